// DrawText's layout, as GDI lays out the DT_ flags ID3DXFont and GDI honour here: lines
// broken at line feeds (not with DT_SINGLELINE) and with DT_WORDBREAK between words that
// would pass the rectangle's right edge; DT_LEFT/CENTER/RIGHT and DT_TOP/VCENTER/BOTTOM;
// DT_EXPANDTABS at eight average widths; DT_EXTERNALLEADING; DT_CALCRECT's size.
#pragma once

#include "text/font_face.h"

#include <d3d9emu/win32_types.h>

#include <string>
#include <vector>

namespace d3d9emu::text {

// A glyph of the laid-out text: its index and its pen position, x along the baseline's
// line and y the top of its line's cell.
struct PlacedGlyph {
    unsigned index;
    int x, y;
    int advance;
};

struct TextLayout {
    std::vector<PlacedGlyph> glyphs;
    int width = 0;  // the widest line
    int height = 0; // lines x line height
    int end = 0;    // below the last line, from the rectangle's top (DrawText's answer with VCENTER/BOTTOM)
};

TextLayout layoutText(FontFace &face, const std::u32string &text, const RECT &area, unsigned format);

// Code points; a count of -1 reads to the terminator. Narrow text is Windows-1252's Latin-1
// part (the ANSI code page of Western Windows).
std::u32string decodeText(const char *text, int count);
std::u32string decodeText(const wchar_t *text, int count);

} // namespace d3d9emu::text
