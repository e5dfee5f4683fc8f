#include "text/font_face.h"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include FT_TRUETYPE_TABLES_H

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace d3d9emu::text {

namespace {

constexpr int kSemibold = 600; // FW_SEMIBOLD

FT_Face ft(void *face) { return static_cast<FT_Face>(face); }

} // namespace

std::unique_ptr<FontFace> FontFace::open(const FaceRequest &request, const char *caller)
{
    // The face: fontconfig's best match for the name, weight and slant (Arial to Liberation Sans).
    // The match uses a configuration of its own, destroyed after it (about 4 ms with the font
    // caches built): fontconfig's process-wide one is only freed by FcFini, which would pull it
    // from under an application that uses fontconfig too, and left alone it is memory that
    // LeakSanitizer reports at exit with Debian 12's fontconfig.
    FcConfig *config = FcInitLoadConfigAndFonts();
    FcPattern *pattern = FcPatternCreate();
    if (!request.name.empty())
        FcPatternAddString(pattern, FC_FAMILY, reinterpret_cast<const FcChar8 *>(request.name.c_str()));
    const unsigned weight = request.weight ? request.weight : 400;
    FcPatternAddInteger(pattern, FC_WEIGHT, FcWeightFromOpenType(int(weight)));
    FcPatternAddInteger(pattern, FC_SLANT, request.italic ? FC_SLANT_ITALIC : FC_SLANT_ROMAN);
    FcConfigSubstitute(config, pattern, FcMatchPattern);
    FcDefaultSubstitute(pattern);
    FcResult result = FcResultNoMatch;
    FcPattern *match = config ? FcFontMatch(config, pattern, &result) : nullptr;
    FcPatternDestroy(pattern);
    FcChar8 *file = nullptr;
    int index = 0, matchedWeight = FC_WEIGHT_REGULAR, matchedSlant = FC_SLANT_ROMAN;
    if (match) {
        FcPatternGetString(match, FC_FILE, 0, &file);
        FcPatternGetInteger(match, FC_INDEX, 0, &index);
        FcPatternGetInteger(match, FC_WEIGHT, 0, &matchedWeight);
        FcPatternGetInteger(match, FC_SLANT, 0, &matchedSlant);
    }
    const std::string path = file ? reinterpret_cast<const char *>(file) : "";
    if (match) FcPatternDestroy(match);
    if (config) FcConfigDestroy(config);

    std::unique_ptr<FontFace> f(new FontFace);
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    if (!path.empty() && FT_Init_FreeType(&library) == 0) {
        f->library_ = library;
        if (FT_New_Face(library, path.c_str(), index, &face) == 0) f->face_ = face;
    }
    if (!face) {
        std::fprintf(stderr, "d3d9emu: %s: no font for \"%s\" (install fonts-liberation2)\n", caller, request.name.c_str());
        return nullptr;
    }
    f->synthesizeBold_ = int(weight) >= kSemibold && matchedWeight < FC_WEIGHT_DEMIBOLD;
    f->synthesizeItalic_ = request.italic && matchedSlant == FC_SLANT_ROMAN;
    f->mono_ = request.mono;

    // Sizes as GDI takes them from the OS/2 table: the cell is winAscent + winDescent.
    const TT_OS2 *os2 = static_cast<const TT_OS2 *>(FT_Get_Sfnt_Table(face, FT_SFNT_OS2));
    const double upem = face->units_per_EM ? face->units_per_EM : 2048;
    const double winAscent = os2 && os2->usWinAscent ? os2->usWinAscent : face->ascender;
    const double winDescent = os2 && os2->usWinAscent ? os2->usWinDescent : -face->descender;
    const int height = request.height ? request.height : -16;
    const double em = height < 0 ? -height : height * upem / (winAscent + winDescent);
    f->em = int(std::lround(em));
    f->ascent = int(std::lround(winAscent * em / upem));
    f->descent = int(std::lround(winDescent * em / upem));
    if (height > 0) f->descent = height - f->ascent; // the cell is exactly the height asked for
    const TT_HoriHeader *hhea = static_cast<const TT_HoriHeader *>(FT_Get_Sfnt_Table(face, FT_SFNT_HHEA));
    if (hhea) {
        const double gap = hhea->Line_Gap - ((winAscent + winDescent) - (hhea->Ascender - hhea->Descender));
        f->externalLeading = std::max(0, int(std::lround(gap * em / upem)));
    }
    FT_UInt xPixels = 0;
    if (request.width && os2 && os2->xAvgCharWidth)
        xPixels = FT_UInt(std::lround(request.width * upem / os2->xAvgCharWidth));
    if (FT_Set_Pixel_Sizes(face, xPixels, FT_UInt(std::max(1, f->em))) != 0) return nullptr;
    f->averageWidth = os2 && os2->xAvgCharWidth ? int(std::lround(os2->xAvgCharWidth * em / upem)) : f->advance('x');
    if (request.width) f->averageWidth = int(request.width);
    f->maxWidth = int(std::lround((face->bbox.xMax - face->bbox.xMin) * (xPixels ? double(xPixels) : em) / upem));
    f->fixedWidth = FT_IS_FIXED_WIDTH(face);
    return f;
}

FontFace::~FontFace()
{
    if (face_) FT_Done_Face(ft(face_));
    if (library_) FT_Done_FreeType(static_cast<FT_Library>(library_));
}

unsigned FontFace::glyphIndex(char32_t c) const { return FT_Get_Char_Index(ft(face_), c); }

unsigned FontFace::glyphCount() const { return unsigned(ft(face_)->num_glyphs); }

bool FontFace::render(unsigned index, GlyphImage &out)
{
    FT_Face face = ft(face_);
    if (index >= unsigned(face->num_glyphs)) return false;
    const FT_Int32 load = FT_LOAD_DEFAULT | (mono_ ? FT_LOAD_TARGET_MONO : FT_LOAD_TARGET_NORMAL);
    if (FT_Load_Glyph(face, index, load) != 0) return false;
    FT_GlyphSlot slot = face->glyph;
    if (synthesizeBold_ && slot->format == FT_GLYPH_FORMAT_OUTLINE) FT_Outline_Embolden(&slot->outline, em * 2);
    if (synthesizeItalic_ && slot->format == FT_GLYPH_FORMAT_OUTLINE) {
        FT_Matrix shear = {0x10000, 0x3800, 0, 0x10000}; // about 12 degrees, as GDI slants
        FT_Outline_Transform(&slot->outline, &shear);
    }
    if (FT_Render_Glyph(slot, mono_ ? FT_RENDER_MODE_MONO : FT_RENDER_MODE_NORMAL) != 0) return false;
    const FT_Bitmap &b = slot->bitmap;
    out.width = b.width;
    out.rows = b.rows;
    out.left = slot->bitmap_left;
    out.top = slot->bitmap_top;
    out.advance = int((slot->advance.x + 32) >> 6) + (synthesizeBold_ ? 1 : 0);
    if (b.pixel_mode == FT_PIXEL_MODE_MONO) { // bits to coverage bytes
        unpacked_.resize(size_t(b.width) * b.rows);
        for (unsigned y = 0; y < b.rows; ++y)
            for (unsigned x = 0; x < b.width; ++x)
                unpacked_[size_t(y) * b.width + x] = ((b.buffer[ptrdiff_t(y) * b.pitch + (x >> 3)] >> (7 - (x & 7))) & 1) * 255;
        out.coverage = unpacked_.data();
        out.pitch = int(b.width);
    } else {
        out.coverage = b.buffer;
        out.pitch = b.pitch;
    }
    return true;
}

int FontFace::advance(char32_t c)
{
    const auto found = advances_.find(c);
    if (found != advances_.end()) return found->second;
    GlyphImage g;
    const int a = render(glyphIndex(c), g) ? g.advance : 0;
    advances_.emplace(c, a);
    return a;
}

} // namespace d3d9emu::text
