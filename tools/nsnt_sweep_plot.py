"""The figures of a finished sweep (nsnt-sweep plot DIR, docs/sweeps.md).

A robustness map in the spirit of Sec. V of Michałek's paper: a metric (the
sweep file's, as the steady error bound) over one or two axes of the sweep,
each point the worst of its seeds, the points where a run jackknifed after the
transient marked and those nsnt refused shown apart; and histograms of metrics over the runs (over the seeds of
each point, for a Monte Carlo sweep). Reads DIR/results.parquet and
DIR/plan.json; writes DIR/figures/*.png.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional

# summary.json's periods of a run jackknifed after the transient (from errors.steady_from_s):
# a jackknife there makes the run poor; one only in the transient does not (docs/scenarios.md).
JACKKNIFE = "jackknife.steady_periods"
MAX_HISTOGRAM_POINTS = 6  # above this many points a histogram pools all runs
LOG_SPAN = 100.0  # a histogram of positive values whose max passes LOG_SPAN x their min gets log bins


@dataclass
class MapCells:
    """A metric on the grid of two axes (y may be absent: one row)."""

    x: List[Any]  # the x axis values, in the table's order
    y: List[Any]  # the y axis values ([None] without a y axis)
    value: List[List[float]]  # [j][i]: the worst (largest) metric over the seeds of (x[i], y[j]); nan: no ok run
    jackknife: List[List[bool]]  # [j][i]: some run of the point jackknifed after the transient
    refused: List[List[bool]]  # [j][i]: no run of the point finished (nsnt refused them, or they failed)


def _distinct(values: List[Any]) -> List[Any]:
    seen: List[Any] = []
    for v in values:
        if v not in seen:
            seen.append(v)
    return seen


def map_cells(records: List[Dict[str, Any]], x: str, y: Optional[str], metric: str) -> MapCells:
    """Returns the map of metric over axes x and y from the table's records."""
    xs = _distinct([r[x] for r in records])
    ys = _distinct([r[y] for r in records]) if y else [None]
    value = [[math.nan] * len(xs) for _ in ys]
    jackknife = [[False] * len(xs) for _ in ys]
    refused = [[True] * len(xs) for _ in ys]
    for r in records:
        i, j = xs.index(r[x]), ys.index(r[y]) if y else 0
        if r["status"] != "ok":
            continue
        refused[j][i] = False
        if (r.get(JACKKNIFE) or 0) > 0:
            jackknife[j][i] = True
        v = r.get(metric)
        if v is not None and (math.isnan(value[j][i]) or v > value[j][i]):
            value[j][i] = v
    return MapCells(x=xs, y=ys, value=value, jackknife=jackknife, refused=refused)


def _label(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _plot_map(plt: Any, records: List[Dict[str, Any]], plan: Dict[str, Any], x: str, y: Optional[str],
              metric: str, path: Path) -> None:
    import numpy as np
    from matplotlib.colors import LogNorm

    cells = map_cells(records, x, y, metric)
    value = np.array(cells.value, dtype=float)
    fig, ax = plt.subplots(figsize=(max(6.0, 0.7 * len(cells.x) + 2.5), max(3.2, 0.6 * len(cells.y) + 2.2)))
    title = f"{plan['name']}: {metric}, worst of {plan['seeds']} seed(s) per point"
    if y:
        finite = value[np.isfinite(value) & (value > 0)]
        norm = LogNorm(vmin=finite.min(), vmax=finite.max()) if finite.size and finite.min() < finite.max() else None
        image = ax.imshow(np.where(np.isfinite(value), value, np.nan), origin="lower", aspect="auto",
                          cmap="viridis", norm=norm)
        fig.colorbar(image, ax=ax, label=metric)
        for j in range(len(cells.y)):
            for i in range(len(cells.x)):
                if cells.refused[j][i]:
                    ax.add_patch(plt.Rectangle((i - 0.5, j - 0.5), 1, 1, facecolor="0.85", edgecolor="0.5"))
                    ax.text(i, j, "refused", ha="center", va="center", fontsize=7, color="0.3")
                    continue
                if cells.jackknife[j][i]:
                    ax.add_patch(plt.Rectangle((i - 0.5, j - 0.5), 1, 1, fill=False, hatch="xx", edgecolor="red",
                                               linewidth=1.5))
                light = image.norm(value[j, i]) > 0.6  # the upper part of viridis is light
                ax.text(i, j, f"{value[j, i]:.3g}", ha="center", va="center", fontsize=7,
                        color="black" if light else "white")
        ax.set_xticks(range(len(cells.x)), [_label(v) for v in cells.x])
        ax.set_yticks(range(len(cells.y)), [_label(v) for v in cells.y])
        ax.set_ylabel(y)
        title += "\nred hatching: jackknife after the transient (jackknife.steady_periods > 0)"
    else:
        positions = np.arange(len(cells.x)) if not all(isinstance(v, (int, float)) for v in cells.x) \
            else np.array(cells.x, dtype=float)
        row = value[0]
        ax.plot(positions, row, "o-", label=f"worst of the seeds")
        knives = [i for i in range(len(cells.x)) if cells.jackknife[0][i]]
        ax.plot(positions[knives], row[knives], "x", color="red", markersize=10, mew=2, label="jackknife after the transient")
        for i in range(len(cells.x)):
            if cells.refused[0][i]:
                ax.axvline(positions[i], color="0.7", linestyle=":")
        ax.set_yscale("log" if np.nanmin(row) > 0 else "linear")
        ax.set_ylabel(metric)
        ax.legend()
        title += "; dotted: refused"
    ax.set_xlabel(x)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _plot_histogram(plt: Any, records: List[Dict[str, Any]], plan: Dict[str, Any], metric: str, path: Path) -> None:
    axes = [a["name"] for a in plan["axes"]]
    ok = [r for r in records if r["status"] == "ok" and r.get(metric) is not None]
    points = _distinct([tuple(r[a] for a in axes) for r in ok])
    import numpy as np

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    every = np.array([r[metric] for r in ok], dtype=float)
    bins: Any = "auto"
    if every.size and every.min() > 0 and every.max() > LOG_SPAN * every.min():
        # Values over decades (a run that went wrong among good ones): log bins keep both visible.
        bins = np.geomspace(every.min(), every.max(), 40)
        ax.set_xscale("log")
    if 1 < len(points) <= MAX_HISTOGRAM_POINTS:
        for point in points:
            values = [r[metric] for r in ok if tuple(r[a] for a in axes) == point]
            ax.hist(values, bins=bins, histtype="step", linewidth=1.5,
                    label=", ".join(f"{a}={_label(v)}" for a, v in zip(axes, point)))
        ax.legend(fontsize=7)
        what = f"{len(ok)} runs, per point"
    else:
        ax.hist(every, bins=bins)
        what = f"{len(ok)} runs" + (f" of {len(points)} points pooled" if len(points) > 1 else "")
    if ok:
        what += f"; median {np.median(every):.3g}, max {every.max():.3g}"
    ax.set_xlabel(metric)
    ax.set_ylabel("runs")
    ax.set_title(f"{plan['name']}: {metric} over {plan['seeds']} seed(s)\n({what})", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot(out: Path, plan: Dict[str, Any], metric: Optional[str] = None) -> List[Path]:
    """Draws the figures the plan's plot section asks for (the map with metric instead of its
    own, if given) into out/figures/; returns their paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pyarrow.parquet as pq

    table = pq.read_table(out / "results.parquet")
    records = table.to_pylist()
    figures = out / "figures"
    figures.mkdir(exist_ok=True)
    spec = plan.get("plot") or {}
    written = []
    axes = [a["name"] for a in plan["axes"]]
    map_spec = dict(spec.get("map") or {})
    if metric:
        map_spec["metric"] = metric
    for name in ([map_spec["metric"]] if map_spec.get("metric") else []) + list(spec.get("histograms") or []):
        if name not in table.column_names:
            raise ValueError(f"{name}: not a column of {out / 'results.parquet'} (docs/sweeps.md lists them)")
    if map_spec.get("metric") and axes:
        x = map_spec.get("x", axes[0])
        y = map_spec.get("y", axes[1] if len(axes) > 1 and "x" not in map_spec else None)
        path = figures / f"map_{map_spec['metric']}.png"
        _plot_map(plt, records, plan, x, y, map_spec["metric"], path)
        written.append(path)
    for name in spec.get("histograms") or []:
        path = figures / f"hist_{name}.png"
        _plot_histogram(plt, records, plan, name, path)
        written.append(path)
    return written
