"""Basins that settle (issue 13, item 3): every start runs until its attractor is identified
(proven PLC, or impacts recurring with a period m <= 8 to tolerance) or its revolutions are
spent (then ``unsettled``); checked against long individual simulations and, for the PLC
proofs, against the independent solve_ivp reference."""

from __future__ import annotations

import numpy as np
import pytest

from solver.model import Model
from solver.report import analyse_report
from solver.simulate import UNSETTLED, basins, initial_state, simulate
from solver.simulate.finite import integrate_finite, kernel_inputs, silent_for_ever
from solver.simulate.finite_kernel import silent_margin
from solver.simulate.impact import _Coefs, stuck_for_ever
from solver.simulate.reference import reference_run
from solver.simulate.system import ContactRegime, ShaftSystem

#: report verdict "silent": no P(m,1,0) exists (epsilon below the O(delta^2) bound of (18))
SILENT = Model(delta=1e-2, kappa=1e3, beta=1e-2, epsilon=1e-5)
#: report verdict "coexisting": PLC and stable rattle orbits
COEXISTING = Model(delta=1e-2, kappa=1e3, beta=1e-2, epsilon=1e-3)


def test_the_two_pumps_have_the_verdicts_named():
    assert analyse_report(SILENT).verdict == "silent"
    assert analyse_report(COEXISTING).verdict == "coexisting"


def test_silent_pump_short_budget_is_unsettled_not_other():
    """The defect of issue 13: with the old plot caps (12 x 12 starts, 60 + 20 revolutions) the
    silent pump's starts have not settled. They are now reported as such, never as `other`."""
    b = basins(SILENT, n_phi=12, n_psi=12, periods=20, transient_periods=60)
    assert b.counts == {UNSETTLED: 144}
    assert np.all(np.isnan(b.identified_at))


@pytest.mark.parametrize("stiffness, n", [("impact", 12), ("finite", 6)])
def test_silent_pump_basin_is_silent_and_matches_long_simulations(stiffness, n):
    """Given the revolutions its transients need (impacts lose energy only by viscous damping,
    ~e^{-delta tau / 2}: about 1100 revolutions from 4 P(1,1,0) impact speeds down to the
    sticking speed), every start of the silent pump is proven PLC, and a long individual
    simulation from the same start ends PLC too."""
    b = basins(SILENT, n_phi=n, n_psi=n, periods=20, transient_periods=2980, stiffness=stiffness)
    assert b.counts == {"PLC": n * n}
    assert b.basin_stability == 1.0
    assert np.all(b.identified_at < 3000.0)
    # the slowest start needs hundreds of revolutions: a fixed 60-revolution transient cannot do
    assert np.max(b.identified_at) > 500.0
    for i, j in ((0, 0), (n - 1, n - 1), (n // 2, 1), (1, n // 2)):
        res = simulate(SILENT, stiffness, {"phi": b.phi[j], "psi": b.psi[i]}, periods=100,
                       transient_periods=5000, points=2, wall_seconds=120)
        assert res.attractor.type == "PLC"
        assert res.impact_times.size == 0


@pytest.mark.parametrize("stiffness", ["impact", "finite"])
def test_coexisting_pump_basin_matches_long_simulations(stiffness):
    """Every start the basin map identifies (PLC, or P(m,n+,n-) by recurrence) ends on the same
    attractor in an individual simulation three times as long; both PLC and rattle basins are
    present. Starts left unsettled are few, and really had not settled (their budget spent)."""
    n = 6
    b = basins(COEXISTING, n_phi=n, n_psi=n, periods=100, transient_periods=3900,
               stiffness=stiffness)
    types = b.types.astype(str)
    assert "PLC" in b.counts and any(k.startswith("P(") for k in b.counts)
    assert b.counts.get(UNSETTLED, 0) <= 3
    assert np.all(np.isnan(b.identified_at) == (types == UNSETTLED))
    for i in range(n):
        for j in range(n):
            if types[i, j] == UNSETTLED:
                continue
            res = simulate(COEXISTING, stiffness, {"phi": b.phi[j], "psi": b.psi[i]},
                           periods=200, transient_periods=12000, points=2, wall_seconds=120)
            assert res.attractor.type == types[i, j], (i, j)


def test_basin_classes_do_not_depend_on_threads():
    """Each start's class depends on its own trajectory and its revolution budget only (not on
    the wall clock, the order of starts or the number of threads): bit-identical maps."""
    kw = dict(n_phi=6, n_psi=5, periods=50, transient_periods=1500)
    for stiffness in ("impact", "finite"):
        b1 = basins(COEXISTING, stiffness=stiffness, **kw)
        b2 = basins(COEXISTING, stiffness=stiffness, workers=2, **kw)
        np.testing.assert_array_equal(b1.types, b2.types)
        np.testing.assert_array_equal(b1.identified_at, b2.identified_at)


def _offset_state(sys, t, dphi):
    """The exact X-drives-Y steady state at t with Phi moved by dphi (shaft speeds kept)."""
    y = ContactRegime(sys, 1).particular(t)
    return np.array(sys.to_psiz(t, y[0] + dphi, y[1], y[2]), float)


def test_silent_certificate_is_sound():
    """finite.silent_for_ever proves that a state never loses contact: states it certifies,
    integrated by the independent solve_ivp reference for 100 revolutions (2.5 contact decay
    times at delta = 5e-2), never leave X-drives-Y contact and converge to the exact steady
    state; a state displaced by three margins towards the face is refused, and does separate."""
    sys = ShaftSystem(5e-2, 1e3, 1e-2, 2e-3)
    kin = kernel_inputs(sys)
    LAM, VV, VI, YC, YW, YN, fpar = kin
    margin = silent_margin(YC, YW, YN, sys.beta)
    assert margin > 0
    # a start that rattles first, certified where the basin run stopped it
    from solver.simulate.finite import basin_start
    *_, settled, t_cert, silent, state = basin_start(sys, kin, 0.0, (0.0, 0.05, 4 * np.pi), 400.0,
                                                     1e-7, 8, np.inf, 10.0)
    assert silent and not settled and silent_for_ever(sys, kin, t_cert, state)
    cases = [(t_cert, state), (0.3, _offset_state(sys, 0.3, -0.5 * margin))]
    rate = float(np.max(LAM[0].real))                           # slowest contact decay < 0
    for t0, st in cases:
        assert silent_for_ever(sys, kin, t0, st)
        tf = t0 - np.floor(t0)
        y = np.array(sys.to_uv(t0, *st)) - (YC[0] + np.real(YW[0] * np.exp(2j * np.pi * tf)))
        rem0 = float(np.sum(np.abs(VV[0, 0, :] * (VI[0] @ y))))
        assert rem0 < margin
        times, regimes, _, final = reference_run(sys, t0, st, t0 + 100.0, rtol=1e-10)
        assert times.size == 0                                  # never a contact change
        steady = _offset_state(sys, t0 + 100.0, 0.0)
        # converged to the exact steady state within the decay envelope of the certificate
        assert abs(final[0] - steady[0]) <= rem0 * np.exp(rate * 100.0) + 1e-10
        assert abs(final[0] - steady[0]) < 0.1 * margin
    # at the peak of the steady gap, 1.2 margins towards the face: still in contact, refused,
    # and the teeth do separate within three revolutions
    t_pk = float((-np.angle(YW[0, 0]) / (2 * np.pi)) % 1.0)
    far = _offset_state(sys, t_pk, -1.2 * margin)
    assert far[0] > sys.beta and not silent_for_ever(sys, kin, t_pk, far)
    run = integrate_finite(sys, t_pk, far, t_pk + 3.0)
    assert run.initial_regime == 1 and np.any(run.change_regimes == 0)


def test_impacting_plc_certificate_is_the_stuck_force_bound():
    """impact.stuck_for_ever: stuck at +beta with the force F = F_p + fz cz e^{-delta s} and
    F_p >= F0 - Famp; the PLC start is certified, and its stuck force sampled densely over 50
    revolutions stays above F0 - Famp - |fz cz| > 0; the -beta face never is."""
    sys = ShaftSystem(1e-2, 1e3, 1e-2, 1e-3, 0.3, 0.1)
    c = _Coefs(sys)
    (phi, psi, z), mode = initial_state(sys, "impact", "plc", 0.25)
    assert stuck_for_ever(sys, mode, 0.25, z + 1.0)             # a transient in Z
    cz = c.stuck_init(0.25, z + 1.0)
    s = np.linspace(0.0, 50.0, 200_001)
    f, _, _ = c.stuck(0.25, cz, s)
    bound = c.F0 - c.Famp - abs(c.fz * cz)
    assert bound > 0 and np.min(f) >= bound - 1e-15
    assert not stuck_for_ever(sys, -1, 0.25, z)


def test_plc_is_never_inferred_from_a_quiet_window():
    """A finite-model start 1.001 margins from the face at the peak of the steady gap (delta =
    1e-4, the contact oscillation decays over ~2e4 revolutions) stays in contact for its first
    5 revolutions, yet is refused by the certificate: `unsettled`, where the earlier rule (no
    contact change in the window) said PLC. It does lose contact, near tau = 10, and is proven
    PLC by tau = 50. The exact steady state itself is PLC at once."""
    m = Model(delta=1e-4, kappa=1e3, beta=1e-4, epsilon=2e-5, eta=0.2)
    sys = ShaftSystem.from_model(m)
    kin = kernel_inputs(sys)
    margin = silent_margin(*kin[3:6], sys.beta)
    t_pk = float((-np.angle(kin[4][0, 0]) / (2 * np.pi)) % 1.0)
    st = dict(zip(("phi", "psi", "z"), _offset_state(sys, t_pk, -1.001 * margin)))
    quiet = simulate(m, "finite", st, periods=5, points=2, tau0=t_pk)
    assert quiet.impact_times.size == 0 and quiet.attractor.type == UNSETTLED
    longer = simulate(m, "finite", st, periods=50, points=2, tau0=t_pk)
    assert longer.impact_times.size >= 1 and 5.0 + t_pk < longer.impact_times[0] < 20.0
    assert longer.attractor.type == "PLC"
    assert simulate(m, "finite", "plc", periods=5, points=2).attractor.type == "PLC"


def test_silent_pump_map_does_not_depend_on_the_last_bit():
    """Every start of the silent pump is proven PLC, and stays so with delta, kappa and epsilon
    each nudged up by one ulp: a proof, unlike a chaotic transient, does not hang on rounding
    (the coexisting pump's individual classes do, README science notes)."""
    up = lambda x: float(np.nextafter(x, np.inf))  # noqa: E731
    nudged = Model(delta=up(SILENT.delta), kappa=up(SILENT.kappa), beta=SILENT.beta,
                   epsilon=up(SILENT.epsilon))
    for m in (SILENT, nudged):
        b = basins(m, n_phi=8, n_psi=8, periods=20, transient_periods=1980)
        assert b.counts == {"PLC": 64}
