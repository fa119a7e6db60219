#!/usr/bin/env bash
# Runs libFuzzer harnesses (test/fuzz, docs/reliability.md) for a bounded time each and prints one
# summary line per harness: seconds, executions, coverage (cov/ft) and the verdict.
#   scripts/run-fuzzers.sh BUILD_DIR SECONDS [harness ...]     (default: every fuzz_* in BUILD_DIR/bin)
# Every harness first replays its seeds and crash reproducers (test/fuzz/corpus/<name>/) and the
# inputs it found before (BUILD_DIR/corpus/<name>/, where new inputs go, so the repository's
# corpus stays small). A crash, leak, uncaught exception other than cm::InputError, an input
# running longer than FUZZ_TIMEOUT seconds (hang) or using more than FUZZ_RSS_MB MB is a finding:
# its input is written to BUILD_DIR/artifacts/<name>/ and the script exits 1 after all harnesses
# ran. Runs under `nice -n FUZZ_NICE` (the build machine is shared).
set -uo pipefail
build=${1:?usage: run-fuzzers.sh BUILD_DIR SECONDS [harness ...]}
seconds=${2:?usage: run-fuzzers.sh BUILD_DIR SECONDS [harness ...]}
shift 2
repo=$(cd "$(dirname "$0")/.." && pwd)
timeout_s=${FUZZ_TIMEOUT:-10}
rss_mb=${FUZZ_RSS_MB:-1024}
nice_level=${FUZZ_NICE:-19}
if [ $# -gt 0 ]; then names=("$@"); else
  names=()
  for f in "$build"/bin/fuzz_*; do [ -x "$f" ] && names+=("${f##*/fuzz_}"); done
fi
[ ${#names[@]} -gt 0 ] || { echo "run-fuzzers: no fuzz_* programs in $build/bin (make fuzz builds them)"; exit 2; }
# Leaks inside uninstrumented third-party libraries are not ours to fix; see test/lsan.supp.
# intercept_tls_get_addr=0: the tracer crash of clang 14's runtime at exit (Makefile, SANITIZER_ENV).
export ASAN_OPTIONS="intercept_tls_get_addr=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$repo/test/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
failed=()
for name in "${names[@]}"; do
  exe="$build/bin/fuzz_$name"
  [ -x "$exe" ] || { echo "run-fuzzers: $exe missing"; failed+=("$name"); continue; }
  mkdir -p "$build/corpus/$name" "$build/artifacts/$name" "$build/logs"
  log="$build/logs/$name.log"
  dict=()  # format keywords for the mutator (test/fuzz/dict/<name>.dict), where the format has them
  [ -f "$repo/test/fuzz/dict/$name.dict" ] && dict=(-dict="$repo/test/fuzz/dict/$name.dict")
  start=$(date +%s)
  nice -n "$nice_level" "$exe" -max_total_time="$seconds" -timeout="$timeout_s" -rss_limit_mb="$rss_mb" \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$name/" "${dict[@]}" \
    "$build/corpus/$name" "$repo/test/fuzz/corpus/$name" >"$log" 2>&1
  rc=$?
  took=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -Eo 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -1)
  if [ $rc -eq 0 ]; then verdict=ok; else
    verdict="FINDING (exit $rc): $(grep -Em1 'ERROR: |==ERROR|runtime error|uncaught exception|Timeout|out-of-memory' "$log")"
    failed+=("$name")
  fi
  printf 'fuzz %-11s %5ss  %9s execs  %-22s %s\n' "$name" "$took" "${execs:-?}" "${cov:-cov: ?}" "$verdict"
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "run-fuzzers: findings in: ${failed[*]} (logs in $build/logs, inputs in $build/artifacts)"
  exit 1
fi
