// What the headless samples share, written only against the D3D9 API: options, a device
// without a window, frame timing and reading the back buffer back to a PNG file.
#pragma once

#include <d3d9.h>
#include <d3dx9.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

struct SampleOptions {
    UINT width = 640;
    UINT height = 480;
    unsigned frames = 1;
    unsigned msPerFrame = 40; // the sample's clock advances this much per frame
    std::string output;
};

// Parses --size WxH, --frames N, --ms-per-frame N and --out FILE. Exits on a bad option.
inline SampleOptions parseSampleOptions(int argc, char **argv, const char *defaultOutput)
{
    SampleOptions o;
    o.output = defaultOutput;
    for (int i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : nullptr;
        if (!std::strcmp(a, "--size") && v && std::sscanf(v, "%ux%u", &o.width, &o.height) == 2) ++i;
        else if (!std::strcmp(a, "--frames") && v && (o.frames = unsigned(std::atoi(v))) > 0) ++i;
        else if (!std::strcmp(a, "--ms-per-frame") && v) { o.msPerFrame = unsigned(std::atoi(v)); ++i; }
        else if (!std::strcmp(a, "--out") && v) { o.output = v; ++i; }
        else {
            std::fprintf(stderr, "usage: %s [--size WxH] [--frames N] [--ms-per-frame N] [--out FILE.png]\n", argv[0]);
            std::exit(2);
        }
    }
    return o;
}

// A windowed device with no window: an explicit back buffer size and, when asked, a D16
// depth buffer.
inline IDirect3DDevice9 *createHeadlessDevice(IDirect3D9 *d3d, UINT width, UINT height, bool depth)
{
    D3DPRESENT_PARAMETERS pp;
    ZeroMemory(&pp, sizeof pp);
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferFormat = D3DFMT_UNKNOWN;
    pp.BackBufferWidth = width;
    pp.BackBufferHeight = height;
    pp.EnableAutoDepthStencil = depth;
    pp.AutoDepthStencilFormat = D3DFMT_D16;
    IDirect3DDevice9 *device = NULL;
    if (FAILED(d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, NULL, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp,
                                 &device)))
        return NULL;
    return device;
}

// The standard readback: an offscreen system-memory surface, GetRenderTargetData, save.
inline bool saveBackBuffer(IDirect3DDevice9 *device, const std::string &path)
{
    IDirect3DSurface9 *back = NULL, *copy = NULL;
    bool ok = false;
    if (SUCCEEDED(device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &back))) {
        D3DSURFACE_DESC desc;
        back->GetDesc(&desc);
        if (SUCCEEDED(device->CreateOffscreenPlainSurface(desc.Width, desc.Height, desc.Format, D3DPOOL_SYSTEMMEM,
                                                          &copy, NULL)) &&
            SUCCEEDED(device->GetRenderTargetData(back, copy)))
            ok = SUCCEEDED(D3DXSaveSurfaceToFileA(path.c_str(), D3DXIFF_PNG, copy, NULL, NULL));
    }
    if (copy) copy->Release();
    if (back) back->Release();
    return ok;
}

// Times frames and prints the median.
class FrameTimer {
public:
    void begin() { start_ = std::chrono::steady_clock::now(); }
    void end()
    {
        samples_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count());
    }
    void report(const char *name, UINT width, UINT height) const
    {
        if (samples_.empty()) return;
        std::vector<double> s = samples_;
        std::sort(s.begin(), s.end());
        const double median = s[s.size() / 2];
        std::printf("%s: %ux%u, %zu frames, median %.3f ms/frame (%.1f fps)\n", name, width, height, s.size(), median,
                    1000.0 / median);
    }

private:
    std::chrono::steady_clock::time_point start_;
    std::vector<double> samples_;
};

// The whole life of a headless sample: parse the options, create the device, let the
// sample set it up, render the frames with the sample's clock advanced per frame, report
// the frame time and write the last frame. Returns the process exit code.
struct SampleHooks {
    const char *name;
    HRESULT (*init)(IDirect3DDevice9 *device); // render states and geometry
    void (*render)(IDirect3DDevice9 *device);  // one frame, Clear to Present
    void (*cleanup)();                         // releases what init created
    DWORD *clock;                              // the sample's timeGetTime(), or NULL
    bool depth;                                // a depth buffer, as the SDK tutorial has one
};

inline int runHeadlessSample(int argc, char **argv, const SampleHooks &hooks)
{
    const SampleOptions options = parseSampleOptions(argc, argv, (std::string(hooks.name) + ".png").c_str());
    IDirect3D9 *d3d = Direct3DCreate9(D3D_SDK_VERSION);
    if (!d3d) return 1;
    IDirect3DDevice9 *device = createHeadlessDevice(d3d, options.width, options.height, hooks.depth);
    if (!device) {
        std::fprintf(stderr, "%s: CreateDevice failed\n", hooks.name);
        d3d->Release();
        return 1;
    }
    int status = 1;
    if (SUCCEEDED(hooks.init(device))) {
        FrameTimer timer;
        for (unsigned frame = 0; frame < options.frames; ++frame) {
            if (hooks.clock) *hooks.clock = frame * options.msPerFrame;
            timer.begin();
            hooks.render(device);
            timer.end();
        }
        timer.report(hooks.name, options.width, options.height);
        status = saveBackBuffer(device, options.output) ? 0 : 1;
        if (status == 0) std::printf("%s: wrote %s\n", hooks.name, options.output.c_str());
    }
    hooks.cleanup();
    device->Release();
    d3d->Release();
    return status;
}
