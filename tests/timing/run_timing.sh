#!/usr/bin/env bash
# Runs one bench image of ports/arm_mps2 under QEMU with the instruction-count
# plugin and fails when its instructions per control period exceed the budget:
#   run_timing.sh SRC PLUGIN IMAGE MAX_MEAN MAX_MAX
# bench/qemu_insn/insn_bench.py does the run and the checks (budgets, the
# plugin's period count against the image's, the markers' order, the image's
# own exit status). Exit 77 (ctest: skipped) when the toolchain or QEMU is
# missing, saying which.
set -euo pipefail
src=$1
plugin=$2
image=$3
max_mean=$4
max_max=$5
source "$(dirname "${BASH_SOURCE[0]}")/../../ports/arm_mps2/require_tools.sh"
require_tools arm-none-eabi-gcc arm-none-eabi-nm qemu-system-arm python3
if [ ! -f "$plugin" ]; then
  echo "FAIL: no plugin $plugin (configure the build with qemu-system-arm installed, then build nsnt_insn_count)"
  exit 1
fi
if [ ! -f "$image" ]; then
  echo "FAIL: no image $image (timing.build_images builds it)"
  exit 1
fi
exec python3 "$src/bench/qemu_insn/insn_bench.py" --plugin "$plugin" --max-mean "$max_mean" --max-max "$max_max" \
  --top 5 "$image"
