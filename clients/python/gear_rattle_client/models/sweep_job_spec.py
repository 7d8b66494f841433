from collections.abc import Mapping
from typing import Any, TypeVar, Optional, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.sweep_job_spec_analysis import SweepJobSpecAnalysis
from ..models.sweep_job_spec_sampling import SweepJobSpecSampling
from ..types import UNSET, Unset
from typing import cast
from typing import cast, Union
from typing import Literal, cast
from typing import Union

if TYPE_CHECKING:
  from ..models.sweep_job_spec_axes import SweepJobSpecAxes
  from ..models.sweep_job_spec_options import SweepJobSpecOptions





T = TypeVar("T", bound="SweepJobSpec")



@_attrs_define
class SweepJobSpec:
    """ A design-space study: a base pump plus axes over any of its fields, sampled on a grid or
    randomly (plain, Latin hypercube or scrambled Sobol), one analysis per sample.

        Attributes:
            kind (Literal['sweep']): Job kind.
            base (Any): The design (or model) every sample starts from: exactly one of `design` or `model`.
            axes (SweepJobSpecAxes): Swept fields: keys of the base `design` or `model`, and their values or ranges [unit of
                each field].
            sampling (Union[Unset, SweepJobSpecSampling]): grid: every combination (axis order as given, the last axis
                fastest); random, lhs (Latin hypercube) or sobol (scrambled, scipy.stats.qmc): `samples` points over the ranges
                (a `values` axis picks among its values). Default: SweepJobSpecSampling.GRID.
            samples (Union[Unset, int]): Number of samples [-] (random, lhs, sobol); see the items limits.
            seed (Union[Unset, int]): Random seed [-] (random, lhs, sobol), 0 to 2^53 - 1; chosen and echoed when omitted.
            analysis (Union[Unset, SweepJobSpecAnalysis]): Analysis run on every sample. Default: SweepJobSpecAnalysis.PLC.
            options (Union[Unset, SweepJobSpecOptions]): Further request keys of the analysis, the same for every sample
                (e.g. m_max, objective, constraints) [units as in that request].
            outputs (Union[Unset, list[str]]): Top-level response fields to keep per sample [-]; default all.
            chunk_size (Union[Unset, int]): Items per chunk [-] (the unit of progress, persistence and cancellation);
                default 100000 for plc, 4 for the slower analyses.
     """

    kind: Literal['sweep']
    base: Any
    axes: 'SweepJobSpecAxes'
    sampling: Union[Unset, SweepJobSpecSampling] = SweepJobSpecSampling.GRID
    samples: Union[Unset, int] = UNSET
    seed: Union[Unset, int] = UNSET
    analysis: Union[Unset, SweepJobSpecAnalysis] = SweepJobSpecAnalysis.PLC
    options: Union[Unset, 'SweepJobSpecOptions'] = UNSET
    outputs: Union[Unset, list[str]] = UNSET
    chunk_size: Union[Unset, int] = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.sweep_job_spec_axes import SweepJobSpecAxes
        from ..models.sweep_job_spec_options import SweepJobSpecOptions
        kind = self.kind

        base: Any
        base = self.base

        axes = self.axes.to_dict()

        sampling: Union[Unset, str] = UNSET
        if not isinstance(self.sampling, Unset):
            sampling = self.sampling.value


        samples = self.samples

        seed = self.seed

        analysis: Union[Unset, str] = UNSET
        if not isinstance(self.analysis, Unset):
            analysis = self.analysis.value


        options: Union[Unset, dict[str, Any]] = UNSET
        if not isinstance(self.options, Unset):
            options = self.options.to_dict()

        outputs: Union[Unset, list[str]] = UNSET
        if not isinstance(self.outputs, Unset):
            outputs = self.outputs



        chunk_size = self.chunk_size


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "kind": kind,
            "base": base,
            "axes": axes,
        })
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
        from ..models.sweep_job_spec_axes import SweepJobSpecAxes
        from ..models.sweep_job_spec_options import SweepJobSpecOptions
        d = dict(src_dict)
        kind = cast(Literal['sweep'] , d.pop("kind"))
        if kind != 'sweep':
            raise ValueError(f"kind must match const 'sweep', got '{kind}'")

        def _parse_base(data: object) -> Any:
            return cast(Any, data)

        base = _parse_base(d.pop("base"))


        axes = SweepJobSpecAxes.from_dict(d.pop("axes"))




        _sampling = d.pop("sampling", UNSET)
        sampling: Union[Unset, SweepJobSpecSampling]
        if isinstance(_sampling,  Unset):
            sampling = UNSET
        else:
            sampling = SweepJobSpecSampling(_sampling)




        samples = d.pop("samples", UNSET)

        seed = d.pop("seed", UNSET)

        _analysis = d.pop("analysis", UNSET)
        analysis: Union[Unset, SweepJobSpecAnalysis]
        if isinstance(_analysis,  Unset):
            analysis = UNSET
        else:
            analysis = SweepJobSpecAnalysis(_analysis)




        _options = d.pop("options", UNSET)
        options: Union[Unset, SweepJobSpecOptions]
        if isinstance(_options,  Unset):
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

