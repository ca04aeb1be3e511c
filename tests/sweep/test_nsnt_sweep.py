"""nsnt-sweep (tools/nsnt_sweep.py, docs/sweeps.md) on a Dask LocalCluster.

The table of a small sweep is held against direct nsnt.run calls, value for
value; a second invocation on the same folder runs nothing; a run nsnt refuses
is recorded with nsnt's message while the others finish; bad sweep files are
refused naming file, line and key. The package comes from PYTHONPATH
(tests/sweep/CMakeLists.txt points it at the build's module directory).
"""

import csv
import json
import math
import os
import pathlib
import subprocess
import sys

import pyarrow.parquet as pq
import pytest

import nsnt

ROOT = pathlib.Path(__file__).resolve().parents[2]
EA = ROOT / "scenarios" / "EA.yaml"
TOOL = ROOT / "tools" / "nsnt_sweep.py"
sys.path.insert(0, str(ROOT / "tools"))
import nsnt_sweep  # noqa: E402  (tools/ is not a package)
import nsnt_sweep_plot  # noqa: E402

# summary.json keys that time the run on the wall clock, so differ between any two runs.
WALL_CLOCK = ("wall_time_s", "real_time_factor")
REFUSED_K0 = -1  # controller.outer_loop.k0 must be > 0: nsnt refuses the run

# Two axes, two seeds: 3 x 2 x 2 = 12 runs of 3 s, the four of k0 = -1 refused by nsnt.
SMALL = f"""name: small
scenario: {EA}
duration: 3
axes:
  - {{key: controller.outer_loop.k0, name: k0, values: [60, 90, {REFUSED_K0}]}}
  - key: initial.pose_offset.y
    grid: {{start: -0.05, stop: 0.05, num: 2}}
seeds: [1, 2]
batch: 2
plot:
  map: {{x: k0, y: initial.pose_offset.y, metric: errors.position_max_m}}
  histograms: [errors.position_rms_m]
"""


def sweep(*args, timeout=300):
    """Returns nsnt-sweep's completed process (stdout and stderr as text)."""
    return subprocess.run([sys.executable, str(TOOL), *map(str, args), "--no-progress"], capture_output=True,
                          text=True, timeout=timeout)


def without_wall_clock(record):
    return {k: v for k, v in record.items() if k not in WALL_CLOCK}


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def cell(value):
    """The CSV text nsnt-sweep writes for a value."""
    return nsnt_sweep._csv_cell(value)


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    folder = tmp_path_factory.mktemp("small")
    file = folder / "small.yaml"
    file.write_text(SMALL)
    out = folder / "out"
    done = sweep(file, "--out", out, "--workers", 2)
    return file, out, done


def direct(k0, y, seed):
    """The same run through nsnt.run, summary only."""
    return nsnt.run(EA, overrides={"controller.outer_loop.k0": k0, "initial.pose_offset.y": y}, seed=seed,
                    duration=3, trace=False)


def test_table_is_the_runs_of_direct_calls(small):
    file, out, done = small
    assert done.returncode == 0, done.stderr
    rows = read_csv(out / "results.csv")
    parquet = pq.read_table(out / "results.parquet").to_pylist()
    assert len(rows) == len(parquet) == 12
    expected_points = [(k0, y, seed) for k0 in (60, 90, REFUSED_K0) for y in (-0.05, 0.05) for seed in (1, 2)]
    for i, (row, record, (k0, y, seed)) in enumerate(zip(rows, parquet, expected_points)):
        assert row["run"] == str(i) and record["run"] == i
        assert (record["k0"], record["initial.pose_offset.y"], record["seed"]) == (k0, y, seed)
        assert (row["k0"], row["initial.pose_offset.y"], row["seed"]) == (cell(k0), cell(y), cell(seed))
        if k0 == REFUSED_K0:
            continue
        assert record["status"] == "ok", record["error"]
        columns = nsnt_sweep.flatten(direct(k0, y, seed).summary)
        assert len(columns) > 50
        for name, value in columns.items():
            if name in WALL_CLOCK:
                assert record[name] > 0
                continue
            assert record[name] == value, f"run {i}: {name}"
            assert row[name] == cell(value), f"run {i}: {name}"
    # Different inputs give different runs: the table is not one run repeated.
    assert len({r["errors.position_rms_m"] for r in parquet if r["status"] == "ok"}) == 8


def test_refused_run_is_recorded_with_nsnts_message(small):
    file, out, done = small
    with pytest.raises(nsnt.ScenarioError) as refused:
        direct(REFUSED_K0, -0.05, 1)
    assert "controller.outer_loop.k0" in str(refused.value)
    records = pq.read_table(out / "results.parquet").to_pylist()
    failed = [r for r in records if r["status"] != "ok"]
    assert [r["k0"] for r in failed] == [REFUSED_K0] * 4
    for r in failed:
        assert r["status"] == "failed"
        assert r["error"] == str(refused.value)
        assert r["errors.position_max_m"] is None
    assert sum(r["status"] == "ok" for r in records) == 8
    assert "8 ok, 4 refused by nsnt, 0 errors" in done.stderr
    assert str(refused.value) in done.stderr


def test_second_invocation_runs_nothing(small):
    file, out, done = small
    before = (out / "results.csv").read_bytes()
    log_before = (out / "runs.jsonl").read_bytes()
    again = sweep(file, "--out", out, "--workers", 2)
    assert again.returncode == 0, again.stderr
    assert "12 already in" in again.stderr and "0 to run" in again.stderr
    assert "worker processes" not in again.stderr  # no cluster was started
    assert (out / "runs.jsonl").read_bytes() == log_before
    assert (out / "results.csv").read_bytes() == before


def test_interrupted_sweep_runs_only_what_is_missing(small, tmp_path):
    file, out, done = small
    resumed = tmp_path / "resumed"
    resumed.mkdir()
    lines = (out / "runs.jsonl").read_text().splitlines(keepends=True)
    # A record of a run that ended in an error (not nsnt's refusal): that run is run again.
    lost = json.loads(lines[0])
    lost.update(status="error", error="KilledWorker: lost")
    kept = [json.dumps(lost) + "\n"] + lines[1:7]
    # The last record cut short, as by a kill while it was written: dropped, and that run run again.
    (resumed / "runs.jsonl").write_text("".join(kept) + lines[7][:25])
    again = sweep(file, "--out", resumed, "--workers", 1)
    assert again.returncode == 0, again.stderr
    assert "6 already in" in again.stderr and "6 to run" in again.stderr
    assert len((resumed / "runs.jsonl").read_text().splitlines()) == 13  # the error's record stays, the newer wins
    first = pq.read_table(out / "results.parquet").to_pylist()
    second = pq.read_table(resumed / "results.parquet").to_pylist()
    assert len(second) == 12
    for a, b in zip(first, second):
        assert without_wall_clock(a) == without_wall_clock(b)


def test_existing_cluster_gives_the_same_table(small, tmp_path):
    from distributed import LocalCluster

    file, out, done = small
    # A cluster nsnt-sweep did not start, its worker with two threads: they take turns with the runs.
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=True, dashboard_address=None) as cluster:
        again = sweep(file, "--out", tmp_path / "out", "--scheduler", cluster.scheduler_address)
    assert again.returncode == 0, again.stderr
    assert "warning: the workers have 2 threads" in again.stderr
    first = pq.read_table(out / "results.parquet").to_pylist()
    second = pq.read_table(tmp_path / "out" / "results.parquet").to_pylist()
    assert [without_wall_clock(r) for r in second] == [without_wall_clock(r) for r in first]


def test_unreachable_scheduler_is_named(small, tmp_path, capsys):
    file, out, done = small
    status = nsnt_sweep.main([str(file), "--out", str(tmp_path / "out"), "--scheduler", "tcp://127.0.0.1:9",
                              "--connect-timeout", "2", "--no-progress"])
    assert status == 2
    last = capsys.readouterr().err.splitlines()[-1]
    assert last.startswith("nsnt-sweep: --scheduler tcp://127.0.0.1:9: cannot connect"), last


def test_map_cells_are_the_worst_seed(small):
    file, out, done = small
    plan = json.loads((out / "plan.json").read_text())
    records = pq.read_table(out / "results.parquet").to_pylist()
    cells = nsnt_sweep_plot.map_cells(records, "k0", "initial.pose_offset.y", "errors.position_max_m")
    assert cells.x == [60, 90, REFUSED_K0] and cells.y == [-0.05, 0.05]
    for i, k0 in enumerate(cells.x):
        for j, y in enumerate(cells.y):
            values = [r["errors.position_max_m"] for r in records
                      if r["k0"] == k0 and r["initial.pose_offset.y"] == y and r["status"] == "ok"]
            if k0 == REFUSED_K0:
                assert math.isnan(cells.value[j][i]) and cells.refused[j][i]
            else:
                assert len(values) == 2 and cells.value[j][i] == max(values)
    written = nsnt_sweep_plot.plot(out, plan)
    assert [p.name for p in written] == ["map_errors.position_max_m.png", "hist_errors.position_rms_m.png"]
    for p in written:
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_plan_random_axes_and_scale_by(tmp_path):
    file = tmp_path / "random.yaml"
    file.write_text(f"""scenario: {ROOT / "scenarios" / "EB.yaml"}
axes:
  - key: controller.model.trailers[2].Lh
    name: rho_h3
    scale_by: vehicle.trailers[2].Lh
    values: [-2, 1]
  - {{key: initial.pose_offset.x, random: {{low: -0.1, high: 0.1}}}}
samples: {{count: 3, seed: 7}}
seeds: {{first: 5, count: 2}}
""")
    runs = nsnt_sweep.plan(nsnt_sweep.load_sweep(file))
    assert len(runs) == 2 * 3 * 2
    assert [r.seed for r in runs[:4]] == [5, 6, 5, 6]
    # EB.yaml's vehicle.trailers[2].Lh is -0.008: rho_h3 = -2 is the paper's model, L^h3 = +0.016.
    assert runs[0].overrides["controller.model.trailers[2].Lh"] == -2 * -0.008
    assert runs[-1].overrides["controller.model.trailers[2].Lh"] == 1 * -0.008
    xs = [r.point["initial.pose_offset.x"] for r in runs[:6:2]]
    assert len(set(xs)) == 3 and all(-0.1 <= x < 0.1 for x in xs)
    assert xs == [r.point["initial.pose_offset.x"] for r in runs[6::2]]  # the same points for each rho_h3
    again = nsnt_sweep.plan(nsnt_sweep.load_sweep(file))
    assert [r.key for r in again] == [r.key for r in runs]  # the seed makes the samples, so the keys, repeat
    assert len({r.key for r in runs}) == len(runs)


# A bad sweep file, the line and key its message names, and a piece of the message.
BAD_SWEEPS = {
    "unknown_key": ("scenario: {EA}\nseeds: [1]\nrepeats: 3\n", 3, "repeats", "unknown key"),
    "no_scenario": ("seeds: [1]\n", 1, "scenario", "missing"),
    "missing_scenario_file": ("seeds: [1]\nscenario: no_such.yaml\n", 2, "scenario", "cannot read"),
    "grid_num": ("scenario: {EA}\naxes:\n  - key: duration\n    grid: {{start: 1, stop: 2, num: 0.5}}\n", 4,
                 "axes[0].grid.num", "whole number"),
    "two_kinds": ("scenario: {EA}\naxes:\n  - {{key: duration, values: [1], grid: {{start: 1, stop: 2, num: 2}}}}\n",
                  3, "axes[0]", "exactly one of"),
    "random_without_samples": ("scenario: {EA}\naxes:\n  - key: duration\n    random: {{low: 1, high: 2}}\n", 3,
                               "samples", "needs samples"),
    "bad_seed": ("scenario: {EA}\nseeds: [1, -4]\n", 2, "seeds[1]", "whole number"),
    "scale_by_absent": ("scenario: {EA}\naxes:\n  - key: duration\n    values: [1]\n"
                        "    scale_by: vehicle.trailers[7].Lh\n", 5, "axes[0].scale_by", "not set in"),
    "twice": ("scenario: {EA}\nseeds: [1]\nseeds: [2]\n", 3, "seeds", "given twice"),
    "not_yaml": ("scenario: {EA}\nseeds: [1\n", 3, None, "not YAML"),
    "plot_axis": ("scenario: {EA}\nplot:\n  map: {{x: rho, metric: errors.position_max_m}}\n", 3, "plot.map.x",
                  "not an axis name"),
}


@pytest.mark.parametrize("case", sorted(BAD_SWEEPS))
def test_bad_sweep_file_is_refused_naming_file_line_and_key(tmp_path, case, capsys):
    text, line, key, message = BAD_SWEEPS[case]
    file = tmp_path / "bad.yaml"
    file.write_text(text.format(EA=EA))
    # In-process (the command's main), to spare a Python start per case; the CLI's stderr is the same text.
    status = nsnt_sweep.main([str(file), "--out", str(tmp_path / "out")])
    assert status == 2
    err = capsys.readouterr().err
    prefix = f"nsnt-sweep: {file}:{line}: " + (f"{key}: " if key else "")
    assert err.startswith(prefix), err
    assert message in err
    assert err.count("\n") == 1  # one line, no traceback
    assert not (tmp_path / "out").exists()


def test_bad_sweep_file_from_the_command_line(tmp_path):
    file = tmp_path / "bad.yaml"
    file.write_text(f"scenario: {EA}\nseeds: [1]\nrepeats: 3\n")
    done = sweep(file, "--out", tmp_path / "out", timeout=60)
    assert done.returncode == 2
    assert done.stderr == f"nsnt-sweep: {file}:3: repeats: unknown key (known: {', '.join(nsnt_sweep.SWEEP_KEYS)})\n"
