// Diagnostics on stderr: errors a caller should see, and "not implemented" notes
// printed once per entry point so that a program that loops on a call stays readable.
#pragma once

#include <cstdarg>
#include <string>

namespace d3d9emu {

void logError(const char *format, ...) __attribute__((format(printf, 1, 2)));
void logWarning(const char *format, ...) __attribute__((format(printf, 1, 2)));

// Prints "d3d9emu: <message>" the first time it is called with that message.
void logOnce(const std::string &message);
// Prints "d3d9emu: <what> is not implemented" the first time it is called for `what`.
void notImplementedOnce(const char *what);

} // namespace d3d9emu
