"""Figures of the design service: existence diagram, time series, basins, sweep heat map.

Two layers, so that each can be tested on its own:

- *data* functions (``existence_data``, ``series_data``, ``basin_data``) call the solver once and
  return plain numpy arrays in a frozen dataclass;
- *figure* functions (``existence_figure``, ...) take those arrays and draw with matplotlib's
  object API on the Agg canvas only (no pyplot state, so concurrent requests are safe). They
  import nothing from the solver.

:func:`render` turns a figure into PNG or SVG bytes and reports where the pump's own point landed
in the image (fractions of width and height from the top-left corner), which the routes send in
the ``X-Pump-Point`` header and the tests check against the plotted data.

Symbols and units follow ``physics.md``: delta [-], epsilon and beta [rad], tau [rev], Phi [rad],
Psi = Phi' [rad/rev].
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field

import matplotlib

matplotlib.use("Agg")  # before any backend is touched: the service has no display

import numpy as np  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

MEDIA_TYPES = {"png": "image/png", "svg": "image/svg+xml"}

#: Colours (colour-blind safe, Okabe-Ito) of the regions and lines.
C_PLC = "#56B4E9"
C_IN = "#E69F00"
C_OUT = "#009E73"
C_EXIST = "#000000"
C_PUMP = "#D55E00"
C_BETA = "#666666"


# ---------------------------------------------------------------------------------------------
# Data (solver calls)


@dataclass(frozen=True)
class ExistenceData:
    """Everything the existence diagram draws, for one pump and the periods ``ms``.

    delta [-] (n,), epsilon [rad] (k,); ``eps_crit`` (n,) the exact PLC bound; per period m:
    ``exist_bound[m]`` (n,) the P(m,1,0) existence bound |rhs of (18)|, ``adm_in[m]`` and
    ``adm_out[m]`` (k, n) the exact admissibility of the in- and out-of-phase orbits on the
    (delta, epsilon) grid, ``eq22[m]``, ``eq23[m]`` (n,) the (22)-(23) boundaries in epsilon
    (NaN where they do not bound epsilon) and ``delta_eq22_23[m]`` the delta at which the drift
    alone reaches beta (the even-m boundary). ``point`` is the pump's (delta, epsilon).
    """

    delta: np.ndarray
    epsilon: np.ndarray
    eps_crit: np.ndarray
    ms: tuple
    exist_bound: dict
    adm_in: dict
    adm_out: dict
    eq22: dict
    eq23: dict
    delta_eq22_23: dict
    point: tuple
    beta: float
    eta: float
    zeta: float
    kappa: float


def default_ranges(model) -> tuple[tuple[float, float], tuple[float, float]]:
    """Delta range: 1.5 decades either side of the pump; epsilon range: from below the lowest
    P(1,1,0) existence bound to above beta and the pump's own epsilon."""
    from solver.orbits import pm10_rhs

    d = float(model.delta)
    dlo, dhi = d / 30.0, d * 30.0
    with np.errstate(all="ignore"):
        lo = float(np.abs(pm10_rhs(_replace(model, delta=dlo), 1)))
    lo = lo if np.isfinite(lo) and lo > 0 else 1e-18
    eps = float(model.epsilon)
    elo = 0.3 * min(lo, eps) if eps > 0 else 0.3 * lo
    ehi = 5.0 * max(float(model.beta), eps, d)
    return (dlo, dhi), (elo, ehi)


def _replace(model, **kw):
    from solver.model import Model

    d = model.as_dict()
    d.update(kw)
    return Model(**d)


def existence_data(model, ms=(1, 2), delta_range=None, epsilon_range=None,
                   grid: int = 60) -> ExistenceData:
    """Existence diagram data: PLC bound, P(m,1,0) bounds and admissible regions (exact).

    Extreme (valid) models overflow harmlessly at the edges of the diagram: what is not finite
    there is simply not drawn."""
    with np.errstate(all="ignore"):
        return _existence_data(model, ms, delta_range, epsilon_range, grid)


def _existence_data(model, ms, delta_range, epsilon_range, grid) -> ExistenceData:
    from solver.model import Model
    from solver.orbits import eq22_23_min_phi, pm10_orbits, pm10_rhs
    from solver.plc import epsilon_crit

    (dlo, dhi), (elo, ehi) = default_ranges(model)
    dlo, dhi = delta_range or (dlo, dhi)
    elo, ehi = epsilon_range or (elo, ehi)
    # keep the axes finite and inside the model's domain (delta, epsilon of ModelIn)
    dlo, dhi = np.clip([dlo, dhi], 1e-12, 1e6)
    elo, ehi = np.clip([elo, ehi], 1e-18, 1.0)
    if not dlo < dhi:
        dlo, dhi = dlo / 10, dhi * 10
    if not elo < ehi:
        elo, ehi = elo / 10, ehi * 10
    beta, eta, zeta, kappa = (float(model.beta), float(model.eta), float(model.zeta),
                              float(model.kappa))
    delta = np.logspace(np.log10(dlo), np.log10(dhi), grid)
    epsilon = np.logspace(np.log10(elo), np.log10(ehi), grid)
    line = Model(delta, kappa, beta, 0.0, eta, zeta)
    eps_crit = epsilon_crit(line)
    dd, ee = np.meshgrid(delta, epsilon)
    orbits = pm10_orbits(Model(dd, kappa, beta, ee, eta, zeta), m_max=max(ms), stability=False)
    exist, adm_in, adm_out, eq22, eq23, dstar = {}, {}, {}, {}, {}, {}
    for m in ms:
        exist[m] = np.abs(pm10_rhs(line, m))                                     # |rhs of (18)|
        adm_in[m] = orbits.admissible[:, :, m - 1, 0]
        adm_out[m] = orbits.admissible[:, :, m - 1, 1]
        # (22)-(23): min_phi = beta - 2 c -+ 2 eps [m odd], so min_phi > -beta is
        # eps < beta - c (in phase) and eps > c - beta (out of phase); for even m, c < beta
        base, _ = eq22_23_min_phi(line, np.full(delta.shape, m))
        c = 0.5 * (beta - base)
        odd = m % 2 == 1
        eq22[m] = np.where(beta - c > 0, beta - c, np.nan) if odd else np.full(grid, np.nan)
        eq23[m] = np.where(c - beta > 0, c - beta, np.nan) if odd else np.full(grid, np.nan)
        dstar[m] = float(delta[0] * beta / c[0]) if c[0] > 0 else np.nan  # c is prop. to delta
    return ExistenceData(delta, epsilon, eps_crit, tuple(ms), exist, adm_in, adm_out, eq22, eq23,
                         dstar, (float(model.delta), float(model.epsilon)), beta, eta, zeta, kappa)


@dataclass(frozen=True)
class SeriesRun:
    """One simulated run: tau [rev], Phi [rad], its label, attractor type and line style."""

    tau: np.ndarray
    phi: np.ndarray
    label: str
    attractor: str
    colour: str
    width: float = 1.6
    style: str = "-"


#: The paper's phase names ((19)): sigma near 0 is "in phase", near 1/2 "out of phase".
PHASE_TEXT = {"in": "in phase", "out": "out of phase"}
#: Unstable orbits, one colour and dash each so that two of them are never drawn alike
#: (stable ones stay grey and thick, as in the paper's Figure 5).
UNSTABLE_STYLE = {"out": ("#000000", "-"), "in": ("#D55E00", "--")}


@dataclass(frozen=True)
class SeriesData:
    """Time series of Phi for the Figure-5 plot: the runs and the freeplay half-width beta."""

    runs: list
    beta: float
    stiffness: str
    title: str = ""


def series_data(model, initial="orbit", m: int = 1, phase: str | None = None,
                stiffness: str = "impact", periods: int = 4, transient_periods: int = 0,
                points: int = 1500, state: dict | None = None,
                wall_seconds: float = 60.0) -> SeriesData:
    """Simulate the pump (solver.simulate) for the time-series plot.

    ``initial="orbit"``: start on the P(m,1,0) orbit(s) (``phase`` "in", "out", or None for both
    that exist: the stable one in grey, the other in black, as in the paper's Figure 5; when
    none exists, the run from the PLC state, labelled so);
    ``"plc"``: the silent steady state; ``"state"``: ``state`` = {"phi", "psi", "z", "tau"}.
    ``wall_seconds`` bounds all runs of the figure together (each run gets what is left);
    beyond it :class:`solver.simulate.WallClockExceeded` is raised.
    """
    import time

    from solver.errors import DomainError
    from solver.orbits import pm10_initial_state, pm10_orbits
    from solver.simulate import WallClockExceeded
    from solver.simulate import simulate as _simulate

    notes = []
    deadline = time.monotonic() + wall_seconds

    def simulate(model, initial, tau0=0.0, **kw):
        # the impacting model starts inside the freeplay band |Phi| <= beta
        if kw["stiffness"] == "impact" and isinstance(initial, dict) \
                and abs(initial["phi"]) > float(model.beta):
            initial = {**initial, "phi": float(np.clip(initial["phi"], -model.beta, model.beta))}
            notes.append("initial Phi clipped to the band")
        left = deadline - time.monotonic()
        if left <= 0:
            raise WallClockExceeded(wall_seconds, tau0)
        try:
            return _simulate(model, initial=initial, tau0=tau0, wall_seconds=left, **kw)
        except WallClockExceeded as exc:
            raise WallClockExceeded(wall_seconds, exc.reached) from exc
        except DomainError as exc:
            # a mesh this stiff has more contact cycles than the finite model may integrate
            # (its cap): it is then the impacting limit kappa -> infinity, drawn instead
            if kw["stiffness"] != "finite" or exc.quantity != "periods":
                raise
            notes.append("finite model beyond its mesh-cycle cap: impacting limit shown")
            return simulate(model, initial, tau0, **{**kw, "stiffness": "impact"})

    kw = dict(stiffness=stiffness, periods=periods, transient_periods=transient_periods,
              points=points)
    runs = []
    if initial == "plc":
        res = simulate(model, initial="plc", **kw)
        runs.append(SeriesRun(res.series.tau, res.series.phi, _plc_start_label(model),
                              res.attractor.type, "#0072B2"))
    elif initial == "state":
        st = dict(state)
        tau0 = float(st.pop("tau", 0.0))
        res = simulate(model, initial=st, tau0=tau0, **kw)
        runs.append(SeriesRun(res.series.tau, res.series.phi, "from the given state",
                              res.attractor.type, "#0072B2"))
    else:
        orb = pm10_orbits(model, m_max=m)
        phases = [phase] if phase else ["out", "in"]
        for ph in phases:
            k = 0 if ph == "in" else 1
            if not bool(orb.exists[m - 1, k]):
                continue
            s = pm10_initial_state(model, m, ph)
            stable = bool(orb.stable[m - 1, k])
            admissible = bool(orb.admissible[m - 1, k])
            res = simulate(model, initial={"phi": s["phi"], "psi": s["psi"], "z": s["z"]},
                           tau0=s["tau"], **kw)
            what = ("stable" if stable and admissible else "inadmissible" if not admissible
                    else "unstable")
            colour, style = ("#999999", "-") if what == "stable" else UNSTABLE_STYLE[ph]
            runs.append(SeriesRun(
                res.series.tau, res.series.phi, f"P({m},1,0) {PHASE_TEXT[ph]} ({what})",
                res.attractor.type, colour, 2.6 if what == "stable" else 1.2, style))
        if not runs:
            # a figure is still useful: say so, and show where the permanent-contact start goes
            which = f"P({m},1,0) {PHASE_TEXT[phase]}" if phase else f"P({m},1,0)"
            res = simulate(model, initial="plc", **kw)
            runs.append(SeriesRun(res.series.tau, res.series.phi,
                                  f"no {which} orbit exists ((18)); "
                                  + _plc_start_label(model)[0].lower() + _plc_start_label(model)[1:],
                                  res.attractor.type, "#0072B2"))
    title = "; ".join(dict.fromkeys(notes))
    return SeriesData(runs, float(model.beta), stiffness, title)


@dataclass(frozen=True)
class BasinData:
    """Basin map: initial Phi [rad] (n_phi,), Psi [rad/rev] (n_psi,), attractor type per start
    (n_psi, n_phi), counts per type, basin stability (share ending silent), beta [rad], and
    the revolutions each start could run (its budget) [rev]."""

    phi: np.ndarray
    psi: np.ndarray
    types: np.ndarray
    counts: dict
    basin_stability: float
    beta: float
    stiffness: str = "impact"
    revolutions: int | None = None


def basin_data(model, n_phi=24, n_psi=24, periods=20, transient_periods=200,
               wall_seconds: float = 600.0, stiffness: str = "impact",
               workers: int = 1) -> BasinData:
    """Basins of attraction of the impacting (or finite-stiffness) model from
    solver.simulate.basins, each start run until identified within periods +
    transient_periods revolutions (beyond ``wall_seconds``
    :class:`solver.simulate.WallClockExceeded` is raised)."""
    from solver.simulate import basins

    b = basins(model, n_phi=n_phi, n_psi=n_psi, periods=periods,
               transient_periods=transient_periods, wall_seconds=wall_seconds,
               stiffness=stiffness, workers=workers)
    return BasinData(np.asarray(b.phi), np.asarray(b.psi), np.asarray(b.types).astype(str),
                     dict(b.counts), float(b.basin_stability), float(model.beta), stiffness,
                     int(periods + transient_periods))


def basin_data_from_job(spec: dict, rows: list[dict]) -> BasinData:
    """The basin map of a finished basins job (POST /v1/jobs): its stored spec and its result
    rows (one per initial Psi, in order). A row that failed counts its starts as ``failed``."""
    n_phi = int(spec["n_phi"])
    lo, hi = spec["phi_range"]
    phi = np.linspace(float(lo), float(hi), n_phi)
    psi = np.array([float(r["psi"]) for r in rows])
    types = np.array([r["types"] if "types" in r else ["failed"] * n_phi for r in rows],
                     dtype=object).astype(str).reshape(len(rows), n_phi)
    labels, counts = np.unique(types, return_counts=True)
    return BasinData(phi, psi, types, {str(k): int(v) for k, v in zip(labels, counts)},
                     float(np.mean(types == "PLC")), float(spec["model_used"]["beta"]),
                     spec.get("stiffness", "impact"),
                     int(spec["periods"]) + int(spec["transient_periods"]))


# ---------------------------------------------------------------------------------------------
# Figures (matplotlib only)


@dataclass
class Rendered:
    """A figure and the pump's point(s) in data coordinates, per axes."""

    figure: Figure
    points: list = field(default_factory=list)   # [(axes, x, y)]


def _figure(width_px: int, aspect: float) -> Figure:
    dpi = 100
    fig = Figure(figsize=(width_px / dpi, width_px * aspect / dpi), dpi=dpi,
                 layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _log_fill(ax, x, y, mask, colour, alpha, hatch=None):
    """Shade the True cells of ``mask`` (shape (len(y), len(x))) on log axes."""
    if not np.any(mask):
        return
    ax.contourf(x, y, mask.astype(float), levels=[0.5, 1.5], colors=[colour], alpha=alpha,
                hatches=[hatch])


def existence_figure(data: ExistenceData, width_px: int = 800) -> Rendered:
    """The paper's Figure 4: epsilon against delta on log axes, one panel per period m."""
    n = len(data.ms)
    fig = _figure(width_px, 0.62 if n == 1 else 0.56 if n == 2 else 0.45)
    axes = fig.subplots(1, n, sharey=True, squeeze=False)[0]
    d, e = data.delta, data.epsilon
    dd, ee = np.meshgrid(d, e)
    rendered = Rendered(fig)
    for ax, m in zip(axes, data.ms):
        _log_fill(ax, d, e, ee < data.eps_crit[None, :], C_PLC, 0.30)
        _log_fill(ax, d, e, data.adm_out[m], C_OUT, 0.40)
        _log_fill(ax, d, e, data.adm_in[m], C_IN, 0.45, hatch="//")
        ax.plot(d, data.eps_crit, color="#0072B2", lw=2.0)
        ax.plot(d, data.exist_bound[m], color=C_EXIST, lw=1.8)
        ax.plot(d, data.eq22[m], color=C_IN, lw=1.6, ls="--")
        ax.plot(d, data.eq23[m], color=C_OUT, lw=1.6, ls="--")
        if m % 2 == 0 and d[0] < data.delta_eq22_23[m] < d[-1]:
            ax.axvline(data.delta_eq22_23[m], color=C_BETA, lw=1.4, ls="--")
        px, py = data.point
        py_plot = py if py > 0 else e[0]
        ax.plot([px], [py_plot], marker="*" if py > 0 else "v", ms=16, color=C_PUMP,
                mec="white", mew=1.0, ls="none", zorder=10)
        rendered.points.append((ax, px, py_plot))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(d[0], d[-1])
        ax.set_ylim(e[0], e[-1])
        ax.minorticks_off()  # 10 decades of minor ticks cost more to lay out than they help
        ax.set_xlabel(r"damping $\delta$ [-]")
        ax.set_title(f"P({m},1,0), m {'odd' if m % 2 else 'even'}")
        ax.grid(True, which="major", alpha=0.3)
    axes[0].set_ylabel(r"eccentricity $\varepsilon$ [rad]")
    handles = [
        Patch(facecolor=C_PLC, alpha=0.45, label=r"silent state exists ($\varepsilon<\varepsilon_{crit}$)"),
        Patch(facecolor=C_IN, alpha=0.55, hatch="//", label="in phase admissible (exact)"),
        Patch(facecolor=C_OUT, alpha=0.5, label="out of phase admissible (exact)"),
        Line2D([], [], color="#0072B2", lw=2, label=r"PLC bound $\varepsilon_{crit}(\delta)$"),
        Line2D([], [], color=C_EXIST, lw=1.8, label="P(m,1,0) existence, (18)"),
        Line2D([], [], color=C_IN, lw=1.6, ls="--", label="(22) in phase"),
        Line2D([], [], color=C_OUT, lw=1.6, ls="--", label="(23) out of phase"),
        Line2D([], [], color=C_BETA, lw=1.4, ls="--", label="(22)-(23), m even"),
        Line2D([], [], color=C_PUMP, marker="*", ms=12, ls="none", label="this pump"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncol=3, fontsize="small")
    fig.suptitle(rf"Existence diagram: $\beta$ = {data.beta:.3g} rad, $\eta$ = {data.eta:.3g}, "
                 rf"$\zeta$ = {data.zeta:.3g}, $\kappa$ = {data.kappa:.3g}", fontsize="medium")
    return rendered


def _plc_start_label(model) -> str:
    """Truthful name of the permanent-contact start: the silent state only where it exists."""
    from solver.plc import analyse_plc

    with np.errstate(all="ignore"):
        silent = bool(np.all(analyse_plc(model).silent))
    return ("From the silent (PLC) state" if silent else
            "From the permanent-contact steady state (no silent state: it separates)")


def series_figure(data: SeriesData, width_px: int = 800) -> Rendered:
    """The paper's Figure 5: Phi against tau with the +-beta freeplay boundaries."""
    fig = _figure(width_px, 0.5)
    ax = fig.subplots()
    for run in data.runs:
        ax.plot(run.tau, run.phi, color=run.colour, lw=run.width, ls=run.style,
                label=f"{run.label} -> {run.attractor}")
    for s in (1, -1):
        ax.axhline(s * data.beta, color=C_BETA, lw=1.2, ls="--")
    ax.plot([], [], color=C_BETA, lw=1.2, ls="--", label=r"$\pm\beta$ (freeplay band)")
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
    ax.set_xlabel(r"time $\tau$ [rev]")
    ax.set_ylabel(r"relative angle $\Phi$ [rad]")
    ax.set_title(f"Time series ({data.stiffness} stiffness model)"
                 + (f"\n{data.title}" if data.title else ""), fontsize="medium")
    ax.legend(loc="best", fontsize="small")
    ax.grid(True, alpha=0.3)
    return Rendered(fig)


#: classes that are no attractor of their own: grey, after the attractors
_UNIDENTIFIED = {"other": "#BBBBBB", "unsettled": "#DDDDDD", "failed": "#FFFFFF"}


def _type_order(t: str) -> tuple:
    return (0,) if t == "PLC" else (2, t) if t in _UNIDENTIFIED else (1, t)


BASIN_COLOURS = ["#56B4E9", "#E69F00", "#009E73", "#CC79A7", "#F0E442", "#0072B2", "#D55E00",
                 "#999999", "#000000"]


def _basin_colours(kinds: list) -> list:
    """PLC sky blue, unidentified classes grey or white, and each periodic attractor its own
    colour: the other Okabe-Ito colours without grey, then tab20 without its greys and its
    PLC-like blues (22 in all before any repeats; a repeat never takes PLC's colour)."""
    import matplotlib as mpl

    tab = [mpl.colors.to_hex(c) for c in mpl.colormaps["tab20"].colors]
    rattle = ([c for c in BASIN_COLOURS[1:] if c != "#999999"]
              + [c for c in tab if c not in ("#7f7f7f", "#c7c7c7", "#aec7e8", "#9edae5", "#1f77b4")])
    out, k = [], 0
    for kind in kinds:
        if kind == "PLC":
            out.append(BASIN_COLOURS[0])
        elif kind in _UNIDENTIFIED:
            out.append(_UNIDENTIFIED[kind])
        else:
            out.append(rattle[k % len(rattle)])
            k += 1
    return out


def basin_figure(data: BasinData, width_px: int = 800) -> Rendered:
    """Basin-of-attraction map over initial (Phi, Psi), one colour per attractor."""
    fig = _figure(width_px, 0.62)
    ax = fig.subplots()
    kinds = sorted(set(data.types.ravel().tolist()), key=_type_order)
    colours = _basin_colours(kinds)
    codes = np.vectorize({k: i for i, k in enumerate(kinds)}.get)(data.types)
    ax.pcolormesh(data.phi, data.psi, codes, cmap=ListedColormap(colours), vmin=-0.5,
                  vmax=len(kinds) - 0.5, shading="nearest")
    for s in (1, -1):
        ax.axvline(s * data.beta, color="k", lw=1.2, ls="--")
    within = f" after {data.revolutions} rev" if data.revolutions else ""
    handles = [Patch(facecolor=c, edgecolor="#888888" if k in _UNIDENTIFIED else c,
                     label=f"{k}{within if k == 'unsettled' else ''}: "
                           f"{data.counts.get(k, 0)} starts")
               for k, c in zip(kinds, colours)]
    handles.append(Line2D([], [], color="k", lw=1.2, ls="--", label=r"$\pm\beta$"))
    fig.legend(handles=handles, loc="outside right upper", fontsize="small")
    ax.ticklabel_format(style="sci", scilimits=(-2, 3))
    ax.set_xlabel(r"initial relative angle $\Phi_0$ [rad]")
    ax.set_ylabel(r"initial relative velocity $\Psi_0$ [rad/rev]")
    which = "impacting model" if data.stiffness == "impact" else "finite-stiffness model"
    ax.set_title(f"Basins of attraction ({which}); silent share "
                 f"{data.basin_stability:.0%}", fontsize="medium")
    return Rendered(fig)


@dataclass(frozen=True)
class SweepData:
    """A sweep to draw: on a full grid ``z`` has shape (len(y), len(x)); otherwise (scattered
    points) x, y, z are equal-length 1-d arrays and ``grid`` is False."""

    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    grid: bool
    x_label: str
    y_label: str
    z_label: str
    log_x: bool = False
    log_y: bool = False
    log_z: bool = False
    contours: tuple = ()
    point: tuple | None = None
    title: str = ""


def sweep_data(points: np.ndarray, x_label: str, y_label: str, z_label: str, log_x=False,
               log_y=False, log_z=False, contours=(), point=None, title="") -> SweepData:
    """Arrange (x, y, z) rows (z NaN for a failed point) as a grid when every x meets every y
    exactly once, else keep them scattered. Points off a log axis (below LOG_FLOOR, e.g. <= 0)
    are left out."""
    pts = np.asarray(points, float).reshape(-1, 3)
    keep = np.all(np.isfinite(pts[:, :2]), axis=1)
    if log_x:
        keep &= pts[:, 0] >= LOG_FLOOR
    if log_y:
        keep &= pts[:, 1] >= LOG_FLOOR
    pts = pts[keep]
    xs, xi = np.unique(pts[:, 0], return_inverse=True)
    ys, yi = np.unique(pts[:, 1], return_inverse=True)
    cells = yi * len(xs) + xi
    if len(pts) == len(xs) * len(ys) and len(np.unique(cells)) == len(pts) and len(pts) > 0:
        z = np.full(len(xs) * len(ys), np.nan)
        z[cells] = pts[:, 2]
        return SweepData(xs, ys, z.reshape(len(ys), len(xs)), True, x_label, y_label, z_label,
                         log_x, log_y, log_z, tuple(contours), point, title)
    return SweepData(pts[:, 0], pts[:, 1], pts[:, 2], False, x_label, y_label, z_label, log_x,
                     log_y, log_z, (), point, title)


#: Sweep points beyond which the cells or markers are drawn as one embedded image in an SVG.
RASTER_ABOVE = 2000
#: Largest |value| of a sweep plot (the request schema's bound): ranges and differences of
#: values stay finite (at 1e308 the colour scale and axis limits overflowed)
SWEEP_LIMIT = 1e150
#: Smallest value on a logarithmic sweep axis or colour scale; smaller ones (subnormal numbers
#: overflowed matplotlib's log tick locator) are left out like values <= 0
LOG_FLOOR = 1e-150


def sweep_figure(data: SweepData, width_px: int = 800) -> Rendered:
    """Heat map of a sweep with a colour bar, optional contour lines and a marked point."""
    from matplotlib.colors import LogNorm, Normalize

    fig = _figure(width_px, 0.62)
    ax = fig.subplots()
    z = np.ma.masked_invalid(np.asarray(data.z, float))
    if data.log_z:
        z = np.ma.masked_less(z, LOG_FLOOR)
    norm = None
    if z.count():
        lo, hi = float(z.min()), float(z.max())
        if lo == hi:  # one value: a colour bar around it
            lo, hi = (lo / 2, hi * 2) if data.log_z else (lo - 0.5 * abs(lo) - 1e-300,
                                                          hi + 0.5 * abs(hi) + 1e-300)
        norm = LogNorm(lo, hi) if data.log_z else Normalize(lo, hi)
    # in an SVG, thousands of cells or markers as vector paths took seconds and tens of MB:
    # beyond RASTER_ABOVE they are embedded as one image (a PNG is pixels anyway)
    raster = int(np.size(z)) > RASTER_ABOVE
    if data.grid:
        mesh = ax.pcolormesh(data.x, data.y, z, shading="nearest", cmap="viridis", norm=norm,
                             rasterized=raster)
    else:
        mesh = ax.scatter(np.asarray(data.x)[~np.ma.getmaskarray(z)],
                          np.asarray(data.y)[~np.ma.getmaskarray(z)], c=z.compressed(), s=60,
                          cmap="viridis", norm=norm, edgecolors="none", rasterized=raster)
    # user text is drawn literally: "$" would start mathtext, and a malformed one broke the draw
    fig.colorbar(mesh, ax=ax).set_label(data.z_label, parse_math=False)
    handles = []
    if data.grid and data.contours and z.count() > 3 and len(data.x) > 1 and len(data.y) > 1:
        levels = sorted({c for c in data.contours if np.isfinite(c)})
        levels = [c for c in levels if float(z.min()) < c < float(z.max())]
        if levels:
            cs = ax.contour(data.x, data.y, z, levels=levels, colors="white", linewidths=1.6)
            ax.clabel(cs, fontsize="small")
            handles.append(Line2D([], [], color="white", lw=1.6, label=f"{data.z_label} = "
                                  + ", ".join(f"{c:g}" for c in levels)))
    rendered = Rendered(fig)
    px, py = data.point if data.point is not None else (np.nan, np.nan)
    if np.isfinite(px) and np.isfinite(py) and (px > 0 or not data.log_x) \
            and (py > 0 or not data.log_y):
        ax.plot([px], [py], marker="*", ms=16, color=C_PUMP, mec="white", ls="none", zorder=10)
        handles.append(Line2D([], [], color=C_PUMP, marker="*", ms=12, ls="none",
                              label="this pump"))
        rendered.points.append((ax, px, py))
    if data.log_x and len(data.x):
        ax.set_xscale("log")
    if data.log_y and len(data.y):
        ax.set_yscale("log")
    if handles:
        leg = ax.legend(handles=handles, loc="upper right", fontsize="small")
        leg.get_frame().set_facecolor("#cccccc")
        for text in leg.get_texts():
            text.set_parse_math(False)
    ax.set_xlabel(data.x_label, parse_math=False)
    ax.set_ylabel(data.y_label, parse_math=False)
    if data.title:
        ax.set_title(data.title, fontsize="medium", parse_math=False)
    return rendered


# ---------------------------------------------------------------------------------------------
# Output


def point_fractions(rendered: Rendered) -> list[tuple[float, float]]:
    """Pump point(s) as (x, y) fractions of the image width and height from the top-left."""
    fig = rendered.figure
    fig.canvas.draw()
    w, h = fig.canvas.get_width_height()
    out = []
    for ax, x, y in rendered.points:
        px, py = ax.transData.transform((x, y))
        out.append((float(px) / w, 1.0 - float(py) / h))
    return out


def render(rendered: Rendered, fmt: str = "png") -> tuple[bytes, list[tuple[float, float]]]:
    """Image bytes (png or svg) and the pump point fractions (see :func:`point_fractions`).

    The layout is fixed first (draw), the point located, then the same figure saved without
    re-layout, so the reported position is where the marker is in the image. A PNG is that
    drawn canvas itself, encoded once (a second draw by savefig cost a third of a figure's time);
    an SVG is drawn again by the SVG backend."""
    pts = point_fractions(rendered)
    fig = rendered.figure
    fig.set_layout_engine("none")
    buf = io.BytesIO()
    if fmt == "png":
        from PIL import Image

        Image.fromarray(np.asarray(fig.canvas.buffer_rgba())).save(buf, format="png")
    else:
        fig.savefig(buf, format=fmt, dpi=fig.dpi, metadata={"Date": None})
    return buf.getvalue(), pts
