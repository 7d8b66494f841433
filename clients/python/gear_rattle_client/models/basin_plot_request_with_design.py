from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..models.basin_plot_request_with_design_stiffness import BasinPlotRequestWithDesignStiffness
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.design_in import DesignIn


T = TypeVar("T", bound="BasinPlotRequestWithDesign")


@_attrs_define
class BasinPlotRequestWithDesign:
    """BasinPlotRequest given by `design`. A basin-of-attraction map (impacting or finite-stiffness model) over initial
    (Phi, Psi):
    exactly one of `design`, `model` (the map is computed within the request's compute budget:
    at most 12 x 12 starts and 640000 start-revolutions) or `job_id` (a finished basins job of
    POST /v1/jobs, up to 200 x 200 starts, drawn as stored). Each start runs until its
    attractor is identified (proven PLC, or a periodic impact sequence) or its revolutions are
    spent (`unsettled`).

        Attributes:
            design (DesignIn): A pump design in SI units: two shafts coupled by a 1:1 spur-gear pair with backlash.
            model (None | Unset): Not allowed together with `design`: give exactly one of `design`, `job_id`, `model`.
            job_id (None | Unset): Not allowed together with `design`: give exactly one of `design`, `job_id`, `model`.
            n_phi (int | Unset): Initial Phi values across [-beta, beta] [-]. Default: 8.
            n_psi (int | Unset): Initial Psi values [-] (range +-4 P(1,1,0) impact velocities). Default: 8.
            periods (int | Unset): The last revolutions of each start's budget, where a start not yet identified gets the
                periodicity test [rev]. Default: 20.
            transient_periods (int | Unset): Revolutions each start may run before those `periods` [rev]; a start identified
                earlier (proven PLC, or converged impacts) stops there; one still unidentified after periods + transient_periods
                is `unsettled` (rattle orbits with multipliers near 1 can need ~10^4 revolutions at delta = 1e-2). n_phi x n_psi
                x (periods + transient_periods) at most 640000 (422 naming transient_periods beyond; larger maps: a basins job).
                Default: 1980.
            stiffness (BasinPlotRequestWithDesignStiffness | Unset): `impact`: the impacting model (kappa -> infinity);
                `finite`: the finite-stiffness model at the pump's kappa (more work per start: within the request's compute
                budget only for small maps). Default: "impact".
            width (int | Unset): Image width [px] (PNG at 100 dpi; SVG the same size in pt * 100/72). Default: 800.
    """

    design: DesignIn
    model: None | Unset = UNSET
    job_id: None | Unset = UNSET
    n_phi: int | Unset = UNSET
    n_psi: int | Unset = UNSET
    periods: int | Unset = UNSET
    transient_periods: int | Unset = UNSET
    stiffness: BasinPlotRequestWithDesignStiffness | Unset = UNSET
    width: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        design = self.design.to_dict()

        model = self.model

        job_id = self.job_id

        n_phi = self.n_phi

        n_psi = self.n_psi

        periods = self.periods

        transient_periods = self.transient_periods

        stiffness: str | Unset = UNSET
        if not isinstance(self.stiffness, Unset):
            stiffness = self.stiffness.value

        width = self.width

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "design": design,
            }
        )
        if model is not UNSET:
            field_dict["model"] = model
        if job_id is not UNSET:
            field_dict["job_id"] = job_id
        if n_phi is not UNSET:
            field_dict["n_phi"] = n_phi
        if n_psi is not UNSET:
            field_dict["n_psi"] = n_psi
        if periods is not UNSET:
            field_dict["periods"] = periods
        if transient_periods is not UNSET:
            field_dict["transient_periods"] = transient_periods
        if stiffness is not UNSET:
            field_dict["stiffness"] = stiffness
        if width is not UNSET:
            field_dict["width"] = width

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_in import DesignIn

        d = dict(src_dict)
        design = DesignIn.from_dict(d.pop("design"))

        model = d.pop("model", UNSET)

        job_id = d.pop("job_id", UNSET)

        n_phi = d.pop("n_phi", UNSET)

        n_psi = d.pop("n_psi", UNSET)

        periods = d.pop("periods", UNSET)

        transient_periods = d.pop("transient_periods", UNSET)

        _stiffness = d.pop("stiffness", UNSET)
        stiffness: BasinPlotRequestWithDesignStiffness | Unset
        if isinstance(_stiffness, Unset):
            stiffness = UNSET
        else:
            stiffness = BasinPlotRequestWithDesignStiffness(_stiffness)

        width = d.pop("width", UNSET)

        basin_plot_request_with_design = cls(
            design=design,
            model=model,
            job_id=job_id,
            n_phi=n_phi,
            n_psi=n_psi,
            periods=periods,
            transient_periods=transient_periods,
            stiffness=stiffness,
            width=width,
        )

        return basin_plot_request_with_design
