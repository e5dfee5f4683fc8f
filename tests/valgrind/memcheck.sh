#!/usr/bin/env bash
# valgrind memcheck on a program: fails on any memory error and on memory that is lost
# (definitely or indirectly); what libraries keep reachable until exit is not a leak.
# Usage: memcheck.sh HWY_TIMER_SHIM PROGRAM [ARGS...]   (see hwy_timer_shim.cpp)
set -euo pipefail
shim=$1
shift
LD_PRELOAD="$shim" exec valgrind --quiet --error-exitcode=99 --leak-check=full \
    --suppressions="$(dirname "$0")/glibc.supp" \
    --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect --track-origins=yes "$@"
