// Device9: creation, lifetime, caps, Reset and Present.
#include "api/device9.h"
#include "api/direct3d9.h"
#include "util/frame_clock.h"
#include "util/log.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace d3d9emu::api {

void retainDevice(Device9 *device) { device->retainForChild(); }
void releaseDevice(Device9 *device) { device->releaseForChild(); }
IDirect3DDevice9 *deviceInterface(Device9 *device) { return device; }
std::unique_lock<std::recursive_mutex> lockDevice(Device9 *device) { return device->lock(); }

void trackChild(Device9 *device, TrackedChild *child)
{
    if (ObjectTracker *t = device->tracker()) t->add(child);
}

void untrackChild(Device9 *device, TrackedChild *child)
{
    if (ObjectTracker *t = device->tracker()) t->remove(child);
}

namespace {

// What all buffers and surfaces of one device may take together: the "video memory".
constexpr uint64_t kMemoryBudget = 2ull << 30;

// Checks and completes presentation parameters as CreateDevice and Reset do.
HWND deviceWindow(const D3DPRESENT_PARAMETERS &p, HWND focusWindow)
{
    return p.hDeviceWindow ? p.hDeviceWindow : focusWindow;
}

// Colour and depth bytes of a swap chain.
int64_t swapChainBytes(const D3DPRESENT_PARAMETERS &p)
{
    const backend::SurfaceDesc color{p.BackBufferWidth, p.BackBufferHeight, p.BackBufferFormat, false};
    const backend::SurfaceDesc depth{p.BackBufferWidth, p.BackBufferHeight, p.AutoDepthStencilFormat, true};
    return int64_t(backend::surfaceBytes(color) + (p.EnableAutoDepthStencil ? backend::surfaceBytes(depth) : 0));
}

HRESULT validatePresentParameters(D3DPRESENT_PARAMETERS &p, HWND focusWindow)
{
    if (p.BackBufferCount > D3DPRESENT_BACK_BUFFERS_MAX) {
        p.BackBufferCount = D3DPRESENT_BACK_BUFFERS_MAX;
        return D3DERR_INVALIDCALL;
    }
    if (p.BackBufferCount == 0) p.BackBufferCount = 1;
    if (p.SwapEffect < D3DSWAPEFFECT_DISCARD || p.SwapEffect > D3DSWAPEFFECT_COPY) return D3DERR_INVALIDCALL;
    if (p.SwapEffect == D3DSWAPEFFECT_COPY && p.BackBufferCount > 1) return D3DERR_INVALIDCALL;
    if (p.MultiSampleType != D3DMULTISAMPLE_NONE) return D3DERR_INVALIDCALL;
    if (p.BackBufferFormat == D3DFMT_UNKNOWN) {
        if (!p.Windowed) return D3DERR_INVALIDCALL;
        p.BackBufferFormat = D3DFMT_X8R8G8B8; // windowed: the display's format
    }
    if (!backend::isRenderTargetFormat(p.BackBufferFormat)) return D3DERR_INVALIDCALL;
    if (p.EnableAutoDepthStencil && !backend::isDepthFormat(p.AutoDepthStencilFormat)) return D3DERR_INVALIDCALL;
    const HWND window = deviceWindow(p, focusWindow);
    if (window && !windowAlive(window)) {
        logError("CreateDevice: the window is not (or no longer) a window");
        return D3DERR_INVALIDCALL;
    }
    if (p.BackBufferWidth == 0 || p.BackBufferHeight == 0) {
        // Windowed devices take the window's client size; without a window there is none.
        UINT w = 0, h = 0;
        if (!window || !windowClientSize(window, w, h)) {
            logError("CreateDevice: a device without a window needs BackBufferWidth and BackBufferHeight");
            return D3DERR_INVALIDCALL;
        }
        if (p.BackBufferWidth == 0) p.BackBufferWidth = w;
        if (p.BackBufferHeight == 0) p.BackBufferHeight = h;
    }
    if (p.BackBufferWidth > 16384 || p.BackBufferHeight > 16384) return D3DERR_INVALIDCALL;
    return D3D_OK;
}

} // namespace

HRESULT Device9::create(Direct3D9 *parent, const Config &config, D3DDEVTYPE type, HWND focusWindow,
                        DWORD behaviorFlags, D3DPRESENT_PARAMETERS *params, Device9 **out)
{
    const DWORD vertexProcessing = behaviorFlags & (D3DCREATE_SOFTWARE_VERTEXPROCESSING |
                                                    D3DCREATE_HARDWARE_VERTEXPROCESSING |
                                                    D3DCREATE_MIXED_VERTEXPROCESSING);
    if (vertexProcessing != D3DCREATE_SOFTWARE_VERTEXPROCESSING &&
        vertexProcessing != D3DCREATE_HARDWARE_VERTEXPROCESSING && vertexProcessing != D3DCREATE_MIXED_VERTEXPROCESSING)
        return D3DERR_INVALIDCALL; // exactly one vertex processing flag, as D3D9 requires
    D3DPRESENT_PARAMETERS p = *params;
    HRESULT hr = validatePresentParameters(p, focusWindow);
    if (FAILED(hr)) {
        params->BackBufferCount = p.BackBufferCount;
        return hr;
    }
    if (config.lighting != "per-vertex" && config.lighting != "per-pixel") {
        logError("D3D9EMU_LIGHTING=%s is not a lighting mode (choose: per-vertex, per-pixel)", config.lighting.c_str());
        return D3DERR_NOTAVAILABLE;
    }
    std::unique_ptr<backend::Backend> backend = backend::createBackend(config);
    if (!backend) return D3DERR_NOTAVAILABLE;
    Device9 *device = new Device9(parent, config, std::move(backend), type, focusWindow, behaviorFlags);
    device->window_ = deviceWindow(p, focusWindow);
    hr = device->createSwapChainSurfaces(p);
    if (FAILED(hr)) {
        device->Release();
        return hr;
    }
    device->implicitChain_ = new SwapChain9(device, true, p, device->window_, nullptr);
    *params = p;
    *out = device;
    return D3D_OK;
}

Device9::Device9(Direct3D9 *parent, const Config &config, std::unique_ptr<backend::Backend> backend, D3DDEVTYPE type,
                 HWND focusWindow, DWORD behaviorFlags)
    : multithreaded_((behaviorFlags & D3DCREATE_MULTITHREADED) != 0), parent_(parent), config_(config),
      backend_(std::move(backend))
{
    if (config_.debug) tracker_ = std::make_unique<ObjectTracker>();
    parent_->AddRef();
    creation_.AdapterOrdinal = 0;
    creation_.DeviceType = type;
    creation_.hFocusWindow = focusWindow;
    creation_.BehaviorFlags = behaviorFlags;
    if (!config_.captureDir.empty()) capture_ = std::make_unique<FrameCapture>(config_.captureDir);
}

Device9::~Device9()
{
    if (config_.stats) printStatistics();
    delete implicitChain_;
    outputs_.clear(); // (their surfaces are the backend's)
    delete backBuffer_;
    delete autoDepthStencil_;
    for (auto &[fvf, declaration] : fvfDeclarations_) delete declaration;
    parent_->Release();
}

void Device9::printStatistics() const
{
    const backend::Statistics s = backend_->statistics();
    std::fprintf(stderr,
                 "d3d9emu stats: backend=%s presents=%llu draws=%llu vertices=%llu primitives=%llu "
                 "ffp-reductions=%llu ffp-reuses=%llu keys=%llu routine-cache-hits=%llu\n",
                 backend_->name(), (unsigned long long)presents_, (unsigned long long)s.draws,
                 (unsigned long long)s.vertices, (unsigned long long)s.primitives, (unsigned long long)ffpReductions_,
                 (unsigned long long)ffpReuses_, (unsigned long long)s.keysSeen,
                 (unsigned long long)s.routineCacheHits);
    if (s.compilesShaders)
        std::fprintf(stderr,
                     "d3d9emu stats: shader-compiles=%llu compile-ms=%.1f shader-cache-hits=%llu shader-disk-hits=%llu "
                     "pipelines=%llu pipeline-cache-hits=%llu uber-stand-ins=%llu swapchain-presents=%llu\n",
                     (unsigned long long)s.shaderCompiles, double(s.compileMicros) / 1000.0,
                     (unsigned long long)s.shaderCacheHits, (unsigned long long)s.shaderDiskHits,
                     (unsigned long long)s.pipelines, (unsigned long long)s.pipelineCacheHits,
                     (unsigned long long)s.uberStandIns, (unsigned long long)s.swapchainPresents);
}

HRESULT Device9::createSwapChainSurfaces(const D3DPRESENT_PARAMETERS &p)
{
    backend::SurfaceDesc color{p.BackBufferWidth, p.BackBufferHeight, p.BackBufferFormat, false};
    const bool lockable = (p.Flags & D3DPRESENTFLAG_LOCKABLE_BACKBUFFER) != 0;
    Surface9 *backBuffer = new Surface9(this, true, backend_->createSurface(color), D3DUSAGE_RENDERTARGET,
                                        D3DPOOL_DEFAULT, lockable);
    Surface9 *depth = nullptr;
    if (p.EnableAutoDepthStencil) {
        backend::SurfaceDesc dd{p.BackBufferWidth, p.BackBufferHeight, p.AutoDepthStencilFormat, true};
        depth = new Surface9(this, true, backend_->createSurface(dd), D3DUSAGE_DEPTHSTENCIL, D3DPOOL_DEFAULT, false);
    }
    presentParams_ = p;
    backBuffer_ = backBuffer;
    autoDepthStencil_ = depth;
    resetState();
    // The back buffer starts black, as a cleared swap chain would.
    const D3DRECT all = {0, 0, LONG(p.BackBufferWidth), LONG(p.BackBufferHeight)};
    backend::ClearCall clear;
    clear.renderTarget = &backBuffer_->surface();
    clear.depthStencil = depth ? &depth->surface() : nullptr;
    clear.rects = &all;
    clear.rectCount = 1;
    clear.flags = D3DCLEAR_TARGET | (depth ? D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL : 0);
    clear.color = 0;
    backend_->clear(clear);
    return D3D_OK;
}

void Device9::releaseBindings()
{
    for (StreamSource &s : state_.streams) rebind<VertexBuffer9>(s.buffer, nullptr);
    rebind<IndexBuffer9>(state_.indices, nullptr);
    for (Surface9 *&rt : state_.renderTargets) rebind<Surface9>(rt, nullptr);
    rebind<Surface9>(state_.depthStencil, nullptr);
    for (TextureImages *&t : state_.textures) rebind<TextureImages>(t, nullptr);
    rebind<VertexDeclaration9>(state_.vertexDeclaration, nullptr);
}

// D3DPOOL_DEFAULT resources the application has released that the device still has bound
// (a stream, the indices, a texture, a render target): they do not hold Reset back, since
// programs release their default-pool objects before Reset without unbinding them first,
// and Windows resets. Reset's unbinding then deletes them.
int Device9::boundOnlyDefaultPool()
{
    std::vector<const void *> seen;
    auto released = [&](const TrackedChild *object, D3DPOOL pool) {
        if (!object || object->publicRefs() != 0 || pool != D3DPOOL_DEFAULT) return 0;
        if (std::find(seen.begin(), seen.end(), object) != seen.end()) return 0;
        seen.push_back(object);
        return 1;
    };
    int count = 0;
    for (StreamSource &s : state_.streams) {
        D3DVERTEXBUFFER_DESC desc = {};
        if (s.buffer && SUCCEEDED(s.buffer->GetDesc(&desc))) count += released(s.buffer, desc.Pool);
    }
    D3DINDEXBUFFER_DESC indexDesc = {};
    if (state_.indices && SUCCEEDED(state_.indices->GetDesc(&indexDesc))) count += released(state_.indices, indexDesc.Pool);
    for (TextureImages *t : state_.textures)
        if (t) count += released(&t->tracked(), t->pool());
    for (Surface9 *rt : state_.renderTargets) {
        D3DSURFACE_DESC desc = {};
        if (rt && rt != backBuffer_ && SUCCEEDED(rt->GetDesc(&desc))) count += released(rt, desc.Pool);
    }
    D3DSURFACE_DESC depthDesc = {};
    if (state_.depthStencil && state_.depthStencil != autoDepthStencil_ && SUCCEEDED(state_.depthStencil->GetDesc(&depthDesc)))
        count += released(state_.depthStencil, depthDesc.Pool);
    return count;
}

void Device9::resetState()
{
    releaseBindings();
    state_.setDefaults(presentParams_.EnableAutoDepthStencil != 0);
    rebind<Surface9>(state_.renderTargets[0], backBuffer_);
    rebind<Surface9>(state_.depthStencil, autoDepthStencil_);
    state_.viewport = D3DVIEWPORT9{0, 0, presentParams_.BackBufferWidth, presentParams_.BackBufferHeight, 0.0f, 1.0f};
    state_.scissorRect = RECT{0, 0, LONG(presentParams_.BackBufferWidth), LONG(presentParams_.BackBufferHeight)};
    inScene_ = false;
    ffpDirty_ = true;
}

DeviceMemory::DeviceMemory(Device9 *device, uint64_t bytes, bool blocksReset)
    : device_(device), bytes_(bytes), blocksReset_(blocksReset)
{
    device_->memoryInUse_ += bytes_;
    if (blocksReset_) ++device_->defaultPoolResources_;
}

DeviceMemory::~DeviceMemory()
{
    device_->memoryInUse_ -= bytes_;
    if (blocksReset_) --device_->defaultPoolResources_;
}

void Device9::beginOcclusionQuery(Query9 *query)
{
    if (std::find(occlusionQueries_.begin(), occlusionQueries_.end(), query) == occlusionQueries_.end())
        occlusionQueries_.push_back(query);
}

void Device9::endOcclusionQuery(Query9 *query)
{
    occlusionQueries_.erase(std::remove(occlusionQueries_.begin(), occlusionQueries_.end(), query),
                            occlusionQueries_.end());
}

HRESULT Device9::QueryInterface(REFIID riid, void **object)
{
    if (!object) return E_POINTER;
    if (IsEqualGUID(riid, IID_IUnknown) || IsEqualGUID(riid, IID_IDirect3DDevice9)) {
        AddRef();
        *object = static_cast<IDirect3DDevice9 *>(this);
        return S_OK;
    }
    *object = nullptr;
    return E_NOINTERFACE;
}

ULONG Device9::AddRef() { return ++refs_; }

void Device9::retainForChild()
{
    ++childRefs_;
    ++refs_;
}

void Device9::releaseForChild()
{
    --childRefs_;
    dropReference();
}

bool Device9::memoryFits(uint64_t bytes) const
{
    return bytes <= kMemoryBudget - std::min(kMemoryBudget, memoryInUse_.load());
}

ULONG Device9::Release()
{
    const ULONG r = dropReference();
    // The application has let go of the device, but its objects still hold it.
    if (r != 0 && r == childRefs_ && tracker_) tracker_->reportLeaks(stderr);
    return r;
}

ULONG Device9::dropReference()
{
    if (refs_ == 0) return 0;
    const ULONG r = --refs_;
    if (r == 0) {
        // Bound objects may hold the last private reference to themselves; dropping the
        // bindings frees them, and they no longer hold the device.
        refs_ = 1; // keep the device alive while its children let go
        releaseBindings();
        recording_.reset(); // a block never ended
        refs_ = 0;
        delete this;
    }
    return r;
}

// A windowed device is only lost by a failed Reset, and can be reset at once.
HRESULT Device9::TestCooperativeLevel()
{
    const auto guard = lock(); // Reset writes lost_ under it
    return lost_ ? D3DERR_DEVICENOTRESET : D3D_OK;
}

// What is left of the budget, rounded down to whole megabytes as D3D9 reports it.
UINT Device9::GetAvailableTextureMem() { return UINT((kMemoryBudget - memoryInUse_) & ~uint64_t(0xFFFFF)); }

HRESULT Device9::EvictManagedResources() { return D3D_OK; }

HRESULT Device9::GetDirect3D(IDirect3D9 **d3d9)
{
    const auto guard = lock();
    if (!d3d9) return D3DERR_INVALIDCALL;
    parent_->AddRef();
    *d3d9 = parent_;
    return D3D_OK;
}

HRESULT Device9::GetDeviceCaps(D3DCAPS9 *caps)
{
    const auto guard = lock();
    if (!caps) return D3DERR_INVALIDCALL;
    fillCaps(*caps, creation_.DeviceType);
    return D3D_OK;
}

HRESULT Device9::GetDisplayMode(UINT swapChain, D3DDISPLAYMODE *mode)
{
    const auto guard = lock();
    if (swapChain != 0) return D3DERR_INVALIDCALL;
    return parent_->GetAdapterDisplayMode(0, mode);
}

HRESULT Device9::GetCreationParameters(D3DDEVICE_CREATION_PARAMETERS *params)
{
    const auto guard = lock();
    if (!params) return D3DERR_INVALIDCALL;
    *params = creation_;
    return D3D_OK;
}

// The implicit swap chains: one (additional chains are not counted, nor given by GetSwapChain,
// as Wine's tests record of Windows).
UINT Device9::GetNumberOfSwapChains() { return 1; }

HRESULT Device9::GetSwapChain(UINT index, IDirect3DSwapChain9 **swapChain)
{
    const auto guard = lock();
    if (!swapChain) return D3DERR_INVALIDCALL;
    *swapChain = nullptr;
    if (index != 0) return D3DERR_INVALIDCALL;
    implicitChain_->AddRef();
    *swapChain = implicitChain_;
    return D3D_OK;
}

HRESULT Device9::frontBufferData(SwapChain9 &chain, IDirect3DSurface9 *dst)
{
    const auto guard = lock();
    // The front buffer: what the chain's window shows. That is the back buffer as last
    // presented, or the picture Presents with rectangles composed.
    auto *out = static_cast<Surface9 *>(dst);
    if (!out || out->inFormatMemory() || out->pool() != D3DPOOL_SYSTEMMEM || out->desc().format != D3DFMT_A8R8G8B8)
        return D3DERR_INVALIDCALL;
    auto it = outputs_.find(config_.headless ? nullptr : chain.window());
    backend::Surface &front = it != outputs_.end() && it->second.frontValid ? *it->second.front
                                                                              : chain.backBuffer()->surface();
    const backend::SurfaceDesc &a = front.desc(), &b = out->desc();
    if (a.width != b.width || a.height != b.height) return D3DERR_INVALIDCALL;
    backend_->wait();
    if (a.format == b.format) {
        backend_->copy(front, nullptr, out->surface(), nullptr, backend::CopyFilter::Point);
        return D3D_OK;
    }
    // An X8R8G8B8 picture into the A8R8G8B8 surface: opaque.
    INT fromPitch = 0, toPitch = 0;
    const uint8_t *from = front.lock(nullptr, D3DLOCK_READONLY, &fromPitch);
    uint8_t *to = out->surface().lock(nullptr, 0, &toPitch);
    if (from && to)
        for (UINT y = 0; y < a.height; ++y)
            for (UINT x = 0; x < a.width; ++x) {
                uint32_t p;
                std::memcpy(&p, from + size_t(y) * fromPitch + 4 * x, 4);
                p |= 0xff000000u;
                std::memcpy(to + size_t(y) * toPitch + 4 * x, &p, 4);
            }
    if (from) front.unlock();
    if (to) out->surface().unlock();
    return D3D_OK;
}

HRESULT Device9::Reset(D3DPRESENT_PARAMETERS *params)
{
    const auto guard = lock();
    if (!params) return D3DERR_INVALIDCALL;
    // D3D9 refuses to reset while the application still holds D3DPOOL_DEFAULT resources,
    // or holds the implicit surfaces. Any failed Reset leaves the device lost (documented
    // for Reset): rendering does nothing and Present reports D3DERR_DEVICELOST until a
    // Reset succeeds. The state stays as it was.
    if (defaultPoolResources_ - boundOnlyDefaultPool() > 0 || backBuffer_->publicRefs() > 0 ||
        (autoDepthStencil_ && autoDepthStencil_->publicRefs() > 0)) {
        lost_ = true;
        return D3DERR_INVALIDCALL;
    }
    D3DPRESENT_PARAMETERS p = *params;
    HRESULT hr = validatePresentParameters(p, creation_.hFocusWindow);
    const int64_t growth = swapChainBytes(p) - swapChainBytes(presentParams_);
    if (SUCCEEDED(hr) && growth > 0 && !memoryFits(uint64_t(growth))) hr = D3DERR_OUTOFVIDEOMEMORY;
    if (FAILED(hr)) {
        lost_ = true;
        return hr;
    }
    releaseBindings();
    outputs_.clear(); // the composed pictures are of the old size
    delete backBuffer_;
    delete autoDepthStencil_;
    backBuffer_ = nullptr;
    autoDepthStencil_ = nullptr;
    hr = createSwapChainSurfaces(p);
    lost_ = FAILED(hr);
    if (SUCCEEDED(hr)) *params = p;
    return hr;
}

HRESULT Device9::Present(const RECT *src, const RECT *dst, HWND window, const RGNDATA *)
{
    const auto guard = lock();
    if (window_ && !windowAlive(window_)) return D3DERR_INVALIDCALL; // the window was closed
    if (window && !windowAlive(window)) return D3DERR_INVALIDCALL;
    if (lost_) return D3DERR_DEVICELOST;
    backend_->wait();
    if (capture_) capture_->write(backBuffer_->surface(), presents_); // the frame as drawn
    show(*backBuffer_, window ? window : window_, src, dst);
    ++presents_;
    advanceFrameClock();
    // D3D9EMU_FRAMES=N: after N frames the window is closed as if by its user, so that an
    // unchanged program ends its message loop through WM_CLOSE, WM_DESTROY and WM_QUIT.
    if (window_ && config_.framesToRun && presents_ == config_.framesToRun) requestWindowClose(window_);
    return D3D_OK;
}

HRESULT Device9::GetBackBuffer(UINT swapChain, UINT index, D3DBACKBUFFER_TYPE, IDirect3DSurface9 **surface)
{
    // The type is not looked at (Wine's tests: LEFT, RIGHT and any value give the back buffer).
    const auto guard = lock();
    if (!surface) return D3DERR_INVALIDCALL;
    *surface = nullptr;
    if (swapChain != 0 || index >= presentParams_.BackBufferCount) return D3DERR_INVALIDCALL;
    // Every back buffer of the chain is the same surface: frames are rendered in place.
    backBuffer_->AddRef();
    *surface = backBuffer_;
    return D3D_OK;
}

HRESULT Device9::presentChain(SwapChain9 &chain, const RECT *src, const RECT *dst, HWND window)
{
    if (chain.implicit()) return Present(src, dst, window, nullptr);
    const auto guard = lock();
    const HWND target = window ? window : chain.window();
    if (target && !windowAlive(target)) return D3DERR_INVALIDCALL;
    if (lost_) return D3DERR_DEVICELOST;
    backend_->wait();
    show(*chain.backBuffer(), target, src, dst);
    return D3D_OK;
}

void Device9::showSurface(backend::Surface &surface, HWND window, WindowOutput &out)
{
    if (!window || config_.headless || backend_->present(surface, window)) return;
    if (!out.presenter) out.presenter = std::make_unique<WindowPresenter>(window);
    out.presenter->present(surface);
}

void Device9::show(Surface9 &backBuffer, HWND window, const RECT *src, const RECT *dst)
{
    WindowOutput &out = outputs_[config_.headless ? nullptr : window];
    if (!src && !dst) {
        out.frontValid = false;
        showSurface(backBuffer.surface(), window, out);
        return;
    }
    // The window's picture: its client size (headless: the back buffer's), black at first.
    const backend::SurfaceDesc &b = backBuffer.desc();
    UINT width = b.width, height = b.height;
    if (window && !config_.headless) windowClientSize(window, width, height);
    if (!out.front || out.front->desc().width != width || out.front->desc().height != height ||
        out.front->desc().format != b.format) {
        out.front = backend_->createSurface(backend::SurfaceDesc{width, height, b.format, false});
        out.frontValid = false;
    }
    if (!out.frontValid) {
        backend::ClearCall clear;
        clear.renderTarget = out.front.get();
        clear.flags = D3DCLEAR_TARGET;
        clear.color = 0xff000000;
        backend_->clear(clear);
        out.frontValid = true;
    }
    // Each rectangle clipped to its surface; the clipped source stretched into the clipped
    // destination (point sampled, as the copies are).
    auto clipped = [](const RECT *r, UINT w, UINT h) {
        RECT c = r ? *r : RECT{0, 0, LONG(w), LONG(h)};
        c.left = std::max<LONG>(c.left, 0), c.top = std::max<LONG>(c.top, 0);
        c.right = std::min<LONG>(c.right, LONG(w)), c.bottom = std::min<LONG>(c.bottom, LONG(h));
        return c;
    };
    const RECT s = clipped(src, b.width, b.height), d = clipped(dst, width, height);
    if (s.left < s.right && s.top < s.bottom && d.left < d.right && d.top < d.bottom)
        backend_->copy(backBuffer.surface(), &s, *out.front, &d, backend::CopyFilter::Point);
    showSurface(*out.front, window, out);
}

HRESULT Device9::GetRasterStatus(UINT swapChain, D3DRASTER_STATUS *status)
{
    const auto guard = lock();
    if (swapChain != 0 || !status) return D3DERR_INVALIDCALL;
    status->InVBlank = FALSE;
    status->ScanLine = 0;
    return D3D_OK;
}

HRESULT Device9::SetDialogBoxMode(BOOL) { return D3D_OK; }

void Device9::SetGammaRamp(UINT, DWORD, const D3DGAMMARAMP *) {}

void Device9::GetGammaRamp(UINT, D3DGAMMARAMP *ramp)
{
    const auto guard = lock();
    if (!ramp) return;
    for (int i = 0; i < 256; ++i) ramp->red[i] = ramp->green[i] = ramp->blue[i] = WORD(i * 257);
}

HRESULT Device9::SetCursorProperties(UINT, UINT, IDirect3DSurface9 *bitmap)
{
    const auto guard = lock();
    return bitmap ? D3D_OK : D3DERR_INVALIDCALL;
}

void Device9::SetCursorPosition(int, int, DWORD) {}

BOOL Device9::ShowCursor(BOOL) { return FALSE; }

HRESULT Device9::BeginScene()
{
    const auto guard = lock();
    if (inScene_) return D3DERR_INVALIDCALL;
    inScene_ = true;
    return D3D_OK;
}

HRESULT Device9::EndScene()
{
    const auto guard = lock();
    if (!inScene_) return D3DERR_INVALIDCALL;
    inScene_ = false;
    return D3D_OK;
}

HRESULT Device9::CreateQuery(D3DQUERYTYPE type, IDirect3DQuery9 **query)
{
    const auto guard = lock();
    // D3D9 answers a NULL out-pointer with whether the type is supported.
    if (type != D3DQUERYTYPE_EVENT && type != D3DQUERYTYPE_OCCLUSION) return D3DERR_NOTAVAILABLE;
    if (!query) return D3D_OK;
    *query = new Query9(this, type);
    return D3D_OK;
}

} // namespace d3d9emu::api
