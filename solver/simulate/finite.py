"""Exact event-driven integration of the finite-stiffness model (1), (6) and the general system.

Inside a regime (X drives Y, freeplay, Y drives X) the solution is exact
(:mod:`solver.simulate.system`); the only numerical work is locating each contact change. The exit
functions are affine in Phi (g = sign Phi + offset, negative inside the regime) and are sampled at a
step bounded by the fastest local motion (1/16 of the shortest period among the modal frequencies
|lam| and the forcing harmonics), so a simple crossing cannot be stepped over. A double crossing
between two samples needs a local maximum of g there: every interval where g' changes sign from
+ to - and the quadratic estimate of the peak comes within the interval's curvature scale of 0 is
refined (peak located by Newton on g'), so a grazing excursion is not missed either. Each crossing
is then polished by safeguarded Newton (bisection fallback) to |ds| < 1e-13.

The event loop runs compiled (:mod:`solver.simulate.finite_kernel`, numba, about 2 us per contact change);
:func:`integrate_finite_python` is the same loop in plain Python (about 60 us per change), kept as
the reference the compiled loop is tested against (identical contact changes, to rounding).
:func:`basin_start` runs one start of a finite-stiffness basin map with the same loop, stopping
early once the start has settled on a periodic orbit or provably stays in contact for ever.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..errors import SolverError
from .system import TWO_PI, ContactRegime, FreeSegment, ShaftSystem

#: samples per shortest local period when scanning for a contact change
SAMPLES_PER_PERIOD = 16
#: absolute tolerance of a contact-change time [revolutions]
ROOT_TOL = 1e-13


class WallClockExceeded(SolverError):
    """A simulation ran past its wall-clock budget; no partial result is returned as final."""

    def __init__(self, seconds: float, reached: float):
        self.seconds, self.reached = seconds, reached
        super().__init__(f"wall-clock budget of {seconds:g} s exceeded at tau = {reached:.6g}")


def newton_bracket(fdf, a: float, b: float, fa: float, fb: float, tol: float = ROOT_TOL) -> float:
    """Root of f in [a, b] with f(a) <= 0 <= f(b), ``fdf(x) = (f(x), f'(x))``: Newton steps kept
    inside a shrinking bracket.

    Falls back to bisection whenever a Newton step leaves the bracket, so it always converges;
    stops when the step or the bracket is below ``tol``.
    """
    x = a - fa * (b - a) / (fb - fa) if fb != fa else 0.5 * (a + b)
    if not a < x < b:
        x = 0.5 * (a + b)
    for _ in range(200):
        fx, d = fdf(x)
        if fx > 0.0:
            b = x
        elif fx < 0.0:
            a = x
        else:
            return x
        xn = x - fx / d if d != 0.0 else 0.5 * (a + b)
        if not a < xn < b:
            xn = 0.5 * (a + b)
        if abs(xn - x) < tol or b - a < tol:
            return xn
        x = xn
    return x


def find_exit(seg, exits, h: float, s_max: float):
    """First local time s in (0, s_max] where an exit function g = sign Phi + offset reaches 0.

    Scalar scan at step h (plain Python: a segment spans few steps, so per-call numpy overhead
    would dominate), with the grazing guard of the module docstring on every interval.

    Parameters
    ----------
    seg : ContactSegment or FreeSegment
    exits : list of (sign, offset, label)
    h : scan step [revolutions]
    s_max : horizon of this segment [revolutions]

    Returns
    -------
    (s, label) of the earliest crossing, or (s_max, None) if none before the horizon.
    """
    s_lo = 0.0
    p, d = seg.phi_pair(0.0)
    lo = [(min(sg * p + of, 0.0), sg * d) for sg, of, _ in exits]
    while s_lo < s_max:
        s_hi = min(s_lo + h, s_max)
        p, d = seg.phi_pair(s_hi)
        best = None
        hi = []
        for (sg, of, label), (g0, d0) in zip(exits, lo):
            g1, d1 = sg * p + of, sg * d
            hi.append((g1, d1))
            br = None
            if d0 > 0.0 > d1 and g0 + 0.5 * d0 * d0 * (s_hi - s_lo) / (d0 - d1) > -(d0 - d1) * (s_hi - s_lo):
                # an interior maximum of g near 0: locate it, test it (grazing guard)
                s_pk = newton_bracket(lambda x: (-sg * seg.phi_scalar(x, 1), -sg * seg.phi_scalar(x, 2)),
                                      s_lo, s_hi, -d0, -d1)
                g_pk = sg * seg.phi_scalar(s_pk, 0) + of
                if g_pk >= 0.0:
                    br = (s_lo, s_pk, g0, g_pk)
            if br is None and g1 > 0.0:
                br = (s_lo, s_hi, g0, g1)
            if br is not None:
                root = _polish(seg, sg, of, *br)
                if best is None or root < best[0]:
                    best = (root, label)
        if best is not None:
            return best
        lo = hi
        s_lo = s_hi
    return s_max, None


def _polish(seg, sg, of, a, b, ga, gb):
    """Newton-polished crossing of g = sg Phi + of in [a, b]."""
    def fdf(x):
        p, d = seg.phi_pair(x)
        return sg * p + of, sg * d

    if a == 0.0:
        # g(0) = 0 up to rounding: keep the root finder off that trivial root
        a1 = 1e-6 * b
        g1 = fdf(a1)[0]
        a, b, ga, gb = (a1, b, g1, gb) if g1 < 0.0 else (0.0, a1, ga, g1)
    return newton_bracket(fdf, a, b, ga, gb)


@dataclass(frozen=True)
class FiniteRun:
    """Raw output of :func:`integrate_finite`.

    Attributes
    ----------
    change_times : contact-change times [revolutions]
    change_regimes : regime entered at each change (+1 X drives Y, 0 freeplay, -1 Y drives X)
    change_states : (Phi, Psi, Z) at each change, shape (n, 3)
    probe_states : (Phi, Psi, Z) at the requested probe times, shape (len(probes), 3)
    probe_regimes : regime at each probe time
    final_time, final_state : end of the run and its (Phi, Psi, Z)
    initial_regime : regime at the start
    """

    change_times: np.ndarray
    change_regimes: np.ndarray
    change_states: np.ndarray
    probe_states: np.ndarray
    probe_regimes: np.ndarray
    final_time: float
    final_state: np.ndarray
    initial_regime: int


def regime_of(sys: ShaftSystem, phi: float, psi: float) -> int:
    """Regime of a state by (1); on a boundary, the side the velocity points to."""
    if phi > sys.beta or (phi == sys.beta and psi > 0):
        return 1
    if phi < -sys.beta or (phi == -sys.beta and psi < 0):
        return -1
    return 0


#: contact changes recorded per compiled chunk, and scan steps per chunk (about 10-50 ms):
#: the wall-clock guard is checked between chunks
CHUNK_CHANGES = 8192
CHUNK_STEPS = 1 << 19


def _steps(sys: ShaftSystem, regs):
    """Scan step of each regime: 1/SAMPLES_PER_PERIOD of the shortest local period."""
    steps = {r: TWO_PI / reg.fastest / SAMPLES_PER_PERIOD for r, reg in regs.items()}
    fast_free = max(TWO_PI, sys.ripple_omega if sys.gamma else 0.0, sys.a, sys.b)
    steps[0] = TWO_PI / fast_free / SAMPLES_PER_PERIOD
    return steps


def _run(sys, state0, t, y, times, regimes, states, pstate, preg, probes):
    """FiniteRun from the change lists (states in (Phi, u, v)) and the final (t, y)."""
    to_pz = lambda arr, tt: np.column_stack(sys.to_psiz(tt, arr[:, 0], arr[:, 1], arr[:, 2])) \
        if len(arr) else np.empty((0, 3))  # noqa: E731
    states = np.asarray(states, float).reshape(-1, 3)
    tt = np.asarray(times, float)
    return FiniteRun(
        change_times=tt, change_regimes=np.asarray(regimes, int),
        change_states=to_pz(states, tt),
        probe_states=to_pz(pstate, probes), probe_regimes=preg,
        final_time=t, final_state=np.array(sys.to_psiz(t, *y), float),
        initial_regime=regime_of(sys, float(state0[0]), float(state0[1])),
    )


def kernel_inputs(sys: ShaftSystem):
    """The constant inputs of :func:`solver.simulate.finite_kernel.finite_chunk` for one system: modal data
    and particular solutions of both contact regimes, the free-flight coefficients and the scan
    steps, (LAM, VV, VI, YC, YW, YN, fpar)."""
    regs = {1: ContactRegime(sys, 1), -1: ContactRegime(sys, -1)}
    steps = _steps(sys, regs)
    pair = (regs[1], regs[-1])
    LAM = np.array([r.lam for r in pair], np.complex128)
    VV = np.array([r.V for r in pair], np.complex128)
    VI = np.array([r.Vinv for r in pair], np.complex128)
    YC = np.array([r.yc for r in pair], float)
    YW = np.array([r.Yw for r in pair], np.complex128)
    YN = np.array([r.Yn for r in pair], np.complex128)
    fseg = FreeSegment(sys, 0.0, (0.0, 0.0, 0.0))
    fpar = np.array([fseg.a, fseg.b, fseg.uinf, fseg.eps, fseg.wn, 1.0 if sys.gamma else 0.0,
                     sys.beta, fseg.U.real, fseg.U.imag, steps[1], steps[0], steps[-1]])
    return LAM, VV, VI, YC, YW, YN, fpar


def silent_for_ever(sys: ShaftSystem, kin, t: float, state) -> bool:
    """True when the state (Phi, Psi, Z) at t is in X-drives-Y contact and provably stays there
    for ever: the certificate of :func:`solver.simulate.finite_kernel.finite_chunk` ("Silent
    for ever"), min Phi_p - beta (less its rounding allowance,
    :func:`~solver.simulate.finite_kernel.silent_margin`) above the bound sum_j |a0_j| of the
    decaying homogeneous part. Such a state converges to the exact PLC steady state (plc.py)
    without losing contact again (tests/test_basins.py::test_silent_certificate_is_sound)."""
    from .finite_kernel import silent_margin

    LAM, VV, VI, YC, YW, YN, fpar = kin
    phi, psi, z = (float(x) for x in state)
    if regime_of(sys, phi, psi) != 1:
        return False
    margin = silent_margin(YC, YW, YN, sys.beta)
    if not margin > 0.0:
        return False
    y = np.array(sys.to_uv(float(t), phi, psi, z), float)
    tf = float(t) - np.floor(float(t))
    yp = (YC[0] + np.real(YW[0] * np.exp(1j * TWO_PI * tf))
          + np.real(YN[0] * np.exp(1j * fpar[4] * tf)) * (fpar[5] != 0.0))
    q = VI[0] @ (y - yp)
    return bool(margin > float(np.sum(np.abs(VV[0, 0, :] * q))))


def kernel_state(sys: ShaftSystem, t0: float, state0):
    """Initial resumable state (st, ist) of the compiled loop from (Phi, Psi, Z) at t0."""
    phi, psi, z = (float(x) for x in state0)
    y = sys.to_uv(float(t0), phi, psi, z)
    st = np.array([float(t0), float(y[0]), float(y[1]), float(y[2]), 0.0])
    ist = np.array([regime_of(sys, phi, psi), 0, 0], np.int64)
    return st, ist


def integrate_finite(sys: ShaftSystem, t0: float, state0, t_end: float, probes=(),
                     max_changes: int = 10**7, wall_seconds: float = 60.0) -> FiniteRun:
    """Integrate the finite-stiffness system exactly from (Phi, Psi, Z) = state0 at t0 to t_end.

    The event loop is compiled (:func:`solver.simulate.finite_kernel.finite_chunk`, the same mathematics as
    :func:`integrate_finite_python`) and runs in chunks of at most CHUNK_CHANGES contact changes
    and CHUNK_STEPS scan steps; the wall clock and the chatter cap are checked between chunks.

    Parameters
    ----------
    sys : ShaftSystem
    t0, t_end : start and end times [revolutions]
    state0 : (Phi, Psi, Z) of (6) at t0
    probes : sorted times in [t0, t_end] at which to report the state
    max_changes : cap on contact changes (chatter guard); beyond it a SolverError is raised
    wall_seconds : wall-clock budget; beyond it :class:`WallClockExceeded` is raised
    """
    from .finite_kernel import DONE, finite_chunk

    start_clock = time.monotonic()
    probes = np.ascontiguousarray(probes, float).reshape(-1)
    kin = kernel_inputs(sys)
    st, ist = kernel_state(sys, t0, state0)
    pstate = np.empty((len(probes), 3))
    preg = np.empty(len(probes), np.int64)
    times, regimes, states = [], [], []
    total = 0
    while True:
        cap = max(1, min(CHUNK_CHANGES, max_changes + 1 - total))
        out_t, out_reg, out_y = np.empty(cap), np.empty(cap, np.int64), np.empty((cap, 3))
        ist[2] = 0
        status = finite_chunk(*kin, st, ist, float(t_end), probes, pstate, preg, out_t, out_reg,
                              out_y, CHUNK_STEPS, ROOT_TOL, False)
        k = int(ist[2])
        if k:
            times.append(out_t[:k])
            regimes.append(out_reg[:k])
            states.append(out_y[:k])
            total += k
        if status == DONE:
            break
        if total > max_changes:
            raise SolverError(f"more than {max_changes} contact changes before tau = {st[0]:.6g} (chatter)")
        if time.monotonic() - start_clock > wall_seconds:
            raise WallClockExceeded(wall_seconds, float(st[0]))
    cat = lambda parts, shape: np.concatenate(parts) if parts else np.empty(shape)  # noqa: E731
    return _run(sys, state0, float(st[0]), st[1:4].copy(), cat(times, 0), cat(regimes, 0),
                cat(states, (0, 3)), pstate, preg, probes)


def integrate_finite_python(sys: ShaftSystem, t0: float, state0, t_end: float, probes=(),
                            max_changes: int = 10**7, wall_seconds: float = 60.0) -> FiniteRun:
    """Plain-Python reference of :func:`integrate_finite` (same mathematics, same arguments,
    ~60 us per contact change): kept to check the compiled loop against, see
    tests/test_simulate.py::test_compiled_finite_matches_python_reference."""
    start_clock = time.monotonic()
    probes = np.asarray(probes, float)
    regs = {1: ContactRegime(sys, 1), -1: ContactRegime(sys, -1)}
    steps = _steps(sys, regs)
    beta = sys.beta
    exits = {1: [(-1.0, beta, 0)], -1: [(1.0, beta, 0)],
             0: [(1.0, -beta, 1), (-1.0, -beta, -1)]}
    phi, psi, z = (float(x) for x in state0)
    regime = regime_of(sys, phi, psi)
    y = np.array(sys.to_uv(t0, phi, psi, z), float)
    t = float(t0)
    times, regimes, states = [], [], []
    pstate = np.empty((len(probes), 3))
    preg = np.empty(len(probes), int)
    pi = 0
    while True:
        seg = regs[regime].segment(t, y) if regime else FreeSegment(sys, t, y)
        s_exit, new = find_exit(seg, exits[regime], steps[regime], t_end - t)
        j = int(np.searchsorted(probes, t + s_exit, side="right"))
        if j > pi:
            pstate[pi:j] = seg.state(probes[pi:j] - t).T
            preg[pi:j] = regime
            pi = j
        y = np.array(seg.state_py(s_exit))
        t = t + s_exit
        if new is None:
            break
        y[0] = beta if (regime == 1 or new == 1) else -beta  # on the boundary by construction
        regime = new
        times.append(t)
        regimes.append(regime)
        states.append(y.copy())
        if len(times) > max_changes:
            raise SolverError(f"more than {max_changes} contact changes before tau = {t:.6g} (chatter)")
        if len(times) % 256 == 0 and time.monotonic() - start_clock > wall_seconds:
            raise WallClockExceeded(wall_seconds, t)
    return _run(sys, state0, t, y, times, regimes, states, pstate, preg, probes)


#: contact changes per compiled call in :func:`basin_start`, between settle checks
BASIN_CHUNK = 512


def settled_period(t, face, v, tol: float, m_max: int, ring: int = 64) -> int:
    """Period m <= m_max with which the last impacts (t, face, v) repeat, else 0: the rule of
    :func:`solver.simulate.impact._retire_settled` for one start (with N the impacts in the m
    revolutions up to the last one among the last ``ring``, each of the last 3 N impacts
    recurs m revolutions after the one N before: times to tol, same face, speeds to tol
    relative)."""
    k = t.size
    if k < 8:
        return 0
    tr = t[-ring:]
    for m in range(1, m_max + 1):
        nper = int(np.count_nonzero(tr > t[-1] - m + 10 * tol))
        if nper < 1 or 4 * nper > min(k, ring):
            continue
        a = slice(k - 3 * nper, k)
        b = slice(k - 4 * nper, k - nper)
        if (np.all(np.abs(t[a] - t[b] - m) < tol) and np.all(face[a] == face[b])
                and np.all(np.abs(v[a] - v[b]) < tol * np.maximum(v[a], 1e-300))):
            return m
    return 0


def basin_start(sys: ShaftSystem, kin, t0: float, state0, t_end: float, settle_tol: float,
                m_max: int, deadline: float, wall_seconds: float, max_changes: int = 10**7):
    """One start of a finite-stiffness basin map: the compiled loop in chunks of BASIN_CHUNK
    changes, stopping early when the start provably stays silent for ever (status SILENT of
    :func:`solver.simulate.finite_kernel.finite_chunk`) or its impacts (entries into contact from freeplay)
    have settled on a period m <= m_max to settle_tol (:func:`settled_period`).

    Returns (change_times, change_regimes, change_speeds |Psi|, initial_regime, settled m or 0,
    end time, silent, final (Phi, Psi, Z)); ``silent`` says the run stopped (or ended) with the
    silent-for-ever certificate (:func:`silent_for_ever`), the only PLC proof of the finite model.
    Raises :class:`WallClockExceeded` past ``deadline`` (time.monotonic()).
    """
    from .finite_kernel import DONE, SILENT, finite_chunk

    st, ist = kernel_state(sys, t0, state0)
    reg0 = int(ist[0])
    empty_p, empty_ps, empty_pr = np.empty(0), np.empty((0, 3)), np.empty(0, np.int64)
    out_t, out_reg, out_y = np.empty(BASIN_CHUNK), np.empty(BASIN_CHUNK, np.int64), np.empty((BASIN_CHUNK, 3))
    times, regs, speeds = [], [], []
    imp_t, imp_f, imp_v = np.empty(0), np.empty(0, np.int64), np.empty(0)
    prev, total, settled = reg0, 0, 0
    while True:
        ist[2] = 0
        status = finite_chunk(*kin, st, ist, float(t_end), empty_p, empty_ps, empty_pr, out_t,
                              out_reg, out_y, CHUNK_STEPS, ROOT_TOL, True)
        k = int(ist[2])
        if k:
            ct, cr = out_t[:k].copy(), out_reg[:k].copy()
            _, psi, _ = sys.to_psiz(ct, out_y[:k, 0], out_y[:k, 1], out_y[:k, 2])
            sp = np.abs(psi)
            times.append(ct)
            regs.append(cr)
            speeds.append(sp)
            total += k
            entry = (cr != 0) & (np.concatenate(([prev], cr[:-1])) == 0)
            prev = int(cr[-1])
            if entry.any():
                imp_t = np.concatenate((imp_t, ct[entry]))[-64:]
                imp_f = np.concatenate((imp_f, cr[entry]))[-64:]
                imp_v = np.concatenate((imp_v, sp[entry]))[-64:]
                settled = settled_period(imp_t, imp_f, imp_v, settle_tol, m_max)
        if status in (DONE, SILENT) or settled:   # SILENT: no change ever after
            break
        if total > max_changes:
            raise SolverError(f"more than {max_changes} contact changes before tau = {st[0]:.6g} (chatter)")
        if time.monotonic() > deadline:
            raise WallClockExceeded(wall_seconds, float(st[0]))
    cat = lambda parts, dt: np.concatenate(parts) if parts else np.empty(0, dt)  # noqa: E731
    t_now = float(st[0] + st[4])
    y = st[1:4].copy()
    if st[4] > 0.0:
        # the scan stopped inside a segment (SILENT or a budget stop) at st[4]: its state there
        from .finite_kernel import _setup, _state
        sf, sc, q = np.zeros(12), np.zeros(12, np.complex128), np.zeros(3, np.complex128)
        LAM, VV, VI, YC, YW, YN, fpar = kin
        _setup(int(ist[0]), float(st[0]), y, LAM, VV, VI, YC, YW, YN, fpar, sf, sc, q)
        out = np.empty((1, 3))
        _state(int(ist[0]), sf, sc, q, VV, YC, YW, YN, float(st[4]), out, 0)
        y = out[0]
    final = np.array(sys.to_psiz(t_now, *y), float)
    silent = status == SILENT or (not settled and silent_for_ever(sys, kin, t_now, final))
    return (cat(times, float), cat(regs, np.int64), cat(speeds, float), reg0, settled, t_now,
            silent, final)
