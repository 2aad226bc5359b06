"""Figures of the net's vibration modes (CR-247 Figs 33-36, eq 62).

Each function takes a result of :mod:`rotornet_ctrl.vibration` (a
:class:`~rotornet_ctrl.vibration.NetModes`, :class:`~rotornet_ctrl.vibration.HubSweep`
or :class:`~rotornet_ctrl.vibration.ConingSweep`) and ``ax=None`` and returns the figure.
"""

import math

import numpy as np

__all__ = [
    "plot_mode_shape",
    "plot_mode_view",
    "plot_hub_sweep",
    "plot_coning_sweep",
]


def _axes(ax, figsize=(6.4, 4.8), projection=None):
    import matplotlib.pyplot as plt

    if ax is None:
        fig = plt.figure(figsize=figsize)
        ax = fig.add_subplot(111, projection=projection)
    return ax.figure, ax


def _label(modes, index):
    return (f"{modes.kinds[index]} ({modes.directions[index]}), "
            f"{modes.frequencies_per_rev[index]:.4f} cycles/rev, n = {modes.harmonic}")


def _surface_normal_angle(modes):
    # local coning angle of the reference meridian at the grid points
    r, z = modes.r_over_R, modes.z_over_R
    return np.arctan2(np.gradient(z), np.gradient(r))


def plot_mode_shape(modes, index, ax=None):
    """Plot a mode's displacement components along the radius (Figs 33-36, left panels).

    Flat net: radial ``U``, tangential ``V`` and axial ``W``; coned net: normal,
    meridional and tangential components about the coned reference surface.

    Parameters
    ----------
    modes : NetModes
        Result of :func:`rotornet_ctrl.vibration.net_modes`.
    index : int
        Mode index in ``modes``.
    ax : matplotlib.axes.Axes, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax)
    r = modes.r_over_R
    U, V, W = modes.shapes[index]
    if modes.coned:
        b = _surface_normal_angle(modes)
        comps = (("normal", -np.sin(b) * U + np.cos(b) * W),
                 ("meridional", np.cos(b) * U + np.sin(b) * W),
                 ("tangential", V))
    else:
        comps = (("axial W (out-of-plane)", W), ("radial U", U), ("tangential V", V))
    for (name, y), st in zip(comps, ("-", "--", ":"), strict=True):
        ax.plot(r, y, st, lw=1.6, label=name)
    if modes.on_tab.any():
        ax.axvspan(r[modes.on_tab].min(), r.max(), color="0.9", label="tip tabs")
    ax.axvline(modes.hub_radius_over_R, color="k", lw=0.8)
    ax.text(modes.hub_radius_over_R, ax.get_ylim()[0], " hub", va="bottom", fontsize=8)
    ax.axhline(0.0, color="0.5", lw=0.5)
    ax.set_xlabel("r / R (reference shape)")
    ax.set_ylabel("displacement amplitude (normalised)")
    ax.set_title(_label(modes, index), fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    return fig


def plot_mode_view(modes, index, ax=None, view="3d", scale=0.15, n_fibres=24):
    """Draw the net's fibres displaced by a mode shape, in 3D or from above.

    The displacement at ``t = 0`` is ``u_r = U cos(n theta)``,
    ``u_theta = -V sin(n theta)``, ``u_z = W cos(n theta)``, scaled so that the
    largest component is ``scale`` R; the reference net is drawn faintly.

    Parameters
    ----------
    modes : NetModes
        Result of :func:`rotornet_ctrl.vibration.net_modes`.
    index : int
        Mode index.
    ax : matplotlib.axes.Axes, optional
        A 3D axes for ``view="3d"``.
    view : {"3d", "top"}, optional
        Perspective view or top view (in-plane modes).
    scale : float, optional
        Largest displacement drawn, over R.
    n_fibres : int, optional
        Fibres per family drawn.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if view not in ("3d", "top"):
        raise ValueError(f"view = {view!r} is not one of '3d', 'top'")
    fig, ax = _axes(ax, (6.4, 5.6), projection="3d" if view == "3d" else None)
    r, z = modes.r_over_R, modes.z_over_R
    U, V, W = modes.shapes[index] * scale
    n = modes.harmonic
    phi = modes.fibre_azimuth
    for k in range(n_fibres):
        th0 = 2 * math.pi * k / n_fibres
        for sign, col in ((1, "C0"), (-1, "C3")):
            th = th0 + sign * phi
            ur, ut, uz = U * np.cos(n * th), -V * np.sin(n * th), W * np.cos(n * th)
            x0, y0 = r * np.cos(th), r * np.sin(th)
            x = (r + ur) * np.cos(th) - ut * np.sin(th)
            y = (r + ur) * np.sin(th) + ut * np.cos(th)
            if view == "3d":
                ax.plot(x0, y0, z, color="0.8", lw=0.4)
                ax.plot(x, y, z + uz, color=col, lw=0.7)
            else:
                ax.plot(x0, y0, color="0.85", lw=0.4)
                ax.plot(x, y, color=col, lw=0.7)
    t = np.linspace(0, 2 * math.pi, 200)
    hub = modes.hub_radius_over_R
    if view == "3d":
        ax.plot(hub * np.cos(t), hub * np.sin(t), 0 * t, "k", lw=1.5)
        ax.set_zlim(-0.6, 0.6)
        ax.set_box_aspect((1, 1, 0.6))
        ax.set_zlabel("z / R")
    else:
        ax.plot(hub * np.cos(t), hub * np.sin(t), "k", lw=1.5)
        ax.set_aspect("equal")
    ax.set_xlabel("x / R")
    ax.set_ylabel("y / R")
    ax.set_title(_label(modes, index) + f"\n(largest displacement drawn {scale:g} R)", fontsize=9)
    return fig


def plot_hub_sweep(sweep, ax=None):
    """Plot the first flat-net frequencies against hub radius beside eq (62).

    Parameters
    ----------
    sweep : HubSweep
        Result of :func:`rotornet_ctrl.vibration.hub_radius_sweep`.
    ax : matplotlib.axes.Axes, optional
        Axes for the out-of-plane panel; without it a second panel shows the
        first in-plane mode.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    if ax is None:
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.6))
    else:
        fig, ax2 = ax.figure, None
    b = sweep.hub_radius_over_R
    ax.plot(b, sweep.eq62_per_rev, "k--", lw=1.4, label="eq (62): 1 + b/(pi R)")
    ax.plot(b, sweep.isotensoid_exact_per_rev, "C0-", lw=1.2,
            label="flat isotensoid, exact (this model)")
    ax.plot(b, sweep.isotensoid_out_of_plane_per_rev, "C0o", ms=4, label="flat isotensoid, FE")
    ax.plot(b, sweep.standard_out_of_plane_per_rev, "C3s-", ms=4, lw=1.0,
            label="standard net (70 deg, tabs), FE")
    ax.set_xlabel("hub radius b / R")
    ax.set_ylabel("first out-of-plane frequency (cycles/rev, rotating)")
    ax.set_title(f"First out-of-plane mode, n = {sweep.harmonic}, flat net", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    if ax2 is not None:
        ax2.plot(b, sweep.isotensoid_in_plane_per_rev, "C0o-", ms=4, label="flat isotensoid")
        ax2.plot(b, sweep.standard_in_plane_per_rev, "C3s-", ms=4, label="standard net")
        ax2.set_xlabel("hub radius b / R")
        ax2.set_ylabel("first in-plane frequency (cycles/rev, rotating)")
        ax2.set_title("First in-plane mode (forward wave)", fontsize=10)
        ax2.grid(True, alpha=0.3)
        ax2.legend(fontsize=8)
    fig.tight_layout()
    return fig


def plot_coning_sweep(sweep, ax=None):
    """Plot the first modes of the coned standard net against hub coning angle.

    Parameters
    ----------
    sweep : ConingSweep
        Result of :func:`rotornet_ctrl.vibration.coning_sweep`.
    ax : matplotlib.axes.Axes, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax)
    c = sweep.coning_deg
    ax.plot(c, sweep.flapping_backward_per_rev, "C0o-", ms=4, label="flapping, backward wave")
    ax.plot(c, sweep.flapping_forward_per_rev, "C1s-", ms=4, label="flapping, forward wave")
    ax.plot(c, sweep.tangential_per_rev, "C2^-", ms=4, label="first tangential (in-surface)")
    ax.axhline(1.0, color="k", lw=0.8, ls=":")
    ax.set_xlabel("hub coning angle beta_b (deg)")
    ax.set_ylabel("frequency (cycles/rev, rotating)")
    ax.set_title(f"Standard net, n = 1, b/R = {sweep.hub_radius_over_R:g}", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return fig
