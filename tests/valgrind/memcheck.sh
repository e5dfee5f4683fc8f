#!/usr/bin/env bash
# valgrind memcheck on a program: fails on any memory error and on memory that is lost
# (definitely or indirectly); what libraries keep reachable until exit is not a leak.
# Usage: memcheck.sh PROGRAM [ARGS...]
#
# Debian's libhwy 1.0.3 executes RDTSCP when it loads. Where the CPU (a virtual machine's)
# executes RDTSCP but its CPUID does not announce it, valgrind refuses the instruction
# before our code runs; the test is then reported as skipped (77), not passed.
set -uo pipefail
log=$(mktemp)
trap 'rm -f "$log"' EXIT
valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect \
    --show-leak-kinds=definite,indirect --track-origins=yes --log-file="$log" "$@"
rc=$?
if grep -q "Illegal opcode" "$log" && grep -q "hwy::platform::TimerResolution" "$log"; then
    echo "memcheck: skipped: valgrind cannot run libhwy's RDTSCP on this CPU (CPUID hides it)"
    exit 77
fi
grep -E "ERROR SUMMARY|definitely lost|indirectly lost|Invalid|uninitialised" "$log" || true
[ "$rc" -eq 0 ] || cat "$log"
exit "$rc"
