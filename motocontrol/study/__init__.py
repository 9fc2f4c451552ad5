"""Design studies over many motorcycles, built on the batch of models.

Populations: ``batch`` (:class:`ModelBatch`, N models as stacked arrays:
modes, exact responses and steady states, ride plants), ``loops``
(:class:`LoopBatch`, one controller closed around every bike:
:func:`close_loops`), ``comfort`` (:func:`batch_comfort`),
``uncertainty`` (:class:`Uncertainty`, uncertain parameters as a box or
distributions), ``distributions`` (:class:`Uniform`, :class:`Normal`,
:func:`sample_parameters`, :class:`Nonuniformity`) and ``engine`` (a
study's chunks here, on a local Dask cluster or on a scheduler).

Tire-wheel studies: ``montecarlo`` (:func:`monte_carlo`, the allowed
exposure and ``a_w`` over speed with confidence intervals), ``mounting``
(:func:`match_mounting`), ``tolerance`` (:func:`tolerance_spec`, the
largest run-out, imbalance and out-of-roundness per wheel) and
``sensitivities`` (:func:`sensitivity`, elasticities of the modes and of
ride comfort).

Controller studies: ``population`` (:func:`population_figures`, a
controller's stability, disk margin and ``a_w`` per bike), ``worstcase``
(:func:`worst_case`, the worst bike of a box by search: sampled, with its
witness), ``tuning`` (:func:`tune_controller`, gains tuned over a
training population and validated on a fresh one) and ``robust``
(:func:`robust_stability`, how far a box of stiffnesses, dampings and
masses may grow before a loop is unstable: a sampled upper bound with its
witness and a guaranteed lower one, on the loop's parametric LFT) and
``diskmargin`` (:func:`robust_disk_margin`, the worst disk margin over a
box: sampled from above, guaranteed from below by mixed mu) and
``gainbound`` (:func:`worst_gain_bound`, the worst ``a_w`` or road norm over
a box bounded from above by mixed mu at each frequency of a grid).

Rider studies: ``seat`` (:func:`seat_absorber`, the saddle cushion's
stiffness and damping that minimise the biodynamic rider's ``a_w`` under a
static-sag bound: a sampled and searched optimum).

``plan`` reads, checks and runs design-study files (TOML), the format of
``motocontrol study``. The studies sit above the ride comfort and the
control layers.
"""

from .batch import BatchPlant, ModelBatch, close_loops
from .comfort import BatchComfort, batch_comfort, exposure_below, steady_comfort
from .distributions import (NONUNIFORMITY_KINDS, SAMPLING_METHODS, Nonuniformity, Normal, Uniform, sample_parameters,
                            uniform_draws)
from .montecarlo import BOUNDARIES_H, MonteCarlo, monte_carlo
from .mounting import Mounting, match_mounting
from .robust import (ParametricLFT, RobustStability, StabilityInterval, parametric_lft,
                     robust_stability, stability_interval)
from .diskmargin import RobustDiskMargin, robust_disk_margin
from .gainbound import WorstGainBound, worst_gain_bound
from .seat import SeatAbsorber, SeatCushion, seat_absorber
from .sensitivities import Sensitivity, sensitivity
from .loops import LoopBatch, balanced_disk_margin
from .steady import BatchSteadyState, combine_steady_states
from .population import PopulationFigures, RoadSpec, population_figures
from .tuning import TunedController, tune_controller
from .worstcase import WorstCase, worst_case
from .tolerance import TOLERANCE_KINDS, ToleranceSpec, tolerance_spec
from .uncertainty import Uncertainty

__all__ = ["ModelBatch", "BatchSteadyState", "combine_steady_states", "BatchPlant", "close_loops", "LoopBatch",
           "balanced_disk_margin", "BatchComfort", "batch_comfort", "exposure_below",
           "steady_comfort", "PopulationFigures", "RoadSpec", "population_figures",
           "WorstCase", "worst_case", "TunedController", "tune_controller", "Sensitivity", "sensitivity", "Uniform", "Normal", "Nonuniformity",
           "sample_parameters", "uniform_draws", "SAMPLING_METHODS", "MonteCarlo", "monte_carlo",
           "BOUNDARIES_H", "Mounting", "match_mounting", "ToleranceSpec", "tolerance_spec",
           "TOLERANCE_KINDS", "NONUNIFORMITY_KINDS", "Uncertainty", "ParametricLFT",
           "parametric_lft", "StabilityInterval", "stability_interval", "RobustStability",
           "robust_stability", "RobustDiskMargin", "robust_disk_margin", "WorstGainBound",
           "worst_gain_bound", "SeatAbsorber", "SeatCushion", "seat_absorber"]
