#include "formats/texture_formats.h"

#include <algorithm>
#include <cstring>

namespace d3d9emu {

TextureFormatInfo textureFormatInfo(D3DFORMAT format)
{
    switch (format) {
    case D3DFMT_A8R8G8B8: return {true, false, 4, true};
    case D3DFMT_X8R8G8B8: return {true, false, 4, false};
    case D3DFMT_R5G6B5: return {true, false, 2, false};
    case D3DFMT_X1R5G5B5: return {true, false, 2, false};
    case D3DFMT_A1R5G5B5: return {true, false, 2, true};
    case D3DFMT_A4R4G4B4: return {true, false, 2, true};
    case D3DFMT_L8: return {true, false, 1, false};
    case D3DFMT_A8: return {true, false, 1, true};
    case D3DFMT_A8L8: return {true, false, 2, true};
    case D3DFMT_V8U8: return {true, false, 2, false};
    case D3DFMT_L6V5U5: return {true, false, 2, false};
    case D3DFMT_X8L8V8U8: return {true, false, 4, false};
    case D3DFMT_DXT1: return {true, true, 8, true};
    case D3DFMT_DXT2: case D3DFMT_DXT3: case D3DFMT_DXT4: case D3DFMT_DXT5: return {true, true, 16, true};
    default: return {};
    }
}

uint32_t levelPitch(D3DFORMAT format, uint32_t width)
{
    const TextureFormatInfo f = textureFormatInfo(format);
    return f.compressed ? (width + 3) / 4 * f.bytes : width * f.bytes;
}

uint32_t levelRows(D3DFORMAT format, uint32_t height)
{
    return textureFormatInfo(format).compressed ? (height + 3) / 4 : height;
}

uint64_t levelBytes(D3DFORMAT format, uint32_t width, uint32_t height)
{
    return uint64_t(levelPitch(format, width)) * levelRows(format, height);
}

bool validImageRect(D3DFORMAT format, uint32_t width, uint32_t height, const RECT *rect)
{
    if (!rect) return true;
    if (rect->left < 0 || rect->top < 0 || rect->left >= rect->right || rect->top >= rect->bottom ||
        uint32_t(rect->right) > width || uint32_t(rect->bottom) > height)
        return false;
    if (!textureFormatInfo(format).compressed) return true;
    return rect->left % 4 == 0 && rect->top % 4 == 0 && (rect->right % 4 == 0 || uint32_t(rect->right) == width) &&
           (rect->bottom % 4 == 0 || uint32_t(rect->bottom) == height);
}

size_t imageRectOffset(D3DFORMAT format, uint32_t pitch, const RECT &rect)
{
    const TextureFormatInfo f = textureFormatInfo(format);
    const size_t unit = f.compressed ? 4 : 1;
    return size_t(rect.top) / unit * pitch + size_t(rect.left) / unit * f.bytes;
}

void copyImageRect(D3DFORMAT format, const RECT &rect, const uint8_t *src, size_t srcPitch, uint8_t *dst,
                   uint32_t dstPitch)
{
    const TextureFormatInfo f = textureFormatInfo(format);
    const LONG unit = f.compressed ? 4 : 1;
    const size_t row = size_t((rect.right - rect.left + unit - 1) / unit) * f.bytes;
    uint8_t *to = dst + imageRectOffset(format, dstPitch, rect);
    for (LONG y = 0; y < (rect.bottom + unit - 1) / unit - rect.top / unit; ++y)
        std::memcpy(to + size_t(y) * dstPitch, src + size_t(y) * srcPitch, row);
}

unsigned fullMipCount(uint32_t width, uint32_t height)
{
    unsigned n = 1;
    for (uint32_t s = std::max(width, height); s > 1; s >>= 1) ++n;
    return n;
}

namespace {

// n-bit channel to 8 bits by bit replication: exactly round(v * 255 / (2^n - 1)).
inline uint32_t expand(uint32_t v, int bits)
{
    v <<= 8 - bits;
    return v | (v >> bits); // bits >= 4: one copy of the top bits fills the rest
}

inline uint32_t argb(uint32_t a, uint32_t r, uint32_t g, uint32_t b) { return a << 24 | r << 16 | g << 8 | b; }

// A signed component s of range `max` (127 for 8 bits, 15 for 5) as a biased byte:
// 128 + 127 x s / max, the most negative value clamped to -1.
inline uint32_t biased(int s, int max)
{
    const int v = s * 127 / max;
    return uint32_t(128 + (v < -127 ? -127 : v));
}

inline uint16_t load16(const uint8_t *p)
{
    uint16_t v;
    std::memcpy(&v, p, 2);
    return v;
}

uint32_t rgb565(uint16_t c)
{
    return argb(0xFF, expand(c >> 11, 5), expand((c >> 5) & 0x3F, 6), expand(c & 0x1F, 5));
}

// One DXT colour block (8 bytes) into 16 pixels; `fourColors` forces the opaque mode
// (DXT2-5 always use four colours).
void decodeColorBlock(const uint8_t *b, bool fourColors, uint32_t out[16])
{
    const uint16_t c0 = load16(b), c1 = load16(b + 2);
    const uint32_t p0 = rgb565(c0), p1 = rgb565(c1);
    auto ch = [](uint32_t p, int shift) { return (p >> shift) & 0xFF; };
    uint32_t palette[4] = {p0, p1, 0, 0};
    if (fourColors || c0 > c1) {
        palette[2] = argb(0xFF, (2 * ch(p0, 16) + ch(p1, 16) + 1) / 3, (2 * ch(p0, 8) + ch(p1, 8) + 1) / 3,
                          (2 * ch(p0, 0) + ch(p1, 0) + 1) / 3);
        palette[3] = argb(0xFF, (ch(p0, 16) + 2 * ch(p1, 16) + 1) / 3, (ch(p0, 8) + 2 * ch(p1, 8) + 1) / 3,
                          (ch(p0, 0) + 2 * ch(p1, 0) + 1) / 3);
    } else {
        palette[2] = argb(0xFF, (ch(p0, 16) + ch(p1, 16)) / 2, (ch(p0, 8) + ch(p1, 8)) / 2, (ch(p0, 0) + ch(p1, 0)) / 2);
        palette[3] = 0; // transparent black
    }
    uint32_t bits;
    std::memcpy(&bits, b + 4, 4);
    for (int i = 0; i < 16; ++i) out[i] = palette[(bits >> (2 * i)) & 3];
}

void decodeBlock(D3DFORMAT format, const uint8_t *b, uint32_t out[16])
{
    if (format == D3DFMT_DXT1) {
        decodeColorBlock(b, false, out);
        return;
    }
    decodeColorBlock(b + 8, true, out);
    uint8_t alpha[16];
    if (format == D3DFMT_DXT2 || format == D3DFMT_DXT3) {
        for (int i = 0; i < 16; ++i) alpha[i] = uint8_t(expand((b[i / 2] >> (4 * (i & 1))) & 0xF, 4));
    } else {
        const uint32_t a0 = b[0], a1 = b[1];
        uint32_t palette[8] = {a0, a1};
        if (a0 > a1) {
            for (uint32_t i = 1; i < 7; ++i) palette[i + 1] = ((7 - i) * a0 + i * a1 + 3) / 7;
        } else {
            for (uint32_t i = 1; i < 5; ++i) palette[i + 1] = ((5 - i) * a0 + i * a1 + 2) / 5;
            palette[6] = 0;
            palette[7] = 255;
        }
        uint64_t bits = 0;
        for (int i = 0; i < 6; ++i) bits |= uint64_t(b[2 + i]) << (8 * i);
        for (int i = 0; i < 16; ++i) alpha[i] = uint8_t(palette[(bits >> (3 * i)) & 7]);
    }
    for (int i = 0; i < 16; ++i) out[i] = (out[i] & 0x00FFFFFFu) | uint32_t(alpha[i]) << 24;
    // DXT2 and DXT4 hold colours premultiplied by alpha; they are sampled as stored, as
    // D3D9's fixed function does (no unpremultiply).
}

} // namespace

void decodeToArgb(D3DFORMAT format, const uint8_t *src, uint32_t pitch, uint32_t width, uint32_t height,
                  uint32_t *out)
{
    const TextureFormatInfo f = textureFormatInfo(format);
    if (f.compressed) {
        for (uint32_t by = 0; by < (height + 3) / 4; ++by)
            for (uint32_t bx = 0; bx < (width + 3) / 4; ++bx) {
                uint32_t block[16];
                decodeBlock(format, src + size_t(by) * pitch + size_t(bx) * f.bytes, block);
                for (uint32_t y = 0; y < 4 && by * 4 + y < height; ++y)
                    for (uint32_t x = 0; x < 4 && bx * 4 + x < width; ++x)
                        out[size_t(by * 4 + y) * width + bx * 4 + x] = block[y * 4 + x];
            }
        return;
    }
    for (uint32_t y = 0; y < height; ++y) {
        const uint8_t *row = src + size_t(y) * pitch;
        uint32_t *o = out + size_t(y) * width;
        for (uint32_t x = 0; x < width; ++x) {
            uint32_t v = 0;
            switch (format) {
            case D3DFMT_A8R8G8B8: std::memcpy(&v, row + 4 * x, 4); break;
            case D3DFMT_X8R8G8B8: std::memcpy(&v, row + 4 * x, 4); v |= 0xFF000000u; break;
            case D3DFMT_R5G6B5: v = rgb565(load16(row + 2 * x)); break;
            case D3DFMT_X1R5G5B5:
            case D3DFMT_A1R5G5B5: {
                const uint16_t c = load16(row + 2 * x);
                const uint32_t a = format == D3DFMT_X1R5G5B5 || (c & 0x8000) ? 0xFF : 0;
                v = argb(a, expand((c >> 10) & 0x1F, 5), expand((c >> 5) & 0x1F, 5), expand(c & 0x1F, 5));
                break;
            }
            case D3DFMT_A4R4G4B4: {
                const uint16_t c = load16(row + 2 * x);
                v = argb(expand(c >> 12, 4), expand((c >> 8) & 0xF, 4), expand((c >> 4) & 0xF, 4), expand(c & 0xF, 4));
                break;
            }
            case D3DFMT_L8: v = argb(0xFF, row[x], row[x], row[x]); break;
            case D3DFMT_A8: v = argb(row[x], 0, 0, 0); break;
            case D3DFMT_A8L8: v = argb(row[2 * x + 1], row[2 * x], row[2 * x], row[2 * x]); break;
            case D3DFMT_V8U8: v = argb(0xFF, biased(int8_t(row[2 * x]), 127), biased(int8_t(row[2 * x + 1]), 127), 0xFF); break;
            case D3DFMT_X8L8V8U8:
                v = argb(0xFF, biased(int8_t(row[4 * x]), 127), biased(int8_t(row[4 * x + 1]), 127), row[4 * x + 2]);
                break;
            case D3DFMT_L6V5U5: {
                const uint16_t c = load16(row + 2 * x);
                auto s5 = [](uint32_t bits) { return int(bits & 0x10 ? int(bits) - 32 : int(bits)); };
                v = argb(0xFF, biased(s5(c & 0x1F), 15), biased(s5((c >> 5) & 0x1F), 15), expand(c >> 10, 6));
                break;
            }
            default: break;
            }
            o[x] = v;
        }
    }
}

namespace {

inline uint32_t quantize(uint32_t v8, int bits) { return (v8 * ((1u << bits) - 1) + 127) / 255; }

inline uint32_t channel(uint32_t p, int shift) { return (p >> shift) & 0xFF; }

uint16_t to565(uint32_t p)
{
    return uint16_t(quantize(channel(p, 16), 5) << 11 | quantize(channel(p, 8), 6) << 5 | quantize(channel(p, 0), 5));
}

// A colour block from the 16 pixels' bounding box: endpoints its corners, each pixel the
// nearest of the four palette colours. DXT1 blocks with transparent pixels use the
// three-colour mode, with index 3 transparent.
void encodeColorBlock(const uint32_t px[16], bool dxt1, uint8_t *out)
{
    bool transparent = false;
    uint32_t mn[3] = {255, 255, 255}, mx[3] = {0, 0, 0};
    for (int i = 0; i < 16; ++i) {
        if (dxt1 && channel(px[i], 24) < 128) {
            transparent = true;
            continue;
        }
        for (int c = 0; c < 3; ++c) {
            mn[c] = std::min(mn[c], channel(px[i], 16 - 8 * c));
            mx[c] = std::max(mx[c], channel(px[i], 16 - 8 * c));
        }
    }
    uint16_t c0 = to565(mx[0] << 16 | mx[1] << 8 | mx[2]), c1 = to565(mn[0] << 16 | mn[1] << 8 | mn[2]);
    if (transparent ? c0 > c1 : c0 < c1) std::swap(c0, c1);
    if (!transparent && c0 == c1) { // one colour: four-colour mode needs c0 > c1
        if (c1 > 0) --c1; else ++c0;
    }
    std::memcpy(out, &c0, 2);
    std::memcpy(out + 2, &c1, 2);
    uint32_t palette[4];
    const uint32_t p0 = rgb565(c0), p1 = rgb565(c1);
    palette[0] = p0;
    palette[1] = p1;
    if (c0 > c1 || !dxt1) {
        palette[2] = argb(0xFF, (2 * channel(p0, 16) + channel(p1, 16) + 1) / 3, (2 * channel(p0, 8) + channel(p1, 8) + 1) / 3,
                          (2 * channel(p0, 0) + channel(p1, 0) + 1) / 3);
        palette[3] = argb(0xFF, (channel(p0, 16) + 2 * channel(p1, 16) + 1) / 3, (channel(p0, 8) + 2 * channel(p1, 8) + 1) / 3,
                          (channel(p0, 0) + 2 * channel(p1, 0) + 1) / 3);
    } else {
        palette[2] = argb(0xFF, (channel(p0, 16) + channel(p1, 16)) / 2, (channel(p0, 8) + channel(p1, 8)) / 2,
                          (channel(p0, 0) + channel(p1, 0)) / 2);
        palette[3] = 0;
    }
    uint32_t bits = 0;
    for (int i = 0; i < 16; ++i) {
        unsigned best = 0;
        if (dxt1 && transparent && channel(px[i], 24) < 128) {
            best = 3;
        } else {
            int bestDistance = 1 << 30;
            const unsigned choices = dxt1 && transparent ? 3 : 4;
            for (unsigned k = 0; k < choices; ++k) {
                int d = 0;
                for (int s = 0; s < 24; s += 8) {
                    const int e = int(channel(px[i], s)) - int(channel(palette[k], s));
                    d += e * e;
                }
                if (d < bestDistance) bestDistance = d, best = k;
            }
        }
        bits |= best << (2 * i);
    }
    std::memcpy(out + 4, &bits, 4);
}

void encodeBlock(D3DFORMAT format, const uint32_t px[16], uint8_t *out)
{
    if (format == D3DFMT_DXT1) {
        encodeColorBlock(px, true, out);
        return;
    }
    encodeColorBlock(px, false, out + 8);
    if (format == D3DFMT_DXT2 || format == D3DFMT_DXT3) {
        std::memset(out, 0, 8);
        for (int i = 0; i < 16; ++i) out[i / 2] |= uint8_t(quantize(channel(px[i], 24), 4) << (4 * (i & 1)));
        return;
    }
    uint32_t a0 = 0, a1 = 255;
    for (int i = 0; i < 16; ++i) a0 = std::max(a0, channel(px[i], 24)), a1 = std::min(a1, channel(px[i], 24));
    if (a0 == a1) a0 = std::min(255u, a0 + 1), a1 = a0 - 1; // eight-value mode needs a0 > a1
    uint32_t palette[8] = {a0, a1};
    for (uint32_t i = 1; i < 7; ++i) palette[i + 1] = ((7 - i) * a0 + i * a1 + 3) / 7;
    uint64_t bits = 0;
    for (int i = 0; i < 16; ++i) {
        unsigned best = 0;
        int bestDistance = 1 << 30;
        for (unsigned k = 0; k < 8; ++k) {
            const int e = std::abs(int(channel(px[i], 24)) - int(palette[k]));
            if (e < bestDistance) bestDistance = e, best = k;
        }
        bits |= uint64_t(best) << (3 * i);
    }
    out[0] = uint8_t(a0);
    out[1] = uint8_t(a1);
    for (int i = 0; i < 6; ++i) out[2 + i] = uint8_t(bits >> (8 * i));
}

} // namespace

void encodeFromArgb(D3DFORMAT format, const uint32_t *argb, uint32_t width, uint32_t height, uint8_t *dst,
                    uint32_t pitch)
{
    const TextureFormatInfo f = textureFormatInfo(format);
    if (f.compressed) {
        for (uint32_t by = 0; by < (height + 3) / 4; ++by)
            for (uint32_t bx = 0; bx < (width + 3) / 4; ++bx) {
                uint32_t block[16];
                for (uint32_t i = 0; i < 16; ++i) { // edge blocks repeat the last row and column
                    const uint32_t x = std::min(width - 1, bx * 4 + i % 4), y = std::min(height - 1, by * 4 + i / 4);
                    block[i] = argb[size_t(y) * width + x];
                }
                encodeBlock(format, block, dst + size_t(by) * pitch + size_t(bx) * f.bytes);
            }
        return;
    }
    for (uint32_t y = 0; y < height; ++y) {
        uint8_t *row = dst + size_t(y) * pitch;
        for (uint32_t x = 0; x < width; ++x) {
            const uint32_t p = argb[size_t(y) * width + x];
            const uint32_t a = channel(p, 24), r = channel(p, 16), g = channel(p, 8), b = channel(p, 0);
            // Luminance with the Rec. 601 weights D3DX uses.
            const uint32_t l = (r * 299 + g * 587 + b * 114 + 500) / 1000;
            uint16_t v16 = 0;
            switch (format) {
            case D3DFMT_A8R8G8B8: std::memcpy(row + 4 * x, &p, 4); break;
            case D3DFMT_X8R8G8B8: { const uint32_t v = p | 0xFF000000u; std::memcpy(row + 4 * x, &v, 4); break; }
            case D3DFMT_R5G6B5: v16 = to565(p); std::memcpy(row + 2 * x, &v16, 2); break;
            case D3DFMT_X1R5G5B5:
            case D3DFMT_A1R5G5B5:
                v16 = uint16_t((format == D3DFMT_X1R5G5B5 || a >= 128 ? 0x8000 : 0) | quantize(r, 5) << 10 |
                               quantize(g, 5) << 5 | quantize(b, 5));
                std::memcpy(row + 2 * x, &v16, 2);
                break;
            case D3DFMT_A4R4G4B4:
                v16 = uint16_t(quantize(a, 4) << 12 | quantize(r, 4) << 8 | quantize(g, 4) << 4 | quantize(b, 4));
                std::memcpy(row + 2 * x, &v16, 2);
                break;
            case D3DFMT_L8: row[x] = uint8_t(l); break;
            case D3DFMT_A8: row[x] = uint8_t(a); break;
            case D3DFMT_A8L8: row[2 * x] = uint8_t(l); row[2 * x + 1] = uint8_t(a); break;
            default: break;
            }
        }
    }
}

std::vector<uint32_t> halveArgb(const std::vector<uint32_t> &src, uint32_t width, uint32_t height)
{
    const uint32_t w = std::max(1u, width / 2), h = std::max(1u, height / 2);
    std::vector<uint32_t> out(size_t(w) * h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const uint32_t x0 = std::min(2 * x, width - 1), x1 = std::min(2 * x + 1, width - 1);
            const uint32_t y0 = std::min(2 * y, height - 1), y1 = std::min(2 * y + 1, height - 1);
            const uint32_t p[4] = {src[size_t(y0) * width + x0], src[size_t(y0) * width + x1],
                                   src[size_t(y1) * width + x0], src[size_t(y1) * width + x1]};
            uint32_t v = 0;
            for (int shift = 0; shift < 32; shift += 8) {
                uint32_t sum = 2;
                for (uint32_t c : p) sum += (c >> shift) & 0xFF;
                v |= (sum / 4) << shift;
            }
            out[size_t(y) * w + x] = v;
        }
    return out;
}

} // namespace d3d9emu
