#!/bin/sh
# Runs one libFuzzer target for a fixed time from its seed corpus (read
# only: new inputs go to a scratch folder that is removed), then prints
# what it did. On a failure it prints the fuzzer's report and the input
# that failed, byte by byte, so the test log is enough to reproduce it:
# save the bytes as a file and run `build/fuzz/bin/fuzz_NAME FILE`.
# usage: run_fuzz.sh FUZZER SEED_FOLDER SECONDS [DICTIONARY]
set -u
bin=$1 seeds=$2 seconds=$3 dict=${4:-}
work=$(mktemp -d "${TMPDIR:-/tmp}/antsar-fuzz.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
mkdir "$work/new" "$work/crash"
set -- -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
  -artifact_prefix="$work/crash/"
[ -n "$dict" ] && set -- "$@" -dict="$dict"
"$bin" "$@" "$work/new" "$seeds" </dev/null >"$work/log" 2>&1
rc=$?
name=$(basename "$bin")
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log")
new=$(sed -n 's/^stat::new_units_added: *//p' "$work/log")
cov=$(grep -o 'cov: [0-9]*' "$work/log" | tail -1)
echo "$name: ${runs:-?} executions in ${seconds} s, ${new:-?} new inputs, $cov, seeds $(ls "$seeds" | wc -l)"
if [ $rc -ne 0 ]; then
  echo "$name: FAILED (exit $rc); the fuzzer said:"
  tail -60 "$work/log"
  for f in "$work"/crash/*; do
    [ -f "$f" ] || continue
    echo "failing input ($(wc -c <"$f") bytes, od -An -tx1):"
    od -An -tx1 -v "$f" | head -100
  done
  exit 1
fi
