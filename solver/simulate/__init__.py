"""Time simulation of the pump: finite-stiffness and impacting models, attractors and basins.

Layout: :mod:`.system` (the shaft equations, contact regimes, modal solutions), :mod:`.finite`
and :mod:`.finite_kernel` (finite-stiffness event loop, compiled), :mod:`.impact` and
:mod:`.impact_kernel` (impacting model, compiled), :mod:`.reference` (solve_ivp reference),
:mod:`.run` (one run and its attractor), :mod:`.basin_maps` (basins of attraction).

Two models of the mesh, both integrated exactly between events:

- ``stiffness="finite"``: the piecewise-linear system (1), (6) (and the general two-shaft system
  with damping asymmetry zeta), exact in each regime, each contact change located by a bracketed
  root find that cannot step over a crossing (:mod:`solver.simulate.finite`).
- ``stiffness="impact"``: the impacting limit kappa -> infinity of section 3: analytic flight,
  impacts with restitution r conserving angular momentum (16), (28), (29), sticking and chatter
  (:mod:`solver.simulate.impact`).

After ``transient_periods`` revolutions, the next ``periods`` revolutions are the statistics
window. The attractor is classified: ``"PLC"`` only with a proof that the end state never loses
contact again (finite model: the state is in X-drives-Y contact and the bound on its decaying
transient, sum_j |a0_j| e^{Re(lam_j) s}, stays below the margin min Phi_p - beta of the exact
steady state, :func:`solver.simulate.finite.silent_for_ever`; impacting model: stuck at +beta with
a stuck force that keeps its sign for ever, :func:`solver.simulate.impact.stuck_for_ever`, the
rigid limit of PLC), ``"P(m,n+,n-)"`` when the impact sequence repeats after m <= 8 revolutions
(each impact's time recurs m revolutions later, within ``period_tol``, on the same face and with
the same speed; n+- impacts per period on each face, notation of section 3), else
``"unsettled"``: not identified within the run. A quiet window without that proof is not PLC, and
a motion that does not repeat is not called chaotic (no finite run can tell a long transient from
a non-periodic attractor without a proof of the latter), so the earlier ``"other"`` is no longer
produced. An impact of the finite model is an entry into contact from freeplay; its speed is |Psi|
there.

Basin maps (:func:`basins`) classify each start as soon as it is identified (a proven PLC, or
impacts that have converged onto a period m <= 8 to 0.1 ``period_tol`` over three periods) and
run the others to the end of their budget of ``transient_periods + periods`` revolutions, where
the last ``periods`` revolutions get the periodicity test above; the rest are ``"unsettled"``.
The budget is in revolutions, never in wall-clock time, so the map is deterministic (the wall
clock only stops a run with an error).

Times are in revolutions, angles in rad, velocities in rad per revolution, energies in
Ibar rad^2 / T_p^2 (the non-dimensionalisation of ``model.py``).

Findings (tests/test_simulate.py):

- Stability of P(1,1,0) by simulation, delta = 1e-2, epsilon = 1e-3, beta = 1e-2, eta = 0: the
  in-phase orbit of (18)-(19) (sigma near 0) is stable, the out-of-phase one (sigma near 1/2)
  unstable (a 1e-9 perturbation grows ~3x per period), in the impacting model and, independently,
  in the finite model at kappa = 1e7. This is the opposite of the paper's remark in section 3.2
  (in phase typically unstable, out of phase stable) for these parameters.
- With restitution 1 and delta ~ 1e-2 the transients decay like e^{-delta tau / 2}: after 2000
  revolutions many rattling starts are periodic only to ~1e-5. A slowly spiralling approach can
  then pass the periodicity test at a multiple of its period (P(k, 2k, 0) reported for a
  P(1,2,0) still converging); use longer transients or a looser ``period_tol`` for such designs.
- Many rattling starts have long chaotic transients before they settle (benchmark design,
  delta = beta = 0.02, epsilon = 2e-3: differences of 1e-14 grow ~1.3x per impact and reach
  1e-3 after ~100 impacts). Which attractor such a start ends on is not determined by the
  model to rounding: the compiled loop and the earlier numpy loop (whose exp/sin differ in the
  last bit) give different classes for ~30% of a 30 x 30 grid, while the class fractions
  agree to a few per cent (silent fraction 0.40 vs 0.42). Basin maps are meaningful as
  fractions and regions, not start by start near their fractal boundaries.
"""

from .basin_maps import BasinResult, basins, check_basin_size
from .finite import WallClockExceeded
from .run import (CAPS, UNSETTLED, Attractor, Series, SimulationResult, classify_impacts,
                  initial_state, simulate)

__all__ = ["simulate", "basins", "SimulationResult", "Attractor", "Series", "BasinResult",
           "classify_impacts", "initial_state", "WallClockExceeded", "CAPS", "check_basin_size",
           "UNSETTLED"]
