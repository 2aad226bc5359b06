"""Figures of the stability augmentation (CR-247 Figs 38 and 39, tuned loci, schedules).

Each function takes a result of :mod:`rotornet_ctrl.augmentation` and ``ax=None``
and returns the figure; matplotlib is imported inside the functions.
"""

import math

import numpy as np

from rotornet_ctrl.plots._axes import deg, figure_axes, mode_style, style_axes

__all__ = [
    "plot_gain_phase_map",
    "plot_gain_loci",
    "plot_compliance_map",
    "plot_tuning",
    "plot_schedule_comparison",
]


def _axes(ax, ncols=1, figsize=(6.4, 4.8)):
    return figure_axes(ax, 1, ncols, figsize=figsize)


def _growth_panel(ax, x, y, z, title, xlabel, ylabel, stable, logx=False, logy=False):
    """One growth-rate map: colours, the zero contour, the region where ``z < 0``
    hatched ``//`` and the region where every root is stable cross-hatched and outlined.

    ``stable`` (all roots stable) is marked when any grid point is; when none is,
    the panel says so in its corner, so that an empty map is not mistaken for a
    missing marking.
    """
    from matplotlib.patches import Patch

    lim = float(np.nanmax(np.abs(z))) or 1.0
    cf = ax.contourf(x, y, z.T, levels=21, cmap="RdBu_r", vmin=-lim, vmax=lim)
    ax.contour(x, y, z.T, levels=[0.0], colors="k", linewidths=1.5)
    handles = [Patch(facecolor="none", edgecolor="k", hatch="//",
                     label="this mode stable (Re s < 0)")]
    if (z < 0).any():
        ax.contourf(x, y, (z < 0).T.astype(float), levels=[0.5, 1.5], colors="none",
                    hatches=["//"])
    if stable is not None and stable.any():
        ax.contourf(x, y, stable.T.astype(float), levels=[0.5, 1.5], colors="none",
                    hatches=["xx"])
        ax.contour(x, y, stable.T.astype(float), levels=[0.5], colors="lime", linewidths=2.0)
        handles.append(Patch(facecolor="none", edgecolor="lime", hatch="xx",
                             label="every root stable"))
    elif stable is not None:
        ax.text(0.02, 0.02, "no grid point has every root stable", transform=ax.transAxes,
                fontsize=8, va="bottom", ha="left",
                bbox=dict(boxstyle="round", fc="w", ec="0.5", alpha=0.9))
    ax.legend(handles=handles, fontsize=7, loc="upper left", framealpha=0.9)
    ax.figure.colorbar(cf, ax=ax, label="growth rate Re s (1/s)")
    style_axes(ax, xlabel, ylabel, title, grid=False, title_size=10)
    if logx:
        ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")


def plot_gain_phase_map(gp_map, ax=None, title=None):
    """Fig 38: spiral and least-damped-other growth over (|A|, phi).

    Parameters
    ----------
    gp_map : rotornet_ctrl.augmentation.maps.GainPhaseMap
        The map.
    ax : sequence of two matplotlib Axes, optional
        Axes for the spiral and the other-mode panels.
    title : str, optional
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Black line: zero growth of the panel's mode; hatched ``//``: that mode
        stable; cross-hatched with a green outline: every root stable (or a note
        that no grid point is).
    """
    fig, (a1, a2) = _axes(ax, 2, figsize=(12, 4.6))
    ph = np.degrees(gp_map.phases)
    _growth_panel(a1, gp_map.gains, ph, gp_map.spiral_growth, "spiral mode",
                  "|A| (rad/rad)", "phase of A (deg, + in spin direction)", gp_map.stable)
    _growth_panel(a2, gp_map.gains, ph, gp_map.other_growth, "least-damped other mode",
                  "|A| (rad/rad)", "phase of A (deg, + in spin direction)", gp_map.stable)
    fig.suptitle(title or f"Gain/phase map, {gp_map.actuator} actuator")
    fig.tight_layout()
    return fig


def plot_gain_loci(loci, ax=None, branch_names=None, title=None, zoom=True):
    """Root loci against |A| at several phases, the spiral and destabilised branches marked.

    Parameters
    ----------
    loci : sequence of rotornet_ctrl.augmentation.maps.GainLocus
        One locus per phase.
    ax : matplotlib Axes, optional
        One axes per locus (a sequence) or None.
    branch_names : sequence of str, optional
        Names of the branches (open-loop modes), for the legend.
    title : str, optional
        Figure title.
    zoom : bool
        Limit the axes to the spiral and destabilised branches (padded), so that
        fast, well-damped roots far away do not squeeze them.

    Returns
    -------
    matplotlib.figure.Figure
    """
    loci = list(loci)
    fig, axes = _axes(ax, len(loci), figsize=(4.6 * len(loci), 4.4))
    for a, loc in zip(axes, loci, strict=True):
        n = loc.roots.shape[1]
        for j in range(n):
            r = loc.roots[:, j]
            if j == loc.spiral_index:
                style = dict(color=mode_style("spiral")["color"], lw=2.2, label="spiral")
            elif j in loc.destabilised:
                name = branch_names[j] if branch_names else f"branch {j}"
                style = dict(color=mode_style(name)["color"] if branch_names else "C1", lw=2.0,
                             label=f"{name} (destabilised)")
            else:
                style = dict(color="0.5", lw=0.9)
            a.plot(r.real, r.imag, **style)
            a.plot(r.real[0], r.imag[0], "x", color=style["color"])
            a.plot(r.real[-1], r.imag[-1], "o", ms=3, color=style["color"])
        a.axvline(0.0, color="k", lw=0.8)
        if zoom:
            keep = [loc.spiral_index, *loc.destabilised]
            pts = loc.roots[:, keep].ravel()
            xr = max(np.ptp(pts.real), 0.05 * max(np.abs(pts).max(), 1e-3))
            yr = max(np.ptp(pts.imag), 0.05 * max(np.abs(pts).max(), 1e-3))
            a.set_xlim(min(pts.real.min(), 0.0) - 0.3 * xr, max(pts.real.max(), 0.0) + 0.3 * xr)
            a.set_ylim(pts.imag.min() - 0.3 * yr, pts.imag.max() + 0.3 * yr)
        a.set_xlabel("Re s (1/s)")
        a.set_ylabel("Im s (rad/s, + whirls with the spin)")
        a.set_title(f"phase {deg(math.degrees(loc.phase))} deg, |A| 0..{loc.gains[-1]:.3g}",
                    fontsize=10)
        handles, labels = a.get_legend_handles_labels()
        if handles:
            a.legend(fontsize=8)
    fig.suptitle(title or "Closed-loop roots against |A| (x: |A| = 0, o: largest |A|)")
    fig.tight_layout()
    return fig


def plot_compliance_map(cmap, ax=None, title=None):
    """Fig 39: growth rates over the series compliance (k_s, c_s) at one gain.

    Parameters
    ----------
    cmap : rotornet_ctrl.augmentation.maps.ComplianceMap
        The map.
    ax : sequence of two matplotlib Axes, optional
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, (a1, a2) = _axes(ax, 2, figsize=(12, 4.6))
    _growth_panel(a1, cmap.ks, cmap.cs, cmap.spiral_growth, "spiral mode",
                  "k_s (N m/rad)", "c_s (N m s/rad)", cmap.stable, logx=True, logy=True)
    _growth_panel(a2, cmap.ks, cmap.cs, cmap.max_growth,
                  f"all modes (stiff actuator: {cmap.stiff_max_growth:.3g} 1/s)",
                  "k_s (N m/rad)", "c_s (N m s/rad)", cmap.stable, logx=True, logy=True)
    fig.suptitle(title or (f"Series compliance at |A| = {cmap.gain:.3g}, "
                           f"phase {deg(math.degrees(cmap.phase))} deg"))
    fig.tight_layout()
    return fig


def plot_tuning(result, points, xlabel="condition", ax=None, title=None):
    """Worst damping ratio at each flight condition of a tuned design.

    Parameters
    ----------
    result : rotornet_ctrl.augmentation.tuning.TuneResult
        The tuned design.
    points : array_like
        Abscissa of each condition (e.g. trajectory time, s).
    xlabel : str
        Abscissa label.
    ax : matplotlib Axes, optional
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, (a,) = _axes(ax, 1)
    x = np.asarray(points, dtype=float)
    a.plot(x, result.damping_ratio, "o-", label="tuned")
    a.axhline(result.coarse_worst_damping_ratio, color="0.5", ls="--",
              label="best coarse-grid point (worst case)")
    a.plot(x[result.worst_condition], result.damping_ratio[result.worst_condition], "rs",
           label="worst condition")
    a.axhline(0.0, color="k", lw=0.8)
    a.set_xlabel(xlabel)
    a.set_ylabel("smallest damping ratio")
    g = result.gains
    extra = "" if g.ks is None else f", k_s {g.ks:.3g} N m/rad, c_s {g.cs:.3g} N m s/rad"
    a.set_title(title or f"|A| {g.gain:.3g}, phase {deg(math.degrees(g.phase), '.1f')} deg{extra}",
                fontsize=10)
    a.legend(fontsize=8)
    fig.tight_layout()
    return fig


def plot_schedule_comparison(cmp, xlabel="condition", ax=None, title=None):
    """Worst damping ratio with a gain schedule and with one fixed set.

    Parameters
    ----------
    cmp : rotornet_ctrl.augmentation.tuning.ScheduleComparison
    xlabel : str
    ax : matplotlib Axes, optional
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, (a,) = _axes(ax, 1)
    a.plot(cmp.points, cmp.scheduled_damping_ratio, "o-", label="scheduled")
    a.plot(cmp.points, cmp.fixed_damping_ratio, "s--", label="fixed")
    a.axhline(0.0, color="k", lw=0.8)
    a.set_xlabel(xlabel)
    a.set_ylabel("smallest damping ratio")
    a.set_title(title or "Gain schedule against one fixed gain set", fontsize=10)
    a.legend(fontsize=8)
    fig.tight_layout()
    return fig
