// D3D9EMU_INPUT's grammar. The actions:
//   key:VK        down at FRAME, up one frame later    down:VK / up:VK     one of the two
//   click:X,Y     left button down at FRAME, up one frame later (rclick, mclick: the others)
//   ldown:X,Y / lup:X,Y (rdown, rup, mdown, mup)       move:X,Y            wheel:DELTA[,X,Y]
#include "win32/scripted_input.h"
#include "win32/virtual_keys.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace d3d9emu::win32 {

namespace {

std::vector<std::string> split(const std::string &text, char separator)
{
    std::vector<std::string> parts;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, separator)) parts.push_back(part);
    return parts;
}

bool number(const std::string &text, long &value)
{
    char *end = nullptr;
    value = std::strtol(text.c_str(), &end, 10);
    return !text.empty() && end && *end == 0;
}

// "X,Y" into x and y.
bool point(const std::string &text, ScriptedInput &in)
{
    const std::vector<std::string> xy = split(text, ',');
    long x = 0, y = 0;
    if (xy.size() != 2 || !number(xy[0], x) || !number(xy[1], y)) return false;
    in.x = int(x);
    in.y = int(y);
    return true;
}

int buttonOf(char c) { return c == 'l' ? VK_LBUTTON : c == 'r' ? VK_RBUTTON : c == 'm' ? VK_MBUTTON : 0; }

// One entry into one or two inputs; false when it is malformed.
bool parseEntry(const std::string &entry, std::vector<ScriptedInput> &out)
{
    const std::vector<std::string> f = split(entry, ':');
    long frame = 0;
    if (f.size() < 2 || f.size() > 3 || !number(f[0], frame) || frame < 0) return false;
    const std::string &action = f[1];
    const std::string arg = f.size() == 3 ? f[2] : std::string();
    ScriptedInput in;
    in.frame = uint64_t(frame);
    ScriptedInput later = in;
    later.frame = in.frame + 1;
    if (action == "key" || action == "down" || action == "up") {
        in.vk = virtualKeyByName(arg);
        if (!in.vk) return false;
        in.kind = action == "up" ? ScriptedInput::KeyUp : ScriptedInput::KeyDown;
        out.push_back(in);
        if (action == "key") {
            later.kind = ScriptedInput::KeyUp;
            later.vk = in.vk;
            out.push_back(later);
        }
        return true;
    }
    if (action == "move") {
        in.kind = ScriptedInput::MouseMove;
        if (!point(arg, in)) return false;
        out.push_back(in);
        return true;
    }
    if (action == "wheel") {
        const std::vector<std::string> p = split(arg, ',');
        long delta = 0;
        if ((p.size() != 1 && p.size() != 3) || !number(p[0], delta)) return false;
        if (p.size() == 3 && !point(p[1] + "," + p[2], in)) return false;
        in.kind = ScriptedInput::Wheel;
        in.delta = int(delta);
        out.push_back(in);
        return true;
    }
    // click (the left button), or a button's letter and click, down or up: rclick, ldown, mup
    const int button = action == "click" ? VK_LBUTTON : buttonOf(action[0]);
    const std::string verb = action == "click" ? action : action.substr(1);
    if (button && (verb == "click" || verb == "down" || verb == "up") && point(arg, in)) {
        in.vk = button;
        in.kind = verb == "up" ? ScriptedInput::ButtonUp : ScriptedInput::ButtonDown;
        out.push_back(in);
        if (verb == "click") {
            later.kind = ScriptedInput::ButtonUp;
            later.vk = in.vk;
            later.x = in.x;
            later.y = in.y;
            out.push_back(later);
        }
        return true;
    }
    return false;
}

} // namespace

std::vector<ScriptedInput> parseScriptedInput(const std::string &text)
{
    std::vector<ScriptedInput> out;
    std::string spaced = text; // entries are separated by ';' or white space
    for (char &c : spaced)
        if (c == ' ' || c == '\t' || c == '\n') c = ';';
    for (const std::string &entry : split(spaced, ';')) {
        if (entry.empty()) continue;
        if (!parseEntry(entry, out))
            std::fprintf(stderr, "d3d9emu: D3D9EMU_INPUT: cannot read \"%s\"; it is left out\n", entry.c_str());
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const ScriptedInput &a, const ScriptedInput &b) { return a.frame < b.frame; });
    return out;
}

} // namespace d3d9emu::win32
