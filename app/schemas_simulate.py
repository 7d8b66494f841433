"""Request and response models of POST /v1/simulate (and of the ``simulate`` and
``simulate_ramp`` job analyses), and the compute budgets that the schema states.

Below the routes (architecture: routes, CLI and jobs -> service -> schemas): the route
(app/routes/simulate.py), the simulating plots, the jobs (app/jobs/analyses.py) and the
service (app/service_simulate.py) all take them from here.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field

from solver.simulate import CAPS

from .schemas import STRICT, JSONInt, ModelOut, PumpRequest, Reduction

#: wall-clock budget of the computation of one HTTP request [s]: well inside common client
#: timeouts (10 s), so that no request holds a worker thread for long
REQUEST_WALL_SECONDS = 5.0
#: wall-clock budget of one simulate item of a job (POST /v1/jobs, analysis simulate) [s]
JOB_WALL_SECONDS = 30.0
#: impacts listed in a response (the last ones of the window)
MAX_LISTED_IMPACTS = 10_000


#: Accepted initial states [rad, rad/rev, rad/rev]: the freeplay band is inside |Phi| <= 1 rad
#: (beta <= 1 rad), and the nominal Z is 4 pi; states of 1e200 rad/rev overflowed the motion.
STATE_LIMITS = {"phi": 1.0, "psi": 1000.0, "z": 1000.0}


def _f(description: str, example: Any, **kw) -> Any:
    return Field(description=description, examples=[example], **kw)


class InitialState(BaseModel):
    """An explicit initial state in the (Phi, Psi, Z) coordinates of eq. (6), at tau = 0."""

    model_config = STRICT

    phi: float = _f("Relative displacement Phi = theta_X - theta_Y + e(0) [rad], -1 to 1 (beta "
                    "is at most 1 rad); within [-beta, beta] for the impacting model.", 0.0,
                    ge=-STATE_LIMITS["phi"], le=STATE_LIMITS["phi"])
    psi: float = _f("Relative velocity Psi = Phi' [rad/rev], -1000 to 1000.", 1.0e-3,
                    ge=-STATE_LIMITS["psi"], le=STATE_LIMITS["psi"])
    z: float = _f("Sum of the shaft speeds Z = theta_X' + theta_Y' [rad/rev], -1000 to 1000; "
                  "4 pi (both shafts at one revolution per revolution) if absent.",
                  12.566370614359172, default=12.566370614359172,
                  ge=-STATE_LIMITS["z"], le=STATE_LIMITS["z"])


class OrbitStart(BaseModel):
    """Start on a rattle orbit of the impacting model, as listed by POST /v1/rattle."""

    model_config = STRICT

    orbit: Literal["P(m,1,0)", "P(1,1,1)"] = _f(
        "Orbit family: `P(m,1,0)` (one +beta impact every m revolutions) or `P(1,1,1)` (one impact "
        "on each face per revolution) [-].", "P(m,1,0)")
    m: JSONInt = _f("Period of a P(m,1,0) orbit [rev].", 1, default=1, ge=1, le=CAPS["m_max"])
    phase: Literal["in", "out"] = _f("P(m,1,0) phase: `in` (impact near sigma = 0) or `out` "
                                     "(near sigma = 1/2) [-].", "in", default="in")
    index: JSONInt = _f("Which P(1,1,1) orbit, in the order of POST /v1/rattle [-].", 0,
                        default=0, ge=0, le=1000)


class RampIn(BaseModel):
    """A slow speed ramp in dimensional time (design requests only): from speed_rpm_start to
    speed_rpm_end in duration_s, held for hold_s, then (with back) back to speed_rpm_start."""

    model_config = STRICT

    speed_rpm_start: float = _f("Speed at the start [rpm], 1 to 1e6.", 3000.0, ge=1, le=1e6)
    speed_rpm_end: float = _f("Speed at the end of the first leg [rpm], 1 to 1e6, != start.",
                              5000.0, ge=1, le=1e6)
    duration_s: float = _f("Duration of one leg [s], > 0.", 30.0, gt=0)
    hold_s: float = _f("Dwell at speed_rpm_end between the legs [s], >= 0.", 0.0, default=0.0,
                       ge=0)
    back: bool = _f("Run the return leg too (run-up then run-down) [-].", True, default=True)


class RampDragLaw(BaseModel):
    """Drag law along the ramp: c_i(N) = c_i (N / speed_rpm)^exponent."""

    model_config = STRICT

    exponent: float = _f("p in [-3, 3] [-]: 0 viscous drag, -1 constant drag torque, 1 drag "
                         "torque growing with the square of speed.", 0.0, default=0.0)


class SimulateRequest(PumpRequest):
    """One pump, one initial state: simulate and classify where the motion ends up."""

    stiffness: Literal["finite", "impact"] = _f(
        "Mesh model: `finite` (stiffness kappa, eqs. (1), (6)) or `impact` (the impacting limit "
        "kappa -> infinity of section 3).", "finite", default="finite")
    initial: Literal["plc"] | InitialState | OrbitStart = _f(
        "`plc` (the exact silent steady state; its rigid limit for `impact`), an explicit "
        "state {phi, psi, z}, or a rattle orbit {orbit, m, phase | index} (its state carried "
        "along the exact flight to an integer time).", "plc", default="plc")
    periods: JSONInt = _f(
        "Revolutions in the statistics window [rev]; periods + transient_periods at most "
        f"{CAPS['revolutions']}, and for the finite model (periods + transient_periods) x mesh "
        f"cycles per revolution at most {CAPS['contact_cycles']:.0e}. One request computes for "
        f"at most {REQUEST_WALL_SECONDS:g} s (a 422 naming periods beyond; longer runs: a "
        "simulate job, POST /v1/jobs).", 100, default=100, ge=1, le=CAPS["revolutions"])
    transient_periods: JSONInt = _f(
        "Revolutions discarded before the window [rev]; counts towards the caps of `periods`.",
        0, default=0, ge=0, le=CAPS["revolutions"])
    points: JSONInt = _f("Samples of the returned series over the window [-].", 500, default=500,
                         ge=2, le=CAPS["points"])
    restitution: float = _f("Impact restitution r in (0, 1] (impacting model) [-].", 1.0,
                            default=1.0, gt=0, le=1)
    ramp: RampIn = Field(None, description="Run-up / run-down through a speed ramp (design "
                         "requests, finite-stiffness model): the response is then the ramp's "
                         "(jumps between silent and rattling, per-revolution record); `initial` "
                         "is `plc` or {phi, psi}; periods, transient_periods and restitution are "
                         "not used.")
    drag_law: RampDragLaw = Field(None, description="Drag law along the ramp (default viscous).")


class JumpOut(BaseModel):
    """One jump between silent and rattling motion along the ramp."""

    time_s: float = _f("When [s] (first loss of contact, or last contact change before the "
                       "silence).", 31.6)
    speed_rpm: float = _f("Scheduled speed then [rpm].", 4054.1)
    direction: Literal["up", "down", "hold"] = _f("Speed rising, falling or held [-].", "up")
    from_state: Literal["silent", "rattling"] = _f("Motion before [-].", "silent")
    to_state: Literal["silent", "rattling"] = _f("Motion after [-].", "rattling")
    becomes: Literal["rattle", "silent"] = _f(
        "The state after, as POST /v1/plots/envelope takes its `jumps` (speed_rpm, direction, "
        "becomes) [-].", "rattle")


class RampLegOut(BaseModel):
    """The quasi-static prediction on one leg of the schedule."""

    direction: Literal["up", "down"] = _f("Run-up or run-down [-].", "up")
    speed_rpm: list[float] = _f("Start and end speed of the leg [rpm].", [3000.0, 5000.0])
    acceleration_rpm_per_s: float = _f("dN/dt on the leg [rpm/s].", 66.7)
    margin_one_speeds: list[float] = _f("Speeds where the envelope margin (constant speed) "
                                        "crosses 1 [rpm].", [4004.7])
    ramp_margin_one_speeds: list[float] = _f(
        "Speeds where the ramp margin margin(N) (1 + I_Y dOmega/dt / (c_Y(N) Omega)) crosses 1 "
        "[rpm]: where the silent state is lost at this acceleration.", [4053.9])


class RampSimulateResponse(BaseModel):
    """Run-up / run-down: jumps, the quasi-static prediction and a per-revolution record."""

    model: ModelOut = Field(description="The non-dimensional model of the design (at its speed).")
    reduction: Reduction = _f("Which reduction is exact at the design speed [-].", "2dof")
    jumps: list[JumpOut] = Field(description="Every jump between silent and rattling, in order.")
    quasi_static: list[RampLegOut] = Field(description="Per leg, the predicted loss speeds.")
    initial_state: Literal["silent", "rattling"] = _f("Motion over the first revolutions [-].",
                                                      "silent")
    final_state: Literal["silent", "rattling"] = _f("Motion over the last revolutions [-].",
                                                    "rattling")
    revolutions: int = _f("Revolutions of shaft X over the schedule [-].", 8000)
    contact_changes: int = _f("Contact changes over the schedule [-].", 12000)
    time_s: list[float] = _f("Per sampled revolution: its end time [s].", [0.02])
    speed_rpm: list[float] = _f("Scheduled speed [rpm].", [3000.0])
    silent: list[bool] = _f("Teeth on one face for the whole revolution [-].", [True])
    contact_changes_per_revolution: list[int] = _f("Contact changes in the revolution [-].", [0])
    free_fraction: list[float] = _f("Share of the revolution in freeplay [-].", [0.0])


class AttractorOut(BaseModel):
    """Classification and statistics of the motion in the statistics window."""

    type: str = _f("`PLC` (silent, proven: at the end of the run the teeth provably never "
                   "lose contact again; impacting model: stuck at +beta for ever), `P(m,n+,n-)` "
                   "(the impacts of the window recur with period m <= 8 revolutions to "
                   "tolerance, n+- impacts per period on +-beta), or `unsettled` (neither "
                   "within the run: a transient still running or a motion that does not "
                   "repeat; run longer, e.g. a larger transient_periods). `other`, of earlier "
                   "versions, is no longer produced [-].", "P(1,1,0)")
    m: int | None = _f("Period in revolutions; null for PLC and unsettled [rev].", 1)
    impacts_per_period_plus: int = _f("Impacts per period on the +beta face [-].", 1)
    impacts_per_period_minus: int = _f("Impacts per period on the -beta face (torque reversal) "
                                       "[-].", 0)
    impacts_per_revolution: float = _f("Impacts in the window per revolution [1/rev].", 1.0)
    max_impact_velocity: float = _f("Largest impact speed |Psi| [rad/rev].", 6.3e-4)
    rms_impact_velocity: float = _f("RMS impact speed [rad/rev].", 6.3e-4)
    fraction_out_of_contact: float = _f("Share of the window spent in freeplay [-].", 0.9)
    energy_dissipated_per_revolution: float | None = _f(
        "Kinetic energy lost in impacts per revolution [Ibar rad^2/T_p^2]; null for the finite "
        "model.", 0.0)
    chatter: bool = _f("Impacts accumulated past the chatter cap with the teeth pulling apart "
                       "(run stopped) [-].", False)


class SeriesOut(BaseModel):
    """The motion at equally spaced times over the statistics window."""

    tau: list[float] = _f("Times [rev].", [0.0, 0.5])
    phi: list[float] = _f("Relative displacement Phi [rad].", [1e-4, 1e-4])
    psi: list[float] = _f("Relative velocity Psi [rad/rev].", [0.0, 0.0])
    z: list[float] = _f("Sum of the shaft speeds Z [rad/rev].", [12.57, 12.57])
    regime: list[int] = _f("+1 X drives Y (or stuck at +beta), 0 freeplay, -1 Y drives X [-].",
                           [1, 1])


class SimulateResponse(BaseModel):
    """Attractor, impacts and the downsampled motion of one simulation."""

    model: ModelOut = Field(description="The non-dimensional model used.")
    reduction: Reduction = _f("Which reduction is exact: 1-dof (4), 2-dof (6) or general [-].",
                              "2dof")
    stiffness: Literal["finite", "impact"] = _f("Mesh model used [-].", "finite")
    window: list[float] = _f("Start and end of the statistics window [rev].", [0.0, 100.0])
    attractor: AttractorOut = Field(description="Classification and statistics.")
    impact_times: list[float] = _f("Impact times in the window, the last 10000 at most [rev].",
                                   [0.99])
    impact_velocities: list[float] = _f("Impact speeds |Psi| [rad/rev].", [6.3e-4])
    impact_faces: list[int] = _f("Face of each impact, +1 or -1 [-].", [1])
    truncated: bool = _f("The run stopped early (chatter) [-].", False)
    series: SeriesOut = Field(description="Downsampled motion over the window.")
