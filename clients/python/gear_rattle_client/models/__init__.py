""" Contains all the data models used in inputs/outputs """

from .active_constraint_out import ActiveConstraintOut
from .active_constraint_out_side import ActiveConstraintOutSide
from .attractor_out import AttractorOut
from .axis_bin import AxisBin
from .axis_summary import AxisSummary
from .batch_job_spec import BatchJobSpec
from .batch_job_spec_analysis import BatchJobSpecAnalysis
from .batch_request_type_1 import BatchRequestType1
from .batch_request_type_2 import BatchRequestType2
from .batch_response import BatchResponse
from .batch_response_analysis import BatchResponseAnalysis
from .batch_response_columns_type_0 import BatchResponseColumnsType0
from .closed_forms import ClosedForms
from .design_columns import DesignColumns
from .design_in import DesignIn
from .design_out import DesignOut
from .epsilon_stats import EpsilonStats
from .error_detail import ErrorDetail
from .error_response import ErrorResponse
from .fractions import Fractions
from .get_job_results_format_type_0 import GetJobResultsFormatType0
from .health import Health
from .initial_state import InitialState
from .item_error import ItemError
from .item_error_info import ItemErrorInfo
from .job_list import JobList
from .job_out import JobOut
from .job_out_kind import JobOutKind
from .job_out_status import JobOutStatus
from .list_jobs_status_type_0 import ListJobsStatusType0
from .mass_constraints_in import MassConstraintsIn
from .mass_constraints_in_rattle_form import MassConstraintsInRattleForm
from .model_columns import ModelColumns
from .model_in import ModelIn
from .model_out import ModelOut
from .multiplier import Multiplier
from .optimise_mass_request import OptimiseMassRequest
from .optimise_mass_request_objective import OptimiseMassRequestObjective
from .optimise_mass_response import OptimiseMassResponse
from .optimise_mass_response_objective import OptimiseMassResponseObjective
from .optimise_mass_response_rattle_check_type_0 import OptimiseMassResponseRattleCheckType0
from .optimise_mass_response_reduction import OptimiseMassResponseReduction
from .optimise_mass_response_status import OptimiseMassResponseStatus
from .orbit_out import OrbitOut
from .orbit_out_asymptotic import OrbitOutAsymptotic
from .orbit_out_phase_type_0 import OrbitOutPhaseType0
from .orbit_out_type import OrbitOutType
from .orbit_start import OrbitStart
from .orbit_start_orbit import OrbitStartOrbit
from .orbit_start_phase import OrbitStartPhase
from .plc_response import PlcResponse
from .plc_response_reduction import PlcResponseReduction
from .plot_basins_format_type_0 import PlotBasinsFormatType0
from .plot_existence_format_type_0 import PlotExistenceFormatType0
from .plot_sweep_format_type_0 import PlotSweepFormatType0
from .plot_time_series_format_type_0 import PlotTimeSeriesFormatType0
from .progress import Progress
from .rattle_response import RattleResponse
from .rattle_response_reduction import RattleResponseReduction
from .report_response import ReportResponse
from .report_response_reduction import ReportResponseReduction
from .report_response_verdict import ReportResponseVerdict
from .results_page import ResultsPage
from .results_page_results_item import ResultsPageResultsItem
from .results_page_status import ResultsPageStatus
from .series_out import SeriesOut
from .simulate_response import SimulateResponse
from .simulate_response_reduction import SimulateResponseReduction
from .simulate_response_stiffness import SimulateResponseStiffness
from .solver_info_out import SolverInfoOut
from .solver_info_out_status import SolverInfoOutStatus
from .state_in import StateIn
from .sweep_axis_in import SweepAxisIn
from .sweep_job_spec import SweepJobSpec
from .sweep_job_spec_analysis import SweepJobSpecAnalysis
from .sweep_job_spec_axes import SweepJobSpecAxes
from .sweep_job_spec_options import SweepJobSpecOptions
from .sweep_job_spec_sampling import SweepJobSpecSampling
from .sweep_plot_request import SweepPlotRequest
from .sweep_point_in import SweepPointIn
from .sweep_summary import SweepSummary
from .sweep_summary_status import SweepSummaryStatus

__all__ = (
    "ActiveConstraintOut",
    "ActiveConstraintOutSide",
    "AttractorOut",
    "AxisBin",
    "AxisSummary",
    "BatchJobSpec",
    "BatchJobSpecAnalysis",
    "BatchRequestType1",
    "BatchRequestType2",
    "BatchResponse",
    "BatchResponseAnalysis",
    "BatchResponseColumnsType0",
    "ClosedForms",
    "DesignColumns",
    "DesignIn",
    "DesignOut",
    "EpsilonStats",
    "ErrorDetail",
    "ErrorResponse",
    "Fractions",
    "GetJobResultsFormatType0",
    "Health",
    "InitialState",
    "ItemError",
    "ItemErrorInfo",
    "JobList",
    "JobOut",
    "JobOutKind",
    "JobOutStatus",
    "ListJobsStatusType0",
    "MassConstraintsIn",
    "MassConstraintsInRattleForm",
    "ModelColumns",
    "ModelIn",
    "ModelOut",
    "Multiplier",
    "OptimiseMassRequest",
    "OptimiseMassRequestObjective",
    "OptimiseMassResponse",
    "OptimiseMassResponseObjective",
    "OptimiseMassResponseRattleCheckType0",
    "OptimiseMassResponseReduction",
    "OptimiseMassResponseStatus",
    "OrbitOut",
    "OrbitOutAsymptotic",
    "OrbitOutPhaseType0",
    "OrbitOutType",
    "OrbitStart",
    "OrbitStartOrbit",
    "OrbitStartPhase",
    "PlcResponse",
    "PlcResponseReduction",
    "PlotBasinsFormatType0",
    "PlotExistenceFormatType0",
    "PlotSweepFormatType0",
    "PlotTimeSeriesFormatType0",
    "Progress",
    "RattleResponse",
    "RattleResponseReduction",
    "ReportResponse",
    "ReportResponseReduction",
    "ReportResponseVerdict",
    "ResultsPage",
    "ResultsPageResultsItem",
    "ResultsPageStatus",
    "SeriesOut",
    "SimulateResponse",
    "SimulateResponseReduction",
    "SimulateResponseStiffness",
    "SolverInfoOut",
    "SolverInfoOutStatus",
    "StateIn",
    "SweepAxisIn",
    "SweepJobSpec",
    "SweepJobSpecAnalysis",
    "SweepJobSpecAxes",
    "SweepJobSpecOptions",
    "SweepJobSpecSampling",
    "SweepPlotRequest",
    "SweepPointIn",
    "SweepSummary",
    "SweepSummaryStatus",
)
