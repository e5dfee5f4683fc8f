#include "util/log.h"

#include <cstdio>
#include <mutex>
#include <set>
#include <string>

namespace d3d9emu {

namespace {
void vlog(const char *level, const char *format, va_list args)
{
    std::fprintf(stderr, "d3d9emu: %s", level);
    std::vfprintf(stderr, format, args);
    std::fputc('\n', stderr);
}
} // namespace

void logError(const char *format, ...)
{
    va_list args;
    va_start(args, format);
    vlog("error: ", format, args);
    va_end(args);
}

void logWarning(const char *format, ...)
{
    va_list args;
    va_start(args, format);
    vlog("warning: ", format, args);
    va_end(args);
}

void logOnce(const std::string &message)
{
    static std::mutex mutex;
    static std::set<std::string> reported;
    std::lock_guard<std::mutex> lock(mutex);
    if (reported.insert(message).second) std::fprintf(stderr, "d3d9emu: %s\n", message.c_str());
}

void notImplementedOnce(const char *what) { logOnce(std::string(what) + " is not implemented"); }

} // namespace d3d9emu
