// Loaded (LD_PRELOAD) into programs that run under valgrind. Debian's libhwy 1.0.3 asks
// for its timer's resolution when it loads, which executes RDTSCP; on a CPU whose CPUID
// does not announce RDTSCP (some virtual machines) valgrind refuses the instruction and
// the program dies before it starts. This stands in for that one function, which only
// Highway's benchmarking timer uses; d3d9emu never calls it.
#include <cstdint>

namespace hwy::platform {
uint64_t TimerResolution() { return 1; }
} // namespace hwy::platform
