#!/usr/bin/env python3
"""nsnt-sim against its Python/SciPy peer (bench/python_peer.py), one after the other.

Runs `nsnt-sim SCENARIO --ideal --no-trace` (the whole process, --sim-runs
times, the fastest counted) and then the peer (--peer-runs times, the fastest
loop counted), and prints both wall times, their real-time factors, the speed
ratio and both runs' tracking errors (they run the same loop, so the errors
agree to the firmware's float precision). The machine's load average is
printed with them: the figures are wall times of a shared machine.

  .venv/bin/python bench/peer_ratio.py [--sim build/host_sim/nsnt-sim] [SCENARIO.yaml]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def run_sim(sim, scenario, duration, out_dir):
    """Returns (whole-process wall seconds, summary.json) of one nsnt-sim run."""
    cmd = [str(sim), str(scenario), "--ideal", "--no-trace", "--quiet", "--out", str(out_dir)]
    if duration is not None:
        cmd += ["--duration", repr(duration)]
    start = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True)
    wall_s = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"peer_ratio: {' '.join(cmd)} exited {done.returncode}: {done.stderr.strip()}")
    with open(Path(out_dir) / "summary.json", encoding="utf-8") as fh:
        return wall_s, json.load(fh)


def run_peer(scenario, duration):
    """Returns the peer's JSON result of one run."""
    cmd = [sys.executable, str(ROOT / "bench" / "python_peer.py"), str(scenario), "--json"]
    if duration is not None:
        cmd += ["--duration", repr(duration)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"peer_ratio: {' '.join(cmd)} exited {done.returncode}: {done.stderr.strip()}")
    return json.loads(done.stdout)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenario", nargs="?", default=str(ROOT / "scenarios" / "EA.yaml"),
                        help="scenario file (default: scenarios/EA.yaml)")
    parser.add_argument("--sim", default=str(ROOT / "build" / "host_sim" / "nsnt-sim"), help="the nsnt-sim binary")
    parser.add_argument("--duration", type=float, help="simulate S seconds instead of the scenario's duration")
    parser.add_argument("--sim-runs", type=int, default=11, help="nsnt-sim runs, the fastest counted (default 11)")
    parser.add_argument("--peer-runs", type=int, default=1, help="peer runs, the fastest counted (default 1)")
    args = parser.parse_args()
    if args.sim_runs < 1 or args.peer_runs < 1:
        sys.exit("peer_ratio: --sim-runs and --peer-runs need at least 1")
    if not os.access(args.sim, os.X_OK):
        sys.exit(f"peer_ratio: --sim: {args.sim} is not an executable (build it: ./scripts/nsnt.sh build)")

    load = os.getloadavg()
    with tempfile.TemporaryDirectory() as tmp:
        sims = [run_sim(args.sim, args.scenario, args.duration, tmp) for _ in range(args.sim_runs)]
    sim_wall_s, summary = min(sims, key=lambda r: r[0])
    peers = [run_peer(args.scenario, args.duration) for _ in range(args.peer_runs)]
    peer = min(peers, key=lambda r: r["wall_time_s"])

    simulated_s = summary["periods"] / summary["rate_hz"]
    print(f"scenario   {args.scenario}, {simulated_s:g} s simulated, ideal mode; load average "
          f"{load[0]:.2f} {load[1]:.2f} {load[2]:.2f} on {os.cpu_count()} cores")
    print(f"nsnt-sim   {sim_wall_s * 1e3:8.1f} ms whole process (fastest of {args.sim_runs}), "
          f"x{simulated_s / sim_wall_s:.0f} real time")
    print(f"python     {peer['wall_time_s'] * 1e3:8.1f} ms loop only (fastest of {args.peer_runs}), "
          f"x{peer['real_time_factor']:.1f} real time")
    print(f"ratio      {peer['wall_time_s'] / sim_wall_s:.0f}x (python peer / nsnt-sim)")
    for key in ("position_final_m", "position_max_steady_m", "position_rms_steady_m"):
        print(f"{key:24s} nsnt-sim {summary['errors'][key]:.6g}  python {peer['errors'][key]:.6g}")


if __name__ == "__main__":
    main()
