"""Figures of the coned net's aerodynamics at incidence and of lifting flight."""

import math

import numpy as np

from rotornet_ctrl.plots._axes import figure_axes, style_axes

__all__ = ["plot_aero_coefficients"]


def plot_aero_coefficients(table, coning_deg=(0.0, 10.0, 20.0, 30.0, 40.0), ax=None):
    """C_L, C_D, L/D and the centre of pressure against incidence for several coning angles.

    Parameters
    ----------
    table : rotornet_ctrl.aero.table.AeroTable
        The aerodynamic table.
    coning_deg : sequence of float
        Hub coning angles (deg).
    ax : sequence of 4 Axes, optional
        Axes to draw into.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = figure_axes(ax, nrows=2, ncols=2, figsize=(10, 7.5), sharex=True,
                            suptitle="Coned net in Newtonian flow (shape held axisymmetric)")
    a = np.linspace(0.0, table.alpha_max, 161)
    for b in coning_deg:
        bb = np.full_like(a, math.radians(b))
        cd, cl = table.value("drag", bb, a), table.value("lift", bb, a)
        lab = f"beta_b = {b:g} deg"
        axes[0].plot(np.degrees(a), cl, label=lab)
        axes[1].plot(np.degrees(a), cd, label=lab)
        axes[2].plot(np.degrees(a), cl / cd, label=lab)
        axes[3].plot(np.degrees(a), table.value("center_of_pressure", bb, a), label=lab)
    axes[2].plot([15.0], [0.25], "k*", ms=10, label="CR-247: L/D about 0.25 at 15 deg")
    axes[3].plot([15.0], [0.04], "k*", ms=10, label="CR-247: c.p. about 4 % of R")
    style_axes(axes[0], ylabel="C_L", legend=True)
    style_axes(axes[1], ylabel="C_D")
    style_axes(axes[2], xlabel="angle of attack (deg)", ylabel="L/D", legend=True)
    style_axes(axes[3], xlabel="angle of attack (deg)",
               ylabel="centre of pressure / R (toward upstream rim)", legend=True)
    return fig
