"""Silent operation (PLC), section 2: exact epsilon_crit against independent computations.

Tolerances are stated on each assertion. Equation numbers are the paper's.
"""

import mpmath as mp
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from solver import plc
from solver.errors import DomainError
from solver.model import Design, Model

RNG = np.random.default_rng(20261213)


def random_models(n, zeta=True):
    """Random models spanning soft to very stiff meshes, light to heavy damping, any asymmetry."""
    delta = 10 ** RNG.uniform(-5, -0.5, n)
    kappa = 10 ** RNG.uniform(0.5, 7, n)
    eta = RNG.uniform(-0.95, 0.95, n)
    z = RNG.uniform(-0.95, 0.95, n) if zeta else np.zeros(n)
    return Model(delta, kappa, 1e-4, 1e-4, eta, z)


def mp_eps_crit(delta, kappa, eta, zeta, dps=50):
    """epsilon_crit at `dps` digits from the shaft equations (model.py docstring) directly."""
    with mp.workdps(dps):
        d, k, e, z = (mp.mpf(x) for x in (delta, kappa, eta, zeta))
        w = 2 * mp.pi
        a = -w**2 * (1 + e) + 1j * w * d * (1 + z)
        b = -w**2 * (1 - e) + 1j * w * d * (1 - z)
        # X a + k (X - Y + 1) = 0 ; Y b - k (X - Y + 1) = 0, solved as a 2x2 system.
        mat = mp.matrix([[a + k, -k], [-k, b + k]])
        x, y = mp.lu_solve(mat, mp.matrix([-k, k]))
        u = x - y + 1
        gap = w * d * (1 - z) / k
        return gap / abs(u)


def test_eps_crit_closed_form_matches_linear_solve():
    """Derived closed form vs numpy.linalg.solve of the (9)-form system: rel. error <= 1e-10."""
    models = random_models(400)
    exact = plc.epsilon_crit(models)
    for i in range(400):
        mi = Model(models.delta[i], models.kappa[i], 1e-4, 1e-4, models.eta[i], models.zeta[i])
        ref = plc.epsilon_crit_linear_solve(mi)
        assert exact[i] == pytest.approx(ref, rel=1e-10)


@pytest.mark.parametrize("delta,kappa,eta,zeta", [
    (1e-4, 1e3, 0.0, 0.0), (1e-4, 1e3, 0.2, 0.0), (1e-4, 1e3, -0.3, 0.1), (2e-4, 5e3, 0.5, 0.5),
    (1e-5, 1e6, 0.1, -0.4), (3e-4, 1e4, 0.9, 0.0), (1e-3, 25.0, 0.3, 0.2),
])
def test_eps_crit_extended_precision(delta, kappa, eta, zeta):
    """Against a 50-digit mpmath evaluation at the paper's typical values: rel. error <= 1e-13."""
    ref = float(mp_eps_crit(delta, kappa, eta, zeta))
    assert plc.epsilon_crit(Model(delta, kappa, 1e-4, 1e-4, eta, zeta)) == pytest.approx(ref, rel=1e-13)


def test_naive_solve_loses_digits_where_closed_form_does_not():
    """The point of the closed form: at kappa = 1e7 the naive solve is worse than the closed form."""
    m = Model(1e-5, 1e7, 1e-4, 1e-4, 0.3, 0.1)
    ref = float(mp_eps_crit(1e-5, 1e7, 0.3, 0.1))
    assert abs(plc.epsilon_crit(m) / ref - 1) <= 1e-14
    assert abs(plc.epsilon_crit_linear_solve(m) / ref - 1) >= abs(plc.epsilon_crit(m) / ref - 1)


def test_eq7_equals_exact_for_symmetric_pump():
    """(7) is exact when eta = zeta = 0: rel. 1e-13 over random delta, kappa."""
    m = random_models(200, zeta=False)
    sym = Model(m.delta, m.kappa, 1e-4, 1e-4)
    np.testing.assert_allclose(plc.eps_crit_eq7(m.delta, m.kappa), plc.epsilon_crit(sym), rtol=1e-13)


def test_eq10_corrected_equals_exact_2dof():
    """(10) with its two misprints corrected is the exact 2-dof (zeta = 0) value: rel. 1e-10
    (the printed arrangement subtracts in its denominator, so it is a few digits less accurate)."""
    m = random_models(300, zeta=False)
    np.testing.assert_allclose(plc.eps_crit_eq10_corrected(m.delta, m.kappa, m.eta),
                               plc.epsilon_crit(m), rtol=1e-10)


def test_eq10_as_printed_is_wrong():
    """(10) as printed disagrees with the exact value and with (11) for eta != 0.

    At eta = 0.3 (typical pump) it is ~16 % low; its eta^2 coefficient is about -1, whereas (11)
    and the exact steady state give +1.
    """
    d, k = 1e-4, 1e3
    exact = plc.epsilon_crit(Model(d, k, 1e-4, 1e-4, 0.3))
    printed = plc.eps_crit_eq10_printed(d, k, 0.3)
    assert printed / exact - 1 < -0.10
    assert plc.eps_crit_eq11(d, k, 0.3) / exact - 1 == pytest.approx(0, abs=0.02)
    # eta^2 coefficient of the printed form by a finite difference in eta^2:
    e1 = plc.eps_crit_eq7(d, k)
    h = 1e-3
    c2_printed = (plc.eps_crit_eq10_printed(d, k, h) / e1 - 1) / h**2
    c2_exact = (plc.epsilon_crit(Model(d, k, 1e-4, 1e-4, h)) / e1 - 1) / h**2
    assert c2_printed == pytest.approx(-1.0, abs=0.05)
    assert c2_exact == pytest.approx(1.0, abs=0.05)
    # and it agrees at eta = 0, as the paper says
    assert plc.eps_crit_eq10_printed(d, k, 0.0) == pytest.approx(e1, rel=1e-14)


def slope(x, y):
    return np.polyfit(np.log(x), np.log(y), 1)[0]


def test_eq8_error_order_delta_cubed_in_stiff_limit():
    """(8): eps_crit - delta/pi = O(delta^3) as kappa -> infinity (slope 3 in delta),
    and O(1/kappa) at fixed delta (slope -1 in kappa)."""
    deltas = np.logspace(-1.5, -0.5, 6)
    err = np.abs(plc.epsilon_crit_stiff_limit(Model(deltas, 1e9, 1, 0)) - plc.eps_crit_eq8(deltas))
    assert slope(deltas, err) == pytest.approx(3.0, abs=0.05)
    kappas = np.logspace(3, 6, 6)
    err_k = np.abs(plc.epsilon_crit(Model(1e-4, kappas, 1, 0)) / plc.eps_crit_eq8(1e-4) - 1)
    assert slope(kappas, err_k) == pytest.approx(-1.0, abs=0.02)
    # the stiff limit is the kappa -> infinity limit of the exact form
    assert plc.epsilon_crit(Model(1e-3, 1e12, 1, 0, 0.4, 0.2)) == pytest.approx(
        plc.epsilon_crit_stiff_limit(Model(1e-3, 1e12, 1, 0, 0.4, 0.2)), rel=1e-10)


def test_eq11_error_order_eta_fourth_with_exact_coefficient():
    """(11) holds with its error O(eta^4) only when kappa -> infinity; at finite kappa the
    eta^2 coefficient is eta2_coefficient(delta, kappa) (derived), and with it the error is O(eta^4)."""
    etas = np.logspace(-2, -0.7, 6)
    # stiff: (11) as printed, slope 4
    d, k = 1e-4, 1e10
    e1 = plc.eps_crit_eq7(d, k)
    err = np.abs(plc.epsilon_crit(Model(d, k, 1, 0, etas)) - plc.eps_crit_eq11(d, k, etas)) / e1
    assert slope(etas, err) == pytest.approx(4.0, abs=0.1)
    # finite kappa: (11) as printed has an O(eta^2) error (slope 2) ...
    d, k = 1e-4, 1e3
    e1 = plc.eps_crit_eq7(d, k)
    exact = plc.epsilon_crit(Model(d, k, 1, 0, etas))
    err11 = np.abs(exact - plc.eps_crit_eq11(d, k, etas)) / e1
    assert slope(etas[:3], err11[:3]) == pytest.approx(2.0, abs=0.1)
    # ... and the exact coefficient restores O(eta^4)
    c2 = plc.eta2_coefficient(d, k)
    err_c2 = np.abs(exact / e1 - (1 + c2 * etas**2))
    assert slope(etas, err_c2) == pytest.approx(4.0, abs=0.1)
    assert c2 == pytest.approx(1.0201, abs=1e-3)  # value at kappa = 1e3, cf. the README note


def test_eta2_coefficient_matches_numerical_derivative():
    """Derived c2 vs a central finite difference in eta^2 of the exact form: abs. 1e-6."""
    for d, k in [(1e-4, 1e3), (1e-2, 60.0), (0.3, 5.0), (1e-3, 1e5)]:
        h = 1e-4
        e1 = plc.epsilon_crit(Model(d, k, 1, 0))
        fd = (plc.epsilon_crit(Model(d, k, 1, 0, h)) / e1 - 1) / h**2
        assert plc.eta2_coefficient(d, k) == pytest.approx(fd, abs=1e-6)


@pytest.mark.parametrize("which", ["mu", "nu"])
def test_eq12_eq13_error_order_cubic(which):
    """(12) and (13): error O(mu^3), O(nu^3) in the stiff limit (slope 3)."""
    xs = np.logspace(-2.3, -1, 6)
    d, k = 1e-4, 1e11
    e1 = plc.eps_crit_eq7(d, k)
    if which == "mu":
        exact = plc.epsilon_crit(plc.model_mass_on_one_shaft(d, k, xs))
        approx = plc.eps_crit_eq12(d, k, xs)
    else:
        exact = plc.epsilon_crit(plc.model_mass_on_both_shafts(d, k, xs))
        approx = plc.eps_crit_eq13(d, k, xs)
    err = np.abs(exact - approx) / e1
    assert slope(xs, err) == pytest.approx(3.0, abs=0.1)
    # removing mass from one shaft beats removing half as much from each (second order effect)
    one = plc.epsilon_crit(plc.model_mass_on_one_shaft(d, k, -0.05))
    both = plc.epsilon_crit(plc.model_mass_on_both_shafts(d, k, -0.05))
    assert one > both > e1


def test_stiff_limit_depends_on_inertias_only_through_reduced_inertia():
    """kappa -> infinity: eps_crit = c_Y T_p (1/I_X + 1/I_Y) / (2 pi) to O(delta^2): rel. 1e-6."""
    base = dict(damping_x=2e-4, damping_y=2e-4, mesh_stiffness=1e13, pitch_radius=0.05,
                backlash=1e-5, eccentricity=1e-6, speed_rpm=3000)
    a = Design(inertia_x=0.04, inertia_y=0.06, **base)
    inv = 1 / 0.04 + 1 / 0.06
    # another pair with the same 1/I_X + 1/I_Y
    ix = 0.03
    iy = 1 / (inv - 1 / ix)
    b = Design(inertia_x=ix, inertia_y=iy, **base)
    ea, eb = plc.epsilon_crit(a.to_model()), plc.epsilon_crit(b.to_model())
    assert ea == pytest.approx(eb, rel=1e-6)
    assert ea == pytest.approx(2e-4 * 0.02 * inv / (2 * np.pi), rel=1e-6)


def test_plc_simulation_stays_in_contact_below_and_loses_it_above():
    """Finite-stiffness two-shaft model started on the analytic steady state (delta ~ 1e-2):
    min (Phi - beta) over 5 revolutions stays > 0 at 0.99 eps_crit and goes < 0 at 1.01 eps_crit."""
    d, k, beta, eta, zeta = 2e-2, 120.0, 1e-3, 0.25, -0.3
    ec = plc.epsilon_crit(Model(d, k, beta, 0, eta, zeta))
    for factor, expect_contact in [(0.99, True), (1.01, False)]:
        eps = factor * ec
        w = 2 * np.pi
        a = -w**2 * (1 + eta) + 1j * w * d * (1 + zeta)
        b = -w**2 * (1 - eta) + 1j * w * d * (1 - zeta)
        mat = np.array([[a + k, -k], [-k, b + k]])
        x, y = np.linalg.solve(mat, [-k * eps, k * eps])
        gap = plc.mean_gap(Model(d, k, beta, eps, eta, zeta))
        # theta_X = 2 pi tau + Re{X e^{iwt}} + c0, theta_Y = 2 pi tau + Re{Y e^{iwt}}: choose c0 = mean Phi
        c0 = beta + gap

        def rhs(t, s):
            tx, vx, ty, vy = s
            phi = tx - ty + eps * np.cos(w * t)
            f = k * (phi - beta) if phi > beta else (k * (phi + beta) if phi < -beta else 0.0)
            return [vx, (4 * np.pi * d - d * (1 + zeta) * vx - f) / (1 + eta),
                    vy, (-d * (1 - zeta) * vy + f) / (1 - eta)]

        s0 = [c0 + x.real, w + (1j * w * x).real, y.real, w + (1j * w * y).real]
        t = np.linspace(0, 5, 5001)
        sol = solve_ivp(rhs, (0, 5), s0, t_eval=t, rtol=1e-12, atol=1e-14, method="DOP853",
                        max_step=1e-3)
        phi = sol.y[0] - sol.y[2] + eps * np.cos(w * t)
        assert bool(phi.min() - beta > 0) is expect_contact
        # and the analytic minimum gap is what the simulation shows, to the sampling error of a
        # 1e-3 grid (amplitude * (pi dt)^2 / 2 ~ 7e-9): abs 1e-8, i.e. 0.1 % of the 1 % gap change
        if expect_contact:
            assert phi.min() - beta == pytest.approx(gap * (1 - factor), abs=1e-8)


def test_analyse_plc_margin_and_perfect_gear():
    m = Model(1e-4, 1e3, 1e-4, 2e-5)
    r = plc.analyse_plc(m)
    assert r.margin == pytest.approx(r.epsilon_crit / 2e-5, rel=1e-15)
    assert r.silent is True
    assert r.min_gap == pytest.approx(r.mean_gap * (1 - 2e-5 / r.epsilon_crit), rel=1e-12)
    perfect = plc.analyse_plc(Model(1e-4, 1e3, 1e-4, 0.0))
    assert perfect.margin == np.inf and perfect.silent is True
    loud = plc.analyse_plc(Model(1e-4, 1e3, 1e-4, 1e-4))
    assert loud.silent is False and loud.margin < 1


def test_analyse_plc_vectorised_matches_scalar():
    m = random_models(1000)
    r = plc.analyse_plc(m)
    for i in [0, 17, 999]:
        ri = plc.analyse_plc(Model(m.delta[i], m.kappa[i], 1e-4, 1e-4, m.eta[i], m.zeta[i]))
        assert r.epsilon_crit[i] == ri.epsilon_crit
        assert r.silent[i] == ri.silent


def test_design_mapping_and_reduction():
    d = Design(0.06, 0.04, 3e-4, 2e-4, 2e8, 0.05, 2e-5, 4e-6, 3000)
    m = d.to_model()
    tp = 0.02
    assert m.delta == pytest.approx(2.5e-4 * tp / 0.05, rel=1e-15)
    assert m.kappa == pytest.approx(2e8 * 0.05**2 * tp**2 / 0.05, rel=1e-15)
    assert m.beta == pytest.approx(2e-4, rel=1e-15)
    assert m.epsilon == pytest.approx(8e-5, rel=1e-15)
    assert m.eta == pytest.approx(0.2, rel=1e-14) and m.zeta == pytest.approx(0.2, rel=1e-14)
    assert m.reduction == "1dof"  # c_X / I_X = c_Y / I_Y
    assert d.replace(damping_x=2e-4).to_model().reduction == "2dof"
    assert d.replace(damping_x=2.5e-4).to_model().reduction == "general"


def test_one_dof_reduction_is_exact_for_proportional_damping():
    """c_X/I_X = c_Y/I_Y: the Phi equation is (4) with kappa/(1-eta^2) and mean torque 4 pi delta/(1+eta)
    (derived, model.py); its (7)-type value equals the general exact value: rel. 1e-13."""
    d, k, eta = 1e-3, 800.0, 0.35
    m = Model(d, k, 1e-4, 1e-4, eta, eta)
    keff = k / (1 - eta**2)
    gap = 4 * np.pi * d / (1 + eta) / (2 * keff)
    w = 2 * np.pi
    a = -w**2 + 1j * w * d
    amp_ratio = abs(a / (a + 2 * keff))
    assert plc.epsilon_crit(m) == pytest.approx(gap / amp_ratio, rel=1e-13)
    # (4) with the printed mean torque 4 pi delta would be off by the factor (1 + eta):
    assert plc.eps_crit_eq7(d, keff) / plc.epsilon_crit(m) == pytest.approx(1 + eta, rel=1e-12)


@pytest.mark.parametrize("field,value,rule", [
    ("delta", 0.0, "> 0"), ("kappa", -1.0, "> 0"), ("beta", np.nan, "finite"),
    ("epsilon", -1e-5, ">= 0"), ("eta", 1.0, "(-1, 1)"), ("zeta", -1.5, "(-1, 1)"),
])
def test_model_domain_errors_name_quantity_value_rule(field, value, rule):
    kw = dict(delta=1e-4, kappa=1e3, beta=1e-4, epsilon=1e-4)
    kw[field] = value
    with pytest.raises(DomainError) as exc:
        Model(**kw)
    assert exc.value.quantity == field and rule in exc.value.rule


@pytest.mark.parametrize("field", ["inertia_x", "damping_y", "mesh_stiffness", "pitch_radius",
                                   "backlash", "speed_rpm"])
def test_design_domain_errors(field):
    kw = dict(inertia_x=0.05, inertia_y=0.05, damping_x=1e-4, damping_y=1e-4, mesh_stiffness=1e8,
              pitch_radius=0.05, backlash=1e-5, eccentricity=5e-6, speed_rpm=3000)
    kw[field] = 0.0
    with pytest.raises(DomainError) as exc:
        Design(**kw)
    assert exc.value.quantity == field and exc.value.value == 0.0


def test_one_design_gives_the_bits_of_its_batch_row():
    """A design given as plain floats (one HTTP request) and the same design as a row of an
    array batch give identical bits for the model and every PLC output (the scalar fast paths
    must not use Python's float pow, which differs from numpy's square by an ulp in ~1e-3 of
    cases)."""
    from solver.model import DESIGN_FIELDS, Design

    rng = np.random.default_rng(12)
    n = 3000
    cols = {f: 10 ** rng.uniform(-3, 1, n) for f in DESIGN_FIELDS}
    cols["speed_rpm"] = rng.uniform(500, 6000, n)
    batch_model = Design(**cols).to_model()
    batch = plc.analyse_plc(batch_model)
    for i in range(0, n, 7):
        one_model = Design(**{f: float(v[i]) for f, v in cols.items()}).to_model()
        for f in ("delta", "kappa", "beta", "epsilon", "eta", "zeta"):
            assert getattr(one_model, f) == getattr(batch_model, f)[i], f
        one = plc.analyse_plc(one_model)
        for f in ("epsilon_crit", "mean_gap", "amplitude", "margin"):
            assert getattr(one, f) == getattr(batch, f)[i], f
        for k, v in one.closed_forms.items():
            assert v == batch.closed_forms[k][i] or (np.isnan(v) and np.isnan(batch.closed_forms[k][i])), k
