"""nsnt's software-in-the-loop simulator, in-process.

    import nsnt
    result = nsnt.run("scenarios/EA.yaml", ideal=False, core="float")
    result.summary["metrics"]   # summary.json as a dict
    result.trace["e_pos"]       # a trace.csv column as a NumPy array

The run is nsnt-sim's (the same parser, runner and summary.json writer, built
into the extension module _nsnt), so the numbers are those of
``nsnt-sim SCENARIO [--ideal] [--core C] [--seed N] [--duration S] --out DIR``.
docs/python.md describes the API.
"""

import json
import os
from dataclasses import dataclass, field
from typing import Dict, List, Mapping, Optional, Union

import numpy as np

from . import _nsnt

__all__ = ["Result", "ScenarioError", "run", "run_text", "version"]

ScenarioError = _nsnt.ScenarioError
ScenarioError.__doc__ = ("A scenario or run option nsnt-sim refuses (its exit status 2); the message is "
                         "nsnt-sim's, without its 'nsnt-sim: ' prefix. A subclass of ValueError.")
version = _nsnt.version


@dataclass
class Result:
    """What one run returns."""

    summary: dict  # summary.json's content
    trace: Optional[Dict[str, np.ndarray]]  # trace.csv's columns, by name, in the file's order; None: trace=False
    trace_csv: Optional[str] = None  # trace.csv's text, when asked for (trace_csv=True)
    warnings: List[str] = field(default_factory=list)  # the scenario's warnings, as nsnt-sim prints them
    scenario_yaml: str = ""  # the resolved scenario, overrides applied (nsnt-sim --out's scenario.yaml)


def _whole_text(name, value):
    """Returns value as the decimal text nsnt-sim's parser checks; TypeError unless an int."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an int, not {type(value).__name__}")
    return str(int(value))


def _real_text(name, value):
    """Returns value as the text nsnt-sim's parser checks; TypeError unless a real number."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a number, not {type(value).__name__}")
    return repr(float(value))


def _yaml_text(value):
    """Returns value as the YAML text of a --set VALUE: str as given (YAML), bool as true/false,
    numbers exactly (repr), None as null, lists and dicts as JSON (YAML's flow style)."""
    if isinstance(value, str):
        return value
    if value is None:
        return "null"
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if isinstance(value, (list, tuple, dict)):
        return json.dumps(value, default=lambda v: v.item() if isinstance(v, np.generic) else v)
    raise TypeError(f"an override's value must be a str, number, bool, None, list or dict, "
                    f"not {type(value).__name__}")


def _settings(overrides):
    """Returns overrides as nsnt-sim's --set arguments, KEY=VALUE, in the mapping's order."""
    if overrides is None:
        return []
    if not isinstance(overrides, Mapping):
        raise TypeError(f"overrides must be a mapping of key to value, not {type(overrides).__name__}")
    settings = []
    for key, value in overrides.items():
        if not isinstance(key, str):
            raise TypeError(f"an override's key must be a str, not {type(key).__name__}: {key!r}")
        settings.append(f"{key}={_yaml_text(value)}")
    return settings


def _run(scenario, from_text, text_name, overrides, seed, ideal, core, duration, trace, trace_csv):
    settings = _settings(overrides)
    if not isinstance(core, str):
        raise TypeError(f"core must be 'float' or 'fixed', not {type(core).__name__}")
    raw = _nsnt.run(scenario, from_text, text_name,
                    None if seed is None else _whole_text("seed", seed),
                    None if duration is None else _real_text("duration", duration),
                    bool(ideal), core, bool(trace), bool(trace_csv), settings)
    # Native-endian bytes of each column (see nsnt_module.cpp); a writable copy.
    columns = {name: np.frombuffer(data, dtype=np.int64 if integer else np.float64).copy()
               for name, data, integer in zip(raw["columns"], raw["arrays"], raw["integer"])}
    return Result(summary=json.loads(raw["summary_json"]), trace=columns if trace else None,
                  trace_csv=raw["trace_csv"], warnings=list(raw["warnings"]), scenario_yaml=raw["scenario_yaml"])


def run(scenario: Union[str, os.PathLike], overrides: Optional[Mapping[str, object]] = None,
        seed: Optional[int] = None, ideal: bool = False, core: str = "float",
        duration: Optional[float] = None, trace: bool = True, trace_csv: bool = False) -> Result:
    """Runs the scenario file at path scenario and returns its Result.

    overrides maps a key path ("vehicle.trailers[2].Lh") to its new value,
    applied and checked as nsnt-sim --set KEY=VALUE (a str value is YAML
    text). seed replaces sensors.seed (nsnt-sim --seed; None: the file's), ideal
    selects the ideal mode (--ideal; default realistic), core is "float" or
    "fixed" (--core), duration replaces the file's duration in s
    (--duration), trace=False returns the summary only (Result.trace is None;
    the run builds no trace at all, as nsnt-sim --no-trace), trace_csv=True also
    returns trace.csv's text (not with trace=False). Raises ScenarioError with
    nsnt-sim's message for input it refuses.
    """
    path = os.fspath(scenario)
    if not isinstance(path, str):
        path = os.fsdecode(path)
    return _run(path, False, "", overrides, seed, ideal, core, duration, trace, trace_csv)


def run_text(yaml_text: str, name: str = "<text>", overrides: Optional[Mapping[str, object]] = None,
             seed: Optional[int] = None, ideal: bool = False, core: str = "float",
             duration: Optional[float] = None, trace: bool = True, trace_csv: bool = False) -> Result:
    """As run(), for a scenario given as YAML text; messages call it name."""
    if not isinstance(yaml_text, str):
        raise TypeError(f"yaml_text must be a str, not {type(yaml_text).__name__}")
    return _run(yaml_text, True, name, overrides, seed, ideal, core, duration, trace, trace_csv)
