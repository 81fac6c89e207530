#!/usr/bin/env bash
# Builds and runs every test: the Release build (tests, benchmarks built but not timed) and an
# ASan+UBSan build of the same tests, then bounded libFuzzer runs of the VESC decoder, the
# problem parser + planner and the scenario parser (FUZZ_SECONDS each, default 30; 0 skips
# them). Usage: scripts/test.sh [--no-sanitize]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${DDPLAN_JOBS:-$(nproc)}
sanitize=1
[ "${1:-}" = "--no-sanitize" ] && sanitize=0

echo "== Release build"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
echo "== Release tests"
ctest --test-dir build --output-on-failure -j"$jobs"

# the car's build: planner and bridge without Ipopt/MUMPS (tree_ipm alone)
echo "== planner without Ipopt (-DDDPLAN_WITH_IPOPT=OFF)"
cmake -S . -B build-noipopt -DCMAKE_BUILD_TYPE=Release -DDDPLAN_WITH_IPOPT=OFF \
  -DDDPLAN_BUILD_TWIN=OFF -DDDPLAN_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-noipopt -j"$jobs"
ctest --test-dir build-noipopt --output-on-failure -j"$jobs"
build-noipopt/bin/plan models/problems/pedestrian_80_20.json --compact >/dev/null

# STYLE.md: clang-tidy runs clean (.clang-tidy says which checks and why); the compile
# commands are GCC's, hence the unknown-warning-option flag
if command -v clang-tidy >/dev/null; then
  echo "== clang-tidy"
  find planner bridge twin -name '*.cc' -print0 | sort -z |
    xargs -0 -P"$jobs" -n4 clang-tidy -p build --quiet --extra-arg=-Wno-unknown-warning-option
else
  echo "== clang-tidy not installed: skipped (scripts/install-deps.sh installs it)"
fi

if [ "$sanitize" = 1 ]; then
  echo "== ASan + UBSan build"
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDDPLAN_SANITIZE=ON \
    -DDDPLAN_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-asan -j"$jobs"
  echo "== ASan + UBSan tests"
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -E '^twin_sweep$'
  # the full sweep ran in Release; instrumented, every 8th case of it
  echo "== ASan + UBSan: one shard of the twin sweep"
  build-asan/bin/twin sweep models/scenarios/*.yaml --shard 0/8
fi

# libFuzzer: FUZZ_SECONDS per target (default 30; 0 skips the stage; a nightly run sets it
# long). 30 s each keeps the stage (one clang build of the planner and the parsers, three
# runs) near 3 min on 2 cores, inside the 30 min CI budget; README "Tests" has the numbers.
fuzz_seconds=${FUZZ_SECONDS:-30}
if [ "$fuzz_seconds" != 0 ]; then
  # its own clang build: libFuzzer needs clang, and only the fuzz targets are built
  echo "== libFuzzer build (clang)"
  cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DDDPLAN_FUZZ=ON -DDDPLAN_BUILD_TWIN=OFF -DDDPLAN_BUILD_BENCHMARKS=OFF \
    -DDDPLAN_WITH_IPOPT=OFF >/dev/null
  cmake --build build-fuzz -j"$jobs" --target vesc_decoder_fuzz problem_planner_fuzz \
    scenario_parser_fuzz
  # each target from its seed corpus in the tree (only read; new inputs go to the build dir);
  # a crash, sanitizer report, checker violation or an input slower than 20 s exits non-zero
  fuzz() {
    local target=$1 seconds=$2
    shift 2
    echo "== libFuzzer: ${target} for ${seconds} s"
    mkdir -p "build-fuzz/corpus/${target}"
    "build-fuzz/bin/${target}_fuzz" -max_total_time="$seconds" -timeout=20 -print_final_stats=1 \
      -artifact_prefix=build-fuzz/ "$@" "build-fuzz/corpus/${target}" "tests/fuzz/corpus/${target}"
  }
  fuzz vesc_decoder "$fuzz_seconds"
  fuzz problem_planner "$fuzz_seconds" -dict=tests/fuzz/corpus/problem_planner.dict
  fuzz scenario_parser "$fuzz_seconds" -dict=tests/fuzz/corpus/scenario_parser.dict
fi
