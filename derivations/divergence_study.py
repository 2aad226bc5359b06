"""The violent instability of the 8-DOF model against the static column-load estimate.

Run ``python derivations/divergence_study.py [--net-tilt rigid|flap]`` from the
repository root.  Writes ``derivations/out/divergence_boundary.csv``,
``divergence_boundary.png`` and ``default_eigenvalues.csv`` for the default rigid-tilt
net (with ``--net-tilt flap``: the same names with ``_flap`` before the suffix, the
flap-only net kept for comparison), and prints the Markdown tables
quoted in ``derivations/README.md``.  (Numeric only: uses the generated model, no SymPy.)

For each coning angle beta and hub radius b (the report's vehicle otherwise, at
its spin rate; q and N from the cone's equilibrium) it finds

* ``h_dyn``: the cg height where the violent root appears (scan in h, onset
  extrapolated from sigma^2 linear in h),
* ``h_static``: where the displacement matrix over (alpha, gamma, eta) loses
  definiteness (det = 0; x_p is a neutral translation),
* ``h_locked``: the same with the hub locked to the payload,
* ``h_est``: the tension estimate (1/2) b cot(beta),
* ``h_est2``: the estimate less the flap-only generators' coning softening,
  (1/2) b cot(beta) - Omega^2 Mn2 sin^2(beta) / (N g m_P),
* ``h_ring``: the estimate with the ring pull F_r the rigid generators actually put
  on the hub (centrifugal less the radial Newtonian force), (1/2) b F_r / (N g m_P).
"""

import argparse
import csv
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rotornet_ctrl import dynamics as dyn  # noqa: E402

HS = np.linspace(-10.0, 10.0, 4001)
BETAS = (10.0, 15.0, 20.0, 25.0, 30.0)


def _cond(base, beta, bR, h):
    kw = {f: getattr(base, f) for f in (
        "payload_mass", "payload_inertia", "hub_stiffness", "hub_damping",
        "hub_polar_inertia", "hub_transverse_inertia", "hub_mass", "net_mass",
        "net_radius", "design", "net_tilt")}
    return dyn.FlightCondition.from_equilibrium(beta, base.spin_rate, speed=base.speed,
                                                hub_radius=bR * base.net_radius,
                                                cg_height=h, **kw)


def _zero(det):
    k = np.flatnonzero(np.sign(det[:-1]) != np.sign(det[1:]))
    if len(k) == 0:
        return float("nan")
    k = k[0]
    return float(HS[k] - det[k] * (HS[k + 1] - HS[k]) / (det[k + 1] - det[k]))


def boundary(base, beta, bR):
    """Return the row of boundaries (m) and the onset whirl frequency (rad/s)."""
    c = _cond(base, beta, bR, HS)
    lm = dyn.matrices(c)
    ev = dyn.complex_form(c).eigenvalues()
    ev = np.where(np.abs(ev) < 1e-9, -np.inf + 0j, ev)
    top = np.take_along_axis(ev, np.argmax(ev.real, -1)[:, None], -1)[:, 0]
    om = float(c.spin_rate)
    viol = top.real > 0.02 * om
    if viol.all() or not viol.any():
        h_dyn, f_on = float("nan"), float("nan")
    else:
        j = int(np.argmax(viol))
        s1, s2 = top.real[j] ** 2, top.real[j + 3] ** 2
        h_dyn = float(HS[j] - s1 * (HS[j + 3] - HS[j]) / (s2 - s1))
        f_on = float(top.imag[j])
    h_static = _zero(np.linalg.det(lm.stiffness[:, 1:4, 1:4]))
    lk = dyn.hub_locked(lm)
    h_locked = _zero(np.linalg.det(lk.stiffness[:, 1:3, 1:3]))
    b = bR * float(base.net_radius)
    h_est = 0.5 * b / math.tan(beta)
    Mn2 = float(np.ravel(c.net_moments[2])[0])
    a_d = float(np.ravel(c.deceleration)[0])
    soft = om**2 * Mn2 * math.sin(beta) ** 2 / (a_d * float(base.payload_mass))
    Mn0, Mn1 = (float(np.ravel(x)[0]) for x in c.net_moments[:2])
    A0, A1 = (float(np.ravel(x)[0]) for x in c.area_moments[:2])
    q = float(np.ravel(c.dynamic_pressure)[0])
    F_r = (om**2 * (b * Mn0 + math.cos(beta) * Mn1) - 2 * q * math.cos(beta) ** 2
           * math.sin(beta) * 2 * math.pi * (b * A0 + math.cos(beta) * A1))
    h_ring = 0.5 * b * F_r / (a_d * float(base.payload_mass))
    return dict(beta_deg=round(math.degrees(beta), 9), b_over_R=bR, b_m=b, h_dyn_m=h_dyn,
                onset_freq_rad_s=f_on, onset_freq_over_omega=f_on / om,
                h_static_m=h_static, h_locked_m=h_locked, h_est_m=h_est,
                h_est2_m=h_est - soft, h_ring_m=h_ring)


def default_modes(cond):
    """Return rows (eigenvalue, frequency/Omega, participation) at a condition."""
    cm = dyn.complex_form(cond)
    w, V = np.linalg.eig(cm.A)
    om = float(cond.spin_rate)
    rows = []
    for k in np.argsort(np.abs(w)):
        v = V[:4, k] * np.array([1 / float(cond.net_radius), 1, 1, 1])
        p = np.abs(v) / np.abs(v).max()
        rows.append(dict(real_per_s=w[k].real, imag_rad_s=w[k].imag,
                         freq_over_omega=w[k].imag / om,
                         part_x_over_R=p[0], part_alpha=p[1], part_gamma=p[2],
                         part_eta=p[3],
                         eta_over_alpha=(V[3, k] / V[1, k]) if abs(V[1, k]) > 0 else np.nan))
    return rows


def main(argv=None):
    """Compute the boundaries and the default modes; write the outputs; print the tables."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--net-tilt", choices=dyn.NET_TILT_CHOICES, default="rigid",
                    help="kinematics of the net tilt mode (default rigid)")
    net_tilt = ap.parse_args(argv).net_tilt
    sfx = "" if net_tilt == "rigid" else "_" + net_tilt
    out = ROOT / "derivations" / "out"
    base = dyn.FlightCondition.report_default(cg_height=0.0, net_tilt=net_tilt)
    rows = [boundary(base, math.radians(bd), bR)
            for bd in BETAS for bR in (0.05, 0.075, 0.1, 0.15, 0.2, 0.25, 0.3)]
    with open(out / f"divergence_boundary{sfx}.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: f"{v:.6g}" for k, v in r.items()})
    print("| beta (deg) | b/R | h_dyn (m) | onset freq/Omega | h_static | h_locked | "
          "h_est = b cot(beta)/2 | h_est2 (less softening) | h_ring | h_dyn/h_ring |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['beta_deg']:.0f} | {r['b_over_R']:.3f} | {r['h_dyn_m']:.2f} | "
              f"{r['onset_freq_over_omega']:+.3f} | {r['h_static_m']:.2f} | "
              f"{r['h_locked_m']:.2f} | {r['h_est_m']:.2f} | {r['h_est2_m']:.2f} | "
              f"{r['h_ring_m']:.2f} | {r['h_dyn_m'] / r['h_ring_m']:.3f} |")
    print()
    for bd in BETAS:
        # the slow progressive coalescence only (at beta = 25 deg, b/R <= 0.1 a
        # regressive root is also unstable over the scan and the onset is ambiguous)
        sel = [r for r in rows if r["beta_deg"] == bd and np.isfinite(r["h_dyn_m"])
               and r["onset_freq_over_omega"] > 0]
        bb = np.array([r["b_m"] for r in sel])
        hd = np.array([r["h_dyn_m"] for r in sel])
        if len(sel) >= 2:
            slope = np.polyfit(bb, hd, 1)[0]
            print(f"beta {bd:.0f} deg: model slope dh_c/db = {slope:.3f}, estimate "
                  f"cot(beta)/2 = {0.5 / math.tan(math.radians(bd)):.3f}, ratio "
                  f"{slope * 2 * math.tan(math.radians(bd)):.3f}")
    print()
    print("critical cg height h_dyn (m) (Fig 37 layout; '-': onset ambiguous, a "
          "regressive root unstable over the scan):")
    bRs = sorted({r["b_over_R"] for r in rows})
    print("| beta (deg) | " + " | ".join(f"b/R = {x:g}" for x in bRs) + " |")
    print("|---|" + "---|" * len(bRs))
    for bd in BETAS:
        print(f"| {bd:.0f} | " + " | ".join(
            f"{r['h_dyn_m']:.2f}" if r["onset_freq_over_omega"] > 0 else "-"
            for r in rows if r["beta_deg"] == bd) + " |")
    # figure
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    for bd, col in zip(BETAS, ("C0", "C1", "C2", "C3", "C4"), strict=True):
        sel = [r for r in rows if r["beta_deg"] == bd]
        bR = [r["b_over_R"] for r in sel]
        ax.plot(bR, [r["h_dyn_m"] if r["onset_freq_over_omega"] > 0 else np.nan
                     for r in sel], "o-", color=col,
                label=f"8-DOF model, beta = {bd:.0f} deg")
        ax.plot(bR, [r["h_est_m"] for r in sel], "--", color=col, lw=1)
        ax.plot(bR, [r["h_est2_m"] if net_tilt == "flap" else r["h_ring_m"] for r in sel],
                ":", color=col, lw=1)
    ax.set_xlabel("hub radius b/R")
    ax.set_ylabel("critical cg height aft of the hub plane h_c (m)")
    ax.set_title(f"Violent instability boundary, net tilt '{net_tilt}' (unstable above "
                 "each curve)\n"
                 "dashed: (1/2) b cot(beta); dotted: "
                 + ("less the coning softening" if net_tilt == "flap" else
                    "(1/2) b F_r / (N g m_P), the ring pull"))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / f"divergence_boundary{sfx}.png", dpi=110)
    plt.close(fig)

    cond = dyn.FlightCondition.report_default(net_tilt=net_tilt)
    modes = default_modes(cond)
    with open(out / f"default_eigenvalues{sfx}.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(modes[0]))
        w.writeheader()
        for r in modes:
            w.writerow({k: (f"{v:.6g}" if not isinstance(v, complex) else
                            f"{v.real:.4g}{v.imag:+.4g}j") for k, v in r.items()})
    print()
    print(f"default condition: Omega = {float(cond.spin_rate):.3f} rad/s, qbar = "
          f"{float(cond.dynamic_pressure):.2f} Pa, N = {float(cond.load_factor):.2f}, "
          f"h = {float(cond.cg_height):.2f} m")
    print("| eigenvalue (1/s) | freq/Omega | |x|/R | |alpha| | |gamma| | |eta| | eta/alpha |")
    print("|---|---|---|---|---|---|---|")
    for r in modes:
        ea = r["eta_over_alpha"]
        print(f"| {r['real_per_s']:.4f} {r['imag_rad_s']:+.3f}i | "
              f"{r['freq_over_omega']:+.4f} | {r['part_x_over_R']:.3f} | "
              f"{r['part_alpha']:.3f} | {r['part_gamma']:.3f} | {r['part_eta']:.3f} | "
              f"{ea.real:+.2f}{ea.imag:+.2f}i |")
    # eq (62): flat net, rigid generators vs the membrane's first mode
    # only the mass moments are used: a flap-only container, not a flight state (no
    # off-equilibrium warning)
    flat = cond.replace(coning=1e-9, dynamic_pressure=0.0, deceleration=0.0, net_tilt="flap")
    Mn0, Mn1, Mn2 = (float(x) for x in flat.net_moments)
    b = float(flat.hub_radius)
    nu = math.sqrt(1 + b * Mn1 / Mn2)
    print()
    print(f"flat net, b/R = {b / float(flat.net_radius):.3f}: rigid-generator flap "
          f"{nu:.4f}/rev vs eq (62) {1 + b / (math.pi * float(flat.net_radius)):.4f}/rev")
    return 0


if __name__ == "__main__":
    sys.exit(main())
