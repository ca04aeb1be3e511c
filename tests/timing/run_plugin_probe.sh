#!/usr/bin/env bash
# Checks the instruction-count plugin on a known instruction stream
# (plugin_probe.S, Cortex-M3 on mps2-an385):
#   run_plugin_probe.sh PLUGIN PROBE_SOURCE LINKER_SCRIPT WORK_DIR
#  1. periods bounded by two functions' entries: 5 periods of exactly 9
#     instructions, 10 of them in probe_begin and 35 in nsnt_reset_handler;
#     in the instruction mix 10 branches (pop into pc, bl), 5 loads/stores
#     (push) and 30 others (nop);
#  2. periods bounded by two addresses inside one straight run of code (the
#     middle of a translation block): 5 periods of exactly 3;
#  3. a missing end address is refused with a message naming it.
# Exit 77 (ctest: skipped) when the toolchain or QEMU is missing, saying which.
set -euo pipefail
plugin=$1
probe_src=$2
ld_script=$3
work=$4
source "$(dirname "${BASH_SOURCE[0]}")/../../ports/arm_mps2/require_tools.sh"
require_tools arm-none-eabi-gcc qemu-system-arm
if [ ! -f "$plugin" ]; then
  echo "FAIL: no plugin $plugin (configure the build with qemu-system-arm installed, then build nsnt_insn_count)"
  exit 1
fi
mkdir -p "$work"
elf=$work/plugin_probe.elf
arm-none-eabi-gcc -mcpu=cortex-m3 -mthumb -nostdlib -nostartfiles -T "$ld_script" -o "$elf" "$probe_src"
addr() { printf '0x%x' "$(( 0x$(arm-none-eabi-nm "$elf" | awk -v s="$1" '$3 == s {print $1}') & ~1 ))"; }
functions=$work/functions.txt # "START END NAME" of each function, as the plugin reads them
arm-none-eabi-nm -S --defined-only "$elf" | while read -r start size type name; do
  case $type in t | T) printf '%x %x %s\n' $((0x$start & ~1)) $(((0x$start & ~1) + 0x$size)) "$name" ;; esac
done > "$functions"
run() { # plugin arguments after the library
  qemu-system-arm -M mps2-an385 -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -kernel "$elf" -d plugin -plugin "$plugin,$1"
}
failures=0
expect() { # report line
  if grep -qx -- "$2" "$1"; then
    echo "ok: $2"
  else
    echo "FAIL: expected the line '$2' in the report:"; cat "$1"; failures=$((failures + 1))
  fi
}
run "begin=$(addr probe_begin),end=$(addr probe_end),syms=$functions,out=$work/functions.report"
for line in "periods 5" "sum 45" "mean 9.000" "max 9" "min 9" "unmatched 0" \
            "func 35 nsnt_reset_handler" "func 10 probe_begin" "class 10 branch" "class 5 load_store" \
            "class 30 other" "class 0 fp_arith"; do
  expect "$work/functions.report" "$line"
done
if [ "$(grep -c '^func ' "$work/functions.report")" -ne 2 ]; then
  echo "FAIL: instructions attributed to functions other than nsnt_reset_handler and probe_begin:"
  cat "$work/functions.report"; failures=$((failures + 1))
fi
run "begin=$(addr probe_mid_a),end=$(addr probe_mid_b),out=$work/mid_block.report"
for line in "periods 5" "mean 3.000" "max 3" "min 3" "unmatched 0"; do
  expect "$work/mid_block.report" "$line"
done
if run "begin=$(addr probe_begin),out=$work/refused.report" > "$work/refused.log" 2>&1; then
  echo "FAIL: QEMU ran with the plugin given no end address"; failures=$((failures + 1))
elif grep -q "needs begin=ADDR and end=ADDR" "$work/refused.log"; then
  echo "ok: a missing end address is refused"
else
  echo "FAIL: no message naming the missing end address:"; cat "$work/refused.log"; failures=$((failures + 1))
fi
[ "$failures" -eq 0 ] && echo "plugin probe: PASS"
exit "$failures"
