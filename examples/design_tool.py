"""A design tool on the generated Python client: evaluate a pump, find the mass change that
makes it silent, and save the plots.

    python3 -m uv run --frozen python examples/design_tool.py [--url http://127.0.0.1:8000] \
        [--out plots/] [--margin 1.5]

Needs a running service (`python3 -m uv run --frozen gear-rattle serve`). The script adds the
generated client clients/python to the path; its dependencies attrs, httpx and python-dateutil
are in the project's dev group, which `uv run` installs (a bare `python3` lacks httpx). The
pump below rattles: its eccentricity is above the critical one.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "clients" / "python"))

from gear_rattle_client import Client  # noqa: E402
from gear_rattle_client.api.analyses import analyse_report  # noqa: E402
from gear_rattle_client.api.optimise import optimise_mass  # noqa: E402
from gear_rattle_client.api.plots import plot_existence, plot_time_series  # noqa: E402
from gear_rattle_client.models import (  # noqa: E402
    DesignIn,
    ErrorResponse,
    ExistencePlotRequestWithDesign,
    OptimiseMassRequest,
    ReportRequestWithDesign,
    SeriesPlotRequestWithDesign,
)

PUMP = {"inertia_x": 0.06, "inertia_y": 0.04, "damping_x": 2.5e-4, "damping_y": 2.5e-4,
        "mesh_stiffness": 5.0e7, "pitch_radius": 0.05, "backlash": 2.0e-5,
        "eccentricity": 1.8e-6, "speed_rpm": 3000.0}


def check(result):
    """The parsed body, or exit with the service's error (field, value, rule)."""
    if isinstance(result, ErrorResponse):
        sys.exit("service rejected the request: " + "; ".join(d.msg for d in result.detail))
    return result


def save_plot(client: Client, route, body, path: Path) -> str:
    resp = route.sync_detailed(client=client, body=body)
    if resp.status_code != 200:
        sys.exit(f"{path.name}: HTTP {resp.status_code} {resp.content[:300]!r}")
    path.write_bytes(resp.parsed.payload.read())
    return resp.headers.get("x-pump-point", "")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--url", default="http://127.0.0.1:8000", help="service base URL")
    ap.add_argument("--out", default="plots", help="folder for the PNG files")
    ap.add_argument("--margin", type=float, default=1.1,
                    help="required margin epsilon_crit / epsilon after the change [-]")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    with Client(base_url=args.url, timeout=120.0) as client:
        # 1. evaluate the pump as designed
        rep = check(analyse_report.sync(
            client=client, body=ReportRequestWithDesign(design=DesignIn(**PUMP), m_max=3)))
        stable = [f"{o.type_.value} m={o.m} {o.phase.value if o.phase else ''}".strip()
                  for o in rep.orbits if o.admissible and o.stable]
        print(f"as designed: verdict {rep.verdict.value}, margin {rep.margin:.3f}, "
              f"e_crit {rep.eccentricity_crit:.3e} m; stable rattle orbits: {stable or 'none'}")

        # 2. the least inertia change that reaches the target margin (a pure redistribution
        #    first; if that cannot reach it, allow adding up to 10 % of the total inertia)
        total = PUMP["inertia_x"] + PUMP["inertia_y"]
        attempts = [{"max_removal_fraction_x": 0.3, "max_removal_fraction_y": 0.3,
                     "total_change_min": 0.0, "total_change_max": 0.0},
                    {"max_removal_fraction_x": 0.3, "max_removal_fraction_y": 0.3,
                     "max_addition_x": 0.1 * total, "max_addition_y": 0.1 * total}]
        for cons in attempts:
            req = OptimiseMassRequest.from_dict({"design": PUMP, "objective": "min_modification",
                                                 "target_margin": args.margin,
                                                 "constraints": cons})
            opt = check(optimise_mass.sync(client=client, body=req))
            if opt.status.value == "optimal":
                break
        if opt.status.value != "optimal":
            print(f"no inertia change within the limits reaches margin {args.margin} "
                  f"({opt.solver.message or opt.status.value})")
            return 1
        silent = opt.design_optimised.to_dict()
        print(f"change: dI_X = {opt.delta_inertia_x:+.5f} kg m^2, dI_Y = "
              f"{opt.delta_inertia_y:+.5f} kg m^2 -> margin {opt.margin_before:.3f} -> "
              f"{opt.margin_after:.3f}; active: {[a.name for a in opt.active_constraints]}")
        after = check(analyse_report.sync(
            client=client, body=ReportRequestWithDesign(design=DesignIn(**silent), m_max=3)))
        print(f"after the change: verdict {after.verdict.value}, margin {after.margin:.3f}")

        # 3. the plots: existence diagrams before and after, Phi time series of both
        for tag, design in (("before", PUMP), ("after", silent)):
            pt = save_plot(client, plot_existence, ExistencePlotRequestWithDesign.from_dict(
                {"design": design, "periods": [1, 2]}), out / f"existence_{tag}.png")
            save_plot(client, plot_time_series, SeriesPlotRequestWithDesign.from_dict(
                {"design": design, "initial": "plc", "stiffness": "finite", "periods": 4}),
                out / f"time_series_{tag}.png")
            print(f"saved {out}/existence_{tag}.png (pump at {pt}) and time_series_{tag}.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
