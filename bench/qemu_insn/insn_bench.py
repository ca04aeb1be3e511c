#!/usr/bin/env python3
"""Instructions per control period of the bench images, counted under QEMU.

Runs each bench image (ports/arm_mps2: nsnt_bench_<core>_n<N>.elf) on its QEMU board
with the instruction-count plugin (insn_count_plugin.c), the period bounded by
the entry addresses of nsnt_bench_period_begin and nsnt_bench_period_end read
from the image with nm. Prints per image the mean, max and min instructions
per period and the breakdown per module (source file of the core, libgcc,
libm) and per function, from the image's symbol table and link map.

With --max-mean / --max-max (one image only) it is a check: exit 1 when the
mean or the max exceeds its budget, and in every case when the image failed,
when the plugin counted another number of periods than the image says it ran,
or when the markers came out of order.

Examples:
  insn_bench.py --plugin build/bench/qemu_insn/libnsnt_insn_count.so build/timing/cortex-m4f/nsnt_bench_float_n3.elf
  insn_bench.py --plugin ... --max-mean 3140 --max-max 3830 build/timing/cortex-m3/nsnt_bench_fixed_n3.elf

The QEMU board is read from qemu_machine.txt beside the image (written by the
port's build) unless --machine names it.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
from collections import defaultdict

# An estimate of TMS320F28335 (C28x + FPU, 150 MHz) cycles per instruction
# of the Cortex-M4F mix, class by class (the plugin's classes). Sources: TI
# SPRUEO2 (C28x FPU) and the C28x instruction set (SPRU430): FPU math and
# conversions (MPYF32, ADDF32, SUBF32, MACF32, I16TOF32, ...) are 2p, two
# pipelined cycles, counted as 2 (the delay slot left empty); other FPU
# instructions (loads, stores, moves, compares, min/max, abs, neg) one cycle;
# a call (LCR) or return (LRETR) 4 cycles, a fast branch (BF, SBF) 4 taken or
# not, a plain B 7 taken / 4 not: counted as 4. The FPU has no divide or
# square root: EINVF32 / EISQRTF32 estimates refined by two Newton-Raphson
# steps of 2p operations, plus the call to the run-time routine, counted as
# 24 and 28 cycles (our derivation). Integer instructions: one cycle.
F28335_CYCLES = {"fp_arith": 2, "fp_div": 24, "fp_sqrt": 28, "fp_other": 1, "branch": 4, "load_store": 1, "other": 1}
F28335_CLOCK_HZ = 150e6
CONTROL_PERIOD_S = 0.01  # the 100 Hz task

BEGIN_MARKER = "nsnt_bench_period_begin"
END_MARKER = "nsnt_bench_period_end"
QEMU_TIMEOUT_S = 120


class BenchError(Exception):
    pass


def read_functions(nm, elf):
    """Returns {name: (start, size)} of the image's functions and the marker addresses."""
    out = subprocess.run([nm, "-S", "-n", "--defined-only", elf], capture_output=True, text=True)
    if out.returncode != 0:
        raise BenchError(f"{nm} failed on {elf}: {out.stderr.strip()}")
    functions = {}
    addresses = {}
    for line in out.stdout.splitlines():
        fields = line.split()
        if len(fields) == 4 and fields[2] in "tTwW":
            start = int(fields[0], 16) & ~1  # the Thumb bit is not part of the address
            functions[fields[3]] = (start, int(fields[1], 16))
        if len(fields) >= 3 and fields[-1] in (BEGIN_MARKER, END_MARKER):
            addresses[fields[-1]] = int(fields[0], 16) & ~1
    for marker in (BEGIN_MARKER, END_MARKER):
        if marker not in addresses:
            raise BenchError(f"{elf}: no symbol {marker} (not a bench image of ports/arm_mps2?)")
    return functions, addresses[BEGIN_MARKER], addresses[END_MARKER]


def disjoint_ranges(functions):
    """Returns [(start, end, name)] without overlaps, for the plugin: aliases
    (one address, several names, as libgcc's __aeabi_fadd and __addsf3) become
    one range named "a=b"; a function entered inside another one's range (an
    assembler routine's second entry) ends the first there."""
    by_start = defaultdict(list)
    for name, (start, size) in functions.items():
        if size > 0:
            by_start[start].append((size, name))
    starts = sorted(by_start)
    ranges = []
    for i, start in enumerate(starts):
        entries = sorted(by_start[start], key=lambda e: (-e[0], e[1]))
        stop = start + entries[0][0]
        if i + 1 < len(starts):
            stop = min(stop, starts[i + 1])
        if ranges and ranges[-1][1] > start:
            ranges[-1] = (ranges[-1][0], start, ranges[-1][2])
        ranges.append((start, stop, "=".join(name for _, name in entries)))
    return ranges


SECTION = re.compile(r"^ (\.text\S*)\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$", re.M)
SECTION_WRAPPED = re.compile(r"^ (\.text\S*)\n\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$", re.M)


def module_of_object(path):
    """Names the module of an object file of the link map: a source file of
    the image, or the library it comes from."""
    path = path.strip()
    library = re.search(r"lib(\w+)\.a\(", path)
    if library:
        return "lib" + library.group(1)
    core = path.rsplit("firmware/src/", 1)
    name = core[1] if len(core) == 2 else os.path.basename(path)  # "kinematics", "fixed/kinematics"
    return re.sub(r"(\.c)?\.(obj|o)$", "", name)


def read_modules(map_path):
    """Returns [(start, end, module)] of the code input sections of a GNU ld map."""
    with open(map_path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    # The sections the link dropped are listed first, at addresses of their
    # objects; only the memory map's addresses are the image's.
    text = text[text.find("Linker script and memory map") :]
    ranges = []
    for pattern in (SECTION, SECTION_WRAPPED):
        for m in pattern.finditer(text):
            start, size = int(m.group(2), 16), int(m.group(3), 16)
            if size > 0:
                ranges.append((start, start + size, module_of_object(m.group(4))))
    ranges.sort()
    return ranges


def module_at(ranges, address):
    for start, end, module in ranges:
        if start <= address < end:
            return module
    return "(unknown)"


def machine_for(elf, given):
    if given:
        return given
    path = os.path.join(os.path.dirname(os.path.abspath(elf)), "qemu_machine.txt")
    try:
        with open(path, encoding="utf-8") as f:
            return f.read().strip()
    except OSError:
        raise BenchError(f"no --machine and no {path} (written by the port's build)") from None


def run_image(args, elf):
    """Runs one image under QEMU with the plugin; returns its figures."""
    functions, begin, end = read_functions(args.nm, elf)
    machine = machine_for(elf, args.machine)
    with tempfile.TemporaryDirectory(prefix="nsnt-insn-") as tmp:
        syms = os.path.join(tmp, "functions.txt")
        report = os.path.join(tmp, "report.txt")
        with open(syms, "w", encoding="utf-8") as f:
            for start, stop, name in disjoint_ranges(functions):
                f.write(f"{start:x} {stop:x} {name}\n")
        plugin = f"{args.plugin},begin={begin:#x},end={end:#x},syms={syms},out={report}"
        cmd = [args.qemu, "-M", machine, "-nographic", "-monitor", "none", "-serial", "none",
               "-semihosting-config", "enable=on,target=native", "-kernel", elf, "-d", "plugin", "-plugin", plugin]
        try:
            run = subprocess.run(cmd, capture_output=True, text=True, timeout=QEMU_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            raise BenchError(f"{elf}: QEMU did not finish within {QEMU_TIMEOUT_S} s") from None
        if run.returncode != 0:
            raise BenchError(f"{elf}: the image exited with status {run.returncode}:\n{run.stdout}{run.stderr}")
        if not os.path.exists(report):
            raise BenchError(f"{elf}: the plugin wrote no report:\n{run.stderr}")
        with open(report, encoding="utf-8") as f:
            lines = f.read().splitlines()
    console = run.stdout + run.stderr  # QEMU writes semihosting output to stderr
    figures = {"console": console, "functions": [], "classes": {}, "machine": machine}
    for line in lines:
        key, _, value = line.partition(" ")
        if key == "func":
            count, _, name = value.partition(" ")
            figures["functions"].append((int(count), name))
        elif key == "class":
            count, _, name = value.partition(" ")
            figures["classes"][name] = int(count)
        elif key == "mean":
            figures[key] = float(value)
        else:
            figures[key] = int(value)
    ran = re.search(r"^periods (\d+)$", console, re.M)
    if not ran:
        raise BenchError(f"{elf}: the image did not say how many periods it ran:\n{console}")
    figures["image_periods"] = int(ran.group(1))
    n = re.search(r"^n_trailers (\d+)$", console, re.M)
    figures["n_trailers"] = int(n.group(1)) if n else None
    core = re.search(r"^core (\w+)$", console, re.M)
    figures["core"] = core.group(1) if core else "?"
    map_path = os.path.splitext(elf)[0] + ".map"
    ranges = read_modules(map_path) if os.path.exists(map_path) else []
    modules = defaultdict(int)
    for count, name in figures["functions"]:
        first = name.split("=")[0]
        modules[module_at(ranges, functions[first][0]) if first in functions else name] += count
    figures["modules"] = sorted(((c, m) for m, c in modules.items()), reverse=True)
    return figures


def problems_of(fig):
    found = []
    if fig["periods"] != fig["image_periods"]:
        found.append(f"the plugin counted {fig['periods']} periods, the image ran {fig['image_periods']}")
    if fig["periods"] == 0:
        found.append("no period counted")
    if fig["unmatched"] != 0:
        found.append(f"{fig['unmatched']} period markers out of order")
    return found


def print_figures(elf, fig, top):
    periods = max(fig["periods"], 1)
    print(
        f"{os.path.basename(elf)} on {fig['machine']}: {fig['core']} core, N = {fig['n_trailers']}, "
        f"{fig['periods']} periods"
    )
    print(f"  instructions per period: mean {fig['mean']:.1f}  max {fig['max']}  min {fig['min']}")
    print(f"  {'module':<24} {'insn/period':>12} {'share':>7}")
    for count, module in fig["modules"]:
        print(f"  {module:<24} {count / periods:12.1f} {100.0 * count / max(fig['sum'], 1):6.1f}%")
    print(f"  top {top} functions:")
    for count, name in fig["functions"][:top]:
        print(f"  {name:<40} {count / periods:12.1f}")
    print("  instruction mix:  " + "  ".join(f"{name} {count / periods:.1f}" for name, count in fig["classes"].items()))
    if fig["classes"].get("fp_arith", 0) > 0:
        cycles = f28335_cycles(fig) / periods
        print(f"  F28335 estimate from this mix (an estimate, docs/performance.md): {cycles:.0f} cycles per period, "
              f"{1e6 * cycles / F28335_CLOCK_HZ:.1f} us at 150 MHz, "
              f"{100.0 * cycles / F28335_CLOCK_HZ / CONTROL_PERIOD_S:.2f} % of the 10 ms period")


def f28335_cycles(fig):
    """Estimated C28x + FPU cycles of all periods, from the instruction mix of a hardware-float image."""
    return sum(F28335_CYCLES[name] * count for name, count in fig["classes"].items())


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("images", nargs="+", help="bench images (nsnt_bench_<core>_n<N>.elf)")
    parser.add_argument("--plugin", required=True, help="the plugin, libnsnt_insn_count.so")
    parser.add_argument("--machine", help="QEMU board (default: qemu_machine.txt beside the image)")
    parser.add_argument("--qemu", default="qemu-system-arm")
    parser.add_argument("--nm", default="arm-none-eabi-nm")
    parser.add_argument("--top", type=int, default=10, help="functions listed per image (default 10)")
    parser.add_argument("--max-mean", type=float, help="budget: most instructions per period on average")
    parser.add_argument("--max-max", type=int, help="budget: most instructions in any period")
    parser.add_argument("--summary-only", action="store_true", help="one line per image, no breakdown")
    args = parser.parse_args()
    budgets = args.max_mean is not None or args.max_max is not None
    if budgets and len(args.images) != 1:
        parser.error("--max-mean and --max-max check one image")
    failed = False
    rows = []
    for elf in args.images:
        try:
            fig = run_image(args, elf)
        except BenchError as e:
            print(f"FAIL: {e}", file=sys.stderr)
            failed = True
            continue
        if not args.summary_only:
            print_figures(elf, fig, args.top)
        rows.append((elf, fig))
        for problem in problems_of(fig):
            print(f"FAIL: {os.path.basename(elf)}: {problem}", file=sys.stderr)
            failed = True
        if args.max_mean is not None and fig["mean"] > args.max_mean:
            print(f"FAIL: {os.path.basename(elf)}: mean {fig['mean']:.1f} instructions per period "
                  f"exceeds the budget {args.max_mean:.0f}", file=sys.stderr)
            failed = True
        if args.max_max is not None and fig["max"] > args.max_max:
            print(f"FAIL: {os.path.basename(elf)}: max {fig['max']} instructions in a period "
                  f"exceeds the budget {args.max_max}", file=sys.stderr)
            failed = True
        if budgets and not failed:
            print(f"within budget: mean {fig['mean']:.1f} <= {args.max_mean}, max {fig['max']} <= {args.max_max}")
    if len(rows) > 1 or args.summary_only:
        print(f"{'image':<24} {'board':<12} {'N':>3} {'periods':>8} {'mean':>9} {'max':>7} {'min':>7} "
              f"{'F28335 cycles (est.)':>21}")
        for elf, fig in rows:
            estimate = f28335_cycles(fig) / max(fig["periods"], 1) if fig["classes"].get("fp_arith", 0) else None
            print(f"{os.path.basename(elf):<24} {fig['machine']:<12} {fig['n_trailers']:>3} {fig['periods']:>8} "
                  f"{fig['mean']:9.1f} {fig['max']:7d} {fig['min']:7d} "
                  f"{(f'{estimate:.0f}' if estimate is not None else '-'):>21}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
