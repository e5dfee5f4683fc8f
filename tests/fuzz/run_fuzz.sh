#!/usr/bin/env bash
# Fuzzes for a bounded time from the committed corpus and prints libFuzzer's figures
# (coverage at start and end, executions). The whole log is $work/fuzz.log; a crash leaves
# its input in $work (crash-*): add it to regressions/.
set -uo pipefail
fuzzer=$1 work=$2 corpus=$3 seconds=$4
mkdir -p "$work/corpus"
"$fuzzer" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$work/" "$work/corpus" "$corpus" > "$work/fuzz.log" 2>&1
rc=$?
grep -E "INITED|DONE|^stat::" "$work/fuzz.log"
if [ "$rc" -ne 0 ]; then
    tail -n 60 "$work/fuzz.log"
    ls "$work"/crash-* "$work"/leak-* "$work"/timeout-* 2>/dev/null
fi
exit "$rc"
