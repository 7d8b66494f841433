"""Contains all the data models used in inputs/outputs"""

from .active_constraint_out import ActiveConstraintOut
from .active_constraint_out_side import ActiveConstraintOutSide
from .attractor_out import AttractorOut
from .axis_bin import AxisBin
from .axis_summary import AxisSummary
from .axis_with_start_stop import AxisWithStartStop
from .axis_with_start_stop_scale import AxisWithStartStopScale
from .axis_with_values import AxisWithValues
from .axis_with_values_scale import AxisWithValuesScale
from .basin_plot_request_with_design import BasinPlotRequestWithDesign
from .basin_plot_request_with_design_stiffness import BasinPlotRequestWithDesignStiffness
from .basin_plot_request_with_job_id import BasinPlotRequestWithJobId
from .basin_plot_request_with_job_id_stiffness import BasinPlotRequestWithJobIdStiffness
from .basin_plot_request_with_model import BasinPlotRequestWithModel
from .basin_plot_request_with_model_stiffness import BasinPlotRequestWithModelStiffness
from .basins_job_spec_with_design import BasinsJobSpecWithDesign
from .basins_job_spec_with_design_stiffness import BasinsJobSpecWithDesignStiffness
from .basins_job_spec_with_model import BasinsJobSpecWithModel
from .basins_job_spec_with_model_stiffness import BasinsJobSpecWithModelStiffness
from .batch_job_spec import BatchJobSpec
from .batch_job_spec_analysis import BatchJobSpecAnalysis
from .batch_request_with_columns import BatchRequestWithColumns
from .batch_request_with_columns_analysis import BatchRequestWithColumnsAnalysis
from .batch_request_with_design_columns import BatchRequestWithDesignColumns
from .batch_request_with_design_columns_analysis import BatchRequestWithDesignColumnsAnalysis
from .batch_request_with_items import BatchRequestWithItems
from .batch_request_with_items_analysis import BatchRequestWithItemsAnalysis
from .batch_response import BatchResponse
from .batch_response_analysis import BatchResponseAnalysis
from .batch_response_columns_type_0 import BatchResponseColumnsType0
from .bifurcation_plot_request_with_design import BifurcationPlotRequestWithDesign
from .bifurcation_plot_request_with_design_parameter import BifurcationPlotRequestWithDesignParameter
from .bifurcation_plot_request_with_design_quantity import BifurcationPlotRequestWithDesignQuantity
from .bifurcation_plot_request_with_model import BifurcationPlotRequestWithModel
from .bifurcation_plot_request_with_model_parameter import BifurcationPlotRequestWithModelParameter
from .bifurcation_plot_request_with_model_quantity import BifurcationPlotRequestWithModelQuantity
from .boundaries_request_with_design import BoundariesRequestWithDesign
from .boundaries_request_with_design_parameter import BoundariesRequestWithDesignParameter
from .boundaries_request_with_model import BoundariesRequestWithModel
from .boundaries_request_with_model_parameter import BoundariesRequestWithModelParameter
from .boundaries_response import BoundariesResponse
from .boundaries_response_p111_status import BoundariesResponseP111Status
from .boundaries_response_parameter import BoundariesResponseParameter
from .boundaries_response_reduction import BoundariesResponseReduction
from .boundary_plot_request_with_design import BoundaryPlotRequestWithDesign
from .boundary_plot_request_with_design_parameters_item import BoundaryPlotRequestWithDesignParametersItem
from .boundary_plot_request_with_model import BoundaryPlotRequestWithModel
from .boundary_plot_request_with_model_parameters_item import BoundaryPlotRequestWithModelParametersItem
from .branch import Branch
from .branch_event import BranchEvent
from .branch_event_face_type_0 import BranchEventFaceType0
from .branch_event_kind import BranchEventKind
from .branch_event_phase_type_0 import BranchEventPhaseType0
from .branch_point import BranchPoint
from .branch_point_phase_type_0 import BranchPointPhaseType0
from .certificate_out import CertificateOut
from .closed_forms import ClosedForms
from .coexistence_in import CoexistenceIn
from .coexistence_out import CoexistenceOut
from .continuation_request_with_design import ContinuationRequestWithDesign
from .continuation_request_with_design_parameter import ContinuationRequestWithDesignParameter
from .continuation_request_with_model import ContinuationRequestWithModel
from .continuation_request_with_model_parameter import ContinuationRequestWithModelParameter
from .continuation_response import ContinuationResponse
from .continuation_response_reduction import ContinuationResponseReduction
from .curve import Curve
from .curve_face_type_0 import CurveFaceType0
from .curve_kind import CurveKind
from .curve_out import CurveOut
from .curve_phase_type_0 import CurvePhaseType0
from .curves_request_with_design import CurvesRequestWithDesign
from .curves_request_with_design_parameters_item import CurvesRequestWithDesignParametersItem
from .curves_request_with_model import CurvesRequestWithModel
from .curves_request_with_model_parameters_item import CurvesRequestWithModelParametersItem
from .curves_response import CurvesResponse
from .curves_response_reason import CurvesResponseReason
from .design_columns import DesignColumns
from .design_in import DesignIn
from .design_out import DesignOut
from .distribution_in import DistributionIn
from .distribution_in_kind import DistributionInKind
from .download_job_results_format import DownloadJobResultsFormat
from .drag_law import DragLaw
from .envelope_plot_request import EnvelopePlotRequest
from .envelope_request import EnvelopeRequest
from .envelope_response import EnvelopeResponse
from .envelope_response_probability_method_type_0 import EnvelopeResponseProbabilityMethodType0
from .epsilon_stats import EpsilonStats
from .error_detail import ErrorDetail
from .error_response import ErrorResponse
from .event_out import EventOut
from .event_out_becomes import EventOutBecomes
from .event_out_face_type_0 import EventOutFaceType0
from .event_out_kind import EventOutKind
from .event_out_orbit import EventOutOrbit
from .event_out_phase_type_0 import EventOutPhaseType0
from .existence_plot_request_with_design import ExistencePlotRequestWithDesign
from .existence_plot_request_with_model import ExistencePlotRequestWithModel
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
from .jump_in import JumpIn
from .jump_in_becomes import JumpInBecomes
from .jump_in_direction import JumpInDirection
from .jump_out import JumpOut
from .jump_out_becomes import JumpOutBecomes
from .jump_out_direction import JumpOutDirection
from .jump_out_from_state import JumpOutFromState
from .jump_out_to_state import JumpOutToState
from .list_jobs_status_type_0 import ListJobsStatusType0
from .margin_out import MarginOut
from .margin_out_direction import MarginOutDirection
from .margin_out_parameter import MarginOutParameter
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
from .orbit_spec_in import OrbitSpecIn
from .orbit_spec_in_orbit import OrbitSpecInOrbit
from .orbit_spec_in_phase import OrbitSpecInPhase
from .orbit_start import OrbitStart
from .orbit_start_orbit import OrbitStartOrbit
from .orbit_start_phase import OrbitStartPhase
from .plc_request_with_design import PlcRequestWithDesign
from .plc_request_with_model import PlcRequestWithModel
from .plc_response import PlcResponse
from .plc_response_reduction import PlcResponseReduction
from .plot_basins_format_type_0 import PlotBasinsFormatType0
from .plot_bifurcation_format_type_0 import PlotBifurcationFormatType0
from .plot_boundaries_format_type_0 import PlotBoundariesFormatType0
from .plot_envelope_format_type_0 import PlotEnvelopeFormatType0
from .plot_existence_format_type_0 import PlotExistenceFormatType0
from .plot_production_format_type_0 import PlotProductionFormatType0
from .plot_sweep_format_type_0 import PlotSweepFormatType0
from .plot_time_series_format_type_0 import PlotTimeSeriesFormatType0
from .production_plot_request import ProductionPlotRequest
from .production_spread import ProductionSpread
from .progress import Progress
from .quantity_distribution import QuantityDistribution
from .quantity_distribution_kind import QuantityDistributionKind
from .quantity_distribution_quantity import QuantityDistributionQuantity
from .ramp_drag_law import RampDragLaw
from .ramp_in import RampIn
from .ramp_leg_out import RampLegOut
from .ramp_leg_out_direction import RampLegOutDirection
from .ramp_simulate_response import RampSimulateResponse
from .ramp_simulate_response_final_state import RampSimulateResponseFinalState
from .ramp_simulate_response_initial_state import RampSimulateResponseInitialState
from .ramp_simulate_response_reduction import RampSimulateResponseReduction
from .rattle_request_with_design import RattleRequestWithDesign
from .rattle_request_with_model import RattleRequestWithModel
from .rattle_response import RattleResponse
from .rattle_response_reduction import RattleResponseReduction
from .report_request_with_design import ReportRequestWithDesign
from .report_request_with_model import ReportRequestWithModel
from .report_response import ReportResponse
from .report_response_reduction import ReportResponseReduction
from .report_response_verdict import ReportResponseVerdict
from .results_page import ResultsPage
from .results_page_results_item import ResultsPageResultsItem
from .results_page_status import ResultsPageStatus
from .series_out import SeriesOut
from .series_plot_request_with_design import SeriesPlotRequestWithDesign
from .series_plot_request_with_design_initial import SeriesPlotRequestWithDesignInitial
from .series_plot_request_with_design_phase import SeriesPlotRequestWithDesignPhase
from .series_plot_request_with_design_stiffness import SeriesPlotRequestWithDesignStiffness
from .series_plot_request_with_model import SeriesPlotRequestWithModel
from .series_plot_request_with_model_initial import SeriesPlotRequestWithModelInitial
from .series_plot_request_with_model_phase import SeriesPlotRequestWithModelPhase
from .series_plot_request_with_model_stiffness import SeriesPlotRequestWithModelStiffness
from .simulate_request_with_design import SimulateRequestWithDesign
from .simulate_request_with_design_stiffness import SimulateRequestWithDesignStiffness
from .simulate_request_with_model import SimulateRequestWithModel
from .simulate_request_with_model_stiffness import SimulateRequestWithModelStiffness
from .simulate_response import SimulateResponse
from .simulate_response_reduction import SimulateResponseReduction
from .simulate_response_stiffness import SimulateResponseStiffness
from .solver_info_out import SolverInfoOut
from .solver_info_out_status import SolverInfoOutStatus
from .speed_robust_out import SpeedRobustOut
from .speed_robust_out_drag_law import SpeedRobustOutDragLaw
from .state_in import StateIn
from .sweep_axis_in import SweepAxisIn
from .sweep_base_with_design import SweepBaseWithDesign
from .sweep_base_with_model import SweepBaseWithModel
from .sweep_job_spec import SweepJobSpec
from .sweep_job_spec_analysis import SweepJobSpecAnalysis
from .sweep_job_spec_axes import SweepJobSpecAxes
from .sweep_job_spec_options import SweepJobSpecOptions
from .sweep_job_spec_sampling import SweepJobSpecSampling
from .sweep_plot_request import SweepPlotRequest
from .sweep_point_in import SweepPointIn
from .sweep_summary import SweepSummary
from .sweep_summary_status import SweepSummaryStatus
from .worst_point_out import WorstPointOut

__all__ = (
    "ActiveConstraintOut",
    "ActiveConstraintOutSide",
    "AttractorOut",
    "AxisBin",
    "AxisSummary",
    "AxisWithStartStop",
    "AxisWithStartStopScale",
    "AxisWithValues",
    "AxisWithValuesScale",
    "BasinPlotRequestWithDesign",
    "BasinPlotRequestWithDesignStiffness",
    "BasinPlotRequestWithJobId",
    "BasinPlotRequestWithJobIdStiffness",
    "BasinPlotRequestWithModel",
    "BasinPlotRequestWithModelStiffness",
    "BasinsJobSpecWithDesign",
    "BasinsJobSpecWithDesignStiffness",
    "BasinsJobSpecWithModel",
    "BasinsJobSpecWithModelStiffness",
    "BatchJobSpec",
    "BatchJobSpecAnalysis",
    "BatchRequestWithColumns",
    "BatchRequestWithColumnsAnalysis",
    "BatchRequestWithDesignColumns",
    "BatchRequestWithDesignColumnsAnalysis",
    "BatchRequestWithItems",
    "BatchRequestWithItemsAnalysis",
    "BatchResponse",
    "BatchResponseAnalysis",
    "BatchResponseColumnsType0",
    "BifurcationPlotRequestWithDesign",
    "BifurcationPlotRequestWithDesignParameter",
    "BifurcationPlotRequestWithDesignQuantity",
    "BifurcationPlotRequestWithModel",
    "BifurcationPlotRequestWithModelParameter",
    "BifurcationPlotRequestWithModelQuantity",
    "BoundariesRequestWithDesign",
    "BoundariesRequestWithDesignParameter",
    "BoundariesRequestWithModel",
    "BoundariesRequestWithModelParameter",
    "BoundariesResponse",
    "BoundariesResponseP111Status",
    "BoundariesResponseParameter",
    "BoundariesResponseReduction",
    "BoundaryPlotRequestWithDesign",
    "BoundaryPlotRequestWithDesignParametersItem",
    "BoundaryPlotRequestWithModel",
    "BoundaryPlotRequestWithModelParametersItem",
    "Branch",
    "BranchEvent",
    "BranchEventFaceType0",
    "BranchEventKind",
    "BranchEventPhaseType0",
    "BranchPoint",
    "BranchPointPhaseType0",
    "CertificateOut",
    "ClosedForms",
    "CoexistenceIn",
    "CoexistenceOut",
    "ContinuationRequestWithDesign",
    "ContinuationRequestWithDesignParameter",
    "ContinuationRequestWithModel",
    "ContinuationRequestWithModelParameter",
    "ContinuationResponse",
    "ContinuationResponseReduction",
    "Curve",
    "CurveFaceType0",
    "CurveKind",
    "CurveOut",
    "CurvePhaseType0",
    "CurvesRequestWithDesign",
    "CurvesRequestWithDesignParametersItem",
    "CurvesRequestWithModel",
    "CurvesRequestWithModelParametersItem",
    "CurvesResponse",
    "CurvesResponseReason",
    "DesignColumns",
    "DesignIn",
    "DesignOut",
    "DistributionIn",
    "DistributionInKind",
    "DownloadJobResultsFormat",
    "DragLaw",
    "EnvelopePlotRequest",
    "EnvelopeRequest",
    "EnvelopeResponse",
    "EnvelopeResponseProbabilityMethodType0",
    "EpsilonStats",
    "ErrorDetail",
    "ErrorResponse",
    "EventOut",
    "EventOutBecomes",
    "EventOutFaceType0",
    "EventOutKind",
    "EventOutOrbit",
    "EventOutPhaseType0",
    "ExistencePlotRequestWithDesign",
    "ExistencePlotRequestWithModel",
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
    "JumpIn",
    "JumpInBecomes",
    "JumpInDirection",
    "JumpOut",
    "JumpOutBecomes",
    "JumpOutDirection",
    "JumpOutFromState",
    "JumpOutToState",
    "ListJobsStatusType0",
    "MarginOut",
    "MarginOutDirection",
    "MarginOutParameter",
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
    "OrbitSpecIn",
    "OrbitSpecInOrbit",
    "OrbitSpecInPhase",
    "OrbitStart",
    "OrbitStartOrbit",
    "OrbitStartPhase",
    "PlcRequestWithDesign",
    "PlcRequestWithModel",
    "PlcResponse",
    "PlcResponseReduction",
    "PlotBasinsFormatType0",
    "PlotBifurcationFormatType0",
    "PlotBoundariesFormatType0",
    "PlotEnvelopeFormatType0",
    "PlotExistenceFormatType0",
    "PlotProductionFormatType0",
    "PlotSweepFormatType0",
    "PlotTimeSeriesFormatType0",
    "ProductionPlotRequest",
    "ProductionSpread",
    "Progress",
    "QuantityDistribution",
    "QuantityDistributionKind",
    "QuantityDistributionQuantity",
    "RampDragLaw",
    "RampIn",
    "RampLegOut",
    "RampLegOutDirection",
    "RampSimulateResponse",
    "RampSimulateResponseFinalState",
    "RampSimulateResponseInitialState",
    "RampSimulateResponseReduction",
    "RattleRequestWithDesign",
    "RattleRequestWithModel",
    "RattleResponse",
    "RattleResponseReduction",
    "ReportRequestWithDesign",
    "ReportRequestWithModel",
    "ReportResponse",
    "ReportResponseReduction",
    "ReportResponseVerdict",
    "ResultsPage",
    "ResultsPageResultsItem",
    "ResultsPageStatus",
    "SeriesOut",
    "SeriesPlotRequestWithDesign",
    "SeriesPlotRequestWithDesignInitial",
    "SeriesPlotRequestWithDesignPhase",
    "SeriesPlotRequestWithDesignStiffness",
    "SeriesPlotRequestWithModel",
    "SeriesPlotRequestWithModelInitial",
    "SeriesPlotRequestWithModelPhase",
    "SeriesPlotRequestWithModelStiffness",
    "SimulateRequestWithDesign",
    "SimulateRequestWithDesignStiffness",
    "SimulateRequestWithModel",
    "SimulateRequestWithModelStiffness",
    "SimulateResponse",
    "SimulateResponseReduction",
    "SimulateResponseStiffness",
    "SolverInfoOut",
    "SolverInfoOutStatus",
    "SpeedRobustOut",
    "SpeedRobustOutDragLaw",
    "StateIn",
    "SweepAxisIn",
    "SweepBaseWithDesign",
    "SweepBaseWithModel",
    "SweepJobSpec",
    "SweepJobSpecAnalysis",
    "SweepJobSpecAxes",
    "SweepJobSpecOptions",
    "SweepJobSpecSampling",
    "SweepPlotRequest",
    "SweepPointIn",
    "SweepSummary",
    "SweepSummaryStatus",
    "WorstPointOut",
)
