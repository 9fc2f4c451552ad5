"""Ideal linear sky/groundhook dampers as static python-control systems.

Each law reads the sprung-mass absolute velocity above a suspension
(``z_susp_r_dot``) and the suspension deflection rate (``defl_r_dot``) and
drives the actuator force (``u_r``); the wheel-side velocity is
``z_susp_dot - defl_dot``. The skyhook and groundhook are Karnopp's.
"""

from __future__ import annotations

import numbers

import control
import numpy as np

from ._checks import pair

__all__ = ["hybrid_hook", "skyhook", "groundhook"]

#: The signals every hook law reads, in input order.
HOOK_INPUTS = ("z_susp_r_dot", "defl_r_dot", "z_susp_f_dot", "defl_f_dot")


def hybrid_hook(c, alpha: float, *, name: str = "hybrid") -> control.StateSpace:
    """Ideal hybrid sky/groundhook: ``u = -c [alpha z_s' - (1 - alpha) z_u']`` per wheel.

    ``z_s'`` is the sprung-mass absolute vertical velocity at the suspension
    (``z_susp_r_dot``), ``z_u' = z_s' - defl'`` the wheel side's. ``alpha = 1``
    is the skyhook (a damper from the sprung mass to an inertial "sky"),
    ``alpha = 0`` the groundhook (from the wheel to the ground).

    Parameters
    ----------
    c : float or (float, float)
        Damping coefficient [N s/m], >= 0, one for both wheels or (rear, front).
    alpha : float
        Blend in [0, 1].
    name : str
        System name.

    Returns
    -------
    control.StateSpace
        Static gain with inputs ``z_susp_r_dot, defl_r_dot, z_susp_f_dot,
        defl_f_dot`` [m/s] and outputs ``u_r, u_f`` [N].

    See Also
    --------
    skyhook, groundhook
    motocontrol.control.close_loop : join the law to the model.
    """
    cr, cf = pair("c", "N s/m", c)
    if isinstance(alpha, bool) or not isinstance(alpha, numbers.Real) or not 0 <= alpha <= 1:
        raise ValueError(f"alpha [-] must be a number in [0, 1], got {alpha!r}")
    D = np.zeros((2, 4))
    for k, cc in enumerate((cr, cf)):
        # u = -c alpha zs' + c (1 - alpha)(zs' - defl')
        D[k, 2 * k] = -cc * alpha + cc * (1 - alpha)
        D[k, 2 * k + 1] = -cc * (1 - alpha)
    return control.ss([], [], [], D, inputs=list(HOOK_INPUTS), outputs=["u_r", "u_f"],
                      name=name)


def skyhook(c_sky, *, name: str = "skyhook") -> control.StateSpace:
    """Ideal skyhook ``u = -c_sky z_s'`` per wheel (:func:`hybrid_hook` with alpha = 1).

    Parameters
    ----------
    c_sky : float or (float, float)
        Sky damping [N s/m], >= 0, one for both wheels or (rear, front).
    name : str
        System name.

    Returns
    -------
    control.StateSpace
        Static gain from ``z_susp_r_dot, defl_r_dot, z_susp_f_dot,
        defl_f_dot`` [m/s] to ``u_r, u_f`` [N].

    See Also
    --------
    hybrid_hook, groundhook
    motocontrol.control.semi_active_skyhook : the clipped law on a controllable damper.
    """
    return hybrid_hook(c_sky, 1.0, name=name)


def groundhook(c_ground, *, name: str = "groundhook") -> control.StateSpace:
    """Ideal groundhook ``u = c_ground z_u'`` per wheel (:func:`hybrid_hook` with alpha = 0).

    Parameters
    ----------
    c_ground : float or (float, float)
        Ground damping [N s/m], >= 0, one for both wheels or (rear, front).
    name : str
        System name.

    Returns
    -------
    control.StateSpace
        Static gain from ``z_susp_r_dot, defl_r_dot, z_susp_f_dot,
        defl_f_dot`` [m/s] to ``u_r, u_f`` [N].

    See Also
    --------
    hybrid_hook, skyhook
    """
    return hybrid_hook(c_ground, 0.0, name=name)
