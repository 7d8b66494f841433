from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..models.sweep_job_spec_analysis import SweepJobSpecAnalysis
from ..models.sweep_job_spec_sampling import SweepJobSpecSampling
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.sweep_base_with_design import SweepBaseWithDesign
    from ..models.sweep_base_with_model import SweepBaseWithModel
    from ..models.sweep_job_spec_axes import SweepJobSpecAxes
    from ..models.sweep_job_spec_options import SweepJobSpecOptions


T = TypeVar("T", bound="SweepJobSpec")


@_attrs_define
class SweepJobSpec:
    """A design-space study: a base pump plus axes over any of its fields, sampled on a grid or
    randomly (plain, Latin hypercube or scrambled Sobol), one analysis per sample.

        Attributes:
            kind (Literal['sweep']): Job kind.
            base (SweepBaseWithDesign | SweepBaseWithModel): The design (or model) every sample starts from: exactly one of
                `design` or `model`.
            axes (SweepJobSpecAxes): Swept fields: keys of the base `design` or `model`, and their values or ranges [unit of
                each field].
            sampling (SweepJobSpecSampling | Unset): grid: every combination (axis order as given, the last axis fastest);
                random, lhs (Latin hypercube) or sobol (scrambled, scipy.stats.qmc): `samples` points over the ranges (a
                `values` axis picks among its values). Default: "grid".
            samples (int | Unset): Number of samples [-] (random, lhs, sobol); see the items limits.
            seed (int | Unset): Random seed [-] (random, lhs, sobol), 0 to 2^53 - 1; chosen and echoed when omitted.
            analysis (SweepJobSpecAnalysis | Unset): Analysis run on every sample. Default: "plc".
            options (SweepJobSpecOptions | Unset): Further request keys of the analysis, the same for every sample (e.g.
                m_max, objective, constraints) [units as in that request].
            outputs (list[str] | Unset): Top-level response fields to keep per sample [-]; default all.
            chunk_size (int | Unset): Items per chunk [-] (the unit of progress, persistence and cancellation); default
                100000 for plc, 4 for the slower analyses.
    """

    kind: Literal["sweep"]
    base: SweepBaseWithDesign | SweepBaseWithModel
    axes: SweepJobSpecAxes
    sampling: SweepJobSpecSampling | Unset = UNSET
    samples: int | Unset = UNSET
    seed: int | Unset = UNSET
    analysis: SweepJobSpecAnalysis | Unset = UNSET
    options: SweepJobSpecOptions | Unset = UNSET
    outputs: list[str] | Unset = UNSET
    chunk_size: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.sweep_base_with_design import SweepBaseWithDesign

        kind = self.kind

        base: dict[str, Any]
        if isinstance(self.base, SweepBaseWithDesign):
            base = self.base.to_dict()
        else:
            base = self.base.to_dict()

        axes = self.axes.to_dict()

        sampling: str | Unset = UNSET
        if not isinstance(self.sampling, Unset):
            sampling = self.sampling.value

        samples = self.samples

        seed = self.seed

        analysis: str | Unset = UNSET
        if not isinstance(self.analysis, Unset):
            analysis = self.analysis.value

        options: dict[str, Any] | Unset = UNSET
        if not isinstance(self.options, Unset):
            options = self.options.to_dict()

        outputs: list[str] | Unset = UNSET
        if not isinstance(self.outputs, Unset):
            outputs = self.outputs

        chunk_size = self.chunk_size

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "base": base,
                "axes": axes,
            }
        )
        if sampling is not UNSET:
            field_dict["sampling"] = sampling
        if samples is not UNSET:
            field_dict["samples"] = samples
        if seed is not UNSET:
            field_dict["seed"] = seed
        if analysis is not UNSET:
            field_dict["analysis"] = analysis
        if options is not UNSET:
            field_dict["options"] = options
        if outputs is not UNSET:
            field_dict["outputs"] = outputs
        if chunk_size is not UNSET:
            field_dict["chunk_size"] = chunk_size

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.sweep_base_with_design import SweepBaseWithDesign
        from ..models.sweep_base_with_model import SweepBaseWithModel
        from ..models.sweep_job_spec_axes import SweepJobSpecAxes
        from ..models.sweep_job_spec_options import SweepJobSpecOptions

        d = dict(src_dict)
        kind = cast(Literal["sweep"], d.pop("kind"))
        if kind != "sweep":
            raise ValueError(f"kind must match const 'sweep', got '{kind}'")

        def _parse_base(data: object) -> SweepBaseWithDesign | SweepBaseWithModel:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_sweep_base_type_0 = SweepBaseWithDesign.from_dict(data)

                return componentsschemas_sweep_base_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_sweep_base_type_1 = SweepBaseWithModel.from_dict(data)

            return componentsschemas_sweep_base_type_1

        base = _parse_base(d.pop("base"))

        axes = SweepJobSpecAxes.from_dict(d.pop("axes"))

        _sampling = d.pop("sampling", UNSET)
        sampling: SweepJobSpecSampling | Unset
        if isinstance(_sampling, Unset):
            sampling = UNSET
        else:
            sampling = SweepJobSpecSampling(_sampling)

        samples = d.pop("samples", UNSET)

        seed = d.pop("seed", UNSET)

        _analysis = d.pop("analysis", UNSET)
        analysis: SweepJobSpecAnalysis | Unset
        if isinstance(_analysis, Unset):
            analysis = UNSET
        else:
            analysis = SweepJobSpecAnalysis(_analysis)

        _options = d.pop("options", UNSET)
        options: SweepJobSpecOptions | Unset
        if isinstance(_options, Unset):
            options = UNSET
        else:
            options = SweepJobSpecOptions.from_dict(_options)

        outputs = cast(list[str], d.pop("outputs", UNSET))

        chunk_size = d.pop("chunk_size", UNSET)

        sweep_job_spec = cls(
            kind=kind,
            base=base,
            axes=axes,
            sampling=sampling,
            samples=samples,
            seed=seed,
            analysis=analysis,
            options=options,
            outputs=outputs,
            chunk_size=chunk_size,
        )

        return sweep_job_spec
