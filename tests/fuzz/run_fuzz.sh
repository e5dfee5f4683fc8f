#!/usr/bin/env bash
# Fuzzes for a bounded time from the committed corpus; prints libFuzzer's final figures.
# A crash leaves its input in the work folder (crash-*): add it to regressions/.
set -euo pipefail
fuzzer=$1 work=$2 corpus=$3 seconds=$4
mkdir -p "$work/corpus"
"$fuzzer" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$work/" "$work/corpus" "$corpus" 2>&1 | tail -n 25
