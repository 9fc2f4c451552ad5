"""Generic plots of the core data: frequency responses, time responses, line spectra, poles.

Every function draws data it is given (or computes it with one call to the
core library and then draws) and returns a :class:`control.ControlPlot`, as
python-control's plotting functions do: ``cplt.figure``, ``cplt.axes`` (a
2-D array in the layout each docstring states), ``cplt.lines`` (an array of
the same shape holding lists of Line2D) and ``cplt.legend``. Nothing here
calls ``plt.show()`` or chooses a backend. New figures are made with
:func:`matplotlib.pyplot.figure` (so ``plt.show()`` and notebooks display
them; close them with ``plt.close(cplt.figure)``); pass ``fig=`` to draw into
an empty figure of your own instead.

* :func:`frf_plot`: magnitude and phase of chosen channels of models,
  frequency responses and LTI systems, overlaid (module ``frequency``);
* :func:`time_overlay_plot`: one output of several time responses, in
  panels (module ``timeplot``);
* :func:`line_spectrum_plot`: amplitude lines of exact periodic steady
  states (module ``spectra``);
* :func:`pole_zero_chart`: the poles and channel zeros of
  :func:`motocontrol.polezero.channel_pole_zero` (module ``polezero``);
* :func:`save_figure`: a figure written to a file with one layout pass
  (module ``saving``).

Conventions
-----------
* Frequency axes are in Hz (the ``omega`` arguments stay in rad/s, as in
  python-control).
* Magnitudes are plotted on a logarithmic axis in the channel's own unit
  (output unit over input unit, e.g. ``(m/s^2)/m``) by default;
  ``magnitude="dB"`` plots ``20 log10 |H|`` in dB re 1 of that unit.
* Phases are in degrees, wrapped to (-180, 180] unless ``unwrap_phase=True``.
* Units are written in brackets, ASCII style: ``[Hz]``, ``[m/s^2]``, ``[deg]``.
* A signal's unit comes from the model's signal table
  (:data:`motocontrol.signals.SIGNALS`); a signal of your own (e.g. from
  :func:`control.interconnect`) can be given a unit with
  ``units={"name": "unit"}``, and is labelled ``[?]`` otherwise.
* The names avoid python-control's (``control.bode_plot``,
  ``control.time_response_plot``, ``control.pole_zero_plot`` take other
  arguments).
"""

from .frequency import DEFAULT_FREQ_RANGE_HZ, frf_plot
from .polezero import pole_zero_chart
from .saving import save_figure
from .spectra import line_spectrum_plot
from .timeplot import time_overlay_plot

__all__ = ["frf_plot", "time_overlay_plot", "line_spectrum_plot", "pole_zero_chart",
           "save_figure", "DEFAULT_FREQ_RANGE_HZ"]
