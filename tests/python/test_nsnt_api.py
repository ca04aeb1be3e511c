"""The nsnt Python package (python/, docs/python.md) against nsnt-sim.

NSNT_SIM is the nsnt-sim of the same build; the package comes from PYTHONPATH
(tests/python/CMakeLists.txt points it at the build's module directory).
"""

import concurrent.futures
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import nsnt

ROOT = pathlib.Path(__file__).resolve().parents[2]
EA = ROOT / "scenarios" / "EA.yaml"
SIM = os.environ["NSNT_SIM"]

# summary.json keys that time the run on the wall clock, so differ between any two runs.
WALL_CLOCK_KEYS = ("wall_time_s", "real_time_factor")


def run_sim(*args, cwd=ROOT):
    """Returns nsnt-sim's completed process (stdout and stderr as text)."""
    return subprocess.run([SIM, *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=600)


def without_wall_clock(summary):
    return {k: v for k, v in summary.items() if k not in WALL_CLOCK_KEYS}


@pytest.mark.parametrize("ideal", [True, False], ids=["ideal", "realistic"])
def test_run_gives_nsnt_sims_summary_and_trace(tmp_path, ideal):
    mode = ["--ideal"] if ideal else []
    done = run_sim(EA, *mode, "--seed", 1, "--out", tmp_path, "--quiet")
    assert done.returncode == 0, done.stderr
    # The same path text, so the summary's file name is the same too.
    result = nsnt.run(pathlib.Path(EA), seed=1, ideal=ideal, trace_csv=True)

    cli_summary = json.loads((tmp_path / "summary.json").read_text())
    assert set(WALL_CLOCK_KEYS) <= set(result.summary)
    assert without_wall_clock(result.summary) == without_wall_clock(cli_summary)

    csv_text = (tmp_path / "trace.csv").read_text()
    assert result.trace_csv == csv_text  # byte for byte

    header = csv_text.split("\n", 1)[0].split(",")
    assert list(result.trace) == header
    cells = np.loadtxt(tmp_path / "trace.csv", delimiter=",", skiprows=1, dtype=str)
    assert cells.shape == (result.summary["periods"], len(header))
    for j, name in enumerate(header):
        column = result.trace[name]
        assert column.shape == (cells.shape[0],), name
        if np.issubdtype(column.dtype, np.integer):
            text = [str(v) for v in column]
        else:
            assert column.dtype == np.float64, name
            text = ["%.9g" % v for v in column]
        mismatch = [k for k in range(len(text)) if text[k] != cells[k, j]]
        assert not mismatch, f"{name}: period {mismatch[0]}: API {text[mismatch[0]]}, trace.csv {cells[mismatch[0], j]}"


def test_run_text_is_run_of_the_same_file():
    from_file = nsnt.run(str(EA), ideal=True, duration=5.0)
    from_text = nsnt.run_text(EA.read_text(), name=str(EA), ideal=True, duration=5.0)
    assert without_wall_clock(from_text.summary) == without_wall_clock(from_file.summary)
    for name, column in from_file.trace.items():
        assert np.array_equal(column, from_text.trace[name]), name


def test_duration_and_core_reach_the_run(tmp_path):
    done = run_sim(EA, "--core", "fixed", "--duration", 3, "--seed", 4, "--out", tmp_path, "--quiet")
    assert done.returncode == 0, done.stderr
    result = nsnt.run(EA, core="fixed", duration=3, seed=4, trace_csv=True)
    cli_summary = json.loads((tmp_path / "summary.json").read_text())
    assert without_wall_clock(result.summary) == without_wall_clock(cli_summary)
    assert result.trace_csv == (tmp_path / "trace.csv").read_text()
    # Without trace_csv the text is not made; the columns are.
    assert nsnt.run(EA, ideal=True, duration=1).trace_csv is None


@pytest.mark.parametrize("ideal", [True, False], ids=["ideal", "realistic"])
def test_summary_only_run_is_nsnt_sims_no_trace(tmp_path, ideal):
    mode = ["--ideal"] if ideal else []
    done = run_sim(EA, *mode, "--duration", 4, "--seed", 3, "--no-trace", "--out", tmp_path, "--quiet")
    assert done.returncode == 0, done.stderr
    assert not (tmp_path / "trace.csv").exists()
    result = nsnt.run(EA, ideal=ideal, duration=4, seed=3, trace=False)
    assert result.trace is None and result.trace_csv is None
    cli_summary = json.loads((tmp_path / "summary.json").read_text())
    assert without_wall_clock(result.summary) == without_wall_clock(cli_summary)
    # The trace changes nothing in the run: the same summary with it.
    traced = nsnt.run(EA, ideal=ideal, duration=4, seed=3)
    assert without_wall_clock(traced.summary) == without_wall_clock(result.summary)
    assert len(traced.trace["t"]) == result.summary["periods"]


def test_summary_only_run_has_no_trace_csv():
    with pytest.raises(nsnt.ScenarioError, match="^trace_csv: "):
        nsnt.run(EA, duration=1, trace=False, trace_csv=True)


def test_runs_in_threads_are_the_runs_one_after_another():
    # The SIL's host HAL is one per process: runs started from several threads
    # must not share it mid-run, or they read each other's sensors.
    seeds = range(1, 7)
    alone = {seed: nsnt.run(EA, duration=2, seed=seed, trace=False).summary for seed in seeds}
    with concurrent.futures.ThreadPoolExecutor(max_workers=3) as pool:
        together = dict(zip(seeds, pool.map(lambda seed: nsnt.run(EA, duration=2, seed=seed, trace=False).summary,
                                            seeds)))
    for seed in seeds:
        assert without_wall_clock(together[seed]) == without_wall_clock(alone[seed]), seed


# A scenario file with one fault, and what it breaks.
BAD_EDITS = {
    "negative_duration": ("duration: 120.0", "duration: -1.0"),
    "not_yaml": ("duration: 120.0", "duration: [120.0"),
    "unknown_key": ("duration: 120.0", "duration: 120.0\ndurations: 3"),
}


@pytest.mark.parametrize("edit", sorted(BAD_EDITS))
def test_bad_scenario_raises_nsnt_sims_message(tmp_path, edit):
    old, new = BAD_EDITS[edit]
    text = EA.read_text()
    assert old in text
    bad = tmp_path / f"{edit}.yaml"
    bad.write_text(text.replace(old, new, 1))
    done = run_sim(bad, "--quiet")
    assert done.returncode == 2
    with pytest.raises(nsnt.ScenarioError) as raised:
        nsnt.run(bad)
    assert isinstance(raised.value, ValueError)
    assert done.stderr == f"nsnt-sim: {raised.value}\n"
    with pytest.raises(nsnt.ScenarioError) as from_text:
        nsnt.run_text(bad.read_text(), name=str(bad))
    assert str(from_text.value) == str(raised.value)


def test_missing_file_raises_nsnt_sims_message(tmp_path):
    missing = tmp_path / "no_such.yaml"
    done = run_sim(missing)
    assert done.returncode == 2
    with pytest.raises(nsnt.ScenarioError) as raised:
        nsnt.run(missing)
    assert done.stderr == f"nsnt-sim: {raised.value}\n"


@pytest.mark.parametrize("options, culprit", [
    ({"core": "double"}, "core"),
    ({"seed": -1}, "seed"),
    ({"seed": 2 ** 60}, "seed"),
    ({"duration": 0.0}, "duration"),
    ({"duration": float("nan")}, "duration"),
])
def test_bad_option_raises_naming_it(options, culprit):
    with pytest.raises(nsnt.ScenarioError, match=f"^{culprit}: "):
        nsnt.run(EA, **options)


@pytest.mark.parametrize("options", [{"seed": 1.5}, {"seed": True}, {"duration": "3"}, {"core": 1}])
def test_option_of_the_wrong_type_raises_type_error(options):
    with pytest.raises(TypeError):
        nsnt.run(EA, **options)


@pytest.mark.parametrize("overrides, arguments", [
    ({"controller.outer_loop.k0": 50}, ["controller.outer_loop.k0=50"]),
    ({"vehicle.trailers[2].Lh": 0.02, "sensors.camera.rate_hz": 20},
     ["vehicle.trailers[2].Lh=0.02", "sensors.camera.rate_hz=20"]),
])
def test_overrides_are_nsnt_sims_set(tmp_path, overrides, arguments):
    sets = [w for a in arguments for w in ("--set", a)]
    done = run_sim(EA, *sets, "--duration", 4, "--out", tmp_path, "--quiet")
    assert done.returncode == 0, done.stderr
    result = nsnt.run(EA, overrides=overrides, duration=4, trace_csv=True)
    cli_summary = json.loads((tmp_path / "summary.json").read_text())
    assert without_wall_clock(result.summary) == without_wall_clock(cli_summary)
    assert result.trace_csv == (tmp_path / "trace.csv").read_text()
    assert result.scenario_yaml == (tmp_path / "scenario.yaml").read_text()
    # The override moved the run: not the summary of the file as it is.
    plain = nsnt.run(EA, duration=4)
    assert plain.summary["scenario"]["sha256"] != result.summary["scenario"]["sha256"]


@pytest.mark.parametrize("key, value, text", [
    ("controller.outer_loop.k0", -5, "-5"),
    ("vehicle.trailers[7].Lh", 0.02, "0.02"),
    ("controller.outer_loop.k0", "[1, 2", "[1, 2"),
])
def test_bad_override_raises_nsnt_sims_message(key, value, text):
    done = run_sim(EA, "--set", f"{key}={text}", "--quiet")
    assert done.returncode == 2
    with pytest.raises(nsnt.ScenarioError) as raised:
        nsnt.run(EA, overrides={key: value})
    assert done.stderr == f"nsnt-sim: {raised.value}\n"


def test_override_of_the_wrong_type_raises_type_error():
    with pytest.raises(TypeError):
        nsnt.run(EA, overrides={"controller.outer_loop.k0": object()})
    with pytest.raises(TypeError):
        nsnt.run(EA, overrides=[("controller.outer_loop.k0", 5)])
