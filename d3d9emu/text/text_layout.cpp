#include "text/text_layout.h"

#include <d3d9emu/win32_user.h>

#include <algorithm>

namespace d3d9emu::text {

TextLayout layoutText(FontFace &face, const std::u32string &text, const RECT &area, unsigned format)
{
    const int tab = 8 * std::max(1, face.averageWidth);
    const int areaWidth = area.right - area.left;
    struct Line {
        std::u32string text;
        int width = 0;
    };
    std::vector<Line> lines(1);
    auto widthOf = [&](const std::u32string &s) {
        int w = 0;
        for (char32_t c : s) w = c == '\t' ? ((format & DT_EXPANDTABS) ? (w / tab + 1) * tab : w) : w + face.advance(c);
        return w;
    };
    std::u32string word;
    auto flushWord = [&]() {
        Line &line = lines.back();
        if ((format & DT_WORDBREAK) && !line.text.empty() && widthOf(line.text + word) > areaWidth) {
            while (!line.text.empty() && line.text.back() == ' ') line.text.pop_back(); // GDI drops the space
            line.width = widthOf(line.text);
            std::u32string rest = word;
            while (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
            lines.push_back(Line());
            lines.back().text = rest;
        } else {
            line.text += word;
        }
        lines.back().width = widthOf(lines.back().text);
        word.clear();
    };
    for (size_t i = 0; i < text.size(); ++i) {
        const char32_t c = text[i];
        if (c == '\r' || c == '\n') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
            if (format & DT_SINGLELINE) continue;
            flushWord();
            lines.push_back(Line());
            continue;
        }
        if (c == ' ' && !word.empty() && word.back() != ' ') flushWord();
        word += c;
    }
    flushWord();

    TextLayout out;
    const int lineHeight = face.ascent + face.descent + ((format & DT_EXTERNALLEADING) ? face.externalLeading : 0);
    out.height = int(lines.size()) * lineHeight;
    for (const Line &l : lines) out.width = std::max(out.width, l.width);
    int y = area.top;
    if (format & DT_BOTTOM) y = area.bottom - out.height;
    else if (format & DT_VCENTER) y = area.top + (area.bottom - area.top - out.height) / 2;
    for (const Line &line : lines) {
        int x = area.left;
        if (format & DT_RIGHT) x = area.right - line.width;
        else if (format & DT_CENTER) x = area.left + (areaWidth - line.width) / 2;
        int pen = 0;
        for (char32_t c : line.text) {
            if (c == '\t') {
                if (format & DT_EXPANDTABS) pen = (pen / tab + 1) * tab;
                continue;
            }
            const int advance = face.advance(c);
            out.glyphs.push_back(PlacedGlyph{face.glyphIndex(c), x + pen, y, advance});
            pen += advance;
        }
        y += lineHeight;
    }
    out.end = y - area.top;
    return out;
}

std::u32string decodeText(const char *text, int count)
{
    std::u32string out;
    for (int i = 0; text && (count < 0 ? text[i] != 0 : i < count); ++i) out += char32_t(static_cast<unsigned char>(text[i]));
    return out;
}

std::u32string decodeText(const wchar_t *text, int count)
{
    std::u32string out;
    for (int i = 0; text && (count < 0 ? text[i] != 0 : i < count); ++i) out += char32_t(text[i]);
    return out;
}

} // namespace d3d9emu::text
