"""Basins of attraction over a grid of initial (Phi, Psi), either model (see the notes on chaotic
transients in :mod:`solver.simulate`)."""

from __future__ import annotations

import math
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from ..errors import DomainError
from .finite import basin_start, kernel_inputs
from .impact import integrate_impact, stuck_for_ever
from .system import TWO_PI, ShaftSystem
from .run import (CAPS, SETTLE_FRACTION, UNSETTLED, _check_common, _finite_impacts, _int_in,
                  classify_impacts)

#: How basins() uses workers > 1: "threads" (numba prange over the starts in this process) or
#: "processes" (interleaved parts of the grid in a process pool).
BASIN_PARALLEL = "threads"


@dataclass(frozen=True)
class BasinResult:
    """Basins of attraction of one design over a grid of initial (Phi, Psi).

    Attributes
    ----------
    phi : grid of initial Phi [rad], shape (n_phi,)
    psi : grid of initial Psi [rad/rev], shape (n_psi,)
    types : attractor type of each start, shape (n_psi, n_phi) (str): "PLC", "P(m,n+,n-)" or
        "unsettled" (not identified within the start's revolutions)
    basin_stability : fraction of starts ending silent (type "PLC") [-]
    counts : number of starts per attractor type
    max_impact_velocity : per start [rad/rev], shape (n_psi, n_phi)
    chatter : per start, the chatter cap was hit, shape (n_psi, n_phi)
    identified_at : per start, the time [rev] by which its attractor was identified (PLC: the
        time from which it provably stays in contact; a periodic orbit: when its impacts had
        converged, or the end of its budget if they recurred only there); NaN for unsettled
    """

    phi: np.ndarray
    psi: np.ndarray
    types: np.ndarray
    basin_stability: float
    counts: dict
    max_impact_velocity: np.ndarray
    chatter: np.ndarray
    identified_at: np.ndarray


def _label(per) -> str:
    return UNSETTLED if per is None else f"P({per[0]},{per[1]},{per[2]})"


def _basin_chunk(args):
    sys, phis, psis, z, tau0, t_stat, t_end, r, stick_velocity, chatter_cap, tol, wall, threads = args
    # identified starts retire early: a converged periodic orbit (simulate_impact._retire_settled)
    # or a start stuck at +beta for ever (the kernel's stuck-force test)
    run = integrate_impact(sys, tau0, phis, psis, np.full(phis.shape, z), 0, t_end, t_stat,
                           restitution=r, stick_velocity=stick_velocity, chatter_cap=chatter_cap,
                           ring=64, wall_seconds=wall, settle_tol=SETTLE_FRACTION * tol,
                           m_max=CAPS["m_max"], threads=threads)
    window = t_end - t_stat
    types = np.empty(phis.size, object)
    at = np.full(phis.size, np.nan)
    vmax = np.where(run.settled > 0, np.max(run.ring_v, axis=1), run.v_max)
    # PLC is proven, never inferred from a quiet window: stuck at +beta with a stuck force that
    # keeps its sign for ever (impact.stuck_for_ever)
    plc = stuck_for_ever(sys, run.final_mode, run.end_time, run.final_state[:, 2]) & ~run.chatter
    for i in range(phis.size):
        if plc[i]:
            types[i], at[i] = "PLC", run.stuck_since[i]
            continue
        if run.chatter[i]:
            types[i] = UNSETTLED
            continue
        rt = run.ring_t[i]
        settled = run.settled[i] > 0
        # a settled start is classified on its converged orbit, wherever it retired; any other
        # on the impacts of the last `periods` revolutions of its budget
        keep = np.isfinite(rt) & ((rt >= t_stat) | settled)
        per = classify_impacts(rt[keep], run.ring_face[i][keep], run.ring_v[i][keep], window, tol)
        types[i] = _label(per)
        if per is not None:
            at[i] = run.end_time[i] if settled else t_end
    return types, vmax, run.chatter, at


def _basin_chunk_finite(args):
    """Finite-stiffness basin starts, one compiled run each (simulate_finite.basin_start)."""
    sys, kin, phis, psis, z, tau0, t_stat, t_end, tol, deadline, wall = args
    window = t_end - t_stat
    types = np.empty(phis.size, object)
    vmax = np.zeros(phis.size)
    at = np.full(phis.size, np.nan)
    for i in range(phis.size):
        ct, cr, sp, reg0, settled, t_now, silent, _ = basin_start(
            sys, kin, tau0, (phis[i], psis[i], z), t_end, SETTLE_FRACTION * tol, CAPS["m_max"],
            deadline, wall, max_changes=2 * CAPS["impacts"])
        if silent:
            # proven: in contact and provably never losing it (finite.silent_for_ever)
            types[i], at[i] = "PLC", t_now
            continue
        if settled:
            # classified on its converged orbit (its last impacts), wherever it stopped
            entry = (cr != 0) & (np.concatenate(([reg0], cr[:-1])) == 0)
            t, face, v = ct[entry][-64:], cr[entry][-64:], sp[entry][-64:]
        else:
            t, face, v, _ = _finite_impacts(ct, cr, sp, reg0, t_stat)
        per = classify_impacts(t, face, v, window, tol, CAPS["m_max"])
        vmax[i] = float(np.max(v)) if v.size else 0.0
        types[i] = _label(per)
        if per is not None:
            at[i] = t_now
    return types, vmax, np.zeros(phis.size, bool), at


def check_basin_size(sys: ShaftSystem, n_phi: int, n_psi: int, revs: int, stiffness: str) -> None:
    """The size caps of a basin map (grid, revolutions, work, and for the finite model its mesh
    cycles); raises DomainError naming the first one exceeded. Called by :func:`basins` and by
    the job planner before any start runs."""
    if n_phi * n_psi > CAPS["grid"]:
        raise DomainError("n_phi * n_psi", n_phi * n_psi, f"grid must hold <= {CAPS['grid']} starts")
    if revs > CAPS["basin_revolutions"]:
        raise DomainError("periods", revs, f"periods + transient_periods must be <= {CAPS['basin_revolutions']}")
    if n_phi * n_psi * revs > CAPS["basin_work"]:
        raise DomainError("n_phi * n_psi * revolutions", n_phi * n_psi * revs,
                          f"must be <= {CAPS['basin_work']:.0e}")
    if stiffness == "finite":
        cycles = n_phi * n_psi * revs * sys.contact_frequency / TWO_PI
        if cycles > CAPS["basin_contact_cycles"]:
            raise DomainError("n_phi * n_psi * revolutions", n_phi * n_psi * revs,
                              f"starts x revolutions x mesh cycles per revolution ({cycles:.3g}) "
                              f"must be <= {CAPS['basin_contact_cycles']:.0e} (finite model)")


def basins(model, phi_range=None, psi_range=None, n_phi: int = 100, n_psi: int = 100,
           periods: int = 100, transient_periods: int = 1900, z: float = 4 * np.pi,
           restitution: float = 1.0, gamma: float = 0.0, n: int = 1, xi: float = 0.0,
           tau0: float = 0.0, period_tol: float = 1e-6, stick_velocity: float | None = None,
           chatter_cap: int = 200, workers: int = 1, wall_seconds: float = 600.0,
           stiffness: str = "impact") -> BasinResult:
    """Classify the attractor from a grid of initial (Phi, Psi) at tau0 (impacting model, or
    with ``stiffness="finite"`` the finite-stiffness model).

    Each start runs until its attractor is identified, for at most ``transient_periods +
    periods`` revolutions (its budget; in revolutions, not seconds, so that the map is
    deterministic): a start whose impact sequence has converged (repeats over three periods to
    0.1 period_tol) retires at once with that orbit's class; a start proven silent for ever
    retires as ``"PLC"`` (impacting model: stuck at +beta with a stuck force that can no longer
    change sign, :func:`solver.simulate.impact.stuck_for_ever`); a start that reaches the end of
    its budget is ``"P(m,n+,n-)"`` if its impacts in the last ``periods`` revolutions recur to
    period_tol (:func:`classify_impacts`), else ``"unsettled"``. ``identified_at`` says when each
    start was identified: a map whose identified_at approaches the budget needs a larger one.

    Every start runs the compiled event loop of :func:`solver.simulate.impact.integrate_impact`;
    ``workers`` > 1 shares the starts among that many threads (numba ``prange``, the default
    ``BASIN_PARALLEL = "threads"``) or, with ``BASIN_PARALLEL = "processes"``, among that many
    processes (interleaved parts of the grid).

    ``stiffness="finite"``: every start is a compiled finite-model run
    (:func:`solver.simulate.finite.basin_start`, classified as :func:`simulate` classifies a
    finite run; impacts are entries into contact from freeplay), retiring early once its impacts
    have settled as above or once an X-drives-Y contact provably never ends (the certificate of
    :func:`solver.simulate.finite.silent_for_ever`: the only way to ``"PLC"``); ``workers`` > 1
    shares the starts among threads (the compiled loop releases the GIL). ``restitution``,
    ``stick_velocity`` and ``chatter_cap`` belong to the impacting model and are ignored;
    ``chatter`` is all False. Its work is capped in starts x revolutions x mesh cycles per
    revolution (``CAPS["basin_contact_cycles"]``).

    Parameters
    ----------
    model : Model, Design, dict or ShaftSystem (scalar)
    phi_range : (lo, hi) of initial Phi [rad], within [-beta, beta]; default (-beta, beta)
    psi_range : (lo, hi) of initial Psi [rad/rev]; default +-4 x the P(1,1,0) impact velocity
    n_phi, n_psi : grid size (n_phi n_psi <= 40000)
    periods, transient_periods : their sum is each start's budget [rev]; the last ``periods``
        revolutions of the budget are the window of the final periodicity test
    z : initial Z = theta_X' + theta_Y' [rad/rev] of every start
    workers : threads or processes (1 or 2 on this machine)
    stiffness : "impact" (default) or "finite"

    Returns
    -------
    BasinResult
    """
    sys = model if isinstance(model, ShaftSystem) else ShaftSystem.from_model(model, gamma, n, xi)
    periods, transient_periods, r, wall = _check_common(sys, stiffness, periods, transient_periods,
                                                        restitution, wall_seconds)
    n_phi = _int_in("n_phi", n_phi, 1, CAPS["grid"])
    n_psi = _int_in("n_psi", n_psi, 1, CAPS["grid"])
    check_basin_size(sys, n_phi, n_psi, periods + transient_periods, stiffness)
    workers = _int_in("workers", workers, 1, 8)
    phi_range = (-sys.beta, sys.beta) if phi_range is None else tuple(map(float, phi_range))
    vr = sys.reference_velocity
    psi_range = (-4 * vr, 4 * vr) if psi_range is None else tuple(map(float, psi_range))
    if not (-sys.beta <= phi_range[0] <= phi_range[1] <= sys.beta):
        raise DomainError("phi_range", phi_range, f"must be an ordered pair within [-beta, beta] = +-{sys.beta:g}")
    if not (math.isfinite(psi_range[0]) and math.isfinite(psi_range[1]) and psi_range[0] <= psi_range[1]):
        raise DomainError("psi_range", psi_range, "must be an ordered pair of finite numbers")
    phi = np.linspace(*phi_range, n_phi)
    psi = np.linspace(*psi_range, n_psi)
    pp, ss = np.meshgrid(phi, psi)
    flat_phi, flat_psi = pp.ravel(), ss.ravel()
    t_stat = tau0 + transient_periods
    t_end = t_stat + periods
    n_all = flat_phi.size
    if stiffness == "finite":
        outs, parts = _basins_finite(sys, flat_phi, flat_psi, float(z), float(tau0), t_stat, t_end,
                                     period_tol, wall, workers)
        return _basin_result(phi, psi, n_phi, n_psi, parts, outs)
    by_threads = workers > 1 and BASIN_PARALLEL == "threads"
    # interleaved parts: neighbouring starts tend to cost alike
    parts = [np.arange(n_all)] if workers == 1 or by_threads else \
        [np.arange(k, n_all, workers) for k in range(workers)]
    jobs = [(sys, flat_phi[p], flat_psi[p], float(z), float(tau0), t_stat, t_end, r, stick_velocity,
             chatter_cap, period_tol, wall, workers if by_threads else 1) for p in parts]
    if len(jobs) == 1:
        outs = [_basin_chunk(jobs[0])]
    else:
        with ProcessPoolExecutor(max_workers=workers) as pool:
            outs = list(pool.map(_basin_chunk, jobs))
    return _basin_result(phi, psi, n_phi, n_psi, parts, outs)


def _basins_finite(sys, flat_phi, flat_psi, z, tau0, t_stat, t_end, tol, wall, workers):
    """Finite-model starts in ``workers`` interleaved parts, on threads (the compiled loop
    releases the GIL)."""
    kin = kernel_inputs(sys)
    deadline = time.monotonic() + wall
    n_all = flat_phi.size
    parts = [np.arange(k, n_all, workers) for k in range(workers)]
    jobs = [(sys, kin, flat_phi[p], flat_psi[p], z, tau0, t_stat, t_end, tol, deadline, wall)
            for p in parts]
    if workers == 1:
        return [_basin_chunk_finite(jobs[0])], parts
    with ThreadPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(_basin_chunk_finite, jobs)), parts


def _basin_result(phi, psi, n_phi, n_psi, parts, outs):
    n_all = n_phi * n_psi
    types, vmax, chat, at = (np.empty(n_all, object), np.empty(n_all), np.empty(n_all, bool),
                             np.empty(n_all))
    for p, o in zip(parts, outs):
        types[p], vmax[p], chat[p], at[p] = o
    types, vmax, chat, at = (a.reshape(n_psi, n_phi) for a in (types, vmax, chat, at))
    labels, counts = np.unique(types.astype(str), return_counts=True)
    return BasinResult(phi, psi, types, float(np.mean(types == "PLC")),
                       {str(k): int(v) for k, v in zip(labels, counts)}, vmax, chat, at)
