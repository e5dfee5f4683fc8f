// compare_images ACTUAL EXPECTED: exits 0 when the images match within the stated tolerance.
//
// Tolerance: every channel of every pixel within 2/255, except at most 0.1% of the pixels
// (rounding at triangle edges may move a pixel centre across an edge between compilers).
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

static bool load(const char *path, int &w, int &h, std::vector<unsigned char> &rgb)
{
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        std::fprintf(stderr, "compare_images: cannot read %s\n", path);
        return false;
    }
    const OIIO::ImageSpec &spec = in->spec();
    w = spec.width;
    h = spec.height;
    rgb.resize(size_t(w) * h * 3);
    const bool ok = in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb.data());
    in->close();
    return ok;
}

int main(int argc, char **argv)
{
    // Against a golden image: at most 1 pixel in 1000 beyond 2/255. With --max-difference N
    // (two backends' pictures of one scene): no channel of any pixel more than N/255 apart,
    // so no pixel covered by one and not the other either.
    int maxDifference = -1;
    if (argc == 5 && std::string(argv[3]) == "--max-difference") maxDifference = std::atoi(argv[4]);
    else if (argc != 3) {
        std::fprintf(stderr, "usage: compare_images ACTUAL EXPECTED [--max-difference N]\n");
        return 2;
    }
    int w1, h1, w2, h2;
    std::vector<unsigned char> a, b;
    if (!load(argv[1], w1, h1, a) || !load(argv[2], w2, h2, b)) return 1;
    if (w1 != w2 || h1 != h2) {
        std::fprintf(stderr, "compare_images: size %dx%d, expected %dx%d\n", w1, h1, w2, h2);
        return 1;
    }
    size_t beyond = 0, beyondMax = 0;
    int worst = 0;
    for (size_t i = 0; i < size_t(w1) * h1; ++i) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[i * 3 + c]) - int(b[i * 3 + c])));
        worst = std::max(worst, d);
        if (d > 2) ++beyond;
        if (maxDifference >= 0 && d > maxDifference) {
            ++beyondMax;
            std::printf("compare_images: pixel (%zu, %zu) differs by %d/255\n", i % size_t(w1), i / size_t(w1), d);
        }
    }
    if (maxDifference >= 0) {
        std::printf("compare_images: max channel difference %d/255 (allowed %d/255)\n", worst, maxDifference);
        return beyondMax == 0 ? 0 : 1;
    }
    const size_t allowed = size_t(w1) * h1 / 1000;
    std::printf("compare_images: max channel difference %d/255, %zu pixels beyond 2/255 (allowed %zu)\n", worst,
                beyond, allowed);
    return beyond <= allowed ? 0 : 1;
}
