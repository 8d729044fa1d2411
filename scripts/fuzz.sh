#!/usr/bin/env bash
# Fuzzes seahold's loaders of user files with libFuzzer (clang, address + undefined-behaviour
# sanitizers) for a bounded time each, and prints the executions per target.
#
#   bash scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET ...]     (default 60 s, every target)
#
# Targets: scenario_file scenario_set vehicle_file rig_file camera_file render_scenario file_name
# (tests/fuzz/fuzz_entry.hpp; camera_file is also the loader of `seahold track --camera`).
# Seeds: data/ (scenarios, vehicles, rigs, cameras), tests/fuzz/corpus/<target>/ and
# tests/fuzz/regressions/<target>/. The working corpus and any crashing input go to
# $FUZZ_BUILD_DIR (default build/fuzz)/corpus/<target> and .../artifacts/<target>/; copy a
# crashing input into tests/fuzz/regressions/<target>/ so the replay test keeps it.
# Exit status: 0 when no target found a failure, 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
((${#targets[@]})) || targets=(scenario_file scenario_set vehicle_file rig_file camera_file render_scenario file_name)
build="${FUZZ_BUILD_DIR:-build/fuzz}"

command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }
cmake -S tests/fuzz/libfuzzer -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build "$build" -j "$(nproc)" >/dev/null

seeds_of() {
  case "$1" in
    scenario_file) echo data/scenarios ;;
    vehicle_file) echo data/vehicles ;;
    rig_file) echo data/rigs ;;
    camera_file) echo data/cameras ;;
  esac
  echo "tests/fuzz/corpus/$1" "tests/fuzz/regressions/$1"
}

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
summary=()
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  artifacts="$build/artifacts/$t/"
  mkdir -p "$corpus" "$artifacts"
  seed_dirs=()
  for d in $(seeds_of "$t"); do [ -d "$d" ] && seed_dirs+=("$d"); done
  log="$build/$t.log"
  echo "fuzz.sh: $t for ${seconds} s (log $log)"
  rc=0
  "$build/bin/fuzz_$t" "$corpus" "${seed_dirs[@]}" -dict=tests/fuzz/yaml.dict -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 -artifact_prefix="$artifacts" \
    >"$log" 2>&1 || rc=$?
  execs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")
  corpus_n=$(find "$corpus" -type f | wc -l)
  crashes=$(find "$artifacts" -type f | wc -l)
  summary+=("$(printf '%-14s %10s executions in %4s s, corpus %5d, failing inputs %d (exit %d)' \
    "$t" "$execs" "$seconds" "$corpus_n" "$crashes" "$rc")")
  if ((rc != 0 || crashes != 0)); then
    status=1
    grep -E 'ERROR|SUMMARY|terminate|what\(\)' "$log" | head -5 >&2 || true
  fi
done
echo
echo "fuzz.sh: clang $(clang++ -dumpversion), ${seconds} s per target"
printf '%s\n' "${summary[@]}"
exit "$status"
