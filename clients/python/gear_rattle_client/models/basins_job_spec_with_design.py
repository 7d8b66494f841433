from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..models.basins_job_spec_with_design_stiffness import BasinsJobSpecWithDesignStiffness
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.design_in import DesignIn


T = TypeVar("T", bound="BasinsJobSpecWithDesign")


@_attrs_define
class BasinsJobSpecWithDesign:
    """BasinsJobSpec given by `design`. Basins of attraction of one pump (impacting model, or the finite-stiffness model)
    over a
    grid of initial (Phi, Psi); one result per row of initial Psi.

        Attributes:
            kind (Literal['basins']): Job kind.
            design (DesignIn): A pump design in SI units: two shafts coupled by a 1:1 spur-gear pair with backlash.
            model (None | Unset): Not allowed together with `design`: give exactly one of `design`, `model`.
            n_phi (int | Unset): Grid points in initial Phi [-]. Default: 50.
            n_psi (int | Unset): Grid points in initial Psi [-] (one result row each). Default: 50.
            phi_range (list[float] | Unset): Range of initial Phi as fractions of the half backlash beta [-], both ends in
                [-1, 1] (in either order); default [-1, 1], the whole freeplay band.
            psi_range (list[float] | Unset): Range of initial Psi [rad/rev] (in either order); default +-4 x the P(1,1,0)
                impact velocity.
            periods (int | Unset): The last revolutions of each start's budget, where a start not yet identified gets the
                periodicity test [rev]. Default: 100.
            transient_periods (int | Unset): Revolutions each start may run before those `periods` [rev]; a start identified
                earlier (proven PLC, or converged impacts) stops there, one not identified within periods + transient_periods is
                `unsettled`. Default: 1900.
            restitution (float | Unset): Impact restitution r in (0, 1] [-] (impacting model only). Default: 1.0.
            z (float | Unset): Initial Z = theta_X' + theta_Y' of every start [rad/rev]. Default: 12.566370614359172.
            stiffness (BasinsJobSpecWithDesignStiffness | Unset): `impact`: the impacting model (kappa -> infinity,
                restitution r); `finite`: the finite-stiffness model at the pump's kappa (exact event-driven integration; about
                100x the work per start at kappa = 1e3; starts x revolutions x mesh cycles per revolution must be <= 5e8).
                Default: "impact".
            chunk_size (int | Unset): Rows of initial Psi per chunk [-]; default 1.
    """

    kind: Literal["basins"]
    design: DesignIn
    model: None | Unset = UNSET
    n_phi: int | Unset = UNSET
    n_psi: int | Unset = UNSET
    phi_range: list[float] | Unset = UNSET
    psi_range: list[float] | Unset = UNSET
    periods: int | Unset = UNSET
    transient_periods: int | Unset = UNSET
    restitution: float | Unset = UNSET
    z: float | Unset = UNSET
    stiffness: BasinsJobSpecWithDesignStiffness | Unset = UNSET
    chunk_size: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        design = self.design.to_dict()

        model = self.model

        n_phi = self.n_phi

        n_psi = self.n_psi

        phi_range: list[float] | Unset = UNSET
        if not isinstance(self.phi_range, Unset):
            phi_range = self.phi_range

        psi_range: list[float] | Unset = UNSET
        if not isinstance(self.psi_range, Unset):
            psi_range = self.psi_range

        periods = self.periods

        transient_periods = self.transient_periods

        restitution = self.restitution

        z = self.z

        stiffness: str | Unset = UNSET
        if not isinstance(self.stiffness, Unset):
            stiffness = self.stiffness.value

        chunk_size = self.chunk_size

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "design": design,
            }
        )
        if model is not UNSET:
            field_dict["model"] = model
        if n_phi is not UNSET:
            field_dict["n_phi"] = n_phi
        if n_psi is not UNSET:
            field_dict["n_psi"] = n_psi
        if phi_range is not UNSET:
            field_dict["phi_range"] = phi_range
        if psi_range is not UNSET:
            field_dict["psi_range"] = psi_range
        if periods is not UNSET:
            field_dict["periods"] = periods
        if transient_periods is not UNSET:
            field_dict["transient_periods"] = transient_periods
        if restitution is not UNSET:
            field_dict["restitution"] = restitution
        if z is not UNSET:
            field_dict["z"] = z
        if stiffness is not UNSET:
            field_dict["stiffness"] = stiffness
        if chunk_size is not UNSET:
            field_dict["chunk_size"] = chunk_size

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_in import DesignIn

        d = dict(src_dict)
        kind = cast(Literal["basins"], d.pop("kind"))
        if kind != "basins":
            raise ValueError(f"kind must match const 'basins', got '{kind}'")

        design = DesignIn.from_dict(d.pop("design"))

        model = d.pop("model", UNSET)

        n_phi = d.pop("n_phi", UNSET)

        n_psi = d.pop("n_psi", UNSET)

        phi_range = cast(list[float], d.pop("phi_range", UNSET))

        psi_range = cast(list[float], d.pop("psi_range", UNSET))

        periods = d.pop("periods", UNSET)

        transient_periods = d.pop("transient_periods", UNSET)

        restitution = d.pop("restitution", UNSET)

        z = d.pop("z", UNSET)

        _stiffness = d.pop("stiffness", UNSET)
        stiffness: BasinsJobSpecWithDesignStiffness | Unset
        if isinstance(_stiffness, Unset):
            stiffness = UNSET
        else:
            stiffness = BasinsJobSpecWithDesignStiffness(_stiffness)

        chunk_size = d.pop("chunk_size", UNSET)

        basins_job_spec_with_design = cls(
            kind=kind,
            design=design,
            model=model,
            n_phi=n_phi,
            n_psi=n_psi,
            phi_range=phi_range,
            psi_range=psi_range,
            periods=periods,
            transient_periods=transient_periods,
            restitution=restitution,
            z=z,
            stiffness=stiffness,
            chunk_size=chunk_size,
        )

        return basins_job_spec_with_design
