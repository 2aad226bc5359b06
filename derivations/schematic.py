"""Draw the coordinate system of the 8-DOF model into ``derivations/out/coordinates.png``.

Run ``python derivations/schematic.py`` (or ``rotornet derive``).  Side view in the
X-Z plane (Z = flight direction, the air arrives from +Z) and a view from ahead
(looking aft, -Z) with the azimuth psi and the spin sense.  Tilt angles are drawn
exaggerated; every tilt is a tilt *vector*: the direction in which the body's axis
tips (alpha: payload, gamma: hub relative to payload, eta: net relative to hub).
"""

import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def draw(root=ROOT):
    """Draw the figure; return its path relative to ``root``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 6.2),
                                  gridspec_kw={"width_ratios": [1.5, 1]})
    beta = math.radians(25)
    b, L, h = 0.6, 3.2, 1.6
    # -- side view: steady state (grey) and a perturbed state (colour) ---------
    ax.annotate("", xy=(0, 4.3), xytext=(0, 3.5), arrowprops=dict(arrowstyle="->", lw=2))
    ax.text(0.1, 4.0, "flight direction $+Z$\n(speed $u$ held fixed)", fontsize=9)
    for xa in (-3.0, -2.0, 2.0, 3.0):
        ax.annotate("", xy=(xa, 2.6), xytext=(xa, 3.4),
                    arrowprops=dict(arrowstyle="->", color="tab:blue", lw=1))
    ax.text(2.1, 3.5, "air, $-u\\,\\hat Z$\n$p=\\rho (V\\cdot n)^2$", color="tab:blue",
            fontsize=9)
    for sgn in (-1, 1):
        ax.plot([sgn * b, sgn * (b + L * math.cos(beta))], [0, -L * math.sin(beta)],
                color="0.6", lw=3, solid_capstyle="round")
    ax.plot([-b, b], [0, 0], color="k", lw=4)
    ax.plot([0], [0], "ko")
    ax.text(0.05, 0.12, "hub centre", fontsize=8)
    # payload below (aft of) the hub plane
    ax.add_patch(plt.Rectangle((-0.45, -h - 1.3), 0.9, 2.3, fill=False, ec="k"))
    ax.plot([0], [-h], "k+", ms=12, mew=2)
    ax.text(0.12, -h - 0.05, "payload cg", fontsize=8)
    ax.annotate("", xy=(-0.7, -h), xytext=(-0.7, 0),
                arrowprops=dict(arrowstyle="<->", color="tab:red"))
    ax.text(-1.55, -h / 2, "$h>0$\n(cg aft)", color="tab:red", fontsize=9)
    ax.annotate("", xy=(b + 1.3 * math.cos(beta), -1.3 * math.sin(beta)), xytext=(b, 0),
                arrowprops=dict(arrowstyle="-", color="0.3"))
    arc = np.linspace(-beta, 0, 20)
    ax.plot(b + 1.0 * np.cos(arc), 1.0 * np.sin(arc), color="tab:green")
    ax.text(b + 1.05, -0.3, r"$\beta$", color="tab:green", fontsize=12)
    ax.annotate("", xy=(b, -0.35), xytext=(0, -0.35), arrowprops=dict(arrowstyle="<->"))
    ax.text(0.18, -0.6, "$b$", fontsize=11)
    ax.text(b + L * math.cos(beta) - 0.6, -L * math.sin(beta) - 0.4,
            "rigid generator, length $L=R-b$\n$s$ from the hinge", fontsize=8)
    # tilt vectors
    a = math.radians(12)
    ax.annotate("", xy=(math.sin(a) * 1.0, -h + math.cos(a) * 1.0), xytext=(0, -h),
                arrowprops=dict(arrowstyle="->", color="tab:purple", lw=1.5))
    ax.text(0.25, -h + 0.85, r"payload axis, tilt $\alpha_x$", color="tab:purple", fontsize=9)
    ax.annotate("", xy=(2.8, -h - 1.0), xytext=(1.8, -h - 1.0),
                arrowprops=dict(arrowstyle="->", lw=1.5))
    ax.text(1.8, -h - 0.85, "$+X$,  $x_p$", fontsize=9)
    ax.text(-3.4, -2.9,
            "tilt vectors: $\\alpha$ (payload), $\\gamma$ (hub rel. payload,\n"
            "spring $k_h$, damper $c_h$, actuator), $\\eta$ (net rel. hub):\n"
            "flap of generator at $\\psi$: $\\beta+\\eta_x\\cos\\psi+\\eta_y\\sin\\psi$\n"
            "deceleration field $a_d=Ng$ on every mass (along $+Z$ in the vehicle frame)",
            fontsize=8, va="top")
    ax.set_xlim(-3.6, 3.6)
    ax.set_ylim(-4.2, 4.6)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title("side view (X-Z plane)", fontsize=10)
    # -- view from ahead ----------------------------------------------------------
    th = np.linspace(0, 2 * np.pi, 200)
    Rc = b + L * math.cos(beta)
    ax2.plot(Rc * np.cos(th), Rc * np.sin(th), color="0.6")
    ax2.plot(b * np.cos(th), b * np.sin(th), color="k", lw=2)
    psi = math.radians(35)
    ax2.plot([b * math.cos(psi), Rc * math.cos(psi)], [b * math.sin(psi), Rc * math.sin(psi)],
             color="tab:orange", lw=2)
    ax2.text(Rc * math.cos(psi) * 0.65 + 0.1, Rc * math.sin(psi) * 0.65 + 0.25,
             "generator at $\\psi$", color="tab:orange", fontsize=9)
    arcp = np.linspace(0, psi, 20)
    ax2.plot(1.2 * np.cos(arcp), 1.2 * np.sin(arcp), color="tab:orange")
    ax2.text(1.3, 0.3, r"$\psi$", color="tab:orange", fontsize=12)
    ax2.annotate("", xy=(3.7, 0), xytext=(0, 0), arrowprops=dict(arrowstyle="->"))
    ax2.annotate("", xy=(0, 3.7), xytext=(0, 0), arrowprops=dict(arrowstyle="->"))
    ax2.text(3.75, -0.1, "$X$", fontsize=11)
    ax2.text(-0.1, 3.8, "$Y$", fontsize=11)
    sp_ = np.linspace(math.radians(100), math.radians(170), 30)
    ax2.plot(2.4 * np.cos(sp_), 2.4 * np.sin(sp_), color="tab:red")
    ax2.annotate("", xy=(2.4 * math.cos(sp_[-1] + 0.05), 2.4 * math.sin(sp_[-1] + 0.05)),
                 xytext=(2.4 * math.cos(sp_[-2]), 2.4 * math.sin(sp_[-2])),
                 arrowprops=dict(arrowstyle="->", color="tab:red"))
    ax2.text(-2.9, 2.1, r"spin $\Omega$ about $+Z$" "\n" r"($X\to Y$)", color="tab:red",
             fontsize=9)
    ax2.text(-3.5, -3.6, "complex form: $X = x + i\\,y$ (tilts alike);\n"
             "$e^{i\\phi}$ turns a tilt in the spin sense", fontsize=8)
    ax2.set_xlim(-3.9, 4.1)
    ax2.set_ylim(-4.0, 4.2)
    ax2.set_aspect("equal")
    ax2.axis("off")
    ax2.set_title("view from ahead (looking aft, along $-Z$)", fontsize=10)
    fig.suptitle("Rotornet 8-DOF model: coordinates and sign conventions", fontsize=11)
    fig.tight_layout()
    rel = "derivations/out/coordinates.png"
    out = Path(root) / rel
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return rel


if __name__ == "__main__":
    print(draw())
    sys.exit(0)
