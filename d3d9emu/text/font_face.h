// A font face as GDI sizes it, for the two places text is drawn: ID3DXFont (glyphs into
// texture atlases) and GDI on a surface's device context (glyphs into its pixels). The face
// is the installed font fontconfig matches to the name, weight and italic; sizes follow
// LOGFONT (a negative height is the em, a positive one the cell of ascent plus descent, both
// from the font's OS/2 table as Windows takes them); what the file lacks is synthesised as
// GDI does (emboldened or slanted outlines).
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace d3d9emu::text {

struct FaceRequest {
    std::string name;       // the face name (ASCII), "" for fontconfig's default
    int height = -16;       // LOGFONT's lfHeight (0 taken as -16)
    unsigned width = 0;     // average character width, 0 for the face's own
    unsigned weight = 400;  // FW_*
    bool italic = false;
    bool mono = false;      // NONANTIALIASED_QUALITY: coverage 0 or 255

    // From a LOGFONTW's (or D3DXFONT_DESCW's) fields: the face name of at most `nameSize`
    // characters (those past ASCII as '?'), weight 0 as FW_NORMAL, quality 3
    // (NONANTIALIASED_QUALITY) as mono.
    static FaceRequest of(const wchar_t *faceName, size_t nameSize, int height, int width, unsigned weight, bool italic,
                          unsigned quality)
    {
        FaceRequest r;
        for (size_t i = 0; i < nameSize && faceName[i]; ++i) r.name += faceName[i] < 0x80 ? char(faceName[i]) : '?';
        r.height = height;
        r.width = unsigned(width < 0 ? -width : width);
        r.weight = weight ? weight : 400;
        r.italic = italic;
        r.mono = quality == 3;
        return r;
    }
};

// One rendered glyph: coverage bytes (0-255), `pitch` apart, placed from the pen at
// (left, -top) above the baseline. Valid until the next render().
struct GlyphImage {
    unsigned width = 0, rows = 0;
    const uint8_t *coverage = nullptr;
    int pitch = 0;
    int left = 0, top = 0, advance = 0;
};

class FontFace {
public:
    // Null, with a line on stderr (naming `caller`), when no font matches.
    static std::unique_ptr<FontFace> open(const FaceRequest &request, const char *caller);
    ~FontFace();
    FontFace(const FontFace &) = delete;
    FontFace &operator=(const FontFace &) = delete;

    unsigned glyphIndex(char32_t c) const;
    unsigned glyphCount() const;
    // False for an index past the face's glyphs or one FreeType cannot render.
    bool render(unsigned index, GlyphImage &out);
    int advance(char32_t c); // the pen's advance in pixels (cached)

    int em = 0, ascent = 0, descent = 0, externalLeading = 0, averageWidth = 0, maxWidth = 0;
    bool fixedWidth = false;

private:
    FontFace() = default;
    void *library_ = nullptr; // FT_Library
    void *face_ = nullptr;    // FT_Face
    bool synthesizeBold_ = false, synthesizeItalic_ = false, mono_ = false;
    std::vector<uint8_t> unpacked_; // a mono glyph's bits as coverage bytes
    std::map<char32_t, int> advances_;
};

// GDI's TEXTMETRICA or TEXTMETRICW of a face: its sizes, the weight, italic and character set
// it was asked for, and the character range GDI gives a TrueType face.
template <class TM>
void fillTextMetrics(const FontFace &f, long weight, bool italic, unsigned char charSet, TM &m)
{
    std::memset(&m, 0, sizeof m);
    m.tmHeight = f.ascent + f.descent;
    m.tmAscent = f.ascent;
    m.tmDescent = f.descent;
    m.tmInternalLeading = f.ascent + f.descent - f.em;
    m.tmExternalLeading = f.externalLeading;
    m.tmAveCharWidth = f.averageWidth;
    m.tmMaxCharWidth = f.maxWidth;
    m.tmWeight = weight;
    m.tmItalic = italic ? 255 : 0;
    m.tmPitchAndFamily = (f.fixedWidth ? 0 : 0x01) | 0x02 | 0x04; // TMPF_ variable pitch, vector, TrueType
    m.tmCharSet = charSet;
    m.tmDigitizedAspectX = m.tmDigitizedAspectY = 96;
    m.tmFirstChar = 32;
    m.tmLastChar = sizeof m.tmLastChar == 1 ? 255 : 0xFFFC;
    m.tmDefaultChar = 31;
    m.tmBreakChar = 32;
}

} // namespace d3d9emu::text
