#!/usr/bin/env bash
# Configures and builds ports/arm_mps2 for each named target, in BUILD/<target>:
#   build.sh SRC BUILD CONFIG_GEN TARGET... [-- CMAKE_ARGS...]
# SRC is the repository, CONFIG_GEN the host's nsnt-config-gen, TARGET one of
# cortex-m4f, cortex-m3 (cmake/toolchains/arm-none-eabi-<target>.cmake).
# Arguments after -- go to each configure (e.g. -DNSNT_BENCH_PERIODS=1000).
# Exit 77 (ctest: skipped) when the toolchain or QEMU is missing, saying which.
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: $0 SRC BUILD CONFIG_GEN TARGET... [-- CMAKE_ARGS...]" >&2
  exit 2
fi
src=$(realpath "$1")
build=$(realpath -m "$2")
config_gen=$(realpath -m "$3")
shift 3
targets=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  targets+=("$1")
  shift
done
[ $# -gt 0 ] && shift # the --
source "$(dirname "${BASH_SOURCE[0]}")/require_tools.sh"
require_tools arm-none-eabi-gcc qemu-system-arm
for target in "${targets[@]}"; do
  toolchain="$src/cmake/toolchains/arm-none-eabi-$target.cmake"
  if [ ! -f "$toolchain" ]; then
    echo "unknown target '$target': no $toolchain" >&2
    exit 2
  fi
  mkdir -p "$build"
  cmake -S "$src/ports/arm_mps2" -B "$build/$target" -G Ninja -DCMAKE_TOOLCHAIN_FILE="$toolchain" \
    -DNSNT_CONFIG_GEN="$config_gen" "$@" > "$build/$target.configure.log" 2>&1 \
    || { cat "$build/$target.configure.log"; exit 1; }
  cmake --build "$build/$target"
done
