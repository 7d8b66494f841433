"""Figures drawn from the traced boundaries and the continued branches: the existence diagram
(the paper's Figure 4) redrawn from the two-parameter curves, the bifurcation diagram of one
branch, and the two-parameter boundary plot.

Same two layers as :mod:`app.plots`: *data* functions call the solver once, *figure* functions
draw with matplotlib's object API on the Agg canvas (:func:`app.plots.render` encodes them).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import plots
from .plots import C_BETA, C_EXIST, C_IN, C_OUT, C_PLC, C_PUMP, Rendered, _figure, _log_fill

from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

C_PD = "#CC79A7"
C_TORUS = "#7F3C8D"
C_LINE_PLC = "#0072B2"

#: Line style of each boundary kind and face: (colour, line style, width).
def _style(curve: dict) -> tuple:
    kind, phase, face = curve["kind"], curve.get("phase"), curve.get("face")
    col = C_IN if phase == "in" else C_OUT
    if kind == "plc":
        return C_LINE_PLC, "-", 2.2
    if kind == "existence":
        return C_EXIST, "-", 2.0
    if kind == "admissibility":
        return col, "-" if face == "minus" else ":", 1.8
    if kind == "period_doubling":
        return C_PD if phase == "in" else C_PD, "-." if phase == "in" else (0, (5, 1, 1, 1, 1, 1)), 1.8
    return C_TORUS, "--", 1.6


# ---------------------------------------------------------------------------------------------
# Existence diagram from the curves


@dataclass(frozen=True)
class ExistenceCurvesData:
    """The grid data of :func:`app.plots.existence_data` (exact admissible regions, shading only)
    and the boundaries traced by :func:`solver.boundaries.curves.boundary_curves` on the same
    (delta, epsilon) rectangle."""

    grid: plots.ExistenceData
    curves: list
    reason: str


def existence_curves_data(model, ms=(1, 2), delta_range=None, epsilon_range=None, grid: int = 60,
                          wall_seconds: float = 3.0) -> ExistenceCurvesData:
    from solver.boundaries.curves import boundary_curves

    from solver.errors import SolverError

    g = plots.existence_data(model, ms, delta_range, epsilon_range, grid)
    d = np.clip([g.delta[0], g.delta[-1]], 1e-12, 1e6)
    e = np.clip([g.epsilon[0], g.epsilon[-1]], 0.0, 1.0)
    if not (d[0] < d[1] and e[0] < e[1]):
        return ExistenceCurvesData(g, [], "empty")
    try:
        with np.errstate(all="ignore"):
            res = boundary_curves(model, "delta", tuple(map(float, d)), "epsilon",
                                  tuple(map(float, e)), ms=tuple(ms), wall_seconds=wall_seconds)
    except (SolverError, np.linalg.LinAlgError):
        # a model at the edge of double precision: the shaded regions are still drawn
        return ExistenceCurvesData(g, [], "failed")
    return ExistenceCurvesData(g, res["curves"], res["reason"])


def existence_curves_figure(data: ExistenceCurvesData, width_px: int = 800) -> Rendered:
    """Figure 4 with every boundary drawn from its traced curve: one panel per period m."""
    g = data.grid
    n = len(g.ms)
    fig = _figure(width_px, 0.66 if n == 1 else 0.6 if n == 2 else 0.5)
    axes = fig.subplots(1, n, sharey=True, squeeze=False)[0]
    d, e = g.delta, g.epsilon
    dd, ee = np.meshgrid(d, e)
    rendered = Rendered(fig)
    for ax, m in zip(axes, g.ms):
        _log_fill(ax, d, e, ee < g.eps_crit[None, :], C_PLC, 0.25)
        _log_fill(ax, d, e, g.adm_out[m], C_OUT, 0.25)
        _log_fill(ax, d, e, g.adm_in[m], C_IN, 0.3, hatch="//")
        for c in data.curves:
            if c["kind"] != "plc" and c["m"] != m:
                continue
            v = np.asarray(c["values"])
            col, ls, lw = _style(c)
            ax.plot(v[:, 0], v[:, 1], color=col, ls=ls, lw=lw)
        ax.plot(d, g.eq22[m], color=C_BETA, lw=1.0, ls="--")
        ax.plot(d, g.eq23[m], color=C_BETA, lw=1.0, ls="--")
        px, py = g.point
        py_plot = py if py > 0 else e[0]
        ax.plot([px], [py_plot], marker="*" if py > 0 else "v", ms=16, color=C_PUMP,
                mec="white", mew=1.0, ls="none", zorder=10)
        rendered.points.append((ax, px, py_plot))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(d[0], d[-1])
        ax.set_ylim(e[0], e[-1])
        ax.minorticks_off()
        ax.set_xlabel(r"damping $\delta$ [-]")
        ax.set_title(f"P({m},1,0), m {'odd' if m % 2 else 'even'}")
        ax.grid(True, which="major", alpha=0.3)
    axes[0].set_ylabel(r"eccentricity $\varepsilon$ [rad]")
    handles = [
        Patch(facecolor=C_PLC, alpha=0.4, label="silent state exists"),
        Patch(facecolor=C_IN, alpha=0.45, hatch="//", label="in phase admissible"),
        Patch(facecolor=C_OUT, alpha=0.4, label="out of phase admissible"),
        Line2D([], [], color=C_LINE_PLC, lw=2.2, label="PLC bound (margin 1)"),
        Line2D([], [], color=C_EXIST, lw=2, label="existence fold, (18)"),
        Line2D([], [], color=C_IN, lw=1.8, label=r"in phase touches $-\beta$"),
        Line2D([], [], color=C_OUT, lw=1.8, label=r"out of phase touches $-\beta$"),
        Line2D([], [], color=C_OUT, lw=1.8, ls=":", label=r"interior return to $+\beta$"),
        Line2D([], [], color=C_PD, lw=1.8, ls="-.", label="period doubling (in phase)"),
        Line2D([], [], color=C_BETA, lw=1.0, ls="--", label="(22)-(23) as printed"),
        Line2D([], [], color=C_PUMP, marker="*", ms=12, ls="none", label="this pump"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncol=4, fontsize="small")
    note = {"complete": "", "budget": " (curves cut by the time budget)"}.get(
        data.reason, " (no curves: the model is at the edge of double precision)")
    fig.suptitle(rf"Existence diagram, boundaries traced by continuation: $\beta$ = {g.beta:.3g} "
                 rf"rad, $\eta$ = {g.eta:.3g}, $\zeta$ = {g.zeta:.3g}, $\kappa$ = {g.kappa:.3g}"
                 + note, fontsize="medium")
    return rendered


# ---------------------------------------------------------------------------------------------
# Bifurcation diagram of a branch


@dataclass(frozen=True)
class BifurcationData:
    """Branches as the JSON shape of POST /v1/continuation (the main one first), the quantity on
    the vertical axis, and the pump's own parameter value (None if outside the range)."""

    branches: list
    quantity: str
    parameter: str
    unit: str
    log_x: bool
    pump_value: float | None


QUANTITY_LABELS = {"impact_velocity": r"impact velocity $|\Psi|$ [rad/rev]",
                   "min_phi": r"min $\Phi$ over the period [rad]",
                   "max_phi": r"max $\Phi$ over the period [rad]",
                   "sigma": r"impact phase $\sigma$ [rev]"}
EVENT_MARKERS = {"existence": ("o", "#000000"), "admissibility": ("s", "#D55E00"),
                 "period_doubling": ("D", C_PD), "fold": ("^", "#000000"),
                 "torus": ("P", C_TORUS)}


def _unwrap(sig):
    y = np.unwrap(2 * np.pi * np.asarray(sig, float)) / (2 * np.pi)
    return y - np.floor(np.median(y) + 0.5) + (1.0 if np.median(y) - np.floor(np.median(y) + 0.5) < -0.25 else 0.0)


def bifurcation_figure(data: BifurcationData, width_px: int = 800) -> Rendered:
    """Parameter against the chosen quantity; stable solid, unstable dashed, inadmissible
    (not a real motion) thin grey; events marked."""
    fig = _figure(width_px, 0.62)
    ax = fig.subplots()
    colours = ["#0072B2", "#D55E00", "#009E73", "#CC79A7"]
    q = data.quantity
    for bi, br in enumerate(data.branches):
        col = colours[bi % len(colours)]
        x = np.array([p["value"] for p in br["points"]])
        if q == "sigma":   # unwrapped across 0 = 1 (the phase is periodic)
            y = _unwrap([p["sigma"] if p["sigma"] is not None else p["sigma_a"] for p in br["points"]])
        else:
            y = np.array([p[q] for p in br["points"]], float)
        state = np.array([0 if not p["admissible"] else 1 if p["stable"] else 2
                          for p in br["points"]])
        # split into runs of one state; neighbouring runs share their end point
        start = 0
        for i in range(1, len(x) + 1):
            if i == len(x) or state[i] != state[start]:
                seg = slice(start, min(i + 1, len(x)))
                s = state[start]
                ax.plot(x[seg], y[seg], color="#AAAAAA" if s == 0 else col,
                        ls="-" if s == 1 else "--" if s == 2 else ":", lw=1.2 if s == 0 else 2.0)
                start = i
        if q == "sigma" and br["points"] and br["points"][0]["sigma_b"] is not None:
            yb = _unwrap([p["sigma_b"] for p in br["points"]])
            ax.plot(x, yb, color=col, lw=0.8, alpha=0.6)
        for ev in br["events"]:
            k = int(np.floor(ev["position"]))
            k = min(max(k, 0), len(x) - 1)
            f = ev["position"] - k
            yv = y[k] if k + 1 >= len(x) else y[k] + f * (y[k + 1] - y[k])
            mk, mc = EVENT_MARKERS.get(ev["kind"], ("x", "k"))
            ax.plot([ev["value"]], [yv], marker=mk, color=mc, ms=8, mec="white", ls="none",
                    zorder=5)
    if data.pump_value is not None:
        ax.axvline(data.pump_value, color=C_PUMP, lw=1.2, ls="-.")
    if data.log_x:
        ax.set_xscale("log")
    if q in ("min_phi", "max_phi"):
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
    ax.set_xlabel(f"{data.parameter} [{data.unit}]")
    ax.set_ylabel(QUANTITY_LABELS[q])
    ax.grid(True, alpha=0.3)
    handles = [Line2D([], [], color=colours[i % 4], lw=2,
                      label=f"{br['orbit'].replace('2m', str(br['m'])) if 'm' in br['orbit'] else br['orbit']}"
                            + (f" (m = {br['m']})" if br["orbit"] == "P(m,1,0)" else ""))
               for i, br in enumerate(data.branches)]
    handles += [Line2D([], [], color="k", lw=2, label="stable"),
                Line2D([], [], color="k", lw=2, ls="--", label="unstable"),
                Line2D([], [], color="#AAAAAA", lw=1.2, ls=":", label="inadmissible")]
    handles += [Line2D([], [], marker=mk, color=mc, ls="none", ms=8, label=k.replace("_", " "))
                for k, (mk, mc) in EVENT_MARKERS.items()
                if any(ev["kind"] == k for br in data.branches for ev in br["events"])]
    if data.pump_value is not None:
        handles.append(Line2D([], [], color=C_PUMP, lw=1.2, ls="-.", label="this pump"))
    fig.legend(handles=handles, loc="outside right upper", fontsize="small")
    ax.set_title("Bifurcation diagram (pseudo-arclength continuation)", fontsize="medium")
    return Rendered(fig)


# ---------------------------------------------------------------------------------------------
# Two-parameter boundary plot


@dataclass(frozen=True)
class BoundaryPlotData:
    curves: list
    parameters: list
    units: list
    ranges: list
    log: tuple
    point: tuple | None
    reason: str


def boundary_figure(data: BoundaryPlotData, width_px: int = 800) -> Rendered:
    """Every traced boundary over the rectangle, one colour per kind and phase."""
    fig = _figure(width_px, 0.68)
    ax = fig.subplots()
    rendered = Rendered(fig)
    seen = {}
    ms = sorted({c["m"] for c in data.curves if c["m"] is not None})
    widths = {m: 2.4 - 0.5 * i for i, m in enumerate(ms)}
    for c in data.curves:
        v = np.asarray(c["values"])
        col, ls, lw = _style(c)
        lw = widths.get(c["m"], lw) if c["m"] is not None else lw
        label = c["name"]
        alpha = 0.95 if c["m"] in (None, ms[0] if ms else None) else 0.55
        (line,) = ax.plot(v[:, 0], v[:, 1], color=col, ls=ls, lw=lw, alpha=alpha)
        seen.setdefault(label, line)
    if data.point is not None:
        ax.plot([data.point[0]], [data.point[1]], marker="*", ms=16, color=C_PUMP, mec="white",
                ls="none", zorder=10)
        rendered.points.append((ax, data.point[0], data.point[1]))
    for k, setter in enumerate((ax.set_xscale, ax.set_yscale)):
        if data.log[k]:
            setter("log")
    ax.set_xlim(*data.ranges[0])
    ax.set_ylim(*data.ranges[1])
    ax.minorticks_off()
    ax.set_xlabel(f"{data.parameters[0]} [{data.units[0]}]")
    ax.set_ylabel(f"{data.parameters[1]} [{data.units[1]}]")
    ax.grid(True, alpha=0.3)
    fig.legend(list(seen.values()), list(seen.keys()), loc="outside right upper",
               fontsize="x-small")
    note = "" if data.reason == "complete" else " (cut by the time budget)"
    ax.set_title("Design-space boundaries traced by continuation" + note, fontsize="medium")
    return rendered
