#!/usr/bin/env python3
"""Compares a PIL run (nsnt-sim --pil m4f) with the host run of the same
scenario, period by period, and checks the PIL run's instruction counts.

  compare_pil.py HOST_DIR PIL_DIR [--max-position-m M] [--max-heading-rad R]
                 [--max-wheel-radps W] [--min-insn N] [--max-insn N]

HOST_DIR and PIL_DIR are the --out folders of the two runs (trace.csv,
summary.json). Prints, per compared column, the largest |PIL - host| over the
run and the period where it occurs, then the instruction figures of
summary.json's "pil". Exit status 0 when both runs completed with the same
number of periods, every difference is within its bound and the instruction
counts are present (as many periods counted as run, min <= mean <= max, the
mean within [--min-insn, --max-insn]); 1 otherwise, saying what failed.
"""
import argparse
import csv
import filecmp
import json
import math
import os
import sys

# The columns compared, and which bound holds each.
COLUMNS = {
    "x_N": "position", "y_N": "position", "e_pos": "position",
    "theta_N": "heading", "e_theta": "heading",
    "wheel_right": "wheel", "wheel_left": "wheel",
    "omega_0": "wheel_twist", "v_0": "wheel_twist",
}


def read_run(folder: str) -> tuple[list[dict[str, str]], dict]:
    with open(os.path.join(folder, "trace.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    return rows, summary


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("host_dir")
    p.add_argument("pil_dir")
    p.add_argument("--max-position-m", type=float, default=math.inf)
    p.add_argument("--max-heading-rad", type=float, default=math.inf)
    p.add_argument("--max-wheel-radps", type=float, default=math.inf)
    p.add_argument("--min-insn", type=float, default=1.0)
    p.add_argument("--max-insn", type=float, default=math.inf)
    a = p.parse_args()
    bounds = {"position": a.max_position_m, "heading": a.max_heading_rad, "wheel": a.max_wheel_radps,
              "wheel_twist": math.inf}

    host_rows, host = read_run(a.host_dir)
    pil_rows, pil = read_run(a.pil_dir)
    failed = []
    for name, s in (("host", host), ("PIL", pil)):
        if not s.get("completed"):
            failed.append(f"the {name} run did not complete: {s.get('verdict_reason')}")
    if len(host_rows) != len(pil_rows):
        failed.append(f"periods differ: host {len(host_rows)}, PIL {len(pil_rows)}")
    identical = 0
    for column, bound_name in COLUMNS.items():
        worst, worst_k = 0.0, 0
        for k, (h, q) in enumerate(zip(host_rows, pil_rows)):
            d = abs(float(q[column]) - float(h[column]))
            if not d <= worst:  # NaN counts as the worst
                worst, worst_k = d, k
        identical += worst == 0.0
        bound = bounds[bound_name]
        verdict = "ok" if worst <= bound else f"above {bound:g}"
        print(f"{column:12s} max |PIL - host| = {worst:.3g} at period {worst_k} ({verdict})")
        if not worst <= bound:
            failed.append(f"{column}: max |PIL - host| {worst:.3g} above {bound:g} at period {worst_k}")
    print(f"columns bit-identical: {identical} of {len(COLUMNS)}")
    same = filecmp.cmp(os.path.join(a.host_dir, "trace.csv"), os.path.join(a.pil_dir, "trace.csv"), shallow=False)
    print(f"trace.csv byte-identical: {'yes' if same else 'no'}")
    for key in ("position_rms_m", "position_final_m", "heading_max_rad"):
        print(f"{key:16s} host {host['errors'][key]:.9g}  PIL {pil['errors'][key]:.9g}")

    info = pil.get("pil")
    if not info:
        failed.append("summary.json of the PIL run has no \"pil\"")
    else:
        insn = info.get("instructions")
        print(f"pil          {info['periods']} periods, round trip mean {info['round_trip_mean_s'] * 1e3:.3f} ms,"
              f" max {info['round_trip_max_s'] * 1e3:.3f} ms")
        if insn is None:
            failed.append("summary.json pil.instructions is null (not counted)")
        else:
            print(f"instructions per period: mean {insn['mean']:.1f}, max {insn['max']}, min {insn['min']}"
                  f" over {insn['periods']} periods")
            if insn["periods"] != info["periods"]:
                failed.append(f"the plugin counted {insn['periods']} periods of {info['periods']}")
            if not insn["min"] <= insn["mean"] <= insn["max"]:
                failed.append(f"instructions: not min <= mean <= max ({insn})")
            if not a.min_insn <= insn["mean"] <= a.max_insn:
                failed.append(f"instructions: mean {insn['mean']:.1f} outside [{a.min_insn:g}, {a.max_insn:g}]")
    for f in failed:
        print(f"FAIL: {f}")
    if not failed:
        print("PIL agreement: PASS")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
