// A scene through the public D3D9 API, on whichever backend D3D9EMU_BACKEND names.
#include "runner/render_d3d9.h"

#include <d3d9.h>
#include <d3dx9.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace conformance {

namespace {

const std::map<std::string, D3DRENDERSTATETYPE> kStates = {
    {"LIGHTING", D3DRS_LIGHTING},
    {"SPECULARENABLE", D3DRS_SPECULARENABLE},
    {"LOCALVIEWER", D3DRS_LOCALVIEWER},
    {"NORMALIZENORMALS", D3DRS_NORMALIZENORMALS},
    {"COLORVERTEX", D3DRS_COLORVERTEX},
    {"DIFFUSEMATERIALSOURCE", D3DRS_DIFFUSEMATERIALSOURCE},
    {"SPECULARMATERIALSOURCE", D3DRS_SPECULARMATERIALSOURCE},
    {"AMBIENTMATERIALSOURCE", D3DRS_AMBIENTMATERIALSOURCE},
    {"EMISSIVEMATERIALSOURCE", D3DRS_EMISSIVEMATERIALSOURCE},
    {"AMBIENT", D3DRS_AMBIENT},
    {"CULLMODE", D3DRS_CULLMODE},
    {"FILLMODE", D3DRS_FILLMODE},
    {"SHADEMODE", D3DRS_SHADEMODE},
    {"ZENABLE", D3DRS_ZENABLE},
    {"ZFUNC", D3DRS_ZFUNC},
    {"ZWRITEENABLE", D3DRS_ZWRITEENABLE},
    {"LASTPIXEL", D3DRS_LASTPIXEL},
    {"TEXTUREFACTOR", D3DRS_TEXTUREFACTOR},
    {"ALPHATESTENABLE", D3DRS_ALPHATESTENABLE},
    {"ALPHAREF", D3DRS_ALPHAREF},
    {"ALPHAFUNC", D3DRS_ALPHAFUNC},
    {"FOGENABLE", D3DRS_FOGENABLE},
    {"FOGCOLOR", D3DRS_FOGCOLOR},
    {"FOGTABLEMODE", D3DRS_FOGTABLEMODE},
    {"FOGVERTEXMODE", D3DRS_FOGVERTEXMODE},
    {"POINTSIZE", D3DRS_POINTSIZE}, {"POINTSIZE_MIN", D3DRS_POINTSIZE_MIN}, {"POINTSIZE_MAX", D3DRS_POINTSIZE_MAX},
    {"POINTSCALEENABLE", D3DRS_POINTSCALEENABLE}, {"POINTSCALE_A", D3DRS_POINTSCALE_A},
    {"POINTSCALE_B", D3DRS_POINTSCALE_B}, {"POINTSCALE_C", D3DRS_POINTSCALE_C},
    {"POINTSPRITEENABLE", D3DRS_POINTSPRITEENABLE},
    {"FOGSTART", D3DRS_FOGSTART},
    {"FOGEND", D3DRS_FOGEND},
    {"FOGDENSITY", D3DRS_FOGDENSITY},
    {"RANGEFOGENABLE", D3DRS_RANGEFOGENABLE},
    {"STENCILENABLE", D3DRS_STENCILENABLE},
    {"STENCILFAIL", D3DRS_STENCILFAIL},
    {"STENCILZFAIL", D3DRS_STENCILZFAIL},
    {"STENCILPASS", D3DRS_STENCILPASS},
    {"STENCILFUNC", D3DRS_STENCILFUNC},
    {"STENCILREF", D3DRS_STENCILREF},
    {"STENCILMASK", D3DRS_STENCILMASK},
    {"STENCILWRITEMASK", D3DRS_STENCILWRITEMASK},
    {"TWOSIDEDSTENCILMODE", D3DRS_TWOSIDEDSTENCILMODE},
    {"CCW_STENCILFAIL", D3DRS_CCW_STENCILFAIL},
    {"CCW_STENCILZFAIL", D3DRS_CCW_STENCILZFAIL},
    {"CCW_STENCILPASS", D3DRS_CCW_STENCILPASS},
    {"CCW_STENCILFUNC", D3DRS_CCW_STENCILFUNC},
    {"DEPTHBIAS", D3DRS_DEPTHBIAS},
    {"CLIPPLANEENABLE", D3DRS_CLIPPLANEENABLE},
    {"CLIPPING", D3DRS_CLIPPING},
    {"SLOPESCALEDEPTHBIAS", D3DRS_SLOPESCALEDEPTHBIAS},
};

const std::map<std::string, D3DTEXTURESTAGESTATETYPE> kStageStates = {
    {"COLOROP", D3DTSS_COLOROP}, {"COLORARG1", D3DTSS_COLORARG1}, {"COLORARG2", D3DTSS_COLORARG2},
    {"ALPHAOP", D3DTSS_ALPHAOP}, {"ALPHAARG1", D3DTSS_ALPHAARG1}, {"ALPHAARG2", D3DTSS_ALPHAARG2},
    {"COLORARG0", D3DTSS_COLORARG0}, {"ALPHAARG0", D3DTSS_ALPHAARG0}, {"RESULTARG", D3DTSS_RESULTARG},
    {"TEXCOORDINDEX", D3DTSS_TEXCOORDINDEX}, {"TEXTURETRANSFORMFLAGS", D3DTSS_TEXTURETRANSFORMFLAGS},
    {"CONSTANT", D3DTSS_CONSTANT}, {"BUMPENVMAT00", D3DTSS_BUMPENVMAT00}, {"BUMPENVMAT01", D3DTSS_BUMPENVMAT01},
    {"BUMPENVMAT10", D3DTSS_BUMPENVMAT10}, {"BUMPENVMAT11", D3DTSS_BUMPENVMAT11},
    {"BUMPENVLSCALE", D3DTSS_BUMPENVLSCALE}, {"BUMPENVLOFFSET", D3DTSS_BUMPENVLOFFSET},
};

const std::map<std::string, D3DSAMPLERSTATETYPE> kSamplerStates = {
    {"ADDRESSU", D3DSAMP_ADDRESSU}, {"ADDRESSV", D3DSAMP_ADDRESSV}, {"ADDRESSW", D3DSAMP_ADDRESSW},
    {"BORDERCOLOR", D3DSAMP_BORDERCOLOR},
    {"MAGFILTER", D3DSAMP_MAGFILTER}, {"MINFILTER", D3DSAMP_MINFILTER}, {"MIPFILTER", D3DSAMP_MIPFILTER},
    {"MIPMAPLODBIAS", D3DSAMP_MIPMAPLODBIAS}, {"MAXMIPLEVEL", D3DSAMP_MAXMIPLEVEL},
};

D3DCOLORVALUE colorValue(const Rgba &c) { return {float(c.r), float(c.g), float(c.b), float(c.a)}; }

D3DMATRIX matrixOf(const double m[16])
{
    D3DMATRIX out;
    for (int i = 0; i < 16; ++i) (&out._11)[i] = float(m[i]);
    return out;
}

D3DPRIMITIVETYPE primitiveOf(const std::string &name, size_t indexCount, UINT &count)
{
    if (name == "trianglelist") return count = UINT(indexCount / 3), D3DPT_TRIANGLELIST;
    if (name == "trianglestrip") return count = UINT(indexCount >= 2 ? indexCount - 2 : 0), D3DPT_TRIANGLESTRIP;
    if (name == "trianglefan") return count = UINT(indexCount >= 2 ? indexCount - 2 : 0), D3DPT_TRIANGLEFAN;
    if (name == "linelist") return count = UINT(indexCount / 2), D3DPT_LINELIST;
    if (name == "pointlist") return count = UINT(indexCount), D3DPT_POINTLIST;
    throw std::runtime_error("unknown primitive " + name);
}

template <class T>
void release(T *&object)
{
    if (object) object->Release();
    object = nullptr;
}

} // namespace

struct D3D9Renderer::Impl {
    IDirect3D9 *d3d = nullptr;
    IDirect3DDevice9 *device = nullptr;
    IDirect3DVertexBuffer9 *vb = nullptr;
    IDirect3DVertexDeclaration9 *declaration = nullptr; // Scene::streams: the vertices in...
    IDirect3DVertexBuffer9 *streams[3] = {};           // ...these, with these strides
    UINT streamStrides[3] = {};
    IDirect3DIndexBuffer9 *ib = nullptr;
    IDirect3DSurface9 *readback = nullptr;
    ID3DXMesh *mesh = nullptr; // a D3DX shape scene's
    std::vector<ID3DXFont *> fonts; // one a text
    std::vector<IDirect3DBaseTexture9 *> textures;
    // By texture: the renderer of the scene it is drawn by (null: its texels are given), and
    // a depth texture's colour target (a pass needs one of the depth buffer's size).
    std::vector<std::unique_ptr<D3D9Renderer>> drawnBy;
    std::vector<IDirect3DSurface9 *> drawnColor;
    IDirect3DStateBlock9 *defaults = nullptr; // the device's states as created: each draw starts from them
    DWORD fvf = 0;
    UINT stride = 0, primitiveCount = 0;
    D3DPRIMITIVETYPE primitive = D3DPT_TRIANGLELIST;
    const Scene *scene = nullptr;

    ~Impl()
    {
        drawnBy.clear();
        for (IDirect3DSurface9 *&c : drawnColor) release(c);
        for (IDirect3DBaseTexture9 *&t : textures) release(t);
        release(defaults);
        release(mesh);
        for (ID3DXFont *&f : fonts) release(f);
        release(vb);
        for (IDirect3DVertexBuffer9 *&b : streams) release(b);
        release(declaration);
        release(ib);
        release(readback);
        release(device);
        release(d3d);
    }
};

namespace {

// The scene's vertices through a vertex declaration, as Scene::streams names it.
void makeStreams(IDirect3DDevice9 *device, const Scene &scene, IDirect3DVertexDeclaration9 *&declaration,
                 IDirect3DVertexBuffer9 *(&streams)[3], UINT (&strides)[3]);

// The scene's D3DX shape, made by D3DXCreate* with the scene's arguments.
HRESULT createShape(IDirect3DDevice9 *device, const Scene &scene, ID3DXMesh **mesh)
{
    const std::vector<double> &a = scene.d3dxArgs;
    auto arg = [&a](size_t i) { return i < a.size() ? a[i] : 0.0; };
    const std::string &shape = scene.d3dxShape;
    if (shape == "box") return D3DXCreateBox(device, float(arg(0)), float(arg(1)), float(arg(2)), mesh, nullptr);
    if (shape == "sphere") return D3DXCreateSphere(device, float(arg(0)), UINT(arg(1)), UINT(arg(2)), mesh, nullptr);
    if (shape == "cylinder")
        return D3DXCreateCylinder(device, float(arg(0)), float(arg(1)), float(arg(2)), UINT(arg(3)), UINT(arg(4)), mesh,
                                  nullptr);
    if (shape == "torus")
        return D3DXCreateTorus(device, float(arg(0)), float(arg(1)), UINT(arg(2)), UINT(arg(3)), mesh, nullptr);
    if (shape == "polygon") return D3DXCreatePolygon(device, float(arg(0)), UINT(arg(1)), mesh, nullptr);
    if (shape == "teapot") return D3DXCreateTeapot(device, mesh, nullptr);
    throw std::runtime_error(scene.name + ": unknown D3DX shape " + shape);
}

} // namespace

void fillD3dxShape(Scene &scene)
{
    setenv("D3D9EMU_BACKEND", "cpu", 1);
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS pp = {};
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferWidth = pp.BackBufferHeight = 8;
    IDirect3DDevice9 *device = nullptr;
    ID3DXMesh *mesh = nullptr;
    if (!d3d || FAILED(d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp, &device)) ||
        FAILED(createShape(device, scene, &mesh)) || mesh->GetFVF() != (D3DFVF_XYZ | D3DFVF_NORMAL)) {
        release(mesh);
        release(device);
        release(d3d);
        throw std::runtime_error(scene.name + ": cannot make its D3DX shape");
    }
    const float *v = nullptr;
    const WORD *idx = nullptr;
    mesh->LockVertexBuffer(D3DLOCK_READONLY, reinterpret_cast<void **>(const_cast<float **>(&v)));
    scene.vertices.assign(mesh->GetNumVertices(), Vertex());
    for (Vertex &x : scene.vertices) {
        for (int k = 0; k < 3; ++k) x.position[k] = *v++;
        for (int k = 0; k < 3; ++k) x.normal[k] = *v++;
    }
    mesh->UnlockVertexBuffer();
    mesh->LockIndexBuffer(D3DLOCK_READONLY, reinterpret_cast<void **>(const_cast<WORD **>(&idx)));
    scene.indices.assign(idx, idx + mesh->GetNumFaces() * 3);
    mesh->UnlockIndexBuffer();
    scene.hasNormal = true;
    release(mesh);
    release(device);
    release(d3d);
}

D3D9Renderer::D3D9Renderer(const std::string &method, const Scene &scene) : impl_(new Impl)
{
    // A method is a backend, optionally with a mode: "cpu", "cpu/per-pixel" (D3D9EMU_LIGHTING),
    // "vulkan/uber" (D3D9EMU_VK_SHADERS).
    const size_t slash = method.find('/');
    const std::string backend = method.substr(0, slash);
    const std::string mode = slash == std::string::npos ? "" : method.substr(slash + 1);
    setenv("D3D9EMU_BACKEND", backend.c_str(), 1);
    unsetenv("D3D9EMU_LIGHTING");
    unsetenv("D3D9EMU_VK_SHADERS");
    if (mode == "uber") setenv("D3D9EMU_VK_SHADERS", "uber", 1);
    else if (!mode.empty()) setenv("D3D9EMU_LIGHTING", mode.c_str(), 1);
    Impl &m = *impl_;
    m.scene = &scene;
    m.d3d = Direct3DCreate9(D3D_SDK_VERSION);
    D3DPRESENT_PARAMETERS pp = {};
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferWidth = UINT(scene.width);
    pp.BackBufferHeight = UINT(scene.height);
    pp.BackBufferFormat = scene.probeAlpha ? D3DFMT_A8R8G8B8 : D3DFMT_X8R8G8B8;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D24S8;
    if (!m.d3d || FAILED(m.d3d->CreateDevice(0, D3DDEVTYPE_HAL, nullptr, D3DCREATE_HARDWARE_VERTEXPROCESSING, &pp,
                                             &m.device)))
        throw std::runtime_error("no device on backend " + backend);
    build(scene);
}

D3D9Renderer::D3D9Renderer(IDirect3DDevice9 *device, const Scene &scene) : impl_(new Impl)
{
    m().scene = &scene;
    m().device = device;
    device->AddRef();
    build(scene);
}

void D3D9Renderer::build(const Scene &scene)
{
    Impl &m = *impl_;
    if (FAILED(m.device->CreateStateBlock(D3DSBT_ALL, &m.defaults)))
        throw std::runtime_error("cannot capture the device's states");
    const size_t weights = scene.blendMatrices.empty() ? 0 : scene.blendMatrices.size() - 1;
    const DWORD blendFvf[4] = {D3DFVF_XYZ, D3DFVF_XYZB1, D3DFVF_XYZB2, D3DFVF_XYZB3};
    m.fvf = scene.transformed ? D3DFVF_XYZRHW : blendFvf[weights];
    if (scene.hasNormal && !scene.transformed) m.fvf |= D3DFVF_NORMAL;
    if (scene.hasPointSize) m.fvf |= D3DFVF_PSIZE;
    if (scene.hasDiffuse) m.fvf |= D3DFVF_DIFFUSE;
    if (scene.hasSpecular) m.fvf |= D3DFVF_SPECULAR;
    if (scene.texCoords > 0) {
        m.fvf |= D3DFVF_TEX1;
        if (scene.texCoords == 1) m.fvf |= D3DFVF_TEXCOORDSIZE1(0);
        else if (scene.texCoords == 3) m.fvf |= D3DFVF_TEXCOORDSIZE3(0);
        else if (scene.texCoords == 4) m.fvf |= D3DFVF_TEXCOORDSIZE4(0);
    }
    std::vector<uint8_t> bytes;
    for (const Vertex &v : scene.vertices) {
        auto put = [&](const void *p, size_t n) {
            bytes.insert(bytes.end(), static_cast<const uint8_t *>(p), static_cast<const uint8_t *>(p) + n);
        };
        const float p[4] = {float(v.position[0]), float(v.position[1]), float(v.position[2]), float(v.position[3])};
        put(p, scene.transformed ? 16 : 12);
        for (size_t i = 0; i < weights; ++i) {
            const float w = float(v.weights[i]);
            put(&w, 4);
        }
        if (m.fvf & D3DFVF_NORMAL) {
            const float n[3] = {float(v.normal[0]), float(v.normal[1]), float(v.normal[2])};
            put(n, 12);
        }
        if (scene.hasPointSize) {
            const float size = float(v.pointSize);
            put(&size, 4);
        }
        if (scene.hasDiffuse) put(&v.diffuse, 4);
        if (scene.hasSpecular) put(&v.specular, 4);
        const float t[4] = {float(v.tex[0]), float(v.tex[1]), float(v.tex[2]), float(v.tex[3])};
        put(t, size_t(scene.texCoords) * 4);
    }
    for (const Texture &t : scene.textures) {
        m.drawnBy.emplace_back();
        m.drawnColor.push_back(nullptr);
        if (t.drawn) { // a render-target or depth-stencil texture, and what draws into it
            const bool depth = t.depthFormat();
            IDirect3DTexture9 *target = nullptr;
            if (FAILED(m.device->CreateTexture(UINT(t.width), UINT(t.height), 1,
                                               depth ? D3DUSAGE_DEPTHSTENCIL : D3DUSAGE_RENDERTARGET,
                                               depth ? D3DFMT_D24S8 : D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT, &target, nullptr)) ||
                (depth && FAILED(m.device->CreateRenderTarget(UINT(t.width), UINT(t.height), D3DFMT_X8R8G8B8,
                                                              D3DMULTISAMPLE_NONE, 0, FALSE, &m.drawnColor.back(), nullptr))))
                throw std::runtime_error("cannot make the drawn texture of " + scene.name);
            m.textures.push_back(target);
            m.drawnBy.back().reset(new D3D9Renderer(m.device, *t.drawn));
            continue;
        }
        const D3DFORMAT format = t.format == "V8U8"       ? D3DFMT_V8U8
                                 : t.format == "X8L8V8U8" ? D3DFMT_X8L8V8U8
                                 : t.format == "L8"       ? D3DFMT_L8
                                                          : D3DFMT_A8R8G8B8;
        const size_t texelBytes = format == D3DFMT_V8U8 ? 2 : format == D3DFMT_L8 ? 1 : 4;
        const UINT levels = UINT(t.levelCount());
        IDirect3DTexture9 *flat = nullptr;
        IDirect3DCubeTexture9 *cube = nullptr;
        IDirect3DVolumeTexture9 *volume = nullptr;
        const HRESULT made =
            t.cube    ? m.device->CreateCubeTexture(UINT(t.width), levels, 0, format, D3DPOOL_MANAGED, &cube, nullptr)
            : t.depth ? m.device->CreateVolumeTexture(UINT(t.width), UINT(t.height), UINT(t.depth), levels, 0, format,
                                                      D3DPOOL_MANAGED, &volume, nullptr)
                      : m.device->CreateTexture(UINT(t.width), UINT(t.height), levels, 0, format, D3DPOOL_MANAGED,
                                                &flat, nullptr);
        if (FAILED(made)) throw std::runtime_error("cannot make a texture of " + scene.name);
        m.textures.push_back(cube ? static_cast<IDirect3DBaseTexture9 *>(cube)
                             : volume ? static_cast<IDirect3DBaseTexture9 *>(volume)
                                      : flat);
        for (size_t i = 0; i < t.levels.size(); ++i) { // a cube's faces one after another
            const UINT face = UINT(i / levels), l = UINT(i % levels);
            D3DLOCKED_BOX r;
            D3DLOCKED_RECT rect;
            const HRESULT locked = cube     ? cube->LockRect(D3DCUBEMAP_FACES(face), l, &rect, nullptr, 0)
                                   : volume ? volume->LockBox(l, &r, nullptr, 0)
                                            : flat->LockRect(l, &rect, nullptr, 0);
            if (FAILED(locked)) throw std::runtime_error("cannot lock a texture");
            if (!volume) r = {rect.Pitch, 0, rect.pBits};
            const int w = std::max(1, t.width >> l), h = std::max(1, t.height >> l);
            const int d = t.depth ? std::max(1, t.depth >> l) : 1;
            if (t.levels[i].size() != size_t(w) * h * d) throw std::runtime_error(scene.name + ": a texture level's size");
            for (int z = 0; z < d; ++z)
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x) // the word's low bytes (little-endian, as D3D9 lays texels out)
                        std::memcpy(static_cast<uint8_t *>(r.pBits) + size_t(z) * r.SlicePitch + size_t(y) * r.RowPitch +
                                        size_t(x) * texelBytes,
                                    &t.levels[i][(size_t(z) * h + y) * w + x], texelBytes);
            if (cube) cube->UnlockRect(D3DCUBEMAP_FACES(face), l);
            else if (volume) volume->UnlockBox(l);
            else flat->UnlockRect(l);
        }
        if (t.lod) m.textures.back()->SetLOD(DWORD(t.lod));
    }
    m.stride = UINT(bytes.size() / std::max<size_t>(scene.vertices.size(), 1));
    void *p = nullptr;
    if (!bytes.empty()) { // a scene of text only has none
        if (FAILED(m.device->CreateVertexBuffer(UINT(bytes.size()), D3DUSAGE_WRITEONLY, m.fvf, D3DPOOL_MANAGED, &m.vb,
                                                nullptr)) ||
            FAILED(m.vb->Lock(0, 0, &p, 0)))
            throw std::runtime_error("cannot make the vertex buffer of " + scene.name);
        std::memcpy(p, bytes.data(), bytes.size());
        m.vb->Unlock();
    }
    if (!scene.streams.empty()) makeStreams(m.device, scene, m.declaration, m.streams, m.streamStrides);
    for (const Text &t : scene.texts) {
        ID3DXFont *font = nullptr;
        if (FAILED(D3DXCreateFontA(m.device, t.height, 0, UINT(t.weight), 1, t.italic, DEFAULT_CHARSET,
                                   OUT_DEFAULT_PRECIS, DEFAULT_QUALITY, DEFAULT_PITCH | FF_DONTCARE, t.face.c_str(),
                                   &font)))
            throw std::runtime_error("cannot make the font of " + scene.name);
        m.fonts.push_back(font);
    }
    if (!scene.indices.empty()) {
        if (FAILED(m.device->CreateIndexBuffer(UINT(scene.indices.size() * 4), D3DUSAGE_WRITEONLY, D3DFMT_INDEX32,
                                               D3DPOOL_MANAGED, &m.ib, nullptr)) ||
            FAILED(m.ib->Lock(0, 0, &p, 0)))
            throw std::runtime_error("cannot make the index buffer of " + scene.name);
        std::memcpy(p, scene.indices.data(), scene.indices.size() * 4);
        m.ib->Unlock();
    }
    m.primitive = primitiveOf(scene.primitive, scene.indices.empty() ? scene.vertices.size() : scene.indices.size(),
                              m.primitiveCount);
    if (!scene.d3dxShape.empty() && FAILED(createShape(m.device, scene, &m.mesh)))
        throw std::runtime_error("cannot make the D3DX shape of " + scene.name);
    m.device->CreateOffscreenPlainSurface(UINT(scene.width), UINT(scene.height),
                                          scene.probeAlpha ? D3DFMT_A8R8G8B8 : D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM,
                                          &m.readback, nullptr);
}

D3D9Renderer::~D3D9Renderer() = default;

namespace {

void makeStreams(IDirect3DDevice9 *device, const Scene &scene, IDirect3DVertexDeclaration9 *&declaration,
                 IDirect3DVertexBuffer9 *(&streams)[3], UINT (&strides)[3])
{
    const bool three = scene.streams == "three";
    if (!three && scene.streams != "packed") throw std::runtime_error(scene.name + ": unknown streams " + scene.streams);
    std::vector<D3DVERTEXELEMENT9> elements;
    std::vector<uint8_t> bytes[3];
    auto element = [&](int stream, BYTE type, BYTE usage, BYTE index, UINT size) {
        elements.push_back({WORD(stream), WORD(strides[stream]), type, D3DDECLMETHOD_DEFAULT, usage, index});
        strides[stream] += size;
    };
    const bool normal = scene.hasNormal && !scene.transformed;
    if (scene.transformed) element(0, D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_POSITIONT, 0, 16);
    else element(0, D3DDECLTYPE_FLOAT3, D3DDECLUSAGE_POSITION, 0, 12);
    if (normal) element(three ? 1 : 0, three ? D3DDECLTYPE_FLOAT3 : D3DDECLTYPE_SHORT4N, D3DDECLUSAGE_NORMAL, 0, three ? 12 : 8);
    if (scene.hasDiffuse) element(three ? 1 : 0, three ? D3DDECLTYPE_D3DCOLOR : D3DDECLTYPE_UBYTE4N, D3DDECLUSAGE_COLOR, 0, 4);
    if (scene.hasSpecular)
        element(three ? 2 : 0, three ? D3DDECLTYPE_D3DCOLOR : D3DDECLTYPE_FLOAT4, D3DDECLUSAGE_COLOR, 1, three ? 4 : 16);
    if (scene.texCoords)
        element(three ? 2 : 0, BYTE(D3DDECLTYPE_FLOAT1 + scene.texCoords - 1), D3DDECLUSAGE_TEXCOORD, 0,
                4 * UINT(scene.texCoords));
    for (const Vertex &v : scene.vertices)
        for (const D3DVERTEXELEMENT9 &e : elements) {
            std::vector<uint8_t> &out = bytes[e.Stream];
            auto put = [&](const void *p, size_t n) {
                out.insert(out.end(), static_cast<const uint8_t *>(p), static_cast<const uint8_t *>(p) + n);
            };
            auto rgba = [](uint32_t c, float f[4]) {
                f[0] = float((c >> 16) & 0xFF) / 255.0f, f[1] = float((c >> 8) & 0xFF) / 255.0f;
                f[2] = float(c & 0xFF) / 255.0f, f[3] = float(c >> 24) / 255.0f;
            };
            if (e.Usage == D3DDECLUSAGE_POSITION || e.Usage == D3DDECLUSAGE_POSITIONT) {
                const float p[4] = {float(v.position[0]), float(v.position[1]), float(v.position[2]), float(v.position[3])};
                put(p, e.Usage == D3DDECLUSAGE_POSITIONT ? 16 : 12);
            } else if (e.Usage == D3DDECLUSAGE_NORMAL && e.Type == D3DDECLTYPE_FLOAT3) {
                const float n[3] = {float(v.normal[0]), float(v.normal[1]), float(v.normal[2])};
                put(n, 12);
            } else if (e.Usage == D3DDECLUSAGE_NORMAL) { // SHORT4N, the fourth unused
                int16_t n[4] = {};
                for (int i = 0; i < 3; ++i) n[i] = int16_t(std::lround(std::clamp(v.normal[i], -1.0, 1.0) * 32767.0));
                put(n, 8);
            } else if (e.Usage == D3DDECLUSAGE_COLOR && e.Type == D3DDECLTYPE_D3DCOLOR) {
                put(e.UsageIndex ? &v.specular : &v.diffuse, 4);
            } else if (e.Usage == D3DDECLUSAGE_COLOR && e.Type == D3DDECLTYPE_UBYTE4N) { // R, G, B, A bytes
                const uint32_t c = v.diffuse;
                const uint8_t b[4] = {uint8_t(c >> 16), uint8_t(c >> 8), uint8_t(c), uint8_t(c >> 24)};
                put(b, 4);
            } else if (e.Usage == D3DDECLUSAGE_COLOR) { // FLOAT4
                float f[4];
                rgba(e.UsageIndex ? v.specular : v.diffuse, f);
                put(f, 16);
            } else {
                const float t[4] = {float(v.tex[0]), float(v.tex[1]), float(v.tex[2]), float(v.tex[3])};
                put(t, 4 * size_t(scene.texCoords));
            }
        }
    elements.push_back(D3DDECL_END());
    if (FAILED(device->CreateVertexDeclaration(elements.data(), &declaration)))
        throw std::runtime_error("cannot make the vertex declaration of " + scene.name);
    for (int i = 0; i < 3; ++i) {
        if (bytes[i].empty()) continue;
        void *p = nullptr;
        if (FAILED(device->CreateVertexBuffer(UINT(bytes[i].size()), D3DUSAGE_WRITEONLY, 0, D3DPOOL_MANAGED,
                                              &streams[i], nullptr)) ||
            FAILED(streams[i]->Lock(0, 0, &p, 0)))
            throw std::runtime_error("cannot make a vertex stream of " + scene.name);
        std::memcpy(p, bytes[i].data(), bytes[i].size());
        streams[i]->Unlock();
    }
}

} // namespace

void D3D9Renderer::draw(size_t frame, uint32_t clearColor, bool present)
{
    Impl &m = *impl_;
    const Scene &s = *m.scene;
    IDirect3DDevice9 *d = m.device;
    for (size_t i = 0; i < m.textures.size(); ++i) {
        if (!m.drawnBy[i]) continue;
        IDirect3DSurface9 *back = nullptr, *depth = nullptr, *level = nullptr;
        d->GetRenderTarget(0, &back);
        d->GetDepthStencilSurface(&depth);
        static_cast<IDirect3DTexture9 *>(m.textures[i])->GetSurfaceLevel(0, &level);
        if (m.drawnColor[i]) {
            d->SetRenderTarget(0, m.drawnColor[i]);
            d->SetDepthStencilSurface(level);
        } else {
            d->SetRenderTarget(0, level);
        }
        m.drawnBy[i]->draw(frame, s.textures[i].drawn->clearColor, false);
        d->SetRenderTarget(0, back);
        d->SetDepthStencilSurface(depth);
        release(level);
        release(back);
        release(depth);
    }
    m.defaults->Apply();
    const D3DVIEWPORT9 whole = {0, 0, DWORD(s.width), DWORD(s.height), 0.0f, 1.0f}; // (the block's is the device's)
    d->SetViewport(&whole);
    IDirect3DStateBlock9 *block = nullptr;
    if (s.stateBlock == "recorded" && FAILED(d->BeginStateBlock()))
        throw std::runtime_error(s.name + ": BeginStateBlock failed");
    for (const auto &[name, value] : s.renderStates) {
        auto it = kStates.find(name);
        if (it == kStates.end()) throw std::runtime_error(s.name + ": unknown render state " + name);
        d->SetRenderState(it->second, value);
    }
    for (size_t st = 0; st < s.stages.size(); ++st)
        for (const auto &[name, value] : s.stages[st]) {
            auto it = kStageStates.find(name);
            if (it == kStageStates.end()) throw std::runtime_error(s.name + ": unknown texture stage state " + name);
            d->SetTextureStageState(DWORD(st), it->second, value);
        }
    for (size_t st = 0; st < s.samplers.size(); ++st)
        for (const auto &[name, value] : s.samplers[st]) {
            auto it = kSamplerStates.find(name);
            if (it == kSamplerStates.end()) throw std::runtime_error(s.name + ": unknown sampler state " + name);
            d->SetSamplerState(DWORD(st), it->second, value);
        }
    for (size_t i = 0; i < s.textures.size(); ++i) d->SetTexture(DWORD(s.textures[i].stage), m.textures[i]);
    const D3DMATRIX textureMatrix = matrixOf(s.textureMatrix);
    d->SetTransform(D3DTS_TEXTURE0, &textureMatrix);
    const D3DMATRIX world = matrixOf(s.world), view = matrixOf(s.view), projection = matrixOf(s.projection);
    d->SetTransform(D3DTS_WORLD, &world);
    for (size_t i = 0; i < s.blendMatrices.size(); ++i) { // WORLDMATRIX(0) is the world matrix
        const D3DMATRIX blend = matrixOf(s.blendMatrices[i].data());
        d->SetTransform(D3DTS_WORLDMATRIX(i), &blend);
    }
    if (!s.blendMatrices.empty()) d->SetRenderState(D3DRS_VERTEXBLEND, DWORD(s.blendMatrices.size() - 1));
    d->SetTransform(D3DTS_VIEW, &view);
    d->SetTransform(D3DTS_PROJECTION, &projection);
    D3DMATERIAL9 mat = {colorValue(s.material.diffuse), colorValue(s.material.ambient), colorValue(s.material.specular),
                        colorValue(s.material.emissive), float(s.material.power)};
    d->SetMaterial(&mat);
    for (const Light &l : s.lightsOf(frame)) {
        D3DLIGHT9 x = {};
        x.Type = D3DLIGHTTYPE(l.type);
        x.Diffuse = colorValue(l.diffuse);
        x.Specular = colorValue(l.specular);
        x.Ambient = colorValue(l.ambient);
        x.Position = {float(l.position[0]), float(l.position[1]), float(l.position[2])};
        x.Direction = {float(l.direction[0]), float(l.direction[1]), float(l.direction[2])};
        x.Range = float(l.range);
        x.Falloff = float(l.falloff);
        x.Attenuation0 = float(l.attenuation[0]);
        x.Attenuation1 = float(l.attenuation[1]);
        x.Attenuation2 = float(l.attenuation[2]);
        x.Theta = float(l.theta);
        x.Phi = float(l.phi);
        d->SetLight(l.index, &x);
        d->LightEnable(l.index, l.enabled);
    }
    for (size_t i = 0; i < s.clipPlanes.size(); ++i) {
        const float plane[4] = {float(s.clipPlanes[i][0]), float(s.clipPlanes[i][1]), float(s.clipPlanes[i][2]),
                                float(s.clipPlanes[i][3])};
        d->SetClipPlane(DWORD(i), plane);
    }
    if (s.stateBlock == "recorded") {
        if (FAILED(d->EndStateBlock(&block))) throw std::runtime_error(s.name + ": EndStateBlock failed");
    } else if (s.stateBlock == "captured") {
        if (FAILED(d->CreateStateBlock(D3DSBT_ALL, &block))) throw std::runtime_error(s.name + ": CreateStateBlock failed");
        // Spoiled: what the block must put back.
        const D3DMATRIX spoiled = {{{2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 1, 1, 1}}};
        d->SetTransform(D3DTS_WORLD, &spoiled);
        d->SetTransform(D3DTS_VIEW, &spoiled);
        d->SetTransform(D3DTS_TEXTURE0, &spoiled);
        d->SetRenderState(D3DRS_LIGHTING, !s.state("LIGHTING", TRUE));
        d->SetRenderState(D3DRS_CULLMODE, D3DCULL_CW);
        d->SetRenderState(D3DRS_FOGENABLE, TRUE);
        const D3DMATERIAL9 black = {};
        d->SetMaterial(&black);
        for (const Light &l : s.lightsOf(frame)) d->LightEnable(l.index, !l.enabled);
        for (DWORD st = 0; st < 8; ++st) d->SetTexture(st, nullptr);
        d->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_DISABLE);
    } else if (!s.stateBlock.empty()) {
        throw std::runtime_error(s.name + ": unknown state_block " + s.stateBlock);
    }
    if (block) {
        block->Apply();
        block->Release();
    }
    d->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, clearColor, 1.0f, 0);
    d->BeginScene();
    d->SetFVF(m.fvf);
    d->SetStreamSource(0, m.vb, 0, m.stride);
    if (m.declaration) {
        d->SetVertexDeclaration(m.declaration);
        for (UINT i = 0; i < 3; ++i) d->SetStreamSource(i, m.streams[i], 0, m.streamStrides[i]);
    }
    if (m.mesh) {
        m.mesh->DrawSubset(0); // SetFVF, SetStreamSource, SetIndices and the draw, as D3DX does them
    } else if (m.primitiveCount && m.vb) {
        if (m.ib) {
            d->SetIndices(m.ib);
            d->DrawIndexedPrimitive(m.primitive, 0, 0, UINT(s.vertices.size()), 0, m.primitiveCount);
        } else {
            d->DrawPrimitive(m.primitive, 0, m.primitiveCount);
        }
    }
    for (size_t i = 0; i < s.texts.size(); ++i) {
        const Text &t = s.texts[i];
        RECT at = {t.x, t.y, t.x, t.y};
        m.fonts[i]->DrawTextA(nullptr, t.text.c_str(), -1, &at, DT_LEFT | DT_TOP | DT_SINGLELINE | DT_NOCLIP, t.color);
    }
    d->EndScene();
    if (present) d->Present(nullptr, nullptr, nullptr, nullptr);
}

std::vector<uint32_t> D3D9Renderer::pixels()
{
    Impl &m = *impl_;
    IDirect3DSurface9 *back = nullptr;
    std::vector<uint32_t> out(size_t(m.scene->width) * m.scene->height);
    m.device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &back);
    D3DLOCKED_RECT lr;
    if (SUCCEEDED(m.device->GetRenderTargetData(back, m.readback)) &&
        SUCCEEDED(m.readback->LockRect(&lr, nullptr, D3DLOCK_READONLY))) {
        for (int y = 0; y < m.scene->height; ++y)
            std::memcpy(&out[size_t(y) * m.scene->width], static_cast<uint8_t *>(lr.pBits) + size_t(y) * lr.Pitch,
                        size_t(m.scene->width) * 4);
        m.readback->UnlockRect();
    }
    release(back);
    return out;
}

Image D3D9Renderer::render(size_t frame)
{
    // Rendered over two clear colours: a pixel the primitives covered is the same in both.
    draw(frame, 0xFF010203u);
    const std::vector<uint32_t> a = pixels();
    draw(frame, 0xFFFEFDFCu);
    const std::vector<uint32_t> b = pixels();
    Image image;
    image.width = m().scene->width;
    image.height = m().scene->height;
    image.pixels.resize(a.size());
    image.covered.resize(a.size());
    const uint32_t clear = m().scene->clearColor | 0xFF000000u;
    if (!m().scene->texts.empty()) {
        // Text blends its glyphs' edges into what is behind: a pixel is covered where the
        // draw changed either clear colour, and its value is the draw over the scene's own.
        draw(frame, clear);
        const std::vector<uint32_t> c = pixels();
        for (size_t i = 0; i < a.size(); ++i) {
            image.covered[i] = (a[i] | 0xFF000000u) != 0xFF010203u || (b[i] | 0xFF000000u) != 0xFFFEFDFCu;
            image.pixels[i] = image.covered[i] ? c[i] : clear;
        }
        return image;
    }
    for (size_t i = 0; i < a.size(); ++i) {
        image.covered[i] = a[i] == b[i];
        image.pixels[i] = image.covered[i] ? a[i] : clear;
    }
    return image;
}

double D3D9Renderer::millisecondsPerFrame(size_t frame, int minimumFrames)
{
    using clock = std::chrono::steady_clock;
    std::vector<double> times;
    const auto start = clock::now();
    while (int(times.size()) < minimumFrames || std::chrono::duration<double>(clock::now() - start).count() < 0.05) {
        const auto t0 = clock::now();
        draw(frame, 0xFF000000u);
        times.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
        if (times.size() >= 1000) break;
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

bool D3D9Renderer::laterDrawsUnaffected()
{
    // After the scene, a plain pre-transformed quad in fresh state must come out exactly.
    IDirect3DDevice9 *d = m().device;
    d->SetRenderState(D3DRS_LIGHTING, FALSE);
    d->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    d->SetRenderState(D3DRS_FILLMODE, D3DFILL_SOLID);
    d->SetRenderState(D3DRS_SHADEMODE, D3DSHADE_GOURAUD);
    d->SetRenderState(D3DRS_ZFUNC, D3DCMP_ALWAYS);
    d->SetRenderState(D3DRS_SPECULARENABLE, FALSE);
    d->SetRenderState(D3DRS_FOGENABLE, FALSE);
    d->SetRenderState(D3DRS_ALPHATESTENABLE, FALSE);
    d->SetRenderState(D3DRS_STENCILENABLE, FALSE);
    d->SetRenderState(D3DRS_DEPTHBIAS, 0);
    d->SetRenderState(D3DRS_SLOPESCALEDEPTHBIAS, 0);
    for (DWORD st = 0; st < 8; ++st) d->SetTexture(st, nullptr);
    d->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    d->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_DIFFUSE);
    d->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
    d->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_DIFFUSE);
    d->SetTextureStageState(0, D3DTSS_RESULTARG, D3DTA_CURRENT);
    d->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_DISABLE);
    struct {
        float x, y, z, rhw;
        DWORD c;
    } quad[4] = {{0, 0, 0.5f, 1, 0xff336699u}, {8, 0, 0.5f, 1, 0xff336699u}, {0, 8, 0.5f, 1, 0xff336699u},
                 {8, 8, 0.5f, 1, 0xff336699u}};
    d->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff000000u, 1.0f, 0);
    d->BeginScene();
    d->SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE);
    d->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof quad[0]);
    d->EndScene();
    const std::vector<uint32_t> px = pixels();
    const int w = m().scene->width;
    for (int y = 0; y < 8 && y < m().scene->height; ++y)
        for (int x = 0; x < 8 && x < w; ++x)
            if (px[size_t(y) * w + x] != 0xff336699u) return false;
    return px.size() > size_t(8 * w) ? px[size_t(9) * w + 9] == 0xff000000u : true;
}

} // namespace conformance
