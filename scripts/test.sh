#!/usr/bin/env bash
# Builds and runs every test: the Release build (tests, benchmarks built but not timed), a
# sharded report through a one-node Slurm (scripts/slurm/test_local_cluster.sh), the car's
# build without Ipopt, clang-tidy, and one clang build with ASan + UBSan and libFuzzer's
# coverage that runs the same tests again and bounded libFuzzer runs of the VESC decoder, the
# problem parser + planner, the scenario parser, the run record's reader, the outside inputs'
# datagrams and the whole `twin run` path (FUZZ_SECONDS each, default 30; 0 skips them).
# Prints where the time went at the end.
#
# Usage: scripts/test.sh [--no-sanitize | --quick]
#   --no-sanitize  everything but the sanitizer + fuzz build
#   --quick        the loop after a one-file change: the Release build's test binaries and
#                  the binaries they run, then ctest (README "Tests" has the times)
#
# ccache (scripts/install-deps.sh installs it) serves repeated builds, also from another clone
# on the same machine (CCACHE_BASEDIR is the clone), and scripts/clang_tidy_cached.py skips
# files whose preprocessed text ran clean before; either cache may be empty (a new machine).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${DDPLAN_JOBS:-$(nproc)}
mode=all
case "${1:-}" in
  "") ;;
  --no-sanitize) mode=no-sanitize ;;
  --quick) mode=quick ;;
  *) echo "usage: scripts/test.sh [--no-sanitize | --quick]" >&2; exit 2 ;;
esac

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
  # (the cache's size is ccache's default, 5 GB, unless the user configured one)
fi

timings=()
stage_start=$SECONDS
stage() {  # stage NAME: ends the previous stage's clock and starts NAME's
  local now=$SECONDS
  if [ -n "${stage_name:-}" ]; then timings+=("$(printf '%5d s  %s' $((now - stage_start)) "$stage_name")"); fi
  stage_name=$1
  stage_start=$now
  if [ -n "$1" ]; then echo "== $1"; fi
}
report_times() {
  stage ""
  echo "== where the time went (wall, $jobs jobs)"
  printf '%s\n' "${timings[@]}"
  echo "$(printf '%5d s' "$SECONDS")  in all"
}
trap report_times EXIT

stage "Release build"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
if [ "$mode" = quick ]; then
  # what the tests run: the test binaries, and plan, twin and render_probe for the CLI tests
  cmake --build build -j"$jobs" --target planner_tests bridge_tests twin_tests render_tests \
    plan twin render_probe
else
  cmake --build build -j"$jobs"
fi
stage "Release tests"
ctest --test-dir build --output-on-failure -j"$jobs"
[ "$mode" = quick ] && exit 0

# a sharded report on a real one-node Slurm (slurm-wlm + munge, installed if absent, daemons
# stopped by pid on exit): 3 array tasks + the merge through scripts/slurm/submit.sh, checked
# against a local run; as root only (CI is), skipped otherwise
stage "Slurm: a 3-task report array and its merge on a one-node cluster"
scripts/slurm/test_local_cluster.sh build

# the car's build: planner and bridge without Ipopt/MUMPS (tree_ipm alone); its objects are the
# Release build's (ccache), so this is mostly linking
stage "planner without Ipopt (-DDDPLAN_WITH_IPOPT=OFF)"
cmake -S . -B build-noipopt -DCMAKE_BUILD_TYPE=Release -DDDPLAN_WITH_IPOPT=OFF \
  -DDDPLAN_BUILD_TWIN=OFF -DDDPLAN_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
cmake --build build-noipopt -j"$jobs"
ctest --test-dir build-noipopt --output-on-failure -j"$jobs"
build-noipopt/bin/plan models/problems/pedestrian_80_20.json --compact >/dev/null

# STYLE.md: clang-tidy runs clean (.clang-tidy says which checks and why); the compile
# commands are GCC's, hence the unknown-warning-option flag
stage "clang-tidy"
if command -v clang-tidy >/dev/null; then
  scripts/clang_tidy_cached.py build -j "$jobs"
else
  echo "clang-tidy not installed: skipped (scripts/install-deps.sh installs it)"
fi
[ "$mode" = no-sanitize ] && exit 0

# One clang build for both: ASan + UBSan on every object, libFuzzer's coverage too (harmless
# for the tests: the sanitizer runtime supplies its hooks), so the fuzz targets link the same
# libraries. -O1 and line tables only: the sanitizers see as much, the build is shorter and
# stack traces still name file and line.
stage "ASan + UBSan + libFuzzer build (clang)"
cmake -S . -B build-asan -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" \
  -DDDPLAN_SANITIZE=ON -DDDPLAN_FUZZ=ON -DDDPLAN_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
cmake --build build-asan -j"$jobs"
stage "ASan + UBSan tests"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# leaks inside third-party libraries (OSMesa), each with its reason in the file
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp"
# the tree_ipm-versus-Ipopt agreement test checks 100 of its 500 problems here (instrumented at
# -O1 all 500 take 217 s of one core, 12 times the Release run, which checks all 500)
DDPLAN_QP_AGREEMENT_PROBLEMS=${DDPLAN_QP_AGREEMENT_PROBLEMS:-100} \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -E '^twin_sweep$'
# the full sweep ran in Release; instrumented, every 8th case of it
stage "ASan + UBSan: one shard of the twin sweep"
build-asan/bin/twin sweep models/scenarios/*.yaml --shard 0/8

# libFuzzer: FUZZ_SECONDS per target (default 30; 0 skips the stage; a nightly run sets it
# long). Each target from its seed corpus in the tree (only read; new inputs go to the build
# dir); a crash, sanitizer report, checker violation or an input slower than 20 s exits non-zero.
fuzz_seconds=${FUZZ_SECONDS:-30}
if [ "$fuzz_seconds" != 0 ]; then
  fuzz() {
    local target=$1 seconds=$2
    shift 2
    stage "libFuzzer: ${target} for ${seconds} s"
    mkdir -p "build-asan/corpus/${target}"
    "build-asan/bin/${target}_fuzz" -max_total_time="$seconds" -timeout=20 -print_final_stats=1 \
      -artifact_prefix=build-asan/ "$@" "build-asan/corpus/${target}" "tests/fuzz/corpus/${target}"
  }
  fuzz vesc_decoder "$fuzz_seconds"
  fuzz problem_planner "$fuzz_seconds" -dict=tests/fuzz/corpus/problem_planner.dict
  fuzz scenario_parser "$fuzz_seconds" -dict=tests/fuzz/corpus/scenario_parser.dict
  fuzz record_reader "$fuzz_seconds"
  fuzz external_message "$fuzz_seconds" -dict=tests/fuzz/corpus/external_message.dict
  # the whole `twin run` path (a scenario and a car file, a 1.5 s episode each): slower per
  # input than the parsers, so the same time covers fewer inputs; -rss_limit for MuJoCo + ASan
  fuzz twin_run "$fuzz_seconds" -dict=tests/fuzz/corpus/scenario_parser.dict -rss_limit_mb=4096
fi
