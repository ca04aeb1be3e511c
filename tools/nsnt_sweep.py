#!/usr/bin/env python3
"""nsnt-sweep: many SIL runs of one scenario on a Dask cluster, one table of their summaries.

    nsnt-sweep SWEEP.yaml [--out DIR] [--scheduler ADDRESS] [--workers N] [--batch N]
    nsnt-sweep plot DIR [--metric COLUMN]

A sweep file names a base scenario, axes over any of its keys (lists, grids or
random samples with a seed) and the sensor seeds each point is repeated with.
Every run goes through the Python API (nsnt.run_text, docs/python.md), summary
only, in batches, on a Dask distributed cluster: a LocalCluster with one worker
per core by default, or the scheduler at --scheduler. Each finished run is
appended to DIR/runs.jsonl as it completes, keyed by a hash of its resolved
parameters, so running the command again on the same DIR runs only what is
missing; DIR/results.csv and DIR/results.parquet hold one row per run. The
plot command draws a robustness map and histograms from DIR. docs/sweeps.md
describes the sweep file, the output and the figures.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import importlib.util
import itertools
import json
import math
import os
import re
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple

PROG = "nsnt-sweep"
EXIT_USER_ERROR = 2  # as nsnt-sim and argparse: bad input
EXIT_RUN_ERROR = 1  # some run raised something other than nsnt's ScenarioError
EXIT_INTERRUPTED = 130

SEED_MAX = 2 ** 53  # nsnt.run's seed range (docs/python.md)
RECORDS = "runs.jsonl"  # one JSON record per finished run, appended as it completes
TABLE_CSV = "results.csv"
TABLE_PARQUET = "results.parquet"
SWEEP_COPY = "sweep.yaml"  # the sweep file the folder was last run with
PLAN = "plan.json"  # its axes, seeds and plot section, for the figures
FIGURES = "figures"

# Columns every row has before its axis values and summary metrics.
RUN_COLUMNS = ("run", "key", "status", "error")
# Top-level keys of summary.json that describe the run's inputs, not its outcome:
# the sweep's own columns (axes, seed) say what varied, so the table leaves them out.
SUMMARY_INPUTS = frozenset({"nsnt_sim_version", "scenario", "mode", "seed", "core", "duration_s", "rate_hz",
                            "plant_step_s", "n_trailers", "outer_loop", "vehicle", "model", "initial",
                            "reference", "sensors", "warnings"})
# Status of a run's record: ok (the summary's metrics follow), failed (nsnt refused the
# run: its message, final), error (anything else, e.g. a lost worker: retried next time).
STATUS_OK, STATUS_FAILED, STATUS_ERROR = "ok", "failed", "error"


class SweepError(Exception):
    """A sweep file or command line nsnt-sweep refuses; str() is file:line: key: message."""


def _need(*packages: str) -> None:
    """Raises SweepError naming the packages this interpreter lacks (run outside the project venv)."""
    missing = [name for name in packages if importlib.util.find_spec(name) is None]
    if missing:
        raise SweepError(f"{', '.join(missing)} not installed for {sys.executable}: use tools/nsnt-sweep "
                         f"(the project venv's python) or pip install -r tools/requirements.txt")


# ---------------------------------------------------------------------------
# The sweep file: YAML read with the line of every key, checked key by key.

@dataclass
class Located:
    """A YAML value and the 1-based line it starts on; mappings and lists hold Located items."""

    value: Any
    line: int


def _locate(loader: Any, node: Any) -> Located:
    """Returns the composed node as Located values (mappings as dict of str to Located)."""
    import yaml

    line = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        items: Dict[Any, Located] = {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if key in items:
                raise _DuplicateKey(key, key_node.start_mark.line + 1)
            items[key] = _locate(loader, value_node)
        return Located(items, line)
    if isinstance(node, yaml.SequenceNode):
        return Located([_locate(loader, item) for item in node.value], line)
    return Located(loader.construct_object(node, deep=True), line)


class _DuplicateKey(Exception):
    def __init__(self, key: Any, line: int):
        super().__init__(key, line)
        self.key, self.line = key, line


def _plain(located: Located) -> Any:
    """Returns the Python value of a Located tree."""
    if isinstance(located.value, dict):
        return {k: _plain(v) for k, v in located.value.items()}
    if isinstance(located.value, list):
        return [_plain(v) for v in located.value]
    return located.value


@dataclass
class Axis:
    name: str  # its column in the table
    key: str  # the scenario key path it overrides (nsnt.run's overrides)
    values: List[Any]  # the values of its column; empty for a random axis until sampled
    kind: str  # "values", "grid" or "random"
    low: float = 0.0  # random: uniform on [low, high)
    high: float = 0.0
    scale: Optional[float] = None  # the key gets value * scale (scale_by's value in the base scenario)


@dataclass
class Sweep:
    path: Path  # the sweep file
    text: str  # its text
    name: str
    scenario: Path  # the base scenario file
    scenario_text: str
    ideal: bool
    core: str
    duration_s: Optional[float]
    fixed: Dict[str, Any]  # set: overrides of every run, in order
    axes: List[Axis]
    samples: int  # random points (1 without random axes)
    sample_seed: int
    seeds: List[Optional[int]]  # sensor seeds each point runs with; [None]: the scenario's own
    batch: Optional[int]
    plot: Dict[str, Any] = field(default_factory=dict)


class _Checker:
    """Reads values out of a Located mapping, raising SweepError as file:line: key: message."""

    def __init__(self, file: str):
        self.file = file

    def error(self, line: int, key: str, message: str) -> SweepError:
        return SweepError(f"{self.file}:{line}: {key}: {message}")

    def mapping(self, located: Located, key: str, known: Sequence[str]) -> Dict[str, Located]:
        if not isinstance(located.value, dict):
            raise self.error(located.line, key, f"must be a mapping, not {_yaml_kind(located.value)}")
        for name, item in located.value.items():
            if name not in known:
                where = f"{key}.{name}" if key else str(name)
                raise self.error(item.line, where, f"unknown key (known: {', '.join(known)})")
        return located.value

    def number(self, located: Located, key: str) -> float:
        value = located.value
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise self.error(located.line, key, f"must be a finite number, not {value!r}")
        return value

    def whole(self, located: Located, key: str, low: int, high: int) -> int:
        value = located.value
        if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
            raise self.error(located.line, key, f"must be a whole number in {low}..{high}, not {value!r}")
        return value

    def text(self, located: Located, key: str, choices: Optional[Sequence[str]] = None) -> str:
        value = located.value
        if not isinstance(value, str) or not value or (choices and value not in choices):
            wanted = f"one of {', '.join(choices)}" if choices else "a non-empty string"
            raise self.error(located.line, key, f"must be {wanted}, not {value!r}")
        return value


def _yaml_kind(value: Any) -> str:
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    return repr(value)


SWEEP_KEYS = ("name", "scenario", "mode", "core", "duration", "set", "axes", "samples", "seeds", "batch", "plot")
AXIS_KEYS = ("key", "name", "values", "grid", "random", "scale_by")
PLOT_KEYS = ("map", "histograms")
MAP_KEYS = ("x", "y", "metric")


def _key_path(key: str) -> List[Any]:
    """Returns the parts of a scenario key path, "vehicle.trailers[2].Lh" -> ["vehicle", "trailers", 2, "Lh"]."""
    parts: List[Any] = []
    for part in key.split("."):
        match = re.fullmatch(r"([^\[\]]+)((?:\[\d+\])*)", part)
        if not match:
            raise ValueError(f"not a key path: {key!r}")
        parts.append(match.group(1))
        parts.extend(int(i) for i in re.findall(r"\[(\d+)\]", match.group(2)))
    return parts


def _value_at(tree: Any, key: str) -> Any:
    """Returns the value at key path in a parsed YAML tree; KeyError if absent."""
    value = tree
    for part in _key_path(key):
        if isinstance(part, int):
            if not isinstance(value, list) or part >= len(value):
                raise KeyError(key)
        elif not isinstance(value, dict) or part not in value:
            raise KeyError(key)
        value = value[part]
    return value


def load_sweep(path: Path) -> Sweep:
    """Reads and checks the sweep file at path; raises SweepError naming file, line and key."""
    import yaml

    file = str(path)
    check = _Checker(file)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise SweepError(f"{file}: cannot read: {e.strerror or e}") from None
    except UnicodeDecodeError as e:
        raise SweepError(f"{file}: not UTF-8 text: {e}") from None
    loader = yaml.SafeLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise SweepError(f"{file}:1: the file is empty (a sweep needs at least scenario)")
        root = _locate(loader, node)
    except _DuplicateKey as e:
        raise check.error(e.line, str(e.key), "given twice") from None
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        line = mark.line + 1 if mark else 1
        raise SweepError(f"{file}:{line}: not YAML: {e.problem or e}") from None
    finally:
        loader.dispose()
    top = check.mapping(root, "", SWEEP_KEYS)
    if "scenario" not in top:
        raise check.error(root.line, "scenario", "missing (the base scenario file, relative to the sweep file)")

    scenario_text_key = check.text(top["scenario"], "scenario")
    scenario = Path(os.path.normpath(path.parent / scenario_text_key))
    try:
        scenario_text = scenario.read_text(encoding="utf-8")
    except OSError as e:
        raise check.error(top["scenario"].line, "scenario", f"cannot read {scenario}: {e.strerror or e}") from None
    try:
        base = yaml.safe_load(scenario_text)
    except yaml.YAMLError:
        base = None  # nsnt refuses it with its own message, run by run

    name = check.text(top["name"], "name") if "name" in top else path.stem
    ideal = check.text(top["mode"], "mode", ("realistic", "ideal")) == "ideal" if "mode" in top else False
    core = check.text(top["core"], "core", ("float", "fixed")) if "core" in top else "float"
    duration_s = None
    if "duration" in top:
        duration_s = check.number(top["duration"], "duration")
        if duration_s <= 0:
            raise check.error(top["duration"].line, "duration", f"must be > 0 s, not {duration_s!r}")

    fixed: Dict[str, Any] = {}
    if "set" in top:
        located_set = top["set"]
        if not isinstance(located_set.value, dict):
            raise check.error(located_set.line, "set", f"must be a mapping of scenario key to value, not "
                                                       f"{_yaml_kind(located_set.value)}")
        for key, value in located_set.value.items():
            if not isinstance(key, str) or not _is_key_path(key):
                raise check.error(value.line, f"set.{key}", "not a scenario key path (as vehicle.trailers[2].Lh)")
            fixed[key] = _plain(value)

    axes: List[Axis] = []
    if "axes" in top:
        located_axes = top["axes"]
        if not isinstance(located_axes.value, list):
            raise check.error(located_axes.line, "axes",
                              f"must be a list of axes, not {_yaml_kind(located_axes.value)}")
        for i, located_axis in enumerate(located_axes.value):
            axes.append(_load_axis(check, located_axis, f"axes[{i}]", fixed, base, scenario))
    names = [a.name for a in axes]
    for i, axis in enumerate(axes):
        if axis.name in RUN_COLUMNS or axis.name == "seed" or axis.name in names[:i]:
            taker = "an earlier axis" if axis.name in names[:i] else "a column of every run"
            raise check.error(top["axes"].value[i].line, f"axes[{i}].name", f"{axis.name!r} is taken (by {taker})")

    has_random = any(a.kind == "random" for a in axes)
    samples, sample_seed = 1, 0
    if "samples" in top:
        located_samples = top["samples"]
        fields = check.mapping(located_samples, "samples", ("count", "seed"))
        if not has_random:
            raise check.error(located_samples.line, "samples", "given, but no axis is random")
        if "count" not in fields:
            raise check.error(located_samples.line, "samples.count", "missing (how many random points)")
        samples = check.whole(fields["count"], "samples.count", 1, 10 ** 7)
        sample_seed = check.whole(fields["seed"], "samples.seed", 0, 2 ** 63) if "seed" in fields else 0
    elif has_random:
        where = next(i for i, a in enumerate(axes) if a.kind == "random")
        raise check.error(top["axes"].value[where].line, "samples",
                          f"axes[{where}] is random: the sweep needs samples: {{count: N, seed: S}}")

    seeds: List[Optional[int]] = [None]
    if "seeds" in top:
        seeds = _load_seeds(check, top["seeds"])
    batch = check.whole(top["batch"], "batch", 1, 10 ** 6) if "batch" in top else None

    plot: Dict[str, Any] = {}
    if "plot" in top:
        plot = _load_plot(check, top["plot"], names)

    sweep = Sweep(path=path, text=text, name=name, scenario=scenario, scenario_text=scenario_text, ideal=ideal,
                  core=core, duration_s=duration_s, fixed=fixed, axes=axes, samples=samples,
                  sample_seed=sample_seed, seeds=seeds, batch=batch, plot=plot)
    _sample(sweep)
    return sweep


def _is_key_path(key: str) -> bool:
    try:
        _key_path(key)
    except ValueError:
        return False
    return True


def _load_axis(check: _Checker, located: Located, where: str, fixed: Dict[str, Any], base: Any,
               scenario: Path) -> Axis:
    fields = check.mapping(located, where, AXIS_KEYS)
    if "key" not in fields:
        raise check.error(located.line, f"{where}.key", "missing (the scenario key the axis sets)")
    key = check.text(fields["key"], f"{where}.key")
    if not _is_key_path(key):
        raise check.error(fields["key"].line, f"{where}.key", f"{key!r} is not a scenario key path "
                                                             f"(as vehicle.trailers[2].Lh)")
    name = check.text(fields["name"], f"{where}.name") if "name" in fields else key
    kinds = [k for k in ("values", "grid", "random") if k in fields]
    if len(kinds) != 1:
        raise check.error(located.line, where, "needs exactly one of values, grid, random"
                                               + (f" (has {', '.join(kinds)})" if kinds else ""))
    kind = kinds[0]
    axis = Axis(name=name, key=key, values=[], kind=kind)
    if kind == "values":
        items = fields["values"]
        if not isinstance(items.value, list) or not items.value:
            raise check.error(items.line, f"{where}.values", "must be a non-empty list")
        axis.values = [_plain(v) for v in items.value]
    elif kind == "grid":
        grid = check.mapping(fields["grid"], f"{where}.grid", ("start", "stop", "num"))
        for part in ("start", "stop", "num"):
            if part not in grid:
                raise check.error(fields["grid"].line, f"{where}.grid.{part}", "missing (grid: {start, stop, num})")
        start = check.number(grid["start"], f"{where}.grid.start")
        stop = check.number(grid["stop"], f"{where}.grid.stop")
        num = check.whole(grid["num"], f"{where}.grid.num", 1, 10 ** 6)
        # num points from start to stop, both included (numpy.linspace), as exact as a product allows.
        axis.values = [start] if num == 1 else [start + (stop - start) * i / (num - 1) for i in range(num)]
    else:
        span = check.mapping(fields["random"], f"{where}.random", ("low", "high"))
        for part in ("low", "high"):
            if part not in span:
                raise check.error(fields["random"].line, f"{where}.random.{part}", "missing (random: {low, high})")
        axis.low = check.number(span["low"], f"{where}.random.low")
        axis.high = check.number(span["high"], f"{where}.random.high")
        if not axis.low < axis.high:
            raise check.error(span["high"].line, f"{where}.random.high", f"must be > low ({axis.low!r}), "
                                                                        f"not {axis.high!r}")
    if "scale_by" in fields:
        scale_key = check.text(fields["scale_by"], f"{where}.scale_by")
        if scale_key in fixed:
            scale = fixed[scale_key]
        else:
            try:
                scale = _value_at(base, scale_key)
            except (KeyError, ValueError):
                raise check.error(fields["scale_by"].line, f"{where}.scale_by",
                                  f"{scale_key!r} is not set in {scenario}") from None
        if isinstance(scale, bool) or not isinstance(scale, (int, float)):
            raise check.error(fields["scale_by"].line, f"{where}.scale_by",
                              f"{scale_key} is {scale!r} in {scenario}, not a number")
        axis.scale = float(scale)
        for v in axis.values:
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise check.error(fields["values"].line, f"{where}.values",
                                  f"with scale_by every value must be a number, not {v!r}")
    return axis


def _load_seeds(check: _Checker, located: Located) -> List[Optional[int]]:
    if isinstance(located.value, list):
        if not located.value:
            raise check.error(located.line, "seeds", "must not be empty")
        seeds = [check.whole(v, f"seeds[{i}]", 0, SEED_MAX) for i, v in enumerate(located.value)]
    else:
        fields = check.mapping(located, "seeds", ("first", "count"))
        if "count" not in fields:
            raise check.error(located.line, "seeds.count", "missing (seeds: {first: F, count: N} or a list)")
        count = check.whole(fields["count"], "seeds.count", 1, 10 ** 7)
        first = check.whole(fields["first"], "seeds.first", 0, SEED_MAX) if "first" in fields else 1
        if first + count - 1 > SEED_MAX:
            raise check.error(fields["count"].line, "seeds.count", f"the last seed would pass {SEED_MAX}")
        seeds = list(range(first, first + count))
    repeated = sorted({s for s in seeds if seeds.count(s) > 1})
    if repeated:
        raise check.error(located.line, "seeds", f"seed {repeated[0]} given twice")
    return list(seeds)


def _load_plot(check: _Checker, located: Located, axis_names: List[str]) -> Dict[str, Any]:
    fields = check.mapping(located, "plot", PLOT_KEYS)
    plot: Dict[str, Any] = {}
    if "map" in fields:
        spec = check.mapping(fields["map"], "plot.map", MAP_KEYS)
        if "x" not in spec or "metric" not in spec:
            raise check.error(fields["map"].line, "plot.map", "needs x (an axis name) and metric (a column)")
        plot["map"] = {}
        for part in ("x", "y"):
            if part in spec:
                axis = check.text(spec[part], f"plot.map.{part}")
                if axis not in axis_names:
                    raise check.error(spec[part].line, f"plot.map.{part}",
                                      f"{axis!r} is not an axis name (axes: {', '.join(axis_names) or 'none'})")
                plot["map"][part] = axis
        plot["map"]["metric"] = check.text(spec["metric"], "plot.map.metric")
    if "histograms" in fields:
        items = fields["histograms"]
        if not isinstance(items.value, list) or not items.value:
            raise check.error(items.line, "plot.histograms", "must be a non-empty list of columns")
        plot["histograms"] = [check.text(v, f"plot.histograms[{i}]") for i, v in enumerate(items.value)]
    return plot


def _sample(sweep: Sweep) -> None:
    """Draws the values of the random axes: samples points, uniform, from sample_seed."""
    random_axes = [a for a in sweep.axes if a.kind == "random"]
    if not random_axes:
        return
    import numpy as np

    rng = np.random.default_rng(sweep.sample_seed)
    for axis in random_axes:
        axis.values = [float(v) for v in rng.uniform(axis.low, axis.high, sweep.samples)]


# ---------------------------------------------------------------------------
# The runs of a sweep.

@dataclass
class Run:
    index: int  # its place in the sweep, from 0
    key: str  # hash of the resolved parameters: the same run has the same key in any sweep
    point: Dict[str, Any]  # axis name -> value
    seed: Optional[int]
    overrides: Dict[str, Any]  # scenario key -> value, in the order applied


def plan(sweep: Sweep) -> List[Run]:
    """Returns every run of the sweep: the product of the list and grid axes, times the random
    points, times the seeds (the seed varying fastest)."""
    fixed_axes = [a for a in sweep.axes if a.kind != "random"]
    random_axes = [a for a in sweep.axes if a.kind == "random"]
    points: List[Dict[str, Any]] = []
    for combination in itertools.product(*(a.values for a in fixed_axes)):
        for k in range(sweep.samples if random_axes else 1):
            point = dict(zip((a.name for a in fixed_axes), combination))
            point.update({a.name: a.values[k] for a in random_axes})
            points.append({a.name: point[a.name] for a in sweep.axes})  # in the file's axis order
    scenario_sha256 = hashlib.sha256(sweep.scenario_text.encode("utf-8")).hexdigest()
    runs = []
    for point in points:
        overrides = dict(sweep.fixed)
        for axis in sweep.axes:
            value = point[axis.name]
            overrides.pop(axis.key, None)  # a later setting of the same key goes last
            overrides[axis.key] = value * axis.scale if axis.scale is not None else value
        for seed in sweep.seeds:
            resolved = {"scenario_sha256": scenario_sha256, "overrides": list(overrides.items()), "seed": seed,
                        "ideal": sweep.ideal, "core": sweep.core, "duration_s": sweep.duration_s}
            key = hashlib.sha256(json.dumps(resolved, sort_keys=True).encode("utf-8")).hexdigest()[:20]
            runs.append(Run(index=len(runs), key=key, point=point, seed=seed, overrides=dict(overrides)))
    return runs


def flatten(summary: Dict[str, Any]) -> Dict[str, Any]:
    """Returns the outcome of a summary.json as columns: its scalar leaves, named by their key path
    (errors.position_max_steady_m, max_abs_beta_rad[2]; lists from 0); the input sections are left
    out but for the resolved scenario's SHA-256."""
    columns: Dict[str, Any] = {"scenario_sha256": summary.get("scenario", {}).get("sha256")}

    def walk(prefix: str, value: Any) -> None:
        if isinstance(value, dict):
            for k, v in value.items():
                walk(f"{prefix}.{k}", v)
        elif isinstance(value, list):
            for i, v in enumerate(value):
                walk(f"{prefix}[{i}]", v)
        else:
            columns[prefix] = value

    for key, value in summary.items():
        if key not in SUMMARY_INPUTS:
            walk(key, value)
    return columns


def run_batch(scenario_text: str, scenario_name: str, ideal: bool, core: str, duration_s: Optional[float],
              runs: List[Tuple[int, str, Dict[str, Any], Optional[int], Dict[str, Any]]]) -> List[Dict[str, Any]]:
    """Runs a batch of runs (index, key, point, seed, overrides) in this process, summary only, and
    returns their records. Runs on a Dask worker: it needs only the nsnt package there."""
    import nsnt

    records = []
    for index, key, point, seed, overrides in runs:
        record: Dict[str, Any] = {"run": index, "key": key, "status": STATUS_OK, "error": "", **point, "seed": seed}
        try:
            result = nsnt.run_text(scenario_text, name=scenario_name, overrides=overrides, seed=seed, ideal=ideal,
                                   core=core, duration=duration_s, trace=False)
        except nsnt.ScenarioError as e:  # refused by nsnt, as nsnt-sim would: final
            record.update(status=STATUS_FAILED, error=str(e))
        except Exception as e:  # anything else is kept too, and retried by the next invocation
            record.update(status=STATUS_ERROR, error=f"{type(e).__name__}: {e}")
        else:
            if seed is None and "seed" in result.summary:
                record["seed"] = result.summary["seed"]
            record.update(flatten(result.summary))
        records.append(record)
    return records


# ---------------------------------------------------------------------------
# The output folder: the records, appended as runs finish, and the tables.

def read_records(out: Path) -> Dict[str, Dict[str, Any]]:
    """Returns the records of out/runs.jsonl by key (a later record of a key replaces an earlier
    one). A last line cut short (the command was killed while writing it) is dropped from the file."""
    path = out / RECORDS
    if not path.exists():
        return {}
    data = path.read_bytes()
    if data and not data.endswith(b"\n"):
        cut = data.rfind(b"\n") + 1
        with open(path, "r+b") as f:
            f.truncate(cut)
        data = data[:cut]
    records: Dict[str, Dict[str, Any]] = {}
    for number, line in enumerate(data.decode("utf-8").splitlines(), start=1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as e:
            raise SweepError(f"{path}:{number}: not a record: {e.msg} (remove the line to run that run again)") \
                from None
        records[record["key"]] = record
    return records


class RecordLog:
    """out/runs.jsonl, open for appending: each record one line, a task's records flushed to disk together."""

    def __init__(self, out: Path):
        self.file = open(out / RECORDS, "a", encoding="utf-8")

    def append(self, records: List[Dict[str, Any]]) -> None:
        self.file.write("".join(json.dumps(record, allow_nan=True) + "\n" for record in records))
        self.file.flush()
        os.fsync(self.file.fileno())

    def close(self) -> None:
        self.file.close()


def table_rows(sweep: Sweep, runs: List[Run],
               records: Dict[str, Dict[str, Any]]) -> Tuple[List[str], List[Dict[str, Any]]]:
    """Returns the columns and the rows of the table: one row per run of this sweep with a record,
    in run order; the run number is the sweep's (a record may come from another sweep)."""
    axis_names = [a.name for a in sweep.axes]
    columns = list(RUN_COLUMNS) + axis_names + ["seed"]
    seen = set(columns)
    rows = []
    for run in runs:
        record = records.get(run.key)
        if record is None:
            continue
        row = dict(record)
        row["run"] = run.index
        row.update(run.point)
        for name in row:
            if name not in seen:
                seen.add(name)
                columns.append(name)
        rows.append(row)
    return columns, rows


def write_tables(out: Path, columns: List[str], rows: List[Dict[str, Any]]) -> None:
    """Writes out/results.csv and out/results.parquet (each replaced whole, never half written)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    full = [{c: row.get(c) for c in columns} for row in rows]
    csv_tmp = out / (TABLE_CSV + ".tmp")
    with open(csv_tmp, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=columns)
        writer.writeheader()
        for row in full:
            writer.writerow({c: _csv_cell(v) for c, v in row.items()})
    os.replace(csv_tmp, out / TABLE_CSV)

    arrays = {}
    for c in columns:
        values = [row[c] for row in full]
        kinds = {type(v) for v in values if v is not None}
        if kinds <= {int, float} and float in kinds:
            values = [None if v is None else float(v) for v in values]  # a real column that printed some 0 as 0
        elif len(kinds) > 1:
            values = [None if v is None else _csv_cell(v) for v in values]  # mixed: as the CSV's text
        arrays[c] = pa.array(values) if kinds else pa.array(values, type=pa.null())
    parquet_tmp = out / (TABLE_PARQUET + ".tmp")
    pq.write_table(pa.table(arrays), parquet_tmp)
    os.replace(parquet_tmp, out / TABLE_PARQUET)


def _csv_cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


# ---------------------------------------------------------------------------
# The command.

def _default_batch(pending: int, workers: int) -> int:
    """Runs per Dask task: about 50 tasks per worker, so that the last tasks even out the load (a
    task costs Dask milliseconds, a run tens of them), and at most 20 runs (a second or two of
    work) so that progress and saving stay fine-grained."""
    return max(1, min(20, math.ceil(pending / (50 * max(1, workers)))))


def _open_cluster(args: argparse.Namespace) -> Tuple[Any, Any]:
    """Returns (client, cluster): a client of --scheduler, or of a LocalCluster made here."""
    from distributed import Client, LocalCluster

    if args.scheduler:
        try:
            client = Client(args.scheduler, timeout=args.connect_timeout)
        except (OSError, TimeoutError, ValueError) as e:
            raise SweepError(f"--scheduler {args.scheduler}: cannot connect within {args.connect_timeout:g} s: "
                             f"{e}") from None
        try:
            client.wait_for_workers(1, timeout=args.connect_timeout)
        except TimeoutError:
            client.close()
            raise SweepError(f"--scheduler {args.scheduler}: no worker joined within {args.connect_timeout:g} s "
                             f"(start some: dask worker {args.scheduler}, docs/sweeps.md)") from None
        return client, None
    # Processes of one thread each: nsnt runs one run at a time per process (docs/python.md).
    cluster = LocalCluster(n_workers=args.workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    return Client(cluster), cluster


def _worker_processes(client: Any) -> Tuple[int, int]:
    """Returns the cluster's worker processes and their threads."""
    workers = client.scheduler_info().get("workers", {}).values()
    return len(workers), sum(w.get("nthreads", 1) for w in workers)


def command_run(args: argparse.Namespace) -> int:
    t_start = time.perf_counter()
    sweep = load_sweep(Path(args.sweep))
    runs = plan(sweep)
    out = Path(args.out) if args.out else Path("out") / "sweeps" / sweep.name
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise SweepError(f"--out: cannot create {out}: {e.strerror or e}") from None
    (out / SWEEP_COPY).write_text(sweep.text, encoding="utf-8")
    write_plan(out, sweep, runs)
    records = read_records(out)
    done = {r.key for r in runs if r.key in records and records[r.key]["status"] != STATUS_ERROR}
    pending = [r for r in runs if r.key not in done]
    print(f"{PROG}: {sweep.name}: {len(runs)} runs of {sweep.scenario} "
          f"({'ideal' if sweep.ideal else 'realistic'}, core {sweep.core}), {len(runs) - len(pending)} already in "
          f"{out / RECORDS}, {len(pending)} to run", file=sys.stderr)

    t_cluster = t_runs = time.perf_counter()
    client = cluster = None
    interrupted = False
    ran = 0  # runs recorded by this invocation
    busy_s = 0.0  # the sum of their own wall_time_s (the SIL's run loops)
    processes = 0
    if pending:
        _need("distributed", "tqdm")
        from distributed import as_completed
        from tqdm import tqdm

        if importlib.util.find_spec("nsnt") is None:
            raise SweepError("the nsnt Python package is not importable here (docs/python.md: "
                             "./scripts/nsnt.sh build puts it on the project venv's path)")
        if __name__ != "__main__":
            # Imported (not run as the script): send run_batch by value all the same, so that the
            # workers need only the nsnt package, not tools/ on their path.
            import cloudpickle

            cloudpickle.register_pickle_by_value(sys.modules[__name__])
        log = RecordLog(out)
        bar = None
        try:
            client, cluster = _open_cluster(args)
            processes, threads = _worker_processes(client)
            t_runs = time.perf_counter()
            t_cluster = t_runs
            batch = args.batch or sweep.batch or _default_batch(len(pending), processes)
            print(f"{PROG}: {processes} worker processes, {batch} runs per task "
                  f"({math.ceil(len(pending) / batch)} tasks), cluster up in {t_runs - t_start:.1f} s",
                  file=sys.stderr)
            if threads > processes:
                print(f"{PROG}: warning: the workers have {threads} threads: nsnt runs one run at a time per "
                      f"process, so only {processes} run at once (start workers with --nthreads 1 and "
                      f"--nworkers N, docs/sweeps.md)", file=sys.stderr)
            scenario_name = os.path.relpath(sweep.scenario)
            text = client.scatter(sweep.scenario_text, broadcast=True) if args.scheduler else sweep.scenario_text
            tasks = []
            for i in range(0, len(pending), batch):
                part = [(r.index, r.key, r.point, r.seed, r.overrides) for r in pending[i:i + batch]]
                tasks.append(client.submit(run_batch, text, scenario_name, sweep.ideal, sweep.core, sweep.duration_s,
                                           part, pure=False))
            bar = tqdm(total=len(pending), unit="run", desc=sweep.name, disable=args.no_progress, file=sys.stderr)
            for future in as_completed(tasks):
                try:
                    batch_records = future.result()
                except Exception as e:  # the task itself was lost (a worker died): record each of its runs
                    index = tasks.index(future)
                    batch_records = [{"run": r.index, "key": r.key, "status": STATUS_ERROR,
                                      "error": f"{type(e).__name__}: {e}", **r.point, "seed": r.seed}
                                     for r in pending[index * batch:(index + 1) * batch]]
                log.append(batch_records)
                for record in batch_records:
                    records[record["key"]] = record
                    busy_s += record.get("wall_time_s") or 0.0
                ran += len(batch_records)
                bar.update(len(batch_records))
        except KeyboardInterrupt:
            interrupted = True
        finally:
            if bar is not None:
                bar.close()
            log.close()
            if client is not None:
                client.close()
            if cluster is not None:
                cluster.close()
    t_end_runs = time.perf_counter()
    columns, rows = table_rows(sweep, runs, records)
    write_tables(out, columns, rows)
    t_end = time.perf_counter()

    counts = {s: sum(1 for row in rows if row["status"] == s) for s in (STATUS_OK, STATUS_FAILED, STATUS_ERROR)}
    print(f"{PROG}: {len(rows)} of {len(runs)} runs in {out / TABLE_CSV} and {TABLE_PARQUET}: "
          f"{counts[STATUS_OK]} ok, {counts[STATUS_FAILED]} refused by nsnt, {counts[STATUS_ERROR]} errors",
          file=sys.stderr)
    rate = ""
    if ran > 0 and t_end_runs > t_runs:
        rate = (f", {ran / (t_end_runs - t_runs):.1f} runs/s; the runs' own wall_time_s add up to {busy_s:.1f} s, "
                f"{100 * busy_s / (max(1, processes) * (t_end_runs - t_runs)):.1f} % of {processes} workers x that time")
    print(f"{PROG}: wall time {t_end - t_start:.2f} s: {ran} runs in {t_end_runs - t_runs:.2f} s{rate} "
          f"(cluster start {t_cluster - t_start:.2f} s, tables {t_end - t_end_runs:.2f} s); load average "
          f"{_load_average()}", file=sys.stderr)
    for row in rows:
        if row["status"] != STATUS_OK:
            print(f"{PROG}: run {row['run']} ({_describe(sweep, row)}): {row['status']}: {row['error']}",
                  file=sys.stderr)
            break
    if interrupted:
        print(f"{PROG}: interrupted: {len(runs) - len(rows)} runs not done; run the same command again to "
              f"resume", file=sys.stderr)
        return EXIT_INTERRUPTED
    return EXIT_RUN_ERROR if counts[STATUS_ERROR] or len(rows) < len(runs) else 0


def _load_average() -> str:
    """Returns the 1, 5 and 15 minute load averages, or "unknown" where the system has none."""
    try:
        return " ".join(f"{v:.2f}" for v in os.getloadavg())
    except OSError:
        return "unknown"


def _describe(sweep: Sweep, row: Dict[str, Any]) -> str:
    parts = [f"{a.name}={row.get(a.name)!r}" for a in sweep.axes] + [f"seed={row.get('seed')!r}"]
    return ", ".join(parts)


def write_plan(out: Path, sweep: Sweep, runs: List[Run]) -> None:
    """Writes out/plan.json: what the figures need of the sweep (its axes, seeds and plot section)."""
    plan_json = {"name": sweep.name, "scenario": str(sweep.scenario), "mode": "ideal" if sweep.ideal else "realistic",
                 "core": sweep.core, "runs": len(runs), "seeds": len(sweep.seeds),
                 "axes": [{"name": a.name, "key": a.key, "kind": a.kind, "scale": a.scale} for a in sweep.axes],
                 "plot": sweep.plot}
    (out / PLAN).write_text(json.dumps(plan_json, indent=2) + "\n", encoding="utf-8")


def command_plot(args: argparse.Namespace) -> int:
    _need("matplotlib", "pyarrow")
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import nsnt_sweep_plot

    out = Path(args.dir)
    for name in (PLAN, TABLE_PARQUET):
        if not (out / name).exists():
            raise SweepError(f"{out}: no {name} (not an output folder of {PROG}, or its sweep never finished a run)")
    try:
        written = nsnt_sweep_plot.plot(out, json.loads((out / PLAN).read_text(encoding="utf-8")), metric=args.metric)
    except ValueError as e:
        raise SweepError(str(e)) from None
    for path in written:
        print(path)
    return 0


def main(argv: Optional[Sequence[str]] = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        _need("yaml", "numpy", "pyarrow")
        if argv and argv[0] == "plot":
            parser = argparse.ArgumentParser(prog=f"{PROG} plot", description="Figures of a finished sweep.")
            parser.add_argument("dir", help="the sweep's output folder (its --out)")
            parser.add_argument("--metric", help="the map's column (default: the sweep file's plot.map.metric)")
            return command_plot(parser.parse_args(argv[1:]))
        parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0],
                                         epilog="docs/sweeps.md describes the sweep file and the output.")
        parser.add_argument("sweep", help="the sweep file (YAML)")
        parser.add_argument("--out", help="output folder (default out/sweeps/NAME); an existing one is resumed")
        parser.add_argument("--scheduler", help="address of a running Dask scheduler (tcp://HOST:8786); "
                                                "default: a LocalCluster on this machine")
        parser.add_argument("--workers", type=int,
                            help="LocalCluster worker processes, one thread each (default: one per core)")
        parser.add_argument("--batch", type=int, help="runs per Dask task (default: the sweep's batch, "
                                                      "else about 50 tasks per worker, at most 20 runs)")
        parser.add_argument("--connect-timeout", type=float, default=30.0, help="seconds to reach --scheduler")
        parser.add_argument("--no-progress", action="store_true", help="no progress bar")
        args = parser.parse_args(argv)
        for option in ("workers", "batch"):
            value = getattr(args, option)
            if value is not None and value <= 0:
                raise SweepError(f"--{option}: must be > 0, not {value}")
        return command_run(args)
    except SweepError as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return EXIT_USER_ERROR


if __name__ == "__main__":
    sys.exit(main())
