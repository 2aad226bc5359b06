"""Figures of the flight-stability analysis (CR-247 Section IX, Fig 37).

Each function takes a result object of :mod:`rotornet_ctrl.stability` and
``ax=None`` (or ``fig=None`` for multi-panel figures) and returns the figure.
matplotlib is imported inside the functions.
"""

import numpy as np

from rotornet_ctrl.plots._axes import figure_axes, mode_style, style_axes, wrap_title

__all__ = [
    "plot_modes",
    "plot_root_locus",
    "plot_parameter_locus",
    "plot_campbell",
    "plot_divergence_boundary",
    "write_divergence_boundary_files",
    "plot_spiral",
    "plot_trajectory_stability",
]


def _ax(ax, figsize=(6.4, 4.8)):
    fig, (a,) = figure_axes(ax, figsize=figsize)
    return fig, a


def plot_modes(res, ax=None, title=None, skip=(), xlim=None, ylim=None):
    """Roots of one condition in the root plane, one marker per named mode.

    Parameters
    ----------
    res : rotornet_ctrl.stability.rotornet.RotornetModes
        From ``rotornet_ctrl.modes(cond)``.
    ax : matplotlib Axes, optional
    title : str, optional
    skip : sequence of str
        Mode names to leave out.
    xlim, ylim : tuple, optional
        Axis limits: real part (1/s), imaginary part (rad/s).

    Returns
    -------
    matplotlib.figure.Figure
        Complex-form roots: real part (1/s) against imaginary part (rad/s,
        + whirls with the spin).
    """
    fig, ax = _ax(ax)
    for m in res.modes:
        if m.name in skip:
            continue
        st = mode_style(m.name)
        ax.plot(m.eigenvalue.real, m.eigenvalue.imag, ls="none", marker=st["marker"] or "D",
                color=st["color"], ms=6, label=f"{m.name}: {m.growth_rate_per_s:+.3g} 1/s")
    style_axes(ax, "real part (1/s)", "imaginary part (rad/s, + forward whirl)",
               wrap_title(title or "modes of the condition (legend: growth rate)"), zero="x",
               legend=True, legend_size=7, xlim=xlim, ylim=ylim)
    return fig


def _pole_names(poles, modes):
    """Name each real-form pole by the mode whose complex-form root (or its conjugate) it is."""
    lam = np.array([m.eigenvalue for m in modes.modes])
    names = [m.name for m in modes.modes]
    dist = np.minimum(np.abs(poles[:, None] - lam[None, :]),
                      np.abs(poles[:, None] - lam.conj()[None, :]))
    return [names[k] for k in np.argmin(dist, axis=1)]


def plot_root_locus(rl, ax=None, title=None, xlim=None, ylim=None, modes=None, skip=()):
    """Closed-loop poles against gain (:class:`~rotornet_ctrl.stability.loci.RootLocus`).

    Open-loop poles are crosses; each branch is one line, its end at the largest
    gain a dot.  Axes: real part (1/s), imaginary part (rad/s).  The legend has
    one entry per branch pair drawn inside the axes limits (a real system's
    branches come in conjugate pairs, drawn in one colour): the mode it starts
    from when ``modes`` (the open-loop :class:`~rotornet_ctrl.stability.rotornet.
    RotornetModes` of the same condition) is given, in that mode's colour, else
    the open-loop pole ``a +- b j``.  Branches of modes named in ``skip`` are
    left out.
    """
    fig, ax = _ax(ax)
    P = rl.poles
    x0, x1 = xlim or (-np.inf, np.inf)
    y0, y1 = ylim or (-np.inf, np.inf)
    starts = np.array([br[np.flatnonzero(np.isfinite(br))[0]] if np.isfinite(br).any()
                       else np.nan for br in P.T])
    if modes is not None:
        names = _pole_names(starts, modes)
    else:
        names = [f"{z.real:+.2f} \u00b1 {abs(z.imag):.2f}j" for z in starts]
    colours, labelled = {}, set()
    for j in range(P.shape[1]):
        if names[j] in skip:
            continue
        br = P[:, j]
        ok = np.isfinite(br)
        if not ok.any():
            continue
        inside = ok & (br.real >= x0) & (br.real <= x1) & (br.imag >= y0) & (br.imag <= y1)
        if names[j] not in colours:
            colours[names[j]] = (mode_style(names[j])["color"] if modes is not None
                                 else f"C{len(colours) % 10}")
        label = None
        if inside.any() and names[j] not in labelled:
            label = names[j]
            labelled.add(names[j])
        ax.plot(br.real[ok], br.imag[ok], lw=1.2, color=colours[names[j]], label=label)
        last = np.flatnonzero(ok)[-1]
        ax.plot(br.real[last], br.imag[last], "o", ms=3, color=colours[names[j]])
    ol = rl.open_loop_poles
    ax.plot(ol.real, ol.imag, "kx", ms=7, label="open loop (k = 0)")
    head = "branch from mode" if modes is not None else "branch from open-loop pole (1/s)"
    style_axes(ax, "real part (1/s)", "imaginary part (rad/s)",
               wrap_title(title or f"root locus, gain 0 to {rl.gains.max():.3g} ({rl.method})"),
               zero="x", xlim=xlim, ylim=ylim, title_size=10, legend=True, legend_size=7,
               legend_kw=dict(loc="best", title=head, title_fontsize=7))
    return fig


def plot_parameter_locus(pl, ax=None, title=None, xlim=None, ylim=None, skip=()):
    """Roots against a parameter (:class:`~rotornet_ctrl.stability.loci.ParameterLocus`).

    Each named branch is a line in the root plane, in the colour and style of
    its mode name (:func:`rotornet_ctrl.plots._axes.mode_style`, the same in
    every panel); its start (first parameter value) a circle, its end a square.
    Branches named in ``skip`` are left out.  Names are those of the shapes at
    the locus's reference value; past a coalescence (an exceptional point, where
    two eigenvectors become parallel) the identity of the two branches is not
    defined.
    """
    fig, ax = _ax(ax)
    for j, name in enumerate(pl.names):
        if name in skip:
            continue
        br = pl.roots[:, j]
        st = mode_style(name)
        ax.plot(br.real, br.imag, lw=1.3, color=st["color"], ls=st["ls"], label=name)
        ax.plot(br.real[0], br.imag[0], "o", ms=4, color=st["color"], mfc="none")
        ax.plot(br.real[-1], br.imag[-1], "s", ms=4, color=st["color"])
    style_axes(ax, "real part (1/s)",
               "imaginary part (rad/s)" + ("  (+: forward whirl)" if pl.complex_form else ""),
               wrap_title(title or f"roots vs {pl.parameter}: {pl.values[0]:.3g} (o) to "
                          f"{pl.values[-1]:.3g} (s) {pl.unit}"),
               zero="x", xlim=xlim, ylim=ylim, legend=True, legend_size=7,
               legend_kw=dict(loc="best"))
    return fig


#: Modes below this |frequency| (cycles/rev) get the zoomed middle panel of the
#: Campbell plot: the slow whole-vehicle whirls (spiral ~0.03, precession and
#: nutation ~0.1-0.2 /rev) that sit on top of one another at the scale of the
#: hub-tilt modes (~10-25 /rev).
CAMPBELL_SLOW_PER_REV = 1.0
#: Damping ratio below which the Campbell plot's symlog damping axis is linear.
CAMPBELL_DAMPING_LINEAR = 1.0e-4


def plot_campbell(pl, fig=None, x_scale=1.0, x_label=None, skip=()):
    """Campbell-type plot: frequency (cycles/rev) and damping ratio against spin rate.

    Three panels: every mode's frequency, the slow modes' frequency on their own
    scale (below :data:`CAMPBELL_SLOW_PER_REV`), and the damping ratios.  Each mode
    has its own colour, line style and marker (:func:`~rotornet_ctrl.plots._axes.
    mode_style`), and the slow modes are labelled at the right-hand end.

    Parameters
    ----------
    pl : ParameterLocus
        From :func:`rotornet_ctrl.stability.loci.campbell` (``spin_rate`` set).
    fig : matplotlib.figure.Figure, optional
        Figure to draw into (three axes are added).
    x_scale : float, optional
        Factor from rad/s to the plotted unit (``1 / RPM`` for rpm).
    x_label : str, optional
        Label of the spin axis.
    skip : sequence of str, optional
        Branch names to leave out.
    """
    import matplotlib.pyplot as plt

    if fig is None:
        fig = plt.figure(figsize=(8.6, 8.4))
    ax1 = fig.add_subplot(3, 1, 1)
    ax3 = fig.add_subplot(3, 1, 2, sharex=ax1)
    ax2 = fig.add_subplot(3, 1, 3, sharex=ax1)
    x = pl.values * x_scale
    om = np.abs(pl.spin_rate)
    k = 0
    for j, name in enumerate(pl.names):
        if name in skip:
            continue
        r = pl.roots[:, j]
        f = (r.imag if pl.complex_form else np.abs(r.imag)) / om
        st = mode_style(name)
        # markers every few points, offset per mode, so coincident lines stay apart
        mk = dict(marker=st["marker"], markevery=(k % 4, 4), ms=4) if st["marker"] else {}
        ax1.plot(x, f, lw=1.3, color=st["color"], ls=st["ls"], label=name, **mk)
        ax2.plot(x, pl.damping_ratio[:, j], lw=1.3, color=st["color"], ls=st["ls"], **mk)
        if np.all(np.abs(f) < CAMPBELL_SLOW_PER_REV):
            ax3.plot(x, f, lw=1.3, color=st["color"], ls=st["ls"], **mk)
            ax3.annotate(name, (x[-1], f[-1]), xytext=(-4, 3), textcoords="offset points",
                         fontsize=7, color=st["color"], ha="right", va="bottom")
        k += 1
    sign_note = "\n+ forward, - backward" if pl.complex_form else ""
    # the legend beside the panel: every part of the panel holds some mode's curve
    style_axes(ax1, None, "frequency (cycles/rev)" + sign_note,
               "Campbell diagram (nonrotating frame)", legend=True, legend_size=7,
               legend_kw=dict(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0))
    style_axes(ax3, None, "slow modes\n(cycles/rev)", zero="y")
    ax1.set_xlim(x.min(), x.max())
    # symmetric-log damping axis: the slow modes' ~1e-3 damping ratios sit apart from one
    # another and from the hub-tilt modes' ~0.3 instead of on one line at zero
    ax2.set_yscale("symlog", linthresh=CAMPBELL_DAMPING_LINEAR)
    shown = [j for j, n in enumerate(pl.names) if n not in skip]
    if shown:
        d = pl.damping_ratio[:, shown]
        lo, hi = float(np.nanmin(d)), float(np.nanmax(d))
        ax2.set_ylim(2.0 * lo if lo < 0 else -CAMPBELL_DAMPING_LINEAR,
                     2.0 * hi if hi > 0 else CAMPBELL_DAMPING_LINEAR)
    style_axes(ax2, x_label or f"spin rate ({pl.unit})",
               f"damping ratio\n(symlog, linear below {CAMPBELL_DAMPING_LINEAR:g})", zero="y")
    return fig


def plot_divergence_boundary(res, ax=None, title=None):
    """Plot the divergence boundary of Fig 37: critical cg height against coning angle.

    One solid curve per hub radius from the 8-DOF roots, our static estimate
    from the model's stiffness dashed and the closed form ``(1/2) b cot(beta)``
    of ``derivations/README.md`` dotted, in the same colour; the unstable side
    is above each curve.

    Parameters
    ----------
    res : rotornet_ctrl.stability.fig37.DivergenceBoundaries
    """
    fig, ax = _ax(ax)
    for c in res.curves:
        line, = ax.plot(c.coning_deg, c.cg_height_over_R, "-", lw=1.6,
                        label=f"b/R = {c.hub_radius_over_R:g}")
        if c.static_coning_deg.size:
            ax.plot(c.static_coning_deg, c.static_cg_height_over_R, "--", lw=1.0,
                    color=line.get_color())
        if c.formula_coning_deg.size:
            ax.plot(c.formula_coning_deg, c.formula_cg_height_over_R, ":", lw=1.0,
                    color=line.get_color())
    ax.plot([], [], "k--", lw=1.0, label="static estimate (model stiffness)")
    ax.plot([], [], "k:", lw=1.0, label="(1/2) b cot(beta)")
    style_axes(ax, "coning angle (deg)", "cg height aft of the hub plane (payload side), h/R",
               title or "divergence boundary (unstable above each curve)", legend=True,
               legend_kw=dict(loc="best"))
    return fig


def write_divergence_boundary_files(res, outdir, stem="fig37_boundary", dpi=120):
    """Write the Fig 37 boundary as CSV, JSON and PNG into ``outdir``.

    The CSV and JSON come from :mod:`rotornet_ctrl.stability.export`; the PNG is
    :func:`plot_divergence_boundary`, saved and closed.  ``rotornet boundary --out``
    and the report's stability section both call this.

    Parameters
    ----------
    res : rotornet_ctrl.stability.fig37.DivergenceBoundaries
        The Fig 37 family.
    outdir : str or pathlib.Path
        Existing directory.
    stem : str
        File name stem.
    dpi : int
        PNG resolution (dots per inch).

    Returns
    -------
    list of pathlib.Path
        The CSV, JSON and PNG paths.
    """
    from pathlib import Path

    import matplotlib.pyplot as plt

    from rotornet_ctrl.stability.export import write_boundary_csv, write_boundary_json

    outdir = Path(outdir)
    csv_path = write_boundary_csv(res, outdir / f"{stem}.csv")
    json_path = write_boundary_json(res, outdir / f"{stem}.json")
    png_path = outdir / f"{stem}.png"
    fig = plot_divergence_boundary(res)
    try:
        from rotornet_ctrl._io import atomic_write

        with atomic_write(png_path, binary=True) as fh:
            fig.savefig(fh, format="png", dpi=dpi)
    finally:
        plt.close(fig)
    return [csv_path, json_path, png_path]


def plot_spiral(res, fig=None):
    """Spiral-mode growth rate (1/s) against each swept parameter, one panel each.

    Parameters
    ----------
    res : sequence of rotornet_ctrl.stability.sweeps.ModeSweep
    """
    import matplotlib.pyplot as plt

    n = len(res)
    if fig is None:
        fig = plt.figure(figsize=(6.4, 2.2 * n + 0.6))
    for i, sw in enumerate(res):
        ax = fig.add_subplot(n, 1, i + 1)
        ax.plot(sw.values, sw.growth_rate_per_s, "-", lw=1.4)
        if sw.nominal_value is not None:
            ax.axvline(sw.nominal_value, color="0.5", lw=0.8, ls=":")
        style_axes(ax, f"{sw.parameter} ({sw.unit})", "growth rate (1/s)",
                   f"{sw.mode_name} mode: growth rate (> 0 diverges)" if i == 0 else None,
                   zero="y")
    fig.tight_layout()
    return fig


def plot_trajectory_stability(res, fig=None, against="time", skip=()):
    """Frozen-time growth rates of each mode along an entry trajectory.

    Parameters
    ----------
    res : rotornet_ctrl.stability.trajectory.TrajectoryStability
    against : {"time", "altitude"}
        Abscissa: time (s) or altitude (km).
    skip : sequence of str
        Mode names to leave out.
    """
    import matplotlib.pyplot as plt

    if against not in ("time", "altitude"):
        raise ValueError(f"against = {against!r} is not one of 'time', 'altitude'")
    if fig is None:
        fig = plt.figure(figsize=(6.4, 6.4))
    x = res.t if against == "time" else res.h / 1000.0
    xl = "time (s)" if against == "time" else "altitude (km)"
    ax1 = fig.add_subplot(2, 1, 1)
    ax2 = fig.add_subplot(2, 1, 2, sharex=ax1)
    for j, name in enumerate(res.names):
        if name in skip:
            continue
        st = mode_style(name)
        ax1.plot(x, res.growth_rate_per_s[:, j], lw=1.2, color=st["color"], ls=st["ls"],
                 label=name)
        ax2.plot(x, res.frequency_per_rev[:, j], lw=1.2, color=st["color"], ls=st["ls"])
    k = res.least_stable_index
    ax1.plot(x[k], res.max_growth_rate_per_s[k], "k*", ms=9, label="least stable")
    if against == "altitude":
        ax1.invert_xaxis()
    style_axes(ax1, None, "growth rate (1/s)", "frozen-time modes along the entry", zero="y",
               legend=True, legend_size=7, legend_kw=dict(loc="best"))
    style_axes(ax2, xl, "frequency (cycles/rev)\n+ forward, - backward")
    return fig
