"""Figures of the flight-stability analysis (CR-247 Section IX, Fig 37).

Each function takes a result object of :mod:`rotornet_ctrl.stability` and
``ax=None`` (or ``fig=None`` for multi-panel figures) and returns the figure.
matplotlib is imported inside the functions.
"""

import numpy as np

__all__ = [
    "plot_root_locus",
    "plot_parameter_locus",
    "plot_campbell",
    "plot_divergence_boundary",
    "write_divergence_boundary_files",
    "plot_spiral",
    "plot_trajectory_stability",
]


def _ax(ax, figsize=(6.4, 4.8)):
    import matplotlib.pyplot as plt

    if ax is None:
        fig, ax = plt.subplots(figsize=figsize)
        return fig, ax
    return ax.figure, ax


def plot_root_locus(rl, ax=None, title=None, xlim=None, ylim=None):
    """Closed-loop poles against gain (:class:`~rotornet_ctrl.stability.loci.RootLocus`).

    Open-loop poles are crosses; each branch is one line, its end at the largest
    gain a dot.  Axes: real part (1/s), imaginary part (rad/s).
    """
    fig, ax = _ax(ax)
    P = rl.poles
    for j in range(P.shape[1]):
        br = P[:, j]
        ok = np.isfinite(br)
        line, = ax.plot(br.real[ok], br.imag[ok], lw=1.2)
        if ok.any():
            last = np.flatnonzero(ok)[-1]
            ax.plot(br.real[last], br.imag[last], "o", ms=3, color=line.get_color())
    ol = rl.open_loop_poles
    ax.plot(ol.real, ol.imag, "kx", ms=7, label="open loop (k = 0)")
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("real part (1/s)")
    ax.set_ylabel("imaginary part (rad/s)")
    ax.set_title(title or f"root locus, gain 0 to {rl.gains.max():.3g} ({rl.method})")
    if xlim:
        ax.set_xlim(xlim)
    if ylim:
        ax.set_ylim(ylim)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return fig


def plot_parameter_locus(pl, ax=None, title=None, xlim=None, ylim=None, skip=()):
    """Roots against a parameter (:class:`~rotornet_ctrl.stability.loci.ParameterLocus`).

    Each named branch is a line in the root plane; its start (first parameter
    value) a circle, its end a square.  Branches named in ``skip`` are left out.
    Names are those of the shapes at the locus's reference value; past a
    coalescence (an exceptional point, where two eigenvectors become parallel)
    the identity of the two branches is not defined.
    """
    fig, ax = _ax(ax)
    for j, name in enumerate(pl.names):
        if name in skip:
            continue
        br = pl.roots[:, j]
        line, = ax.plot(br.real, br.imag, lw=1.2, label=name)
        ax.plot(br.real[0], br.imag[0], "o", ms=4, color=line.get_color(), mfc="none")
        ax.plot(br.real[-1], br.imag[-1], "s", ms=4, color=line.get_color())
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("real part (1/s)")
    ax.set_ylabel("imaginary part (rad/s)" + ("  (+: forward whirl)" if pl.complex_form else ""))
    ax.set_title(title or f"roots vs {pl.parameter}: {pl.values[0]:.3g} (o) to "
                 f"{pl.values[-1]:.3g} (s) {pl.unit}")
    if xlim:
        ax.set_xlim(xlim)
    if ylim:
        ax.set_ylim(ylim)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=7)
    return fig


def plot_campbell(pl, fig=None, x_scale=1.0, x_label=None, skip=()):
    """Campbell-type plot: frequency (cycles/rev) and damping ratio against spin rate.

    Parameters
    ----------
    pl : ParameterLocus
        From :func:`rotornet_ctrl.stability.loci.campbell` (``spin_rate`` set).
    fig : matplotlib.figure.Figure, optional
        Figure to draw into (two axes are added).
    x_scale : float, optional
        Factor from rad/s to the plotted unit (``1 / RPM`` for rpm).
    x_label : str, optional
        Label of the spin axis.
    skip : sequence of str, optional
        Branch names to leave out.
    """
    import matplotlib.pyplot as plt

    if fig is None:
        fig = plt.figure(figsize=(6.4, 6.4))
    ax1 = fig.add_subplot(2, 1, 1)
    ax2 = fig.add_subplot(2, 1, 2, sharex=ax1)
    x = pl.values * x_scale
    om = np.abs(pl.spin_rate)
    for j, name in enumerate(pl.names):
        if name in skip:
            continue
        r = pl.roots[:, j]
        f = (r.imag if pl.complex_form else np.abs(r.imag)) / om
        line, = ax1.plot(x, f, lw=1.2, label=name)
        ax2.plot(x, pl.damping_ratio[:, j], lw=1.2, color=line.get_color())
    sign_note = "\n+ forward, - backward" if pl.complex_form else ""
    ax1.set_ylabel("frequency (cycles/rev)" + sign_note)
    ax2.set_ylabel("damping ratio")
    ax2.axhline(0.0, color="0.5", lw=0.8)
    ax2.set_xlabel(x_label or f"spin rate ({pl.unit})")
    ax1.grid(True, alpha=0.3)
    ax2.grid(True, alpha=0.3)
    ax1.legend(loc="best", fontsize=7)
    ax1.set_title("Campbell diagram (nonrotating frame)")
    return fig


def plot_divergence_boundary(res, ax=None, title=None):
    """Plot the divergence boundary of Fig 37: critical cg height against coning angle.

    One solid curve per hub radius from the 8-DOF roots, our static estimate
    from the model's stiffness dashed and the closed form ``(1/2) b cot(beta)``
    of ``derivations/README.md`` dotted, in the same colour; the unstable side
    is above each curve.

    Parameters
    ----------
    res : rotornet_ctrl.stability.rotornet.DivergenceBoundaries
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
    ax.set_xlabel("coning angle (deg)")
    ax.set_ylabel("cg height aft of the hub plane (payload side), h/R")
    ax.set_title(title or "divergence boundary (unstable above each curve)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return fig


def write_divergence_boundary_files(res, outdir, stem="fig37_boundary", dpi=120):
    """Write the Fig 37 boundary as CSV, JSON and PNG into ``outdir``.

    The CSV and JSON come from :mod:`rotornet_ctrl.stability.export`; the PNG is
    :func:`plot_divergence_boundary`, saved and closed.  ``rotornet boundary --out``
    and the report's stability section both call this.

    Parameters
    ----------
    res : rotornet_ctrl.stability.rotornet.DivergenceBoundaries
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
    res : sequence of rotornet_ctrl.stability.rotornet.ModeSweep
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
        ax.axhline(0.0, color="0.5", lw=0.8)
        ax.set_xlabel(f"{sw.parameter} ({sw.unit})")
        ax.set_ylabel("growth rate (1/s)")
        ax.grid(True, alpha=0.3)
        if i == 0:
            ax.set_title(f"{sw.mode_name} mode: growth rate (> 0 diverges)")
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
        line, = ax1.plot(x, res.growth_rate_per_s[:, j], lw=1.2, label=name)
        ax2.plot(x, res.frequency_per_rev[:, j], lw=1.2, color=line.get_color())
    k = res.least_stable_index
    ax1.plot(x[k], res.max_growth_rate_per_s[k], "k*", ms=9, label="least stable")
    ax1.axhline(0.0, color="0.5", lw=0.8)
    ax1.set_ylabel("growth rate (1/s)")
    ax2.set_ylabel("frequency (cycles/rev)\n+ forward, - backward")
    ax2.set_xlabel(xl)
    if against == "altitude":
        ax1.invert_xaxis()
    ax1.grid(True, alpha=0.3)
    ax2.grid(True, alpha=0.3)
    ax1.legend(loc="best", fontsize=7)
    ax1.set_title("frozen-time modes along the entry")
    return fig
