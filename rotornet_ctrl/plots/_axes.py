"""The one axes set-up of the figures: new figure or given axes, labels, grid, styles.

Every ``plot_*`` function of :mod:`rotornet_ctrl.plots` takes ``ax=None`` (or a
sequence of axes for multi-panel figures) and gets its figure and axes from
:func:`figure_axes`, and sets labels and grid with :func:`style_axes`.  Modes
are drawn in one colour and line style per mode name everywhere
(:func:`mode_style`), and angles in titles go through :func:`deg` so that a
rounded -0 prints as 0.
"""

import textwrap

import numpy as np

__all__ = ["figure_axes", "style_axes", "mode_style", "MODE_STYLES", "deg", "wrap_title"]


def figure_axes(ax=None, nrows=1, ncols=1, figsize=(6.4, 4.8), sharex=False, suptitle=None):
    """Return ``(fig, axes)``: a new figure with ``nrows x ncols`` axes, or the given ones.

    Parameters
    ----------
    ax : matplotlib Axes or sequence of Axes, optional
        Axes to draw into; at least ``nrows * ncols`` of them (the first ones
        are used).  Default: a new figure.
    nrows, ncols : int
        Panel layout of a new figure.
    figsize : tuple of float
        Size of a new figure (inches).
    sharex : bool
        Share the x axis between the panels of a new figure.
    suptitle : str, optional
        Title of a new figure.

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : list of matplotlib Axes
        ``nrows * ncols`` axes, row by row.

    Raises
    ------
    ValueError
        If ``ax`` holds fewer than ``nrows * ncols`` axes.
    """
    n = nrows * ncols
    if ax is None:
        import matplotlib.pyplot as plt

        fig, axs = plt.subplots(nrows, ncols, figsize=figsize, sharex=sharex, squeeze=False)
        if suptitle:
            fig.suptitle(suptitle)
        return fig, list(np.asarray(axs).ravel())
    axs = list(np.atleast_1d(np.asarray(ax, dtype=object)).ravel())
    if len(axs) < n:
        raise ValueError(f"ax: this figure needs {n} axes, got {len(axs)}")
    return axs[0].figure, axs[:n]


def style_axes(ax, xlabel=None, ylabel=None, title=None, zero=None, grid=True, legend=False,
               xlim=None, ylim=None, title_size=None, legend_size=8, legend_kw=None):
    """Labels, limits, grid, a zero reference line and the legend of one axes.

    Parameters
    ----------
    ax : matplotlib Axes
    xlabel, ylabel, title : str, optional
    zero : {"x", "y", None}
        Draw the line x = 0 (``"x"``, the imaginary axis of a root plane) or
        y = 0 (``"y"``) in grey.
    grid : bool or str
        Grid on (``True``; ``"both"`` also at minor ticks).
    legend : bool
        Draw a legend if anything is labelled.
    xlim, ylim : tuple, optional
    title_size, legend_size : float, optional
        Font sizes.
    legend_kw : dict, optional
        Further arguments of ``ax.legend`` (``loc``, ``title``...).
    """
    if zero == "x":
        ax.axvline(0.0, color="0.5", lw=0.8)
    elif zero == "y":
        ax.axhline(0.0, color="0.5", lw=0.8)
    if xlabel is not None:
        ax.set_xlabel(xlabel)
    if ylabel is not None:
        ax.set_ylabel(ylabel)
    if title is not None:
        ax.set_title(title, fontsize=title_size)
    if xlim:
        ax.set_xlim(xlim)
    if ylim:
        ax.set_ylim(ylim)
    if grid:
        ax.grid(True, which="both" if grid == "both" else "major", alpha=0.3)
    if legend and ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=legend_size, **(legend_kw or {}))
    return ax


#: Colour, line style and marker of each mode name of the Rotornet analysis
#: (:data:`rotornet_ctrl.stability.rotornet.MODE_NAMES`): the same in every
#: panel and figure.  The three slow whole-vehicle whirls (spiral, nutation,
#: precession) differ also in line style and marker, since they lie close
#: together at the scale of the fast hub-tilt modes.
MODE_STYLES = {
    "lateral position (neutral)": dict(color="0.6", ls=":", marker=None),
    "path (artefact, u fixed)": dict(color="C6", ls=":", marker=None),
    "spiral": dict(color="C5", ls="-", marker="o"),
    "nutation": dict(color="C4", ls="--", marker="^"),
    "precession": dict(color="C3", ls="-.", marker="s"),
    "divergence (growing)": dict(color="C1", ls="-", marker="v"),
    "divergence (decaying)": dict(color="C9", ls="--", marker="v"),
    "net flapping progressive": dict(color="C2", ls="-", marker=None),
    "hub tilt forward": dict(color="C0", ls="-", marker=None),
    "hub tilt backward": dict(color="C8", ls="--", marker=None),
}
_OTHER = ("C7", "tab:olive", "tab:cyan", "k")


def mode_style(name):
    """Colour, line style and marker (``dict(color, ls, marker)``) of a mode name.

    Names not in :data:`MODE_STYLES` (e.g. ``"mode 3"``) get a colour from their
    text (the same every run), dotted.
    """
    if name in MODE_STYLES:
        return dict(MODE_STYLES[name])
    return dict(color=_OTHER[sum(map(ord, name)) % len(_OTHER)], ls=":", marker=None)


def deg(angle_deg, fmt=".0f"):
    """Text of an angle in degrees with ``fmt``; a value that rounds to zero prints ``0``.

    Examples
    --------
    >>> deg(-0.2), deg(-90.0), deg(-0.04, ".1f")
    ('0', '-90', '0.0')
    """
    text = format(float(angle_deg), fmt)
    if text.startswith("-") and float(text) == 0.0:
        text = text[1:]
    return text


def wrap_title(text, width=48):
    """``text`` broken into lines of at most ``width`` characters (titles of narrow panels)."""
    return "\n".join(textwrap.wrap(text, width)) if text else text
