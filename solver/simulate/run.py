"""One simulation run: initial states, the run itself, and the classification of its attractor
(the package overview, with the findings, is in :mod:`solver.simulate`)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import DomainError
from ..model import Model
from .finite import FiniteRun, WallClockExceeded, integrate_finite, kernel_inputs, silent_for_ever
from .impact import STUCK_PLUS, _Coefs, integrate_impact, stuck_for_ever
from .system import TWO_PI, ContactRegime, ShaftSystem

__all__ = ["simulate", "SimulationResult", "Attractor", "Series",
           "classify_impacts", "initial_state", "WallClockExceeded", "CAPS", "UNSETTLED"]

#: Attractor type of a motion not identified (neither proven PLC nor periodic with m <= m_max
#: to tolerance) within its revolutions: a transient still running, or a motion that does not
#: repeat (chaotic or quasi-periodic), which no finite run can tell apart without a proof. It
#: replaces the earlier ``"other"``, which is no longer produced.
UNSETTLED = "unsettled"

#: A basin start retires early once its impacts repeat to this fraction of period_tol.
SETTLE_FRACTION = 1e-1

#: Input caps (every request beyond them is a DomainError).
CAPS = {
    "revolutions": 100_000,          # transient_periods + periods
    "contact_cycles": 50_000_000,    # revolutions x mesh cycles per revolution (finite model)
    "points": 100_000,
    "grid": 40_000,                  # n_phi x n_psi
    "basin_revolutions": 20_000,     # revolutions per start at most (its budget)
    "basin_work": 400_000_000,       # starts x revolutions (200 x 200 starts x 10^4 rev)
    "basin_contact_cycles": 4e9,     # starts x revolutions x mesh cycles per revolution (finite)
    "impacts": 1_000_000,            # recorded impacts of one simulation
    "wall_seconds": 3600.0,
    "m_max": 8,
}


@dataclass(frozen=True)
class Attractor:
    """Classification and statistics of the motion in the statistics window.

    Attributes
    ----------
    type : "PLC" (proven: the start provably never loses contact again), "P(m,n+,n-)"
        (impacts recur with period m to tolerance) or "unsettled" (neither, see UNSETTLED)
    m : period [revolutions] (None for PLC and unsettled)
    impacts_per_period_plus, impacts_per_period_minus : impacts per period on +beta / -beta
    impacts_per_revolution : all impacts in the window / window length [1/rev]
    max_impact_velocity, rms_impact_velocity : impact speeds |Psi| [rad/rev] (0 without impacts)
    fraction_out_of_contact : share of the window spent in freeplay [-]
    energy_dissipated_per_revolution : kinetic energy lost in impacts per revolution
        [Ibar rad^2 / T_p^2] (impacting model; None for the finite model, whose losses are
        the continuous viscous ones)
    chatter : impacts accumulated beyond the chatter cap with the teeth pulling apart (run stopped)
    """

    type: str
    m: int | None
    impacts_per_period_plus: int
    impacts_per_period_minus: int
    impacts_per_revolution: float
    max_impact_velocity: float
    rms_impact_velocity: float
    fraction_out_of_contact: float
    energy_dissipated_per_revolution: float | None
    chatter: bool = False


@dataclass(frozen=True)
class Series:
    """The motion sampled at equally spaced times over the statistics window.

    Attributes
    ----------
    tau : times [rev]; phi : Phi [rad]; psi : Psi = Phi' [rad/rev]; z : Z = theta_X' + theta_Y'
    [rad/rev]; regime : +1 X drives Y (or stuck at +beta), 0 freeplay, -1 Y drives X
    """

    tau: np.ndarray
    phi: np.ndarray
    psi: np.ndarray
    z: np.ndarray
    regime: np.ndarray


@dataclass(frozen=True)
class SimulationResult:
    """Result of :func:`simulate`.

    Attributes
    ----------
    attractor : :class:`Attractor`
    series : :class:`Series`
    impact_times, impact_velocities, impact_faces : impacts in the statistics window
        (times [rev], speeds |Psi| [rad/rev], faces +1 / -1)
    stiffness, restitution : the model used
    initial : (tau0, Phi, Psi, Z) of the start
    final : (tau, Phi, Psi, Z) at the end
    window : (start, end) of the statistics window [rev]
    truncated : the run stopped early (chatter)
    model : the scalar non-dimensional system used (:class:`ShaftSystem`)
    """

    attractor: Attractor
    series: Series
    impact_times: np.ndarray
    impact_velocities: np.ndarray
    impact_faces: np.ndarray
    stiffness: str
    restitution: float
    initial: tuple
    final: tuple
    window: tuple
    truncated: bool
    model: ShaftSystem


def _int_in(name, value, lo, hi):
    if isinstance(value, bool) or not float(value).is_integer():
        raise DomainError(name, value, "must be an integer")
    value = int(value)
    if not lo <= value <= hi:
        raise DomainError(name, value, f"must lie in [{lo}, {hi}]")
    return value


def _check_common(sys, stiffness, periods, transient_periods, restitution, wall_seconds):
    if stiffness not in ("finite", "impact"):
        raise DomainError("stiffness", stiffness, 'must be "finite" or "impact"')
    periods = _int_in("periods", periods, 1, CAPS["revolutions"])
    transient_periods = _int_in("transient_periods", transient_periods, 0, CAPS["revolutions"])
    if periods + transient_periods > CAPS["revolutions"]:
        raise DomainError("periods", periods + transient_periods,
                          f"periods + transient_periods must be <= {CAPS['revolutions']}")
    if stiffness == "finite":
        cycles = (periods + transient_periods) * sys.contact_frequency / TWO_PI
        if cycles > CAPS["contact_cycles"]:
            raise DomainError("periods", periods + transient_periods,
                              f"revolutions x mesh cycles per revolution ({cycles:.3g}) must be "
                              f"<= {CAPS['contact_cycles']:.0e}")
    r = float(restitution)
    if not 0.0 < r <= 1.0:
        raise DomainError("restitution", restitution, "must lie in (0, 1]")
    w = float(wall_seconds)
    if not 0.0 < w <= CAPS["wall_seconds"]:
        raise DomainError("wall_seconds", wall_seconds, f"must lie in (0, {CAPS['wall_seconds']:g}]")
    return periods, transient_periods, r, w


def initial_state(sys: ShaftSystem, stiffness: str, initial, tau0: float = 0.0):
    """Initial (Phi, Psi, Z) and mode (0 flight / free, +1 stuck at +beta) of a start.

    ``"plc"``: the exact PLC steady state at tau0 (finite model: the linear contact solution,
    Phi = beta + mean_gap + Re{U e^{2 pi i tau}} of ``plc.py``; impacting model: its rigid limit,
    stuck at +beta with Z on the stuck steady state). A dict {"phi", "psi", "z"} (z defaults to
    4 pi, both shafts at one revolution per revolution) is used as given. A dict with "orbit"
    ("P(m,1,0)" with "m", "phase", or "P(1,1,1)" with "index") starts on that rattle orbit of
    :mod:`solver.orbits` (:func:`solver.orbits.orbit_start`).
    """
    if isinstance(initial, str):
        if initial != "plc":
            raise DomainError("initial", initial, 'must be "plc" or a dict with phi, psi, z')
        if stiffness == "finite":
            phi, u, v = ContactRegime(sys, 1).particular(tau0)
            return tuple(float(x) for x in sys.to_psiz(tau0, phi, u, v)), 0
        c = _Coefs(sys)
        z = c.zinf + np.real(c.Zh * np.exp(1j * TWO_PI * (tau0 % 1.0))) \
            + np.real(c.Zr * np.exp(1j * c.wn * (tau0 % 1.0)))
        return (sys.beta, 0.0, float(z)), STUCK_PLUS
    if isinstance(initial, dict) and "orbit" in initial:
        # a rattle orbit of the impacting model (solver.orbits), carried to an integer time
        from ..orbits import orbit_start
        model = Model(sys.delta, sys.kappa, sys.beta, sys.epsilon, sys.eta, sys.zeta)
        try:
            initial = orbit_start(model, **initial)
        except TypeError as exc:   # unknown keys
            raise DomainError("initial", initial, "orbit start takes orbit, m, phase, index") from exc
    if not isinstance(initial, dict) or not {"phi", "psi"} <= set(initial) \
            or not set(initial) <= {"phi", "psi", "z"}:
        raise DomainError("initial", initial, 'must be "plc" or a dict with phi, psi and optional z')
    vals = (float(initial["phi"]), float(initial["psi"]), float(initial.get("z", 4 * np.pi)))
    for name, val in zip(("phi", "psi", "z"), vals):
        if not math.isfinite(val):
            raise DomainError(f"initial.{name}", val, "must be a finite number")
    if stiffness == "impact" and abs(vals[0]) > sys.beta:
        raise DomainError("initial.phi", vals[0], f"impacting model needs |phi| <= beta = {sys.beta:g}")
    return vals, 0


def _recurs(t, face, v, m, tol, vs):
    """Impacts per period n if the record recurs with period m to tol (see classify_impacts).

    The period counted is (t_last - m + 10 tol, t_last], t_last the last impact: its own image
    one period back is then never counted with it, wherever the run ended.
    """
    n = int(np.count_nonzero(t > t[-1] - m + 10 * tol))
    if n == 0 or t.size < 2 * n:
        return None
    k = np.arange(t.size - (2 * n if t.size >= 3 * n else n), t.size)
    ok = (np.all(np.abs(t[k] - t[k - n] - m) < tol) and np.all(face[k] == face[k - n])
          and np.all(np.abs(v[k] - v[k - n]) < tol * vs))
    return n if ok else None


def classify_impacts(t, face, v, window: float, tol: float = 1e-6,
                     m_max: int = 8, spiral_factor: float = 1e3):
    """Smallest period m <= m_max of an impact sequence, and impacts per period on each face.

    The sequence is P(m, n+, n-) when, for the N impacts of the m revolutions up to the last
    impact and the N before them, each impact recurs m revolutions later (|t_k - t_{k-N} - m| < tol) on the same
    face with the same speed (|v_k - v_{k-N}| < tol max v); two periods of recurrences are
    required when the record holds them. A slow spiral onto a period-d orbit (complex
    multipliers near a root of unity) can recur after m = k d revolutions first: a divisor d of
    the m found that recurs to ``spiral_factor`` tol (at most 1e-2) is reported instead.
    Returns (m, n_plus, n_minus) or None.
    """
    t, face, v = np.asarray(t, float), np.asarray(face), np.asarray(v, float)
    if t.size == 0:
        return None
    vs = max(float(np.max(v)), 1e-300)
    for m in range(1, m_max + 1):
        if 2 * m > window + 1e-12:
            break
        if _recurs(t, face, v, m, tol, vs) is None:
            continue
        loose = min(spiral_factor * tol, 1e-2)
        for d in range(1, m + 1):
            if m % d == 0 and (d == m or _recurs(t, face, v, d, loose, vs) is not None):
                last = face[t > t[-1] - d + 10 * tol]
                return d, int(np.count_nonzero(last > 0)), int(np.count_nonzero(last < 0))
    return None


def _attractor(plc: bool, t, face, v, window, tol, out_frac, dissipated, chatter=False):
    n_imp = int(np.size(t))
    stats = dict(
        impacts_per_revolution=n_imp / window,
        max_impact_velocity=float(np.max(v)) if n_imp else 0.0,
        rms_impact_velocity=float(np.sqrt(np.mean(np.square(v)))) if n_imp else 0.0,
        fraction_out_of_contact=float(out_frac),
        energy_dissipated_per_revolution=None if dissipated is None else float(dissipated) / window,
        chatter=bool(chatter),
    )
    if plc and not chatter:
        return Attractor("PLC", None, 0, 0, **stats)
    per = None if chatter else classify_impacts(t, face, v, window, tol, CAPS["m_max"])
    if per is None:
        return Attractor(UNSETTLED, None, 0, 0, **stats)
    m, npl, nmi = per
    return Attractor(f"P({m},{npl},{nmi})", m, npl, nmi, **stats)


def simulate(model, stiffness: str = "finite", initial="plc", periods: int = 100,
             transient_periods: int = 0, points: int = 1000, restitution: float = 1.0,
             gamma: float = 0.0, n: int = 1, xi: float = 0.0, tau0: float = 0.0,
             period_tol: float = 1e-6, stick_velocity: float | None = None,
             chatter_cap: int = 200, wall_seconds: float = 60.0) -> SimulationResult:
    """Simulate one pump from one initial state and classify where it ends up.

    Parameters
    ----------
    model : Model, Design, dict, or :class:`ShaftSystem` (scalar)
    stiffness : "finite" (mesh stiffness kappa) or "impact" (kappa -> infinity, section 3)
    initial : "plc" (exact steady state, see :func:`initial_state`) or {"phi", "psi", "z"}
    periods : revolutions in the statistics window (1 .. 100000)
    transient_periods : revolutions discarded first
    points : samples of the returned series over the window (2 .. 100000)
    restitution : impact restitution r in (0, 1] (impacting model)
    gamma, n, xi : torque ripple gamma cos(2 pi n tau + xi) of (4)
    tau0 : start time [rev] (the eccentric phase at the start)
    period_tol : tolerance of the periodicity test [rev, and relative speed]
    stick_velocity, chatter_cap : sticking rules of the impacting model (:mod:`solver.simulate.impact`)
    wall_seconds : wall-clock budget; beyond it :class:`WallClockExceeded` is raised

    Returns
    -------
    SimulationResult
    """
    sys = model if isinstance(model, ShaftSystem) else ShaftSystem.from_model(model, gamma, n, xi)
    periods, transient_periods, r, wall = _check_common(sys, stiffness, periods, transient_periods,
                                                        restitution, wall_seconds)
    points = _int_in("points", points, 2, CAPS["points"])
    chatter_cap = _int_in("chatter_cap", chatter_cap, 2, 100_000)
    tau0 = float(tau0)
    if not math.isfinite(tau0):
        raise DomainError("tau0", tau0, "must be a finite number")
    if not 0 < float(period_tol) < 1:
        raise DomainError("period_tol", period_tol, "must lie in (0, 1)")
    state0, mode0 = initial_state(sys, stiffness, initial, tau0)
    t_stat = tau0 + transient_periods
    t_end = t_stat + periods
    probes = np.linspace(t_stat, t_end, points)
    if stiffness == "finite":
        run = integrate_finite(sys, tau0, state0, t_end, probes, max_changes=2 * CAPS["impacts"],
                               wall_seconds=wall)
        return _finite_result(sys, run, state0, tau0, t_stat, t_end, probes, period_tol)
    run = integrate_impact(sys, tau0, state0[0], state0[1], state0[2], mode0, t_end, t_stat,
                           restitution=r, stick_velocity=stick_velocity, chatter_cap=chatter_cap,
                           ring=1, record_events=True,  # impacts are rebuilt from the events
                           max_events=CAPS["impacts"], wall_seconds=wall)
    return _impact_result(sys, run, state0, tau0, t_stat, t_end, probes, period_tol, r)


def _finite_impacts(ct, cr, speeds, initial_regime, t_stat):
    """Impacts of the finite model in the window (entries into contact from freeplay: times,
    faces, speeds |Psi|), and whether the window is silent: no contact change in it, and X
    driving Y at its start."""
    entry = (cr != 0) & (np.concatenate(([initial_regime], cr[:-1])) == 0)
    win = ct >= t_stat
    imp = entry & win
    regs = np.concatenate(([initial_regime], cr))
    reg_at_stat = regs[int(np.searchsorted(ct, t_stat, side="right"))]
    return ct[imp], cr[imp], speeds[imp], (not np.any(win)) and reg_at_stat == 1


def _finite_result(sys, run: FiniteRun, state0, tau0, t_stat, t_end, probes, tol):
    ct, cr = run.change_times, run.change_regimes
    t, face, v, _ = _finite_impacts(ct, cr, np.abs(run.change_states[:, 1]), run.initial_regime,
                                    t_stat)
    # PLC only with the proof that the end state never loses contact again
    plc = silent_for_ever(sys, kernel_inputs(sys), run.final_time, run.final_state)
    # freeplay time in the window from the regime timeline
    edges = np.concatenate(([tau0], ct, [run.final_time]))
    regs = np.concatenate(([run.initial_regime], cr))
    lo, hi = np.maximum(edges[:-1], t_stat), np.minimum(edges[1:], t_end)
    free = float(np.sum(np.where(regs == 0, np.maximum(hi - lo, 0.0), 0.0)))
    window = t_end - t_stat
    att = _attractor(plc, t, face, v, window, tol, free / window, None)
    ps = run.probe_states
    series = Series(probes, ps[:, 0], ps[:, 1], ps[:, 2], run.probe_regimes)
    return SimulationResult(att, series, t, v, face, "finite", 1.0, (tau0, *state0),
                            (run.final_time, *run.final_state), (t_stat, t_end), False, sys)


def _impact_series(sys, events, probes):
    """Series of the impacting model from its event list (post-event states)."""
    c = _Coefs(sys)
    et = np.array([e[0] for e in events])
    k = np.clip(np.searchsorted(et, probes, side="right") - 1, 0, len(events) - 1)
    ev = np.array([e[1:] for e in events], float)[k]
    t0, mode, phi0, u0, v0 = et[k], ev[:, 0].astype(int), ev[:, 1], ev[:, 2], ev[:, 3]
    s = probes - t0
    base, cu = c.flight_init(t0, phi0, u0, v0)
    p, _, u, v = c.flight(t0, base, cu, v0, s)
    _, psi, z = sys.to_psiz(probes, p, u, v)
    cz = c.stuck_init(t0, u0 + v0)
    _, _, zs = c.stuck(t0, cz, s)
    stuck = mode != 0
    return Series(probes, np.where(stuck, mode * sys.beta, p), np.where(stuck, 0.0, psi),
                  np.where(stuck, zs, z), mode)


def _impact_result(sys, run, state0, tau0, t_stat, t_end, probes, tol, r):
    events = run.events
    # the impacts are the events that land on a face from flight: rebuild them from the list
    # (the pre-impact speed from the flight that ends there)
    c = _Coefs(sys)
    ev = np.array(events, float).reshape(-1, 5)
    a, b = ev[:-1], ev[1:]
    sel = (a[:, 1] == 0) & (b[:, 0] >= t_stat)
    ta, pa, ua, va, tb = a[sel, 0], a[sel, 2], a[sel, 3], a[sel, 4], b[sel, 0]
    base, cu = c.flight_init(ta, pa, ua, va)
    _, d, _, _ = c.flight(ta, base, cu, va, tb - ta)
    t, face, v = tb, np.where(b[sel, 2] > 0, 1, -1), np.abs(d)
    window = t_end - t_stat
    end = float(run.end_time[0])
    # PLC only with the proof that the end state stays stuck at +beta for ever
    plc = bool(stuck_for_ever(sys, run.final_mode[0], end, run.final_state[0][2])) \
        and not run.chatter[0]
    att = _attractor(plc, t, face, v, window, tol, run.flight_time[0] / window,
                     run.dissipated[0], bool(run.chatter[0]))
    series = _impact_series(sys, events, probes)
    return SimulationResult(att, series, t, v, face, "impact", r, (tau0, *state0),
                            (end, *run.final_state[0]), (t_stat, t_end), bool(run.chatter[0]), sys)
