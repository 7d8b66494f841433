"""Sweep summaries: verdict fractions and epsilon_crit statistics per axis value.

The verdict of a sample is the report's ``verdict`` (silent / coexisting / rattle) when the
sweep ran ``report``; for ``plc`` only ``silent`` is known, so the fractions are silent and
rattle (no silent state) and ``coexisting`` is null. A sample whose result is an error counts
in ``failed`` and nowhere else. A grid axis is summarised per grid value; a randomly sampled
range axis in ``bins`` equal bins (log-spaced for a log axis).
"""

from __future__ import annotations

import numpy as np

from . import plan, work
from .store import JobStore

DEFAULT_BINS = 10


def _stats(ec: np.ndarray) -> dict:
    ec = ec[np.isfinite(ec)]
    if ec.size == 0:
        return {"count": 0, "min": None, "max": None, "mean": None, "median": None}
    return {"count": int(ec.size), "min": float(ec.min()), "max": float(ec.max()),
            "mean": float(ec.mean()), "median": float(np.median(ec))}


def _float(values: list) -> np.ndarray:
    return np.array([np.nan if v is None else v for v in values], dtype=float)


class _Verdicts:
    def __init__(self, result: dict, n: int, error: np.ndarray) -> None:
        self.error = error
        if "verdict" in result:
            v = np.array([x or "" for x in result["verdict"]], dtype=object)
            self.kind = "verdict"
            self.silent, self.coex, self.rattle = v == "silent", v == "coexisting", v == "rattle"
        elif "silent" in result:
            s = np.array([x is True for x in result["silent"]])
            self.kind = "silent"
            self.silent, self.coex, self.rattle = s, np.zeros(n, bool), ~s & ~error
        else:
            self.kind = None
        self.ec = _float(result["epsilon_crit"]) if "epsilon_crit" in result else np.full(n, np.nan)

    def fractions(self, sel: np.ndarray) -> dict:
        ok = sel & ~self.error
        k = int(ok.sum())
        if self.kind is None or k == 0:
            return {"silent": None, "coexisting": None, "rattle": None}
        frac = lambda m: float((m & ok).sum() / k)  # noqa: E731
        return {"silent": frac(self.silent),
                "coexisting": frac(self.coex) if self.kind == "verdict" else None,
                "rattle": frac(self.rattle)}

    def entry(self, sel: np.ndarray) -> dict:
        return {"count": int(sel.sum()), "failed": int((sel & self.error).sum()),
                "fractions": self.fractions(sel), "epsilon_crit": _stats(self.ec[sel])}


def _bin_edges(ax: dict, bins: int) -> np.ndarray:
    if ax.get("scale") == "log":
        return np.geomspace(ax["start"], ax["stop"], bins + 1)
    return np.linspace(ax["start"], ax["stop"], bins + 1)


def summarise(store: JobStore, job: dict, spec: dict, bins: int = DEFAULT_BINS) -> dict:
    """The summary of the finished chunks of a sweep job (SweepSummary shape)."""
    reader = plan.inputs_reader(spec)
    inputs: dict[str, list] = {f: [] for f in spec["axes"]}
    result: dict[str, list] = {}
    errors: list[bool] = []
    for _, count, data in store.iter_chunks(job["id"]):
        cols = work.columns_of(data, reader)
        for f in inputs:
            inputs[f] += np.asarray(cols["inputs"][f], dtype=float).tolist()
        for k in ("verdict", "silent", "epsilon_crit"):
            if k in cols["result"]:
                result.setdefault(k, [None] * len(errors))
        for k in result:
            v = cols["result"].get(k, [None] * count)
            result[k] += v.tolist() if isinstance(v, np.ndarray) else list(v)
        errors += np.asarray(cols["error"], dtype=bool).tolist()
    n = len(errors)
    err = np.array(errors, dtype=bool)
    v = _Verdicts(result, n, err)
    axes = []
    grid = plan.grid_values(spec) if spec["sampling"] == "grid" else None
    for f, ax in spec["axes"].items():
        x = np.array(inputs[f], dtype=float)
        entries = []
        if grid is not None or "values" in ax:
            values = grid[f] if grid is not None else np.asarray(ax["values"], dtype=float)
            for val in dict.fromkeys(values.tolist()):  # distinct, in axis order
                entries.append({"value": val, "low": val, "high": val, **v.entry(x == val)})
        else:
            edges = _bin_edges(ax, bins)
            idx = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, bins - 1)
            for b in range(bins):
                lo, hi = float(edges[b]), float(edges[b + 1])
                centre = float(np.sqrt(lo * hi)) if ax.get("scale") == "log" else 0.5 * (lo + hi)
                entries.append({"value": centre, "low": lo, "high": hi, **v.entry(idx == b)})
        axes.append({"field": f, "bins": entries})
    every = np.ones(n, dtype=bool)
    return {"id": job["id"], "status": job["status"], "analysis": spec["analysis"], "count": n,
            "failed": int(err.sum()), "fractions": v.fractions(every),
            "epsilon_crit": _stats(v.ec), "axes": axes}
