#!/usr/bin/env bash
# Hardening pass (issues 7 and 12): the quick tests under ASan+UBSan, a headless build (no VTK,
# OSMesa or FFmpeg) that checks and runs a scene, then bounded libFuzzer runs of the three input
# surfaces: scene files, --set/--vary overrides and checkpoints. Installs what is missing (Debian
# 12, as root), safe to run again; exits non-zero on any build failure, test failure, sanitizer
# report or fuzzer crash. See docs/hardening.md.
#   bash scripts/hardening.sh            # all three parts
#   bash scripts/hardening.sh asan       # only the sanitizer test run   (build-asan/)
#   bash scripts/hardening.sh headless   # only the headless build       (build-headless/)
#   bash scripts/hardening.sh fuzz       # only the fuzzers              (build-fuzz/)
# Environment: FUZZ_SECONDS (default 60: the total, shared evenly by the three fuzzers),
# JOBS (default: nproc, at most 2).
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-all}
case "$mode" in all|asan|headless|fuzz) ;; *) echo "usage: $0 [all|asan|headless|fuzz]" >&2; exit 2 ;; esac
fuzz_seconds=${FUZZ_SECONDS:-60}
jobs=${JOBS:-$(( $(nproc) < 2 ? $(nproc) : 2 ))}
start=$SECONDS
stamp() { echo "== [$((SECONDS - start)) s] $*"; }

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libvtk9-dev libosmesa6-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  libgtest-dev
  clang libclang-rt-14-dev libomp-dev  # libFuzzer and the sanitizer runtimes; OpenMP for clang
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "the hardening pass needs these Debian packages: ${missing[*]}" >&2
    echo "run this script as root, or: sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
  stamp "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

run_asan() {
  stamp "configuring build-asan/ (preset asan: -fsanitize=address,undefined, -O1 -g1 for engine/, -O0 outside it, unity build)"
  cmake --preset asan >/dev/null
  # Only the quick test executables (and what they depend on: pipeflow, the SIGINT helper);
  # the *_slow and *_long suites are not built, and ctest -L quick does not ask for them. Nor
  # is test_render: the renderer's own code runs under ASan in the command-line tests (frames,
  # videos, charts), and its ~100 image tests spend their time in the uninstrumented VTK and
  # OSMesa (about 2 minutes of CI).
  mapfile -t targets < <(ninja -C build-asan -t targets all |
    sed -n 's/^\(test_[A-Za-z0-9_]*\): phony$/\1/p' | grep -v -e '_slow$' -e '_long$' -e '^test_render$' | sort -u)
  [ ${#targets[@]} -gt 0 ] || { echo "no test targets found in build-asan" >&2; exit 1; }
  stamp "building ${targets[*]}"
  cmake --build build-asan -j"$jobs" --target "${targets[@]}"
  stamp "ctest -L quick under ASan+UBSan"
  ctest --preset asan -j"$jobs"
}

run_headless() {
  # Only the pipeflow target: the engine, the app and the null drawing seam, no renderer.
  stamp "configuring build-headless/ (PIPEFLOW_WITH_RENDER=OFF)"
  # -O0: this build proves that the project compiles and runs without the renderer; its speed
  # does not matter, and -O3 -march=native took three minutes of CI here.
  # A unity build (as in build-asan/): at -O0 most of the time went into parsing the same headers
  # (CLI11, yaml-cpp, fmt, nlohmann/json, Eigen) once per source.
  cmake -S . -B build-headless -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O0 -DNDEBUG" \
    -DCMAKE_UNITY_BUILD=ON -DPIPEFLOW_WERROR=ON -DPIPEFLOW_WITH_RENDER=OFF -DPIPEFLOW_BUILD_TESTS=OFF \
    -DPIPEFLOW_BUILD_BENCH=OFF >/dev/null
  stamp "building the headless pipeflow"
  cmake --build build-headless -j"$jobs" --target pipeflow
  local pipeflow=build-headless/app/pipeflow out=build-headless/run-check
  "$pipeflow" check scenes/validation.yaml | tee build-headless/check.txt
  grep -q "unavailable in this build" build-headless/check.txt ||
    { echo "headless check does not say that frames are unavailable" >&2; exit 1; }
  stamp "a short headless run (10 steps)"
  rm -rf "$out"
  OMP_NUM_THREADS=1 "$pipeflow" run scenes/validation.yaml --quiet --out "$out" \
    --set run.duration_s=1e-4 --set output.interval_s=5e-5
  for f in flow.csv particles.csv summary.json; do
    test -s "$out/$f" || { echo "headless run wrote no $f" >&2; exit 1; }
  done
  grep -q '"status": "completed"' "$out/summary.json" ||
    { echo "headless run did not complete" >&2; exit 1; }
}

# fuzz_one NAME SECONDS CORPUS [extra libFuzzer options]: the regression inputs of that fuzzer,
# then a bounded run over a fresh copy of its seeds.
fuzz_one() {
  local name=$1 seconds=$2 seeds=$3
  shift 3
  local fuzzer=build-fuzz/fuzz/$name corpus=build-fuzz/corpus/$name artifacts=build-fuzz/artifacts/$name
  local regressions=(fuzz/regressions/"$name"/*)
  if [ -e "${regressions[0]}" ]; then
    stamp "$name: replaying ${#regressions[@]} regression inputs from fuzz/regressions/$name/"
    "$fuzzer" -timeout=10 "${regressions[@]}"
  fi
  rm -rf "$corpus"
  mkdir -p "$corpus" "$artifacts"
  cp "$seeds"/* "$corpus"/
  stamp "$name: fuzzing for ${seconds} s (crashes go to $artifacts/)"
  "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$artifacts/" -print_final_stats=1 "$@" "$corpus"
}

run_fuzz() {
  stamp "configuring build-fuzz/ (preset fuzz: clang, -fsanitize=fuzzer,address,undefined, -O0)"
  cmake --preset fuzz >/dev/null
  cmake --build build-fuzz -j"$jobs" --target scene_loader_fuzzer override_fuzzer \
    checkpoint_fuzzer checkpoint_seed_writer
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:suppressions=$PWD/scripts/sanitizers/asan.supp"
  export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitizers/lsan.supp"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$PWD/scripts/sanitizers/ubsan.supp"
  local each=$(( fuzz_seconds / 3 > 1 ? fuzz_seconds / 3 : 1 ))
  # Real checkpoints of a tiny scene, written now so that they always match the reader.
  rm -rf build-fuzz/seeds/checkpoint
  build-fuzz/fuzz/checkpoint_seed_writer fuzz/checkpoint_seed.yaml build-fuzz/seeds/checkpoint
  rm -rf build-fuzz/seeds/scene && mkdir -p build-fuzz/seeds/scene && cp scenes/*.yaml build-fuzz/seeds/scene/
  fuzz_one scene_loader_fuzzer "$each" build-fuzz/seeds/scene -max_len=8192 -dict=fuzz/scene.dict
  fuzz_one override_fuzzer "$each" fuzz/override_seeds -max_len=1024 -dict=fuzz/override.dict
  fuzz_one checkpoint_fuzzer "$each" build-fuzz/seeds/checkpoint
}

case "$mode" in
  all) run_asan; run_headless; run_fuzz ;;
  asan) run_asan ;;
  headless) run_headless ;;
  fuzz) run_fuzz ;;
esac
stamp "hardening pass passed"
