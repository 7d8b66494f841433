"""solver.boundaries.params: a pump moved along one parameter gives the models of the moved pump."""

from __future__ import annotations

import numpy as np
import pytest

from solver.boundaries.params import along, check_range
from solver.errors import DomainError
from solver.model import Design, Model

DESIGN = Design(0.06, 0.04, 2.5e-4, 2.0e-4, 5e7, 0.05, 2e-5, 1e-6, 3000.0)


def test_speed_moves_delta_and_kappa_together():
    """delta ~ 1/N and kappa ~ 1/N^2 (T_p = 60/N): doubling the speed halves delta, quarters kappa,
    and leaves beta, epsilon, eta, zeta unchanged; each value equals the design rebuilt directly."""
    a = along(DESIGN, "speed_rpm")
    m = a.models(np.array([3000.0, 6000.0]))
    base = DESIGN.to_model()
    np.testing.assert_allclose(m.delta, [base.delta, base.delta / 2], rtol=1e-15)
    np.testing.assert_allclose(m.kappa, [base.kappa, base.kappa / 4], rtol=1e-15)
    for f in ("beta", "epsilon", "eta", "zeta"):
        np.testing.assert_array_equal(getattr(m, f), getattr(base, f))
    direct = DESIGN.replace(speed_rpm=6000.0).to_model()
    assert m.delta[1] == direct.delta and m.kappa[1] == direct.kappa
    assert a.value == 3000.0


def test_model_key_moves_that_quantity_alone():
    a = along(DESIGN, "epsilon")
    m = a.models([1e-5, 3e-5])
    base = DESIGN.to_model()
    np.testing.assert_array_equal(m.epsilon, [1e-5, 3e-5])
    assert m.delta == base.delta and m.kappa == base.kappa and m.eta == base.eta
    assert a.value == base.epsilon


def test_inertia_moves_delta_kappa_and_eta():
    m = along(DESIGN, "inertia_x").models(0.04)
    assert m.eta == 0.0 and m.delta == DESIGN.replace(inertia_x=0.04).to_model().delta


def test_bad_parameters_and_ranges_are_domain_errors():
    with pytest.raises(DomainError, match="must be one of"):
        along(DESIGN, "colour")
    with pytest.raises(DomainError, match="needs the pump as a design"):
        along(Model(1e-4, 1e3, 1e-4, 2e-5), "speed_rpm")
    with pytest.raises(DomainError, match="increasing"):
        check_range("epsilon", 2e-5, 1e-5)
    with pytest.raises(DomainError, match="increasing"):
        check_range("epsilon", 1e-5, 1e-5)
    with pytest.raises(DomainError, match=r"\[1, 1e\+06\]"):
        check_range("speed_rpm", 0.5, 100.0)
    with pytest.raises(DomainError, match=r"\(-1, 1\)"):
        check_range("eta", -1.0, 0.5)
    with pytest.raises(DomainError, match="finite"):
        check_range("delta", 1e-4, float("inf"))
    check_range("eta", -0.9, 0.9)
