#!/usr/bin/env bash
# nsnt.sh - set up, build, run and test nsnt on a Debian 12 machine.
#
#   scripts/nsnt.sh setup   install what is missing (apt packages, Python venv)
#   scripts/nsnt.sh build   setup + configure and build everything in build/
#   scripts/nsnt.sh demo    build + SIL run of the paper's experiment EA + figures in out/EA/
#   scripts/nsnt.sh test    build + the whole ctest suite, then the same suite
#                           under ASan/UBSan, the fuzz targets, the MISRA check
#   scripts/nsnt.sh test --plain | --sanitize | --fuzz | --misra
#                           one part only:
#     --plain     the ctest suite in build/
#     --sanitize  the ctest suite built with ASan and UBSan in build-sanitize/
#     --fuzz      the libFuzzer targets (clang-16) for NSNT_FUZZ_SECONDS each, in build-fuzz/
#     --misra     cppcheck's MISRA C:2012 addon over firmware/ and hal/ (scripts/misra_check.py)
#
# Safe to run again: it installs and rebuilds only what changed. Needs root or
# sudo for apt-get the first time. NSNT_JOBS sets the build's parallel jobs.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_DIR=${NSNT_BUILD_DIR:-$ROOT/build}
VENV=$ROOT/.venv
JOBS=${NSNT_JOBS:-$(nproc 2>/dev/null || echo 2)}

# Debian packages the build and the tests need.
APT_PACKAGES=(cmake ninja-build g++ gcc make pkg-config libeigen3-dev libyaml-cpp-dev
              libgtest-dev libcli11-dev nlohmann-json3-dev python3 python3-venv libglib2.0-0 iproute2
              gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm clang-format
              clang-16 libclang-rt-16-dev cppcheck pybind11-dev python3-dev)

say() { printf '\033[1m[nsnt]\033[0m %s\n' "$*"; }

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

install_apt_packages() {
  local missing=()
  for p in "${APT_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    say "installing Debian packages: ${missing[*]}"
    as_root env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

setup_venv() {
  local req=$ROOT/tools/requirements.txt stamp=$VENV/.requirements.sha256
  [ -f "$req" ] || return 0
  if [ ! -x "$VENV/bin/python" ]; then
    say "creating the Python venv in .venv"
    python3 -m venv "$VENV"
  fi
  local want; want=$(sha256sum "$req" | cut -d' ' -f1)
  if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
    say "installing Python packages from tools/requirements.txt"
    "$VENV/bin/python" -m pip install -q --upgrade pip
    "$VENV/bin/python" -m pip install -q -r "$req"
    echo "$want" > "$stamp"
  fi
}

cmd_setup() {
  install_apt_packages
  setup_venv
}

# configure DIR [cmake arguments...]: configures the tree into DIR (its log in DIR/configure.log).
configure() {
  local dir=$1; shift
  mkdir -p "$dir"
  cmake -S "$ROOT" -B "$dir" -G Ninja -DNSNT_PYTHON="$VENV/bin/python" "$@" > "$dir/configure.log" 2>&1 \
    || { cat "$dir/configure.log"; exit 1; }
}

# Puts the nsnt Python package of the build (python/, docs/python.md) on the
# venv's path: a .pth file in its site-packages naming $BUILD_DIR/python, so
# `.venv/bin/python -c "import nsnt"` imports what the build made. Without the
# package (NSNT_BUILD_PYTHON off, no pybind11) any earlier .pth is removed.
install_python_package() {
  local site pth
  site=$("$VENV/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
  pth=$site/nsnt-build.pth
  if [ -f "$BUILD_DIR/python/nsnt/__init__.py" ]; then
    echo "$BUILD_DIR/python" > "$pth"
  else
    rm -f "$pth"
  fi
}

cmd_build() {
  cmd_setup
  say "building in ${BUILD_DIR#$ROOT/}"
  configure "$BUILD_DIR"
  cmake --build "$BUILD_DIR" -j "$JOBS"
  install_python_package
}

cmd_demo() {
  cmd_build
  local out=$ROOT/out/EA
  say "SIL run of experiment EA (paper Table I, realistic mode) -> ${out#$ROOT/}"
  "$BUILD_DIR/host_sim/nsnt-sim" "$ROOT/scenarios/EA.yaml" --out "$out"
  say "figures"
  "$VENV/bin/python" "$ROOT/tools/nsnt_plot.py" "$out"
}

SANITIZE_DIR=$ROOT/build-sanitize
FUZZ_DIR=$ROOT/build-fuzz

# Prints how long a part of the test command took (bash's SECONDS since $1).
took() { say "$2 took $(( (SECONDS - $1) / 60 )) min $(( (SECONDS - $1) % 60 )) s"; }

test_plain() {
  local t0=$SECONDS
  cmd_build
  say "running the test suite"
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS"
  took "$t0" "the test suite (build/)"
}

# configure_preset NAME: configures the tree as CMakePresets.json's preset NAME.
configure_preset() {
  local dir=$1 preset=$2
  mkdir -p "$dir"
  (cd "$ROOT" && cmake --preset "$preset") > "$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; exit 1; }
}

# The whole suite with ASan and UBSan (CMakePresets.json "sanitize", which
# also sets ASAN_OPTIONS and UBSAN_OPTIONS for ctest). A finding aborts the
# program (-fno-sanitize-recover=all), so the test that ran it fails; leaks
# are findings too, in the programs the Python tests start as well (they
# inherit ASAN_OPTIONS).
test_sanitize() {
  local t0=$SECONDS
  cmd_setup
  say "building with ASan and UBSan in ${SANITIZE_DIR#$ROOT/}"
  configure_preset "$SANITIZE_DIR" sanitize
  (cd "$ROOT" && cmake --build --preset sanitize -j "$JOBS")
  say "running the test suite under ASan and UBSan"
  (cd "$ROOT" && ctest --preset sanitize -j "$JOBS")
  took "$t0" "the sanitizer suite (build-sanitize/)"
}

# fuzz_summary LOG: prints the executions of each fuzz test in ctest's log
# (libFuzzer's final statistics; a forked run's last status line instead).
fuzz_summary() {
  [ -f "$1" ] || return 0
  awk '/[0-9]+\/[0-9]+ Testing: fuzz\./ { name = $3; last = "" }
       /^#[0-9]+: cov:/ { last = $0 }
       /stat::number_of_executed_units:/ { print "  " name ": " $2 " executions"; name = "" }
       /^Test (Passed|Failed)/ && name != "" && last != "" {
         split(last, f, ":"); sub("#", "", f[1]); t = last; sub(/.*oom\/timeout\/crash: /, "", t); sub(/ .*/, "", t)
         print "  " name ": " f[1] " executions (oom/timeout/crash " t ")"; name = "" }' "$1"
}

# The libFuzzer targets (preset "fuzz"): clang-16 builds the tree with
# coverage, ASan and UBSan; without clang-16 the fuzz tests report
# themselves skipped, with the reason.
test_fuzz() {
  local t0=$SECONDS
  cmd_setup
  if command -v clang-16 >/dev/null && command -v clang++-16 >/dev/null; then
    say "building the fuzz targets with clang-16 in ${FUZZ_DIR#$ROOT/}"
    configure_preset "$FUZZ_DIR" fuzz
    (cd "$ROOT" && cmake --build --preset fuzz -j "$JOBS")
  else
    say "clang-16 not found: the fuzz tests report themselves skipped"
    configure "$FUZZ_DIR" -DNSNT_FUZZ=ON -DNSNT_BUILD_TESTS=OFF -DNSNT_BUILD_HOST_SIM=OFF
  fi
  say "running the fuzz targets"
  local rc=0
  ctest --test-dir "$FUZZ_DIR" --output-on-failure -L fuzz || rc=$?
  fuzz_summary "$FUZZ_DIR/Testing/Temporary/LastTest.log"
  took "$t0" "the fuzz targets (build-fuzz/)"
  return "$rc"
}

test_misra() {
  local t0=$SECONDS
  cmd_setup
  say "MISRA C:2012 check of firmware/ and hal/ (cppcheck)"
  local rc=0
  python3 "$ROOT/scripts/misra_check.py" --self-test || rc=$?
  [ "$rc" -eq 0 ] && { python3 "$ROOT/scripts/misra_check.py" || rc=$?; }
  if [ "$rc" -eq 77 ]; then
    say "MISRA check skipped: cppcheck is not installed"
  elif [ "$rc" -ne 0 ]; then
    exit "$rc"
  fi
  took "$t0" "the MISRA check"
}

cmd_test() {
  case "${1:-}" in
    "") test_plain; test_sanitize; test_fuzz; test_misra ;;
    --plain) test_plain ;;
    --sanitize) test_sanitize ;;
    --fuzz) test_fuzz ;;
    --misra) test_misra ;;
    *) echo "nsnt.sh test: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
}

case "${1:-}" in
  setup) cmd_setup ;;
  build) cmd_build ;;
  demo) cmd_demo ;;
  test) cmd_test "${2:-}" ;;
  -h|--help|help|"") sed -n '2,17p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; [ -n "${1:-}" ] ;;
  *) echo "nsnt.sh: unknown command '$1' (try --help)" >&2; exit 2 ;;
esac
