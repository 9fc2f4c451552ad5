"""Suspension control: skyhook, groundhook, hybrid, semi-active, LQR and H-infinity.

Every controller is a python-control system whose inputs and outputs are
*signal names of the plant* (``z_susp_r_dot``, ``defl_r``, ``u_r`` ...), so
:func:`close_loop` joins it to the model with :func:`control.interconnect`;
the closed loop keeps the plant's input and output names and exposes the
actuator forces ``u_r``, ``u_f`` as outputs. The plant is the model's exact
ride subsystem (:meth:`~motocontrol.MotorcycleModel.ride_state_space`: the
torsional blocks, which no actuator or road reaches, are left out; with the
paper's zero tire damping they are undamped and would make every closed
loop only marginally stable).

Sign conventions: the actuator force ``u`` acts between the sprung mass and
the wheel, positive pushing them apart, along the suspension deflection
``defl`` (positive in extension). The unsprung (wheel-side) velocity at a
suspension is ``z_susp_dot - defl_dot``.

The modules (all their public names are here):

* ``hooks``: :func:`hybrid_hook` (:func:`skyhook`,
  :func:`groundhook`), ideal linear dampers to the sky / to the ground,
  ``u = -c [alpha z_s' - (1 - alpha) z_u']``.
* ``loop``: :func:`close_loop`, :func:`passive_loop`,
  :class:`ClosedLoop`, :func:`simulate_closed_loop`, :func:`loop_steady_state`.
* ``semi_active``: :func:`semi_active_skyhook`,
  clipped skyhook on a controllable damper, a :func:`control.nlsys` that can
  only dissipate (``u defl' <= 0``); piecewise linear, simulated exactly
  between switching instants by :func:`simulate_closed_loop` (or with
  :func:`control.input_output_response`, ``method="nlsys"``).
* ``actuator``: :class:`Actuator` (force and stroke limits, first-order
  bandwidth, ``close_loop(..., actuator=...)``) and :func:`actuator_power`
  (power ``u defl'``, mean, peak and energy of a simulated record).
* ``optimal``: :func:`lqr_design`, full-state LQR
  (:func:`control.lqr`) on the ride states, taken relative to the road, plus
  an ISO 2631-1 Wk filter on the saddle acceleration; :func:`hinf_design`,
  output-feedback H-infinity (:func:`control.hinfsyn`, slycot) from
  suspension deflections and sprung-mass accelerations, with a Wk-weighted
  comfort objective.
* ``lqg``: :func:`lqg_design`, the LQR of :func:`lqr_design` on a Kalman
  filter (:func:`control.lqe`) of suspension deflections and high-passed
  sprung-mass accelerometers, checked by the disk margin at the plant input
  and the static compliance of ``diagnostics``.
* ``preview``: :func:`wheelbase_preview`, the rear actuator driven by the
  road height at the front through the wheelbase delay (a controller may
  read the plant's exogenous inputs).
* ``tradeoff``: :func:`lqr_tradeoff`, the LQR over its comfort weight on
  one road (comfort against travel and tire load, with a plot).
* ``compare``: :func:`compare_controllers`, passive
  vs closed loops on comfort, travel, road holding (with the share of time a
  tire would lift off) and force, on ISO 8608 roads and on the
  nonuniformity cases passed in, with each loop's margins.
* ``diagnostics``: :func:`loop_diagnostics` (:class:`LoopDiagnostics`,
  :class:`ActuatorMargins`), loop-at-a-time and MIMO disk margins at the
  plant input (:func:`loop_transfer`), the peaks of S and T, the static
  compliance against the passive bike (:func:`static_compliance`) and the
  controller's own stability; :func:`disk_margin` of any loop transfer;
  :func:`check_disk_margin` (what
  ``close_loop(..., min_disk_margin=...)`` uses).
* ``norms``: :func:`road_norms` (:class:`RoadNorms`), H2 and H-infinity
  norms from the road velocity (white for an ISO 8608 road) to the
  Wk-weighted saddle acceleration, travel, tire and actuator forces, with
  the exact wheelbase delay on a grid and a Pade delay in state space (a
  sampled-data loop: the band norms on its exact sample-instant response,
  up to its Nyquist frequency).

Designs that do not stabilize the loop raise :class:`ControlDesignError`;
linear controllers in any LTI form are checked.
"""

from ._checks import ControlDesignError
from .actuator import Actuator, ActuatorPower, actuator_power
from .diagnostics import (ActuatorMargins, LoopDiagnostics, check_disk_margin, disk_margin,
                          loop_diagnostics, loop_transfer, static_compliance)
from .norms import NORM_OUTPUTS, RoadNorms, road_norms
from .compare import Comparison, ComparisonRow, compare_controllers
from .hooks import groundhook, hybrid_hook, skyhook
from .lqg import LQG_MEASUREMENTS, LQGDesign, lqg_design
from .loop import (PERFORMANCE_OUTPUTS, ClosedLoop, close_loop, loop_steady_state, passive_loop,
                   simulate_closed_loop)
from .optimal import HINF_MEASUREMENTS, HinfDesign, LQRDesign, hinf_design, lqr_design
from .preview import wheelbase_preview
from .semi_active import SemiActiveDamper, semi_active_skyhook
from .tradeoff import LQRTradeoff, lqr_tradeoff

__all__ = [
    "ControlDesignError",
    "ClosedLoop",
    "PERFORMANCE_OUTPUTS",
    "hybrid_hook",
    "skyhook",
    "groundhook",
    "close_loop",
    "passive_loop",
    "Actuator",
    "ActuatorPower",
    "actuator_power",
    "SemiActiveDamper",
    "semi_active_skyhook",
    "simulate_closed_loop",
    "LQRDesign",
    "lqr_design",
    "HinfDesign",
    "hinf_design",
    "HINF_MEASUREMENTS",
    "LQGDesign",
    "lqg_design",
    "LQG_MEASUREMENTS",
    "wheelbase_preview",
    "LQRTradeoff",
    "lqr_tradeoff",
    "loop_steady_state",
    "ComparisonRow",
    "Comparison",
    "compare_controllers",
    "ActuatorMargins",
    "LoopDiagnostics",
    "loop_diagnostics",
    "loop_transfer",
    "disk_margin",
    "static_compliance",
    "check_disk_margin",
    "NORM_OUTPUTS",
    "RoadNorms",
    "road_norms",
]
