#!/bin/sh
# run-fuzzers.sh BUILD_DIR SECONDS [TARGET...] — runs each libFuzzer target of BUILD_DIR/fuzz for SECONDS on its
# corpus (BUILD_DIR/fuzz-corpus/TARGET, started from the seeds in BUILD_DIR/fuzz-seeds/TARGET and kept between
# runs), then prints one line per target: executions, executions per second, coverage (edges, features) and the
# corpus size. A crash, leak, sanitizer report or timeout leaves its input in BUILD_DIR/fuzz-artifacts/TARGET/
# and fails the run; to keep it, copy it to tests/data/fuzz/TARGET/ (tests/test_fuzz_regressions replays those).
set -u
build=$1 seconds=$2
shift 2
targets=${*:-session-manifest template-json character-folder character-pack actor-pack curves-csv truth-csv osc-mapping project-file layered-art layered-psd}
src=$(cd "$(dirname "$0")/.." && pwd)
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$src/tests/sanitizers/lsan.supp:print_suppressions=0"
failed=""
report="$build/fuzz-report.txt"
: > "$report"
printf '%-18s %10s %8s %7s %7s %7s  %s\n' target executions exec/s cov ft corpus result | tee -a "$report"
for t in $targets; do
  corpus="$build/fuzz-corpus/$t" artifacts="$build/fuzz-artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  log="$build/fuzz-logs/$t.log"
  mkdir -p "$build/fuzz-logs"
  # libFuzzer's default -max_len (1 MiB for big seeds) would cut an actor pack or a project short: the largest
  # seed and a quarter more.
  largest=$(find "$build/fuzz-seeds/$t" -type f -printf '%s\n' | sort -n | tail -1)
  maxlen=$(( ${largest:-4096} + ${largest:-4096} / 4 + 4096 ))
  "$build/fuzz/fuzz-$t" -max_total_time="$seconds" -max_len=$maxlen -timeout=30 -rss_limit_mb=2560 -print_final_stats=1 \
    -dict="$src/fuzz/numbers.dict" -artifact_prefix="$artifacts/" "$corpus" "$build/fuzz-seeds/$t" > "$log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -1)
  cov=$(echo "$last" | sed -n 's/.*cov: \([0-9]*\).*/\1/p')
  ft=$(echo "$last" | sed -n 's/.* ft: \([0-9]*\).*/\1/p')
  corp=$(echo "$last" | sed -n 's/.* corp: \([0-9]*\).*/\1/p')
  if [ $rc -eq 0 ]; then result=clean; else result="FAILED (rc $rc, see $log)"; failed="$failed $t"; fi
  printf '%-18s %10s %8s %7s %7s %7s  %s\n' "$t" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" \
    "$result" | tee -a "$report"
done
if [ -n "$failed" ]; then
  echo "fuzz: findings in$failed (inputs in $build/fuzz-artifacts/)" | tee -a "$report"
  exit 1
fi
echo "fuzz: $seconds s per target, nothing found" | tee -a "$report"
