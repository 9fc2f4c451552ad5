"""motocontrol: a 10-DOF motorcycle ride model with tire-wheel nonuniformities
as a first-class python-control system.

>>> import motocontrol as mc
>>> model = mc.build_model()                  # the paper's Pirelli motorcycle
>>> sys = model.state_space()                 # named 20-state control.StateSpace
>>> print(round(mc.modal_table(model)[0].frequency_hz, 2))
1.87
"""

from .parameters import (
    GRAVITY,
    MEASURED_INFO,
    PARAMETER_INFO,
    MotorcycleParameters,
    ParameterInfo,
    parameter_table,
)
from .model import (
    COORDINATES,
    COUPLINGS,
    FORCE_INPUTS,
    INPUT_UNITS,
    GROUND_INPUTS,
    INPUTS,
    EnergyElement,
    MotorcycleModel,
    OutputMap,
    build_model,
    energy_elements,
)
from .modal import ModalTable, Mode, modal_table
from .units import kmh
from .excitation import (
    Eccentricity,
    Excitation,
    Harmonic,
    InputSignals,
    MassImbalance,
    OutOfRoundness,
    RoadProfile,
    same_position_angles,
)
from .frequency import (
    ROAD_INPUT,
    PadeError,
    frf,
    frf_array,
    pade_error,
    select_pade_order,
    wheelbase_frf,
    wheelbase_system,
)
from .simulation import SteadyStateResponse, simulate, steady_state, steady_state_sweep
from . import comfort, road
from .comfort import (
    BandSpectrum,
    ExposureVerdict,
    OneThirdOctaveBands,
    band_rms,
    comfort_reaction,
    iso2631_1978_boundary,
    iso2631_1978_exposure,
    line_spectrum_band_rms,
    third_octave_bands,
    weighted_rms,
    weighted_vibration,
    weighting_filter,
    weighting_response,
)
from .road import road_psd, road_temporal_psd, synthetic_profile
from .plotting import (
    bode_plot,
    fig2_plot,
    fig11b_plot,
    line_spectrum_plot,
    pole_zero_plot,
    time_response_plot,
)
from .ride import (
    ComfortMap,
    NonuniformityComfort,
    RandomRoadComfort,
    RoadResponse,
    comfort_map,
    nonuniformity_comfort,
    random_road_comfort,
    road_response,
)

__version__ = "0.1.0"

__all__ = [
    "GRAVITY",
    "MEASURED_INFO",
    "PARAMETER_INFO",
    "MotorcycleParameters",
    "ParameterInfo",
    "parameter_table",
    "COORDINATES",
    "COUPLINGS",
    "FORCE_INPUTS",
    "INPUT_UNITS",
    "GROUND_INPUTS",
    "INPUTS",
    "EnergyElement",
    "MotorcycleModel",
    "OutputMap",
    "build_model",
    "energy_elements",
    "ModalTable",
    "Mode",
    "modal_table",
    "kmh",
    "Eccentricity",
    "Excitation",
    "Harmonic",
    "InputSignals",
    "MassImbalance",
    "OutOfRoundness",
    "RoadProfile",
    "same_position_angles",
    "ROAD_INPUT",
    "PadeError",
    "frf",
    "frf_array",
    "pade_error",
    "select_pade_order",
    "wheelbase_frf",
    "wheelbase_system",
    "SteadyStateResponse",
    "simulate",
    "steady_state",
    "steady_state_sweep",
    "comfort",
    "road",
    "BandSpectrum",
    "ExposureVerdict",
    "OneThirdOctaveBands",
    "band_rms",
    "comfort_reaction",
    "iso2631_1978_boundary",
    "iso2631_1978_exposure",
    "line_spectrum_band_rms",
    "third_octave_bands",
    "weighted_rms",
    "weighted_vibration",
    "weighting_filter",
    "weighting_response",
    "road_psd",
    "road_temporal_psd",
    "synthetic_profile",
    "ComfortMap",
    "NonuniformityComfort",
    "RandomRoadComfort",
    "RoadResponse",
    "comfort_map",
    "nonuniformity_comfort",
    "random_road_comfort",
    "road_response",
    "bode_plot",
    "fig2_plot",
    "fig11b_plot",
    "line_spectrum_plot",
    "pole_zero_plot",
    "time_response_plot",
]

