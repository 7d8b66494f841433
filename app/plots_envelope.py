"""Figures of the operating envelope: the margin along speed (rattle intervals shaded, the exact
worst point and any run-up / run-down jumps marked) and the distribution of worst-case margins
over production.

Same two layers as app/plots.py: *data* functions call the solver (through
:func:`solver.envelope.envelope`) and return arrays; *figure* functions draw them with
matplotlib's object API on the Agg canvas and return :class:`app.plots.Rendered` (the worst point
is the figure's reported point).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from solver.envelope import Envelope, eccentricity_crit_at
from solver.model import Design

from .plots import C_BETA, C_PUMP, Rendered, _figure

C_RATTLE = "#D55E00"
C_SILENT = "#009E73"
C_CURVE = "#0072B2"
C_UP = "#E69F00"
C_DOWN = "#CC79A7"


@dataclass(frozen=True)
class Jump:
    """A jump between silent and rattling seen on a speed ramp."""

    speed_rpm: float
    direction: str      # "up" (run-up) or "down" (run-down)
    becomes: str        # "rattle" or "silent"


@dataclass(frozen=True)
class MarginCurveData:
    """Margin along speed: the curve (grid plus a cluster of speeds around the worst point, so the
    dip is drawn with its true depth), the worst point, the rattle intervals and the jumps."""

    speed_rpm: np.ndarray
    margin: np.ndarray
    worst_speed: float
    worst_margin: float
    rattle_speeds: list
    jumps: list
    speed_range: tuple
    exponent: float
    probability_silent: float | None
    unbounded: bool
    coexistence: list = ()


def margin_curve_data(design: Design, env: Envelope, jumps: list[Jump] = (), points: int = 1500,
                      coexistence: list | None = None):
    """The figure's arrays from an envelope (one more vectorised solver call for the curve)."""
    lo, hi = env.speed_range
    e = float(design.eccentricity)
    # a cluster of speeds at relative offsets 1e-9 .. 1e-1 around the worst point: every dip
    # width the physics allows (relative width O(delta)) is drawn by at least a dozen points
    off = np.geomspace(1e-9, 1e-1, 120)
    around = env.worst_speed_rpm * np.concatenate([1 - off, [1.0], 1 + off])
    ends = [x for iv in env.rattle_speeds for x in iv]
    s = np.unique(np.clip(np.concatenate([np.linspace(lo, hi, points), around, ends]), lo, hi))
    ec = eccentricity_crit_at(design, s, env.exponent)
    unbounded = not e > 0
    margin = ec / e if e > 0 else ec / ec.max()
    return MarginCurveData(
        speed_rpm=s, margin=margin, worst_speed=env.worst_speed_rpm,
        worst_margin=(env.worst_margin if e > 0 else env.worst_eccentricity_crit / ec.max()),
        rattle_speeds=env.rattle_speeds, jumps=list(jumps), speed_range=(lo, hi),
        exponent=env.exponent, probability_silent=env.probability_silent, unbounded=unbounded,
        coexistence=list(coexistence or []))


def margin_curve_figure(data: MarginCurveData, width_px: int = 800) -> Rendered:
    """Margin against speed on a log margin axis: margin = 1 line, rattle intervals shaded."""
    fig = _figure(width_px, 0.55)
    ax = fig.subplots()
    for k, (a, b) in enumerate(data.rattle_speeds):
        ax.axvspan(a, b, color=C_RATTLE, alpha=0.18, lw=0,
                   label="rattle speeds (margin < 1)" if k == 0 else None)
    for k, iv in enumerate(data.coexistence):
        ax.axvspan(*iv["speed_rpm"], facecolor="none", edgecolor=C_CURVE, hatch="//", alpha=0.35,
                   lw=0, label="silent, a stable rattle orbit coexists" if k == 0 else None)
    ax.plot(data.speed_rpm, data.margin, color=C_CURVE, lw=1.6,
            label="margin" if not data.unbounded else "eccentricity_crit / its maximum")
    if not data.unbounded:
        ax.axhline(1.0, color=C_BETA, lw=1.2, ls="--", label="margin = 1")
    ax.plot([data.worst_speed], [data.worst_margin], "v", color=C_PUMP, ms=9, zorder=5,
            label=f"worst: {data.worst_margin:.3g} at {data.worst_speed:.6g} rpm")
    ax.set_yscale("log")
    ylo, yhi = ax.get_ylim()
    for j in data.jumps:
        colour = C_UP if j.direction == "up" else C_DOWN
        ax.axvline(j.speed_rpm, color=colour, lw=1.4, ls=":")
        y = np.interp(j.speed_rpm, data.speed_rpm, data.margin)
        ax.plot([j.speed_rpm], [y], ">" if j.direction == "up" else "<", color=colour, ms=9, zorder=6)
    if any(j.direction == "up" for j in data.jumps):
        ax.plot([], [], ">", color=C_UP, ls=":", label="run-up jump")
    if any(j.direction == "down" for j in data.jumps):
        ax.plot([], [], "<", color=C_DOWN, ls=":", label="run-down jump")
    ax.set_xlim(*data.speed_range)
    ax.set_xlabel("speed N [rpm]")
    ax.set_ylabel("margin = eccentricity_crit / eccentricity [-]" if not data.unbounded
                  else "eccentricity_crit / max [-]")
    title = f"Silent margin over speed, drag law c(N) = c (N/N0)^{data.exponent:g}"
    if data.probability_silent is not None:
        title += f"\nprobability silent at every speed: {data.probability_silent:.4g}"
    ax.set_title(title, fontsize="medium")
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(loc="best", fontsize="small")
    return Rendered(fig, [(ax, data.worst_speed, data.worst_margin)])


@dataclass(frozen=True)
class ProductionData:
    """Worst-case margins of sampled pumps (QMC) or of a stratified inverse-CDF sample of the
    eccentricity (closed form), and the probability of silence."""

    margins: np.ndarray
    probability_silent: float
    standard_error: float
    method: str
    worst_eccentricity_crit: float
    bins: int


def production_data(env: Envelope, bins: int = 60) -> ProductionData:
    m = np.asarray(env.production_margins, float)
    return ProductionData(margins=m, probability_silent=float(env.probability_silent),
                          standard_error=float(env.probability_standard_error or 0.0),
                          method=str(env.probability_method),
                          worst_eccentricity_crit=env.worst_eccentricity_crit, bins=bins)


def production_figure(data: ProductionData, width_px: int = 800) -> Rendered:
    """Histogram of log10(worst-case margin) over production, rattling and silent pumps in two
    colours, with margin = 1 marked and probability_silent stated."""
    fig = _figure(width_px, 0.55)
    ax = fig.subplots()
    m = data.margins[np.isfinite(data.margins) & (data.margins > 0)]
    lm = np.log10(m) if m.size else np.zeros(0)
    shown = 1.0
    if lm.size:
        lo, hi = np.percentile(lm, [0.5, 99.5])
        lo, hi = min(lo, -0.05), max(hi, 0.05)
        step = (hi - lo) / data.bins
        edges = step * np.arange(np.floor(lo / step), np.ceil(hi / step) + 1)   # 0 is an edge
        inside = (lm >= edges[0]) & (lm <= edges[-1])
        shown = float(np.mean(inside))
        w = np.full(lm.size, 1.0 / lm.size)
        for sel, colour, label in ((lm < 0, C_RATTLE, "rattle somewhere in the range (margin < 1)"),
                                   (lm >= 0, C_SILENT, "silent at every speed (margin > 1)")):
            ax.hist(lm[sel & inside], bins=edges, weights=w[sel & inside], color=colour, alpha=0.8,
                    label=label)
    ax.axvline(0.0, color=C_BETA, lw=1.2, ls="--", label="margin = 1")
    ax.set_xlabel("log10 of the worst-case margin over the speed range [-]"
                  + (f" ({100 * shown:.1f} % of the pumps inside the axis)" if shown < 1 else ""))
    ax.set_ylabel("fraction of production per bin [-]")
    how = ("closed form" if data.method == "closed_form"
           else f"quasi-Monte Carlo, standard error {data.standard_error:.2g}")
    ax.set_title(f"Worst-case margin over production: probability silent "
                 f"{data.probability_silent:.4g} ({how})", fontsize="medium")
    ax.grid(True, alpha=0.25)
    ax.legend(loc="best", fontsize="small")
    return Rendered(fig)
