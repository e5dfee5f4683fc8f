// The most this process has had resident (VmHWM), in kB; -1 if unknown.
#pragma once

#include <cstdlib>
#include <fstream>
#include <string>

namespace bench {

inline long peakResidentKb()
{
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
    return -1;
}

} // namespace bench
