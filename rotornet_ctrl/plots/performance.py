"""Figures of the performance relations: CR-247 Figs 18, 20-30.

Functions take results of :mod:`rotornet_ctrl.sizing` (a :class:`RotorSize` with
array fields from one vectorised call) plus their abscissa, and ``ax=None``
(``axes=None`` for the three-panel figures); they return the figure.  Axes are in
the report's units.
"""

import numpy as np

from rotornet_ctrl import sizing as sz
from rotornet_ctrl import units as u
from rotornet_ctrl.plots._axes import figure_axes

__all__ = [
    "plot_max_temperature_vs_heating_parameter",
    "plot_size_map",
    "plot_size_vs",
    "plot_glide_conditions",
    "plot_load_density",
]

_P_ENG = u.FT**3 / u.LBF   # m^3/N per ft^3/lb
_LD_ENG = u.LBF / u.FT**3  # N/m^3 per lb/ft^3


def _axes(ax, figsize=(6.4, 4.6)):
    fig, (a,) = figure_axes(ax, figsize=figsize)
    return fig, a


def plot_max_temperature_vs_heating_parameter(parameter, entry_velocities, scale_height,
                                              points=None, ax=None):
    """Fig 18: maximum temperature against pi R^3 C_D / (W sin theta).

    Parameters
    ----------
    parameter : array_like
        Heating parameter values (m^3/N).
    entry_velocities : sequence of float
        u_i (m/s), one curve each.
    scale_height : float
        h_s (m).
    points : sequence of IdealizedTrajectory, optional
        Individual cases to mark (e.g. Table 1).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax)
    p = np.asarray(parameter, dtype=float)
    for ui in entry_velocities:
        t = sz.max_temperature_from_heating_parameter(p, ui, scale_height)
        ax.plot(p / _P_ENG, u.K_to_degF(t), label=f"u_i = {ui / u.FT:,.0f} ft/s")
    for r in points or ():
        ax.plot(r.heating_parameter / _P_ENG, u.K_to_degF(r.max_temperature), "ko")
    ax.set_xscale("log")
    ax.set_xlabel(r"$\pi R^3 C_D / (W \sin\theta_i)$ (ft$^3$/lb)")
    ax.set_ylabel("maximum temperature (degF)")
    ax.set_title(f"Fig 18: idealized ballistic entry, h_s = {scale_height / u.FT:,.0f} ft, "
                 "eps(VF) = 1.4")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    return fig


def plot_size_map(weight, sizes, quantity, ax=None):
    """Figs 20, 21, 25: radius or weight fraction against vehicle weight.

    Parameters
    ----------
    weight : array_like
        Vehicle weights (N), the abscissa.
    sizes : dict of str to RotorSize
        Curve label to the RotorSize computed over ``weight``.
    quantity : {"radius", "weight_fraction"}
        What to plot.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax)
    w = np.asarray(weight, dtype=float) / u.LBF
    for label, s in sizes.items():
        y = s.radius / u.FT if quantity == "radius" else s.weight_fraction * 100.0
        ax.plot(w, y, label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("vehicle weight W (lb)")
    ax.set_ylabel("radius R (ft)" if quantity == "radius" else "weight fraction W_R/W_P (%)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def plot_size_vs(x, size, xlabel, axes=None):
    """Figs 22-24, 26-28: radius, weight fraction and thickness against one parameter.

    Parameters
    ----------
    x : array_like
        Abscissa values, already in the unit named by ``xlabel``.
    size : RotorSize
        Result of one vectorised :func:`~rotornet_ctrl.sizing.size_rotor` call over ``x``.
    xlabel : str
        Abscissa label with unit.
    axes : sequence of 3 matplotlib.axes.Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = figure_axes(axes, 3, 1, figsize=(6.0, 8.0), sharex=True)
    x = np.asarray(x, dtype=float)
    axes[0].plot(x, size.radius / u.FT)
    axes[0].set_ylabel("radius R (ft)")
    axes[1].plot(x, size.weight_fraction * 100.0)
    axes[1].set_ylabel("W_R/W_P (%)")
    axes[2].plot(x, size.thickness / u.INCH * 1000.0)
    axes[2].set_ylabel("thickness t_sq (mil)")
    axes[2].set_xlabel(xlabel)
    for a in axes:
        a.grid(True, alpha=0.3)
    return fig


def plot_glide_conditions(velocity_ratio, load_factors, ax=None):
    """Fig 29: L/D needed for an equilibrium glide, eqs 54-55.

    Parameters
    ----------
    velocity_ratio : array_like
        u / U (-), U = sqrt(r g).
    load_factors : sequence of float
        Drag load factors N (-), one curve each.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from rotornet_ctrl import constants as c

    fig, ax = _axes(ax)
    r = np.asarray(velocity_ratio, dtype=float)
    for n in load_factors:
        ld = sz.glide_lift_to_drag(r * c.ORBIT_VELOCITY_REPORT, n)
        ax.plot(r, ld, label=f"N = {n:g}")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("u / U  (U = sqrt(r g) = 26,000 ft/s)")
    ax.set_ylabel("L/D = (1 - n)/N")
    ax.set_title("Fig 29: conditions for equilibrium glide")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return fig


def plot_load_density(load_density, velocities, ax=None):
    """Fig 30: temperature against the load density N W / (C_D pi R^3), eq 59.

    Parameters
    ----------
    load_density : array_like
        Load densities (N/m^3).
    velocities : sequence of float
        Local flight speeds (m/s), one curve each.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax)
    ld = np.asarray(load_density, dtype=float)
    for vel in velocities:
        t = sz.temperature_from_load_density(ld, vel)
        ax.plot(ld / _LD_ENG, u.K_to_degF(t), label=f"u = {vel / u.FT:,.0f} ft/s")
    ax.set_xscale("log")
    ax.set_xlabel(r"load density $NW/(C_D \pi R^3)$ (lb/ft$^3$)")
    ax.set_ylabel("temperature (degF)")
    ax.set_title("Fig 30: maximum temperature vs load density (eq 59)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    return fig
