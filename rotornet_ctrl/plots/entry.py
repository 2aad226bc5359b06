"""Entry-trajectory figures: Fig 17a (vehicle motion), Fig 17b (rotor response), Fig 19.

Each function takes :class:`~rotornet_ctrl.entry.EntryResult` objects and an optional
``ax`` (a sequence of axes to draw into), and returns the figure.  Report units on
the axes (ft, ft/s, g, degF, rpm, deg) as in CR-247.
"""

import math

import numpy as np

from rotornet_ctrl import constants as c
from rotornet_ctrl import units as un
from rotornet_ctrl.plots._axes import figure_axes, style_axes

__all__ = ["plot_vehicle_motion", "plot_rotor_response", "plot_spin_decay_comparison",
           "plot_table1"]


def _axes(ax, n, title):
    return figure_axes(ax, n, 1, figsize=(7.0, 2.1 * n + 0.6), sharex=True, suptitle=title)


def _coning_limits(a):
    """The two coning references of CR-247, labelled (Section IV.B, p. 361 of the text)."""
    a.axhline(math.degrees(c.SHOCK_DETACHMENT_MAX_CONING), color="r", lw=0.8, ls="--",
              label="33 deg: shock-detachment limit (Ref 14)")
    a.axhline(math.degrees(c.DESIGN_MAX_CONING), color="orange", lw=0.8, ls=":",
              label="30 deg: design coning limit")


def _marks(axes, res):
    for a in axes:
        for p, style in ((res.max_temperature, ":"), (res.max_deceleration, "--")):
            a.axvline(p.t, color="0.6", ls=style, lw=0.8)


def plot_vehicle_motion(res, ax=None):
    """Fig 17a: altitude, velocity, flight-path angle, deceleration and temperature vs time.

    Parameters
    ----------
    res : EntryResult
        The run.
    ax : sequence of 5 matplotlib axes, optional
        Axes to draw into (default: a new figure).

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = _axes(ax, 5, f"Vehicle motion: {res.case_name} ({res.program})")
    t = res.t
    axes[0].plot(t, res.h / un.FT / 1e3)
    axes[0].set_ylabel("altitude\n(1000 ft)")
    axes[1].plot(t, res.u / un.FT / 1e3)
    axes[1].set_ylabel("velocity\n(1000 ft/s)")
    axes[2].plot(t, np.degrees(res.theta))
    axes[2].set_ylabel("theta (deg)")
    axes[3].plot(t, res.deceleration / c.G0)
    axes[3].set_ylabel("D/m (g)")
    axes[4].plot(t, un.K_to_degF(res.temperature))
    axes[4].set_ylabel("rim temp\n(degF)")
    axes[-1].set_xlabel("time (s)   dotted: max temperature, dashed: max deceleration")
    _marks(axes, res)
    for a in axes:
        style_axes(a)
    return fig


def plot_rotor_response(res, ax=None):
    """Fig 17b: spin rate, hub coning angle, C_D and hub stress vs time.

    Parameters
    ----------
    res : EntryResult
        The run.
    ax : sequence of 4 matplotlib axes, optional
        Axes to draw into.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = _axes(ax, 4, f"Rotor response: {res.case_name} ({res.program})")
    t = res.t
    axes[0].plot(t, res.omega / un.RPM)
    axes[0].set_ylabel("spin (rpm)")
    axes[1].plot(t, np.degrees(res.beta_b), label="hub coning")
    _coning_limits(axes[1])
    axes[1].set_ylabel("hub coning\n(deg)")
    axes[1].legend(fontsize=7, loc="center left")
    axes[2].plot(t, res.drag_coefficient)
    axes[2].set_ylabel("C_D")
    axes[3].plot(t, res.hub_stress / un.KSI, label="hub stress")
    axes[3].plot(t, res.ultimate_strength / un.KSI, label="ultimate at rim temperature")
    axes[3].set_ylabel("stress (ksi)")
    axes[3].legend(fontsize=7)
    axes[-1].set_xlabel("time (s)")
    _marks(axes, res)
    for a in axes:
        style_axes(a)
    return fig


def plot_spin_decay_comparison(constant_margin, spin_decay, ax=None, extra=None):
    """Fig 19: spin rate and coning angle, constant margin against spin decay.

    Parameters
    ----------
    constant_margin : EntryResult
        The constant-margin run.
    spin_decay : EntryResult
        The spin-decay ("corrected") program along the same trajectory.
    ax : sequence of 2 matplotlib axes, optional
        Axes to draw into.
    extra : EntryResult, optional
        A further run to overlay (e.g. the coupled spin decay).

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = _axes(ax, 2, f"Spin rate and coning: {constant_margin.case_name}")
    runs = [(constant_margin, "constant margin"), (spin_decay, "spin decay (trajectory held)")]
    if extra is not None:
        runs.append((extra, "spin decay (coupled)"))
    for r, label in runs:
        axes[0].plot(r.t, r.omega / un.RPM, label=label)
        axes[1].plot(r.t, np.degrees(r.beta_b), label=label)
    axes[0].set_ylabel("spin (rpm)")
    axes[1].set_ylabel("hub coning (deg)")
    _coning_limits(axes[1])
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7, loc="center left")
    axes[-1].set_xlabel("time (s)")
    _marks(axes, constant_margin)
    for a in axes:
        style_axes(a)
    return fig


def plot_table1(rows, ax=None):
    """Table 1 as a figure: ours against the report's computer column (relative difference).

    Parameters
    ----------
    rows : list of Table1Row
        From :func:`rotornet_ctrl.entry.table1.table1_rows`.
    ax : matplotlib axes, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, (ax,) = figure_axes(ax, figsize=(7.0, 3.2))
    names = [r.quantity.replace("_", " ") for r in rows]
    ax.barh(names, [100 * r.relative_difference for r in rows])
    ax.axvline(0, color="k", lw=0.8)
    ax.set_xlabel("ours vs Table 1 computer column (%)")
    ax.invert_yaxis()
    ax.tick_params(axis="y", labelsize=7)
    fig.tight_layout()
    return fig
