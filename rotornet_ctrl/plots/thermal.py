"""Figures of heating and materials: CR-247 Figs 13, 31 and 32.

Each function takes the data (or the materials) and ``ax=None`` and returns the
figure; matplotlib is imported inside the functions.  Axes are in the report's
units (degF, ksi, Btu/ft^2 s, ft) because those are the figures being rebuilt.
"""

import numpy as np

from rotornet_ctrl import aerothermal as at
from rotornet_ctrl import units as u
from rotornet_ctrl.plots._axes import figure_axes

__all__ = ["plot_equilibrium_temperature", "plot_strength", "plot_temperature_weight"]

_Q_ENG = u.BTU / u.FT**2          # W/m^2 per Btu/(ft^2 s)
_TWP_ENG = _Q_ENG ** (2.0 / 3.0) * u.FT   # (W/m^2)^(2/3) m per (Btu/ft^2 s)^(2/3) ft


def _axes(ax, figsize=(6.4, 4.6)):
    fig, (a,) = figure_axes(ax, figsize=figsize)
    return fig, a


def plot_equilibrium_temperature(heating_rate, eps_vf_values=(1.0, 1.4, 1.8, 2.0), ax=None):
    """Fig 13: radiative-equilibrium temperature against heating rate (eq 8).

    Parameters
    ----------
    heating_rate : array_like
        Heating rates (W/m^2), > 0.
    eps_vf_values : sequence of float, optional
        Emissivity times view factor values, one curve each (-).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax)
    q = np.asarray(heating_rate, dtype=float)
    for e in eps_vf_values:
        t = at.radiative_equilibrium_temperature(q, e)
        ax.plot(q / _Q_ENG, u.K_to_degF(t), label=f"eps(VF) = {e:g}",
                lw=2.2 if e == 1.4 else 1.2)
    ax.set_xscale("log")
    ax.set_xlabel("heating rate q (Btu/ft$^2$ s)")
    ax.set_ylabel("equilibrium temperature (degF)")
    ax.set_title("Fig 13: equilibrium temperature vs heating rate (eq 8)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    return fig


def plot_strength(materials, ax=None, n=200):
    """Fig 31: ultimate strength against temperature for each material.

    Parameters
    ----------
    materials : iterable of Material
        Materials to draw.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on.
    n : int, optional
        Points per curve.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax)
    for m in materials:
        t = np.linspace(m.table_start_temperature, m.zero_strength_temperature, n)
        ax.plot(u.K_to_degF(t), m.ultimate_strength(t) / u.KSI, label=m.name)
        tt = np.array([p[0] for p in m.table])
        ax.plot(u.K_to_degF(tt), np.array([p[1] for p in m.table]) / u.KSI, "k.", ms=3)
    ax.set_xlabel("temperature (degF)")
    ax.set_ylabel("ultimate strength (ksi)")
    ax.set_title("Fig 31 (approximate tables, sources in rotornet_ctrl.materials)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return fig


def plot_temperature_weight(materials, ax=None, n=300):
    """Fig 32: temperature-weight parameter (sigma tau^4)^(2/3) lambda_ult against temperature.

    Parameters
    ----------
    materials : iterable of Material
        Materials to draw; each curve's optimum is marked.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on.
    n : int, optional
        Points per curve.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax)
    for m in materials:
        t = np.linspace(m.table_start_temperature, m.zero_strength_temperature, n)
        (line,) = ax.plot(u.K_to_degF(t), m.temperature_weight_parameter(t) / _TWP_ENG,
                          label=m.name)
        t_opt = m.optimum_temperature()
        ax.plot(u.K_to_degF(t_opt), m.temperature_weight_parameter(t_opt) / _TWP_ENG, "o",
                color=line.get_color())
    ax.set_xlabel("temperature tau (degF)")
    ax.set_ylabel(r"$(\sigma\tau^4)^{2/3}\lambda_{ult}$  ((Btu/ft$^2$ s)$^{2/3}$ ft)")
    ax.set_title("Fig 32: temperature-weight parameter (eps(VF) = 1, SF = 1)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return fig
