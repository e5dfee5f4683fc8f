// IDirect3DDevice9. The device validates arguments as D3D9 does, keeps the state in a
// DeviceState, and at each draw reduces it to an FfpKey and FfpConstants for the backend.
// Its methods are split by topic: device9.cpp (life cycle, caps, present),
// device9_state.cpp (Set/Get), device9_resources.cpp (Create*), device9_draw.cpp (Clear
// and Draw*), device9_unsupported.cpp (what is not implemented yet).
#pragma once

#include "api/buffer9.h"
#include "api/object_tracker.h"
#include "api/query9.h"
#include "api/state_block9.h"
#include "api/surface9.h"
#include "api/swap_chain9.h"
#include "api/texture9.h"
#include "api/vertex_declaration9.h"
#include "backends/backend.h"
#include "ffp/ffp_key.h"
#include "ffp/vertex_blend.h"
#include "present/capture.h"
#include "present/window_presenter.h"
#include "state/device_state.h"
#include "util/config.h"

#include <d3d9.h>

#include <array>
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace d3d9emu::api {

class Direct3D9;

class Device9 final : public IDirect3DDevice9 {
    friend class DeviceMemory;

public:
    // Creates the device, or returns the HRESULT that CreateDevice should report.
    static HRESULT create(Direct3D9 *parent, const Config &config, D3DDEVTYPE type, HWND focusWindow,
                          DWORD behaviorFlags, D3DPRESENT_PARAMETERS *params, Device9 **out);

    backend::Backend &backend() { return *backend_; }
    Surface9 *implicitBackBuffer() const { return backBuffer_; }
    const D3DPRESENT_PARAMETERS &presentParameters() const { return presentParams_; }
    // A swap chain's Present and GetFrontBufferData (the implicit chain's are the device's).
    HRESULT presentChain(SwapChain9 &chain, const RECT *src, const RECT *dst, HWND window);
    HRESULT frontBufferData(SwapChain9 &chain, IDirect3DSurface9 *dst);
    void beginOcclusionQuery(Query9 *query);
    void endOcclusionQuery(Query9 *query);
    // A child's reference on the device, counted apart so that the leak report can tell
    // when the application's own references are gone.
    void retainForChild();
    void releaseForChild();
    ObjectTracker *tracker() { return tracker_.get(); }
    // Held by every call when the device was created with D3DCREATE_MULTITHREADED.
    std::unique_lock<std::recursive_mutex> lock()
    {
        return multithreaded_ ? std::unique_lock<std::recursive_mutex>(mutex_)
                              : std::unique_lock<std::recursive_mutex>(mutex_, std::defer_lock);
    }
    // Bytes of buffers and surfaces alive, counted by their DeviceMemory; creation fails
    // past the budget, as a card runs out of memory.
    bool memoryFits(uint64_t bytes) const;
    const DeviceState &state() const { return state_; }

    // IUnknown
    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **object) override;
    ULONG STDMETHODCALLTYPE AddRef() override;
    ULONG STDMETHODCALLTYPE Release() override;

    // IDirect3DDevice9
    HRESULT STDMETHODCALLTYPE TestCooperativeLevel() override;
    UINT STDMETHODCALLTYPE GetAvailableTextureMem() override;
    HRESULT STDMETHODCALLTYPE EvictManagedResources() override;
    HRESULT STDMETHODCALLTYPE GetDirect3D(IDirect3D9 **d3d9) override;
    HRESULT STDMETHODCALLTYPE GetDeviceCaps(D3DCAPS9 *caps) override;
    HRESULT STDMETHODCALLTYPE GetDisplayMode(UINT swapChain, D3DDISPLAYMODE *mode) override;
    HRESULT STDMETHODCALLTYPE GetCreationParameters(D3DDEVICE_CREATION_PARAMETERS *params) override;
    HRESULT STDMETHODCALLTYPE SetCursorProperties(UINT x, UINT y, IDirect3DSurface9 *bitmap) override;
    void STDMETHODCALLTYPE SetCursorPosition(int x, int y, DWORD flags) override;
    BOOL STDMETHODCALLTYPE ShowCursor(BOOL show) override;
    HRESULT STDMETHODCALLTYPE CreateAdditionalSwapChain(D3DPRESENT_PARAMETERS *params,
                                                        IDirect3DSwapChain9 **swapChain) override;
    HRESULT STDMETHODCALLTYPE GetSwapChain(UINT index, IDirect3DSwapChain9 **swapChain) override;
    UINT STDMETHODCALLTYPE GetNumberOfSwapChains() override;
    HRESULT STDMETHODCALLTYPE Reset(D3DPRESENT_PARAMETERS *params) override;
    HRESULT STDMETHODCALLTYPE Present(const RECT *src, const RECT *dst, HWND window, const RGNDATA *dirty) override;
    HRESULT STDMETHODCALLTYPE GetBackBuffer(UINT swapChain, UINT index, D3DBACKBUFFER_TYPE type,
                                            IDirect3DSurface9 **surface) override;
    HRESULT STDMETHODCALLTYPE GetRasterStatus(UINT swapChain, D3DRASTER_STATUS *status) override;
    HRESULT STDMETHODCALLTYPE SetDialogBoxMode(BOOL enable) override;
    void STDMETHODCALLTYPE SetGammaRamp(UINT swapChain, DWORD flags, const D3DGAMMARAMP *ramp) override;
    void STDMETHODCALLTYPE GetGammaRamp(UINT swapChain, D3DGAMMARAMP *ramp) override;
    HRESULT STDMETHODCALLTYPE CreateTexture(UINT width, UINT height, UINT levels, DWORD usage, D3DFORMAT format,
                                            D3DPOOL pool, IDirect3DTexture9 **texture, HANDLE *shared) override;
    HRESULT STDMETHODCALLTYPE CreateVolumeTexture(UINT width, UINT height, UINT depth, UINT levels, DWORD usage,
                                                  D3DFORMAT format, D3DPOOL pool, IDirect3DVolumeTexture9 **texture,
                                                  HANDLE *shared) override;
    HRESULT STDMETHODCALLTYPE CreateCubeTexture(UINT edge, UINT levels, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                                                IDirect3DCubeTexture9 **texture, HANDLE *shared) override;
    HRESULT STDMETHODCALLTYPE CreateVertexBuffer(UINT length, DWORD usage, DWORD fvf, D3DPOOL pool,
                                                 IDirect3DVertexBuffer9 **buffer, HANDLE *shared) override;
    HRESULT STDMETHODCALLTYPE CreateIndexBuffer(UINT length, DWORD usage, D3DFORMAT format, D3DPOOL pool,
                                                IDirect3DIndexBuffer9 **buffer, HANDLE *shared) override;
    HRESULT STDMETHODCALLTYPE CreateRenderTarget(UINT width, UINT height, D3DFORMAT format,
                                                 D3DMULTISAMPLE_TYPE multiSample, DWORD quality, BOOL lockable,
                                                 IDirect3DSurface9 **surface, HANDLE *shared) override;
    HRESULT STDMETHODCALLTYPE CreateDepthStencilSurface(UINT width, UINT height, D3DFORMAT format,
                                                        D3DMULTISAMPLE_TYPE multiSample, DWORD quality, BOOL discard,
                                                        IDirect3DSurface9 **surface, HANDLE *shared) override;
    HRESULT STDMETHODCALLTYPE UpdateSurface(IDirect3DSurface9 *src, const RECT *srcRect, IDirect3DSurface9 *dst,
                                            const POINT *dstPoint) override;
    HRESULT STDMETHODCALLTYPE UpdateTexture(IDirect3DBaseTexture9 *src, IDirect3DBaseTexture9 *dst) override;
    HRESULT STDMETHODCALLTYPE GetRenderTargetData(IDirect3DSurface9 *renderTarget, IDirect3DSurface9 *dst) override;
    HRESULT STDMETHODCALLTYPE GetFrontBufferData(UINT swapChain, IDirect3DSurface9 *dst) override;
    HRESULT STDMETHODCALLTYPE StretchRect(IDirect3DSurface9 *src, const RECT *srcRect, IDirect3DSurface9 *dst,
                                          const RECT *dstRect, D3DTEXTUREFILTERTYPE filter) override;
    HRESULT STDMETHODCALLTYPE ColorFill(IDirect3DSurface9 *surface, const RECT *rect, D3DCOLOR color) override;
    HRESULT STDMETHODCALLTYPE CreateOffscreenPlainSurface(UINT width, UINT height, D3DFORMAT format, D3DPOOL pool,
                                                          IDirect3DSurface9 **surface, HANDLE *shared) override;
    HRESULT STDMETHODCALLTYPE SetRenderTarget(DWORD index, IDirect3DSurface9 *surface) override;
    HRESULT STDMETHODCALLTYPE GetRenderTarget(DWORD index, IDirect3DSurface9 **surface) override;
    HRESULT STDMETHODCALLTYPE SetDepthStencilSurface(IDirect3DSurface9 *surface) override;
    HRESULT STDMETHODCALLTYPE GetDepthStencilSurface(IDirect3DSurface9 **surface) override;
    HRESULT STDMETHODCALLTYPE BeginScene() override;
    HRESULT STDMETHODCALLTYPE EndScene() override;
    HRESULT STDMETHODCALLTYPE Clear(DWORD count, const D3DRECT *rects, DWORD flags, D3DCOLOR color, float z,
                                    DWORD stencil) override;
    HRESULT STDMETHODCALLTYPE SetTransform(D3DTRANSFORMSTATETYPE state, const D3DMATRIX *matrix) override;
    HRESULT STDMETHODCALLTYPE GetTransform(D3DTRANSFORMSTATETYPE state, D3DMATRIX *matrix) override;
    HRESULT STDMETHODCALLTYPE MultiplyTransform(D3DTRANSFORMSTATETYPE state, const D3DMATRIX *matrix) override;
    HRESULT STDMETHODCALLTYPE SetViewport(const D3DVIEWPORT9 *viewport) override;
    HRESULT STDMETHODCALLTYPE GetViewport(D3DVIEWPORT9 *viewport) override;
    HRESULT STDMETHODCALLTYPE SetMaterial(const D3DMATERIAL9 *material) override;
    HRESULT STDMETHODCALLTYPE GetMaterial(D3DMATERIAL9 *material) override;
    HRESULT STDMETHODCALLTYPE SetLight(DWORD index, const D3DLIGHT9 *light) override;
    HRESULT STDMETHODCALLTYPE GetLight(DWORD index, D3DLIGHT9 *light) override;
    HRESULT STDMETHODCALLTYPE LightEnable(DWORD index, BOOL enable) override;
    HRESULT STDMETHODCALLTYPE GetLightEnable(DWORD index, BOOL *enable) override;
    HRESULT STDMETHODCALLTYPE SetClipPlane(DWORD index, const float *plane) override;
    HRESULT STDMETHODCALLTYPE GetClipPlane(DWORD index, float *plane) override;
    HRESULT STDMETHODCALLTYPE SetRenderState(D3DRENDERSTATETYPE state, DWORD value) override;
    HRESULT STDMETHODCALLTYPE GetRenderState(D3DRENDERSTATETYPE state, DWORD *value) override;
    HRESULT STDMETHODCALLTYPE CreateStateBlock(D3DSTATEBLOCKTYPE type, IDirect3DStateBlock9 **block) override;
    HRESULT STDMETHODCALLTYPE BeginStateBlock() override;
    HRESULT STDMETHODCALLTYPE EndStateBlock(IDirect3DStateBlock9 **block) override;
    HRESULT STDMETHODCALLTYPE SetClipStatus(const D3DCLIPSTATUS9 *status) override;
    HRESULT STDMETHODCALLTYPE GetClipStatus(D3DCLIPSTATUS9 *status) override;
    HRESULT STDMETHODCALLTYPE GetTexture(DWORD stage, IDirect3DBaseTexture9 **texture) override;
    HRESULT STDMETHODCALLTYPE SetTexture(DWORD stage, IDirect3DBaseTexture9 *texture) override;
    HRESULT STDMETHODCALLTYPE GetTextureStageState(DWORD stage, D3DTEXTURESTAGESTATETYPE type, DWORD *value) override;
    HRESULT STDMETHODCALLTYPE SetTextureStageState(DWORD stage, D3DTEXTURESTAGESTATETYPE type, DWORD value) override;
    HRESULT STDMETHODCALLTYPE GetSamplerState(DWORD sampler, D3DSAMPLERSTATETYPE type, DWORD *value) override;
    HRESULT STDMETHODCALLTYPE SetSamplerState(DWORD sampler, D3DSAMPLERSTATETYPE type, DWORD value) override;
    HRESULT STDMETHODCALLTYPE ValidateDevice(DWORD *passes) override;
    HRESULT STDMETHODCALLTYPE SetPaletteEntries(UINT palette, const PALETTEENTRY *entries) override;
    HRESULT STDMETHODCALLTYPE GetPaletteEntries(UINT palette, PALETTEENTRY *entries) override;
    HRESULT STDMETHODCALLTYPE SetCurrentTexturePalette(UINT palette) override;
    HRESULT STDMETHODCALLTYPE GetCurrentTexturePalette(UINT *palette) override;
    HRESULT STDMETHODCALLTYPE SetScissorRect(const RECT *rect) override;
    HRESULT STDMETHODCALLTYPE GetScissorRect(RECT *rect) override;
    HRESULT STDMETHODCALLTYPE SetSoftwareVertexProcessing(BOOL software) override;
    BOOL STDMETHODCALLTYPE GetSoftwareVertexProcessing() override;
    HRESULT STDMETHODCALLTYPE SetNPatchMode(float segments) override;
    float STDMETHODCALLTYPE GetNPatchMode() override;
    HRESULT STDMETHODCALLTYPE DrawPrimitive(D3DPRIMITIVETYPE type, UINT startVertex, UINT count) override;
    HRESULT STDMETHODCALLTYPE DrawIndexedPrimitive(D3DPRIMITIVETYPE type, INT baseVertex, UINT minIndex,
                                                   UINT numVertices, UINT startIndex, UINT count) override;
    HRESULT STDMETHODCALLTYPE DrawPrimitiveUP(D3DPRIMITIVETYPE type, UINT count, const void *data,
                                              UINT stride) override;
    HRESULT STDMETHODCALLTYPE DrawIndexedPrimitiveUP(D3DPRIMITIVETYPE type, UINT minIndex, UINT numVertices,
                                                     UINT count, const void *indexData, D3DFORMAT indexFormat,
                                                     const void *data, UINT stride) override;
    HRESULT STDMETHODCALLTYPE ProcessVertices(UINT srcStart, UINT destIndex, UINT count,
                                              IDirect3DVertexBuffer9 *dest, IDirect3DVertexDeclaration9 *decl,
                                              DWORD flags) override;
    HRESULT STDMETHODCALLTYPE CreateVertexDeclaration(const D3DVERTEXELEMENT9 *elements,
                                                      IDirect3DVertexDeclaration9 **decl) override;
    HRESULT STDMETHODCALLTYPE SetVertexDeclaration(IDirect3DVertexDeclaration9 *decl) override;
    HRESULT STDMETHODCALLTYPE GetVertexDeclaration(IDirect3DVertexDeclaration9 **decl) override;
    HRESULT STDMETHODCALLTYPE SetFVF(DWORD fvf) override;
    HRESULT STDMETHODCALLTYPE GetFVF(DWORD *fvf) override;
    HRESULT STDMETHODCALLTYPE CreateVertexShader(const DWORD *function, IDirect3DVertexShader9 **shader) override;
    HRESULT STDMETHODCALLTYPE SetVertexShader(IDirect3DVertexShader9 *shader) override;
    HRESULT STDMETHODCALLTYPE GetVertexShader(IDirect3DVertexShader9 **shader) override;
    HRESULT STDMETHODCALLTYPE SetVertexShaderConstantF(UINT start, const float *data, UINT count) override;
    HRESULT STDMETHODCALLTYPE GetVertexShaderConstantF(UINT start, float *data, UINT count) override;
    HRESULT STDMETHODCALLTYPE SetVertexShaderConstantI(UINT start, const int *data, UINT count) override;
    HRESULT STDMETHODCALLTYPE GetVertexShaderConstantI(UINT start, int *data, UINT count) override;
    HRESULT STDMETHODCALLTYPE SetVertexShaderConstantB(UINT start, const BOOL *data, UINT count) override;
    HRESULT STDMETHODCALLTYPE GetVertexShaderConstantB(UINT start, BOOL *data, UINT count) override;
    HRESULT STDMETHODCALLTYPE SetStreamSource(UINT stream, IDirect3DVertexBuffer9 *buffer, UINT offset,
                                              UINT stride) override;
    HRESULT STDMETHODCALLTYPE GetStreamSource(UINT stream, IDirect3DVertexBuffer9 **buffer, UINT *offset,
                                              UINT *stride) override;
    HRESULT STDMETHODCALLTYPE SetStreamSourceFreq(UINT stream, UINT setting) override;
    HRESULT STDMETHODCALLTYPE GetStreamSourceFreq(UINT stream, UINT *setting) override;
    HRESULT STDMETHODCALLTYPE SetIndices(IDirect3DIndexBuffer9 *buffer) override;
    HRESULT STDMETHODCALLTYPE GetIndices(IDirect3DIndexBuffer9 **buffer) override;
    HRESULT STDMETHODCALLTYPE CreatePixelShader(const DWORD *function, IDirect3DPixelShader9 **shader) override;
    HRESULT STDMETHODCALLTYPE SetPixelShader(IDirect3DPixelShader9 *shader) override;
    HRESULT STDMETHODCALLTYPE GetPixelShader(IDirect3DPixelShader9 **shader) override;
    HRESULT STDMETHODCALLTYPE SetPixelShaderConstantF(UINT start, const float *data, UINT count) override;
    HRESULT STDMETHODCALLTYPE GetPixelShaderConstantF(UINT start, float *data, UINT count) override;
    HRESULT STDMETHODCALLTYPE SetPixelShaderConstantI(UINT start, const int *data, UINT count) override;
    HRESULT STDMETHODCALLTYPE GetPixelShaderConstantI(UINT start, int *data, UINT count) override;
    HRESULT STDMETHODCALLTYPE SetPixelShaderConstantB(UINT start, const BOOL *data, UINT count) override;
    HRESULT STDMETHODCALLTYPE GetPixelShaderConstantB(UINT start, BOOL *data, UINT count) override;
    HRESULT STDMETHODCALLTYPE DrawRectPatch(UINT handle, const float *segments,
                                            const D3DRECTPATCH_INFO *info) override;
    HRESULT STDMETHODCALLTYPE DrawTriPatch(UINT handle, const float *segments, const D3DTRIPATCH_INFO *info) override;
    HRESULT STDMETHODCALLTYPE DeletePatch(UINT handle) override;
    HRESULT STDMETHODCALLTYPE CreateQuery(D3DQUERYTYPE type, IDirect3DQuery9 **query) override;

private:
    Device9(Direct3D9 *parent, const Config &config, std::unique_ptr<backend::Backend> backend, D3DDEVTYPE type,
            HWND focusWindow, DWORD behaviorFlags);
    ~Device9();

    HRESULT createSwapChainSurfaces(const D3DPRESENT_PARAMETERS &params);
    // A render-target or depth-stencil texture's level surfaces, made with it.
    void adoptDrawnLevels(TextureImages &texture);
    // What a window shows: through the backend (a Vulkan swap chain) or an SDL presenter,
    // and, after a Present with rectangles, the picture those composed (black before any),
    // which the next such Present draws into and GetFrontBufferData reads.
    struct WindowOutput {
        std::unique_ptr<WindowPresenter> presenter;
        std::unique_ptr<backend::Surface> front;
        bool frontValid = false;
    };
    // Shows `backBuffer` in `window` (null when headless): whole, stretched to the window, or
    // `src` of it (all when null) into `dst` of the window (all when null).
    void show(Surface9 &backBuffer, HWND window, const RECT *src, const RECT *dst);
    void showSurface(backend::Surface &surface, HWND window, WindowOutput &out);
    template <class Make>
    HRESULT createWithin(D3DPOOL pool, uint64_t bytes, Make make);
    void releaseBindings();
    int boundOnlyDefaultPool();
    void resetState();
    void printStatistics() const;

    // draw helpers (device9_draw.cpp)
    HRESULT prepareDraw(D3DPRIMITIVETYPE type, UINT count, backend::DrawCall &call, uint32_t &indexCount);
    HRESULT submitDraw(backend::DrawCall &call);
    HRESULT checkStreams(const backend::VertexStream *up) const;
    HRESULT sourceVertices(const backend::VertexStream *up, uint32_t first, uint32_t count, int64_t instance,
                           backend::DrawCall &call);
    void unsetStreamZero();
    void updateFfp(const FvfLayout &layout, bool worldInVertices);
    VertexDeclaration9 *fvfDeclaration(DWORD fvf);

    // state helpers (device9_state.cpp)
    DeviceState &setTarget();
    HeldStates *recordingHeld();
    LightSlot &lightToSet(DWORD index);
    void setDeclaration(VertexDeclaration9 *declaration);

    ULONG dropReference();

    std::atomic<ULONG> refs_{1};
    std::atomic<ULONG> childRefs_{0}; // of refs_, those held by children
    const bool multithreaded_;
    std::recursive_mutex mutex_;
    std::unique_ptr<ObjectTracker> tracker_; // D3D9EMU_DEBUG=1
    std::atomic<uint64_t> memoryInUse_{0};
    bool lost_ = false; // a failed Reset; only Reset brings the device back
    Direct3D9 *parent_;
    Config config_;
    std::unique_ptr<backend::Backend> backend_;
    D3DDEVICE_CREATION_PARAMETERS creation_{};
    D3DPRESENT_PARAMETERS presentParams_{};
    DeviceState state_;
    Surface9 *backBuffer_ = nullptr;
    Surface9 *autoDepthStencil_ = nullptr;
    bool inScene_ = false;
    std::unique_ptr<FrameCapture> capture_;
    HWND window_ = nullptr; // the device window (an SDL_Window*), null when headless by design
    SwapChain9 *implicitChain_ = nullptr;
    std::map<HWND, WindowOutput> outputs_; // by window: the device's, additional chains', overrides
    uint64_t presents_ = 0;
    std::atomic<int> defaultPoolResources_{0};
    std::vector<Query9 *> occlusionQueries_;
    uint64_t occlusionSamples_ = 0;

    // The texture palettes SetPaletteEntries set, by number, and the current one. No format
    // samples them (P8 is not a texture format here, as on Windows' drivers since DirectX 9).
    std::map<UINT, std::array<PALETTEENTRY, 256>> palettes_;
    UINT currentPalette_ = 0xFFFF; // none chosen yet
    float nPatchSegments_ = 0.0f;  // SetNPatchMode's, kept: no draw is tessellated

    // SetFVF's declarations, one per code, owned by the device.
    std::map<DWORD, VertexDeclaration9 *> fvfDeclarations_;
    std::vector<uint8_t> gathered_; // a draw's vertices gathered from a declaration's streams
    std::vector<uint32_t> alignedIndices_; // a UP draw's indices, when the caller's are misaligned
    std::unique_ptr<BlockContents> recording_; // between BeginStateBlock and EndStateBlock

    BlendSetup blend_; // the draw's vertex blending, from prepareDraw

    // The FFP reduction, kept until a state it reads changes (the declaration included).
    bool ffpDirty_ = true;
    bool ffpWorldInVertices_ = false;
    FfpKey ffpKey_;
    FfpConstants ffpConstants_{};
    uint64_t ffpReductions_ = 0;
    uint64_t ffpReuses_ = 0;
};

} // namespace d3d9emu::api
