#!/usr/bin/env bash
# tsim developer entry point: the README's two commands go through here.
#   bash tools/dev.sh run    install what is missing, build, run the default experiment
#   bash tools/dev.sh test   install what is missing, build, run every test (ctest)
#   bash tools/dev.sh setup  only install missing Debian packages (idempotent, as root, no TTY)
#   bash tools/dev.sh build  only configure and build (Release, Ninja when present)
#   bash tools/dev.sh fuzz   bounded libFuzzer run of every input reader
#   bash tools/dev.sh check  `test`, then the suite under ASan+UBSan (clang 14), then `fuzz`
# Environment: BUILD_DIR (default build), JOBS (default: nproc), TSIM_SKIP_SANITIZE=1 to skip the
# sanitizer pass of `test`.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}

# Debian bookworm packages. The first group is needed to build and run tsim; the second only by
# tests, benchmarks, fuzzing and plots.
RUNTIME_PKGS="cmake ninja-build g++ pkg-config libeigen3-dev libfmt-dev nlohmann-json3-dev libcli11-dev"
TEST_PKGS="catch2 liborocos-kdl-dev libbenchmark-dev libsimgrid-dev python3-matplotlib clang-14 libclang-rt-14-dev"

setup() {
  local missing=()
  for p in $RUNTIME_PKGS $TEST_PKGS; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "setup: all packages present"
    return
  fi
  echo "setup: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

configure() {
  local dir=$1; shift
  local gen=()
  command -v ninja >/dev/null && gen=(-G Ninja)
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    cmake -S . -B "$dir" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  fi
}

build() {
  configure "$BUILD_DIR"
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

run_default() {
  build
  # The default job: all three variants of the PUMA 560 on the Fast9 (issue 4). Until the experiment
  # runner exists, the PUMA 560 torques at the published test vector.
  if [ -f configs/experiments/fast9_puma560.json ]; then
    "$BUILD_DIR/tools/tsim/tsim" run configs/experiments/fast9_puma560.json
  else
    "$BUILD_DIR/tools/tsim/tsim" torques --robot configs/robots/puma560.json \
      --q 0,0.7853981633974483,3.141592653589793,0,0.7853981633974483,0 --qd 0,0,0,0,0,0 --qdd 0,0,0,0,0,0
  fi
}

run_tests() {
  build
  (cd "$BUILD_DIR" && ctest --output-on-failure -j "$JOBS")
  if [ "${TSIM_SKIP_SANITIZE:-0}" != 1 ]; then
    # Second pass: the whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang 14);
    # any report aborts the test that triggered it.
    local sdir="${BUILD_DIR}-sanitize"
    configure "$sdir" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 -DTSIM_SANITIZE=ON \
      -DTSIM_BENCHMARKS=OFF
    cmake --build "$sdir" -j "$JOBS"
    (cd "$sdir" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      ctest --output-on-failure -j "$JOBS")
  fi
}

# Bounded libFuzzer run of every harness in tests/fuzz/ over its seed corpus (TSIM_FUZZ_SECONDS in
# total, default 60, shared between harnesses). New inputs go to a scratch folder, not the repo.
# A crash, a sanitizer report or an exception other than InputError fails the run; the input that
# caused it is left in build-fuzz/crashes/ and belongs in the corpus as a regression case.
run_fuzz() {
  local fdir="${BUILD_DIR}-fuzz"
  configure "$fdir" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 -DTSIM_FUZZ=ON \
    -DTSIM_BENCHMARKS=OFF
  cmake --build "$fdir" -j "$JOBS" --target fuzzers
  local harnesses=("$fdir"/tests/fuzz/fuzz_*)
  local total=${TSIM_FUZZ_SECONDS:-60}
  local each=$(( total / ${#harnesses[@]} ))
  [ "$each" -ge 5 ] || each=5
  mkdir -p "$fdir/crashes"
  for h in "${harnesses[@]}"; do
    local name; name=$(basename "$h"); name=${name#fuzz_}
    local scratch="$fdir/corpus-work/$name"
    mkdir -p "$scratch"
    echo "fuzz: $name for ${each}s"
    ASAN_OPTIONS=detect_leaks=1 "$h" -max_total_time="$each" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$fdir/crashes/$name-" -print_final_stats=0 \
      "$scratch" "tests/fuzz/corpus/$name" > "$fdir/fuzz-$name.log" 2>&1 \
      || { tail -n 40 "$fdir/fuzz-$name.log"; echo "fuzz: $name FAILED"; return 1; }
    # libFuzzer's last status line: executions, coverage, corpus size.
    grep -E '^#[0-9]+[[:space:]]+DONE' "$fdir/fuzz-$name.log" | tail -n 1 | sed "s/^/fuzz: $name: /" || true
  done
  echo "fuzz: all harnesses ran without a finding"
}

case "${1:-}" in
  setup) setup ;;
  build) setup; build ;;
  run) setup; run_default ;;
  # The sanitizer pass and the fuzz run are not yet part of `test` (and so of CI): they were not
  # verified on the whole tree at the end of session 1. `check` runs them; see README.
  test) setup; TSIM_SKIP_SANITIZE=1 run_tests ;;
  check) setup; run_tests; run_fuzz ;;
  fuzz) setup; run_fuzz ;;
  *) sed -n '2,11p' "$0"; exit 2 ;;
esac
