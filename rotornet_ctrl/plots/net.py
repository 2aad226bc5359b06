"""Figures of the filamentary net (CR-247 Figs 4-12).

Each function takes a result object (a :class:`~rotornet_ctrl.net.NetDesign`, a
:class:`~rotornet_ctrl.net.CylinderDevelopment`, :class:`~rotornet_ctrl.net.ConedSolution`
list or a :class:`~rotornet_ctrl.net.ConedTable`) and ``ax=None`` and returns the figure.
"""

import math

import numpy as np

__all__ = [
    "plot_fibre_pattern",
    "plot_cylinder_development",
    "plot_truncated_stress",
    "plot_coned_shapes",
    "plot_coning_angle",
    "plot_tension",
    "plot_hub_force",
    "plot_drag_coefficient",
    "plot_hub_angle",
    "plot_coned_radius_inertia",
]


def _axes(ax, figsize=(6.4, 4.8)):
    import matplotlib.pyplot as plt

    if ax is None:
        fig, ax = plt.subplots(figsize=figsize)
    return ax.figure, ax


def plot_fibre_pattern(design, n_fibres=24, ax=None):
    """Plot the flat fibre pattern of a truncated, tabbed net (Fig 4).

    Parameters
    ----------
    design : NetDesign
        The net.
    n_fibres : int, optional
        Fibre paths drawn per family.
    ax : matplotlib.axes.Axes, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    from rotornet_ctrl.net import fibre_path

    fig, ax = _axes(ax, (6, 6))
    g = design.gamma_tip
    for k in range(n_fibres):
        ph = 2 * math.pi * k / n_fibres
        for sign, col in ((1, "C0"), (-1, "C3")):
            x, y = fibre_path(1.0, g, 0.0)
            xx, yy = x, sign * y
            c, s = math.cos(ph), math.sin(ph)
            ax.plot(c * xx - s * yy, s * xx + c * yy, color=col, lw=0.6)
    t = np.linspace(0, 2 * math.pi, 400)
    a = design.truncation_radius_over_Rref()
    rr = design.effective_radius_over_Rref()
    b = design.hub_radius_over_Rref()
    ax.plot(np.cos(t), np.sin(t), "k:", lw=0.8, label="isotensoid rim $R_{ref}$")
    ax.plot(a * np.cos(t), a * np.sin(t), "k-", lw=1.0,
            label=f"truncation $a$ = {a:.3f} $R_{{ref}}$")
    ax.plot(rr * np.cos(t), rr * np.sin(t), "k--", lw=1.0,
            label=f"tabs to $R$ = {rr:.3f} $R_{{ref}}$")
    ax.plot(b * np.cos(t), b * np.sin(t), "g-", lw=1.5,
            label=f"hub ring $b$ = {design.hub_radius_over_R:.3f} $R$")
    ax.set_aspect("equal")
    ax.set_xlabel("$x/R_{ref}$")
    ax.set_ylabel("$y/R_{ref}$")
    ax.set_title("Fibre pattern: circular arcs through the origin, "
                 f"$\\gamma_{{tip}}$ = {math.degrees(g):.0f} deg")
    ax.legend(loc="upper right", fontsize=7)
    return fig


def plot_cylinder_development(dev, ax=None):
    """Plot the flat development of the cylinder the net deforms into (Fig 5).

    Parameters
    ----------
    dev : CylinderDevelopment
        From :func:`rotornet_ctrl.net.cylinder_development`.
    ax : matplotlib.axes.Axes, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax, (8, 3.2))
    L = dev.circumference_over_Rref
    H = dev.length_over_Rref
    ax.plot([0, L, L, 0, 0], [0, 0, H, H, 0], "k-")
    tg = math.tan(dev.helix_angle)
    n = 16
    for k in range(-n, 2 * n):
        x0 = k * L / n
        for sgn, col in ((1, "C0"), (-1, "C3")):
            xs = np.array([x0, x0 + sgn * H * tg])
            ys = np.array([0.0, H])
            # the line clipped to the rectangle
            t = np.linspace(0, 1, 50)
            xl, yl = xs[0] + t * (xs[1] - xs[0]), ys[0] + t * (ys[1] - ys[0])
            m = (xl >= 0) & (xl <= L)
            ax.plot(xl[m], yl[m], color=col, lw=0.6)
    ax.annotate("", (0, -0.3), (L, -0.3), arrowprops=dict(arrowstyle="<->"))
    ax.text(L / 2, -0.38, f"$2\\pi r_c$ = {L:.3f} $R_{{ref}}$ (= $\\sqrt{{2}}\\pi R_{{ref}}$)",
            ha="center", va="top")
    ax.annotate("", (L + 0.12, 0), (L + 0.12, H), arrowprops=dict(arrowstyle="<->"))
    ax.text(L + 0.2, H / 2, f"{H:.3f} $R_{{ref}}$\n($\\pi R_{{ref}}/2\\sqrt{{2}}$)", va="center")
    ax.text(0.02, H + 0.05, "rim edge", fontsize=8)
    ax.text(0.02, -0.08, "hub edge", fontsize=8, va="top")
    ax.set_xlim(-0.2, L + 1.0)
    ax.set_ylim(-0.75, H + 0.3)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title(f"Cylindrical development, square pattern (helix 45 deg): area = "
                 f"{dev.area_over_Rref2:.4f} $R_{{ref}}^2$ = $(\\pi/2)\\pi R_{{ref}}^2$ (eq 47)",
                 fontsize=9)
    return fig


def plot_truncated_stress(gamma_tip, rim_stress_ratios, labels=None, ax=None):
    """Plot the flat truncated-disk stress s/s_ref along the radius (Fig 6).

    Parameters
    ----------
    gamma_tip : float
        Truncation fibre angle (rad).
    rim_stress_ratios : sequence of float
        Rim stresses s_a/s_ref (the tip force over the truncated fibre's).
    labels : sequence of str, optional
    ax : matplotlib.axes.Axes, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    from rotornet_ctrl.net import truncated_disk_stress

    fig, ax = _axes(ax)
    a = math.sin(gamma_tip)
    x = np.linspace(0, a, 300)
    for i, sa in enumerate(rim_stress_ratios):
        lab = labels[i] if labels else f"$s_a/s_{{ref}}$ = {sa:.2f}"
        ax.plot(x / a, truncated_disk_stress(x, gamma_tip, sa), label=lab)
    ax.axhline(1.0, color="k", lw=0.5)
    ax.set_xlabel("$r/a$ (a = truncation radius)")
    ax.set_ylabel("fibre stress $s/s_{ref}$")
    ax.set_title(f"Truncated disk, $\\gamma_{{tip}}$ = {math.degrees(gamma_tip):.0f} deg, "
                 "several tip masses")
    ax.legend(fontsize=8)
    return fig


def _label(s):
    return f"B = {s.loading:.3g} ($\\beta_b$ = {math.degrees(s.beta_hub):.0f} deg)"


def plot_coned_shapes(solutions, ax=None):
    """Plot coned meridian shapes z(r) for several B, tabs dashed (Fig 7)."""
    fig, ax = _axes(ax)
    for s in solutions:
        line, = ax.plot(s.r, s.z, label=_label(s))
        ax.plot([s.r[-1], s.tab_tip_r], [s.z[-1], s.tab_tip_z], "--", color=line.get_color())
    ax.axvline(solutions[0].design.hub_radius_over_R, color="k", lw=0.5)
    ax.set_xlabel("$r/R$")
    ax.set_ylabel("$z/R$ (downstream)")
    ax.invert_yaxis()
    ax.set_aspect("equal")
    ax.set_title("Coned shapes under Newtonian load")
    ax.legend(fontsize=7)
    return fig


def plot_coning_angle(solutions, ax=None):
    """Plot the local coning angle beta along the net for several B (Fig 8)."""
    fig, ax = _axes(ax)
    for s in solutions:
        ax.plot(s.r, np.degrees(s.beta), label=_label(s))
    ax.set_xlabel("$r/R$")
    ax.set_ylabel("local coning angle $\\beta$ (deg)")
    ax.set_title("Local coning angle")
    ax.legend(fontsize=7)
    return fig


def plot_tension(solutions, ax=None):
    """Plot the fibre stress s/s_ref along the fibre (over l/R) for several B (Fig 9)."""
    fig, ax = _axes(ax)
    for s in solutions:
        ax.plot(s.l, s.tension, label=_label(s))
    ax.set_xlabel("fibre arc length from the centre $l/R$")
    ax.set_ylabel("fibre stress $s/s_{ref}$")
    ax.set_title("Tension distributions")
    ax.legend(fontsize=7)
    return fig


def plot_hub_force(table, ax=None):
    """Plot the hub force balance versus B (Fig 10).

    Top: the axial hub force per unit (s_b a_f) from eq (6), ``sin(beta_b) cos(gamma_b)``,
    eq (7)'s ``sin(beta_b)`` and the integrated Newtonian pressure.  Bottom (only
    when ``ax`` is None): eq (6) and eq (7) relative to the pressure integral.

    Parameters
    ----------
    table : ConedTable
    ax : matplotlib.axes.Axes, optional
        Axes for the top panel alone.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    if ax is None:
        fig, (ax, ax2) = plt.subplots(2, 1, figsize=(6.4, 6.4), sharex=True,
                                      gridspec_kw={"height_ratios": [2, 1]})
    else:
        fig, ax2 = ax.figure, None
    d = table.design
    scale = table.loading * d.effective_radius_over_Rref() * d.total_mass()  # C_D -> F/(s_ref a_f)
    sb = table.hub_stress_over_sref
    eq6 = np.sin(table.beta_hub) * table.cos_gamma_hub
    press = table.drag_coefficient_pressure * scale / sb
    ax.plot(table.loading, eq6, label="eq (6): $F_b/(s_b a_f) = \\sin\\beta_b\\cos\\gamma_b$")
    ax.plot(table.loading, np.sin(table.beta_hub), "--", label="eq (7): $\\sin\\beta_b$")
    ax.plot(table.loading[1:], press[1:], "k:", lw=2, label="integrated Newtonian pressure")
    ax.set_ylabel("axial hub force / $(s_b a_f)$")
    ax.set_title(f"Hub force balance (b/R = {d.hub_radius_over_R:.3g})")
    ax.legend(fontsize=8)
    if ax2 is None:
        ax.set_xlabel("loading parameter B")
        return fig
    B = table.loading[1:]
    ax2.plot(B, 100 * (table.drag_coefficient_eq7[1:] / table.drag_coefficient_pressure[1:] - 1),
             "--", color="C1", label="eq (7) / pressure - 1")
    ax2.plot(B, 100 * (table.drag_coefficient_net[1:] / table.drag_coefficient_pressure[1:] - 1),
             color="C0", label="eq (6) / pressure - 1")
    ax2.axhline(100 * (1 / table.cos_gamma_hub[0] - 1), color="k", lw=0.5)
    ax2.set_ylabel("difference (%)")
    ax2.set_xlabel("loading parameter B")
    ax2.legend(fontsize=8)
    return fig


def plot_drag_coefficient(table, ax=None):
    """Plot C_D (referred to pi R^2) versus hub coning angle (Fig 11)."""
    fig, ax = _axes(ax)
    deg = np.degrees(table.beta_hub)
    ax.plot(deg, table.drag_coefficient, label="net + tabs + flat hub cap")
    ax.plot(deg, table.drag_coefficient_net, "--", label="net + tabs (hub force, eq 6)")
    ax.plot(deg, table.drag_coefficient_pressure, "k:", label="net + tabs (integrated pressure)")
    ax.axvline(33, color="r", lw=0.6)
    ax.text(33.5, 1.9, "shock detachment limit 33 deg", color="r", fontsize=7)
    ax.set_xlabel("hub coning angle $\\beta_b$ (deg)")
    ax.set_ylabel("$C_D$ (referred to $\\pi R^2$)")
    ax.set_title("Drag coefficient of the coned net (Newtonian)")
    ax.legend(fontsize=8)
    return fig


def plot_hub_angle(table, ax=None):
    """Plot the hub coning angle versus the loading parameter B (Fig 12)."""
    fig, ax = _axes(ax)
    ax.plot(table.loading, np.degrees(table.beta_hub))
    ax.set_xlabel("loading parameter $B = \\rho u^2 \\pi R^2/(\\omega^2 R m_R)$")
    ax.set_ylabel("hub coning angle $\\beta_b$ (deg)")
    ax.set_title("Hub coning angle vs loading")
    ax.grid(alpha=0.3)
    return fig


def plot_coned_radius_inertia(table, ax=None):
    """Plot R_c/R and I_c/I (solution and eq 22's (R_c/R)^2) versus beta_b (eqs 21-23)."""
    fig, ax = _axes(ax)
    deg = np.degrees(table.beta_hub)
    ax.plot(deg, table.rc_over_r, label="$R_c/R$")
    ax.plot(deg, table.ic_over_i, label="$I_c/I$ from $\\int r^2 dm$")
    ax.plot(deg, table.ic_over_i_eq22, "--", label="$(R_c/R)^2$ (eq 22, erratum E3)")
    ax.set_xlabel("hub coning angle $\\beta_b$ (deg)")
    ax.set_ylabel("ratio")
    ax.set_title("Coned radius and spin inertia")
    ax.legend(fontsize=8)
    return fig
