#!/usr/bin/env bash
# Runs the fuzz targets of BUILD (configured with -DSLOSH_FUZZ=ON, `cmake --build BUILD --target fuzz_all`)
# for SECONDS each, from the seed corpora (fuzz/make_seeds.sh) into a working corpus that grows across runs
# (BUILD/fuzz/corpus/NAME). Per target it writes BUILD/fuzz/results/NAME.log and a row of
# BUILD/fuzz/results/summary.md (executions, coverage, features, corpus, peak memory, crashes); a crash
# input lands in BUILD/fuzz/artifacts/NAME/. Exits 1 if any target crashed.
# Usage: fuzz/run.sh BUILD SECONDS [NAME...]   JOBS=2 runs two targets at a time (default 1).
set -uo pipefail
build=$(cd "$1" && pwd)
secs=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(record_at2 record_smc record_esm record_text tank excitation periods study)
jobs=${JOBS:-1}
res="$build/fuzz/results"
mkdir -p "$res"

dict_of() { case $1 in record_*) echo record ;; *) echo "$1" ;; esac; }
maxlen_of() { case $1 in record_* | study) echo 8192 ;; periods) echo 1024 ;; *) echo 256 ;; esac; }

run_one() {
  local t=$1 exe="$build/fuzz/fuzz_$1" corpus="$build/fuzz/corpus/$1" art="$build/fuzz/artifacts/$1"
  mkdir -p "$corpus" "$art"
  local log="$res/$t.log" start rc
  start=$(date -u +%Y-%m-%dT%H:%M:%SZ)
  {
    echo "target: $t  start: $start  seconds: $secs  binary sha256: $(sha256sum "$exe" | cut -c1-16)"
    echo "source: $(git -C "$here" rev-parse --short HEAD 2>/dev/null)$(git -C "$here" diff --quiet 2>/dev/null || echo '+dirty')"
  } > "$log"
  "$exe" -max_total_time="$secs" -rss_limit_mb=2048 -timeout=30 -max_len="$(maxlen_of "$t")" \
    -print_final_stats=1 -dict="$here/dict/$(dict_of "$t").dict" -artifact_prefix="$art/" \
    "$corpus" "$build/fuzz/seeds/$t" >> "$log" 2>&1
  rc=$?
  local execs cov ft corp rss crashes
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}' | tail -1)
  rss=$(grep -oE 'stat::peak_rss_mb: +[0-9]+' "$log" | awk '{print $2}' | tail -1)
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | awk '{print $2}')
  ft=$(grep -oE 'ft: [0-9]+' "$log" | tail -1 | awk '{print $2}')
  corp=$(grep -oE 'corp: [0-9]+' "$log" | tail -1 | awk '{print $2}')
  crashes=$(find "$art" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  echo "| $t | $start | $secs | ${execs:-?} | ${cov:-?} | ${ft:-?} | ${corp:-?} | ${rss:-?} | $crashes | $rc |" \
    >> "$res/summary.md"
  echo "fuzz: $t: exit $rc, ${execs:-?} executions, cov ${cov:-?}, ft ${ft:-?}, corpus ${corp:-?}, $crashes crash inputs"
  [ "$rc" -eq 0 ] && [ "$crashes" -eq 0 ]
}

[ -f "$res/summary.md" ] ||
  printf '| target | start (UTC) | seconds | executions | coverage (edges) | features | corpus | peak RSS MB | crash inputs | exit |\n|---|---|---|---|---|---|---|---|---|---|\n' \
    > "$res/summary.md"
failed=0
pids=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
exit $failed
