#!/usr/bin/env bash
# The PIL tests of tests/pil/CMakeLists.txt:
#   run_pil.sh agreement SRC NSNT_SIM IMAGE PLUGIN OUT
#     EA in ideal mode for 5 s in this process and on the emulated Cortex-M4F
#     (--pil m4f), compared by compare_pil.py within the bounds docs/pil.md gives;
#   run_pil.sh bad_image SRC NSNT_SIM IMAGE PLUGIN OUT
#     IMAGE (a bench image, which does not speak the protocol) as --pil-image:
#     nsnt-sim must fail, saying that no READY came and quoting the image's console.
# Exit 77 (ctest: skipped) when the toolchain or QEMU is missing, saying which.
set -euo pipefail
what=$1
src=$2
sim=$3
image=$4
plugin=$5
out=$6
source "$src/ports/arm_mps2/require_tools.sh"
require_tools arm-none-eabi-gcc qemu-system-arm python3
for f in "$image" "$plugin"; do
  if [ ! -f "$f" ]; then
    echo "FAIL: no $f (timing.build_images builds the images; the plugin is nsnt_insn_count)"
    exit 1
  fi
done
rm -rf "$out"
mkdir -p "$out"
case $what in
  agreement)
    "$sim" "$src/scenarios/EA.yaml" --ideal --duration 5 --quiet --out "$out/host"
    "$sim" "$src/scenarios/EA.yaml" --ideal --duration 5 --out "$out/pil" --pil m4f --pil-image "$image" \
      --pil-plugin "$plugin"
    exec python3 "$src/tests/pil/compare_pil.py" "$out/host" "$out/pil" --max-position-m 1e-6 \
      --max-heading-rad 1e-6 --max-wheel-radps 1e-4 --min-insn 300 --max-insn 20000
    ;;
  bad_image)
    cp "$image" "$out/not_pil.elf" # a path of its own, for the look for a QEMU left behind
    image=$out/not_pil.elf
    set +e
    "$sim" "$src/scenarios/EA.yaml" --ideal --duration 1 --quiet --pil m4f --pil-image "$image" \
      --pil-plugin "$plugin" > "$out/stdout.txt" 2> "$out/stderr.txt"
    status=$?
    set -e
    cat "$out/stderr.txt"
    if [ "$status" -eq 0 ]; then
      echo "FAIL: nsnt-sim accepted a bench image as the PIL image"
      exit 1
    fi
    if ! grep -q "pil: the target's output ended while waiting for READY 0" "$out/stderr.txt" \
      || ! grep -q "its stderr: nsnt bench" "$out/stderr.txt"; then
      echo "FAIL: the message does not name the missing frame and quote the image's console"
      exit 1
    fi
    if pgrep -f -- "-kernel $image" > /dev/null; then
      echo "FAIL: a qemu-system-arm of $image is still running"
      exit 1
    fi
    echo "PASS: exit status $status, the missing frame named"
    ;;
  *)
    echo "unknown test '$what'" >&2
    exit 2
    ;;
esac
