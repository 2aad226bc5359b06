"""Independent checks of the net's finite-element energies (rotornet_ctrl.vibration.fem).

1. The harmonic reduction (complex amplitudes, the two fibre families, the
   rotating e_r/e_theta basis) against a brute-force evaluation of the same
   physical energy: a 2D field built from the FE mode, differentiated along the
   actual circular-arc fibres in Cartesian coordinates and integrated over the
   net (fibre tension |du/dl|^2 plus fibre extension (t.du/dl)^2).
2. Rotating-frame terms: a free flat net (no hub clamp) admits rigid in-plane
   translation, which an observer spinning with the net sees at exactly 1/rev
   ((lambda - omega)^2 = 0), and axial translation (n = 0) at zero frequency.
"""

import math

import numpy as np

from rotornet_ctrl.vibration import modes as vm
from rotornet_ctrl.vibration.fem import assemble, build_mesh, solve_quadratic

RATIO = 250.0


def _flat(b, n_el=24):
    design = vm._resolve_net("isotensoid", b)[1]
    regions = vm._flat_regions(design, n_el, RATIO)
    return regions, build_mesh(regions)


def _field(mesh, nodal, xi):
    """Evaluate the quadratic-element interpolation of nodal values at xi."""
    out = np.empty_like(xi)
    for _k, nodes, a, b in mesh.elements:
        sel = (xi >= a) & (xi <= b)
        s = 2 * (xi[sel] - a) / (b - a) - 1
        nvals = np.stack([0.5 * s * (s - 1), 1 - s * s, 0.5 * s * (s + 1)], axis=-1)
        out[sel] = nvals @ nodal[nodes]
    return out


def test_harmonic_energy_matches_brute_force_fibre_integral():
    regions, mesh = _flat(0.075)
    n = 1
    mats = assemble(regions, mesh, n, omega=1.0)
    lam, q = solve_quadratic(mats.M, mats.H, mats.K)
    field = mats.free % 3
    # first in-plane mode (W = 0) with a real eigenvalue: real eigenvector
    j = next(i for i in range(len(lam))
             if np.abs(q[field == 2, i]).max() < 1e-9 * np.abs(q[:, i]).max())
    qj = q[:, j] / q[np.argmax(np.abs(q[:, j])), j]
    qj = qj.real
    full = np.zeros(3 * mats.n_nodes)
    full[mats.free] = qj
    U, V = full[0::3], full[1::3]
    # FE Rayleigh quotient of the fibre energies alone (omega = 0: no centrifugal, no Coriolis)
    ks = assemble(regions, mesh, n, omega=0.0).K
    fe_ratio = (qj @ ks @ qj) / (qj @ mats.M @ qj)

    # brute force over fibres: + family theta = theta0 + l, - family theta0 - l (R_ref = 1)
    gx, gw = np.polynomial.legendre.leggauss(8)
    th0 = np.linspace(0, 2 * math.pi, 64, endpoint=False)   # periodic: trapezoid is spectral
    dth = 2 * math.pi / len(th0)
    T, EA, h = 0.5, 0.5 * RATIO, 1e-6                         # isotensoid s = s_ref; FD step

    def u_cart(lv, theta):
        r = np.sin(lv)
        ur = _field(mesh, U, lv) * np.cos(n * theta)
        ut = -_field(mesh, V, lv) * np.sin(n * theta)
        return np.stack([ur * np.cos(theta) - ut * np.sin(theta),
                         ur * np.sin(theta) + ut * np.cos(theta)]), r

    num = den = 0.0
    for _k, _nodes, a, b in mesh.elements:
        lq = 0.5 * (a + b) + 0.5 * (b - a) * gx
        wq = 0.5 * (b - a) * gw
        L, TH0 = np.meshgrid(lq, th0, indexing="ij")
        W = np.broadcast_to(wq[:, None] * dth, L.shape)
        for sgn in (1, -1):
            up, _ = u_cart(L + h, TH0 + sgn * (L + h))
            um, _ = u_cart(L - h, TH0 + sgn * (L - h))
            du = (up - um) / (2 * h)
            th = TH0 + sgn * L
            # fibre tangent d x/dl of x = sin(l) (cos th, sin th), th = th0 +- l
            t = np.stack([np.cos(L) * np.cos(th) - sgn * np.sin(L) * np.sin(th),
                          np.cos(L) * np.sin(th) + sgn * np.sin(L) * np.cos(th)])
            assert np.allclose((t * t).sum(0), 1.0)
            num += np.sum(W * (T * (du * du).sum(0) + EA * (t * du).sum(0) ** 2)) / (8 * math.pi)
        u0, _ = u_cart(L, TH0)
        den += np.sum(W * (u0 * u0).sum(0)) / (4 * math.pi)   # (1/2) (rho_e a_f / 2 pi) |u|^2
    # Gauss (8 points on quadratic fields with smooth trigonometric weights), spectral
    # trapezoid in theta0 and the FD derivative: agreement to 1e-7 relative.
    assert abs(num / den - fe_ratio) / fe_ratio < 1e-7


def test_free_net_rigid_translation_at_one_per_rev():
    regions, mesh = _flat(0.0, n_el=16)
    # in-plane, n = 1: rigid translation U = V = const is a double root lambda = omega
    mats = assemble(regions, mesh, 1, omega=1.0, clamp=False)
    field = mats.free % 3
    uv = np.flatnonzero(field != 2)
    lam, _ = solve_quadratic(mats.M[np.ix_(uv, uv)], mats.H[np.ix_(uv, uv)],
                             mats.K[np.ix_(uv, uv)])
    # a defective double root: the solver splits it by ~sqrt(eps * cond) ~ 1e-6, while
    # the pair's mean is accurate to rounding
    pair = lam[np.abs(lam - 1.0) < 1e-4]
    assert len(pair) == 2
    assert abs(pair.mean() - 1.0) < 1e-9
    # out-of-plane, n = 0: axial translation at zero frequency
    mats0 = assemble(regions, mesh, 0, omega=1.0, clamp=False)
    w = np.flatnonzero(mats0.free % 3 == 2)
    lam0, _ = solve_quadratic(mats0.M[np.ix_(w, w)], mats0.H[np.ix_(w, w)], mats0.K[np.ix_(w, w)])
    assert abs(lam0[0]) < 1e-6


def test_follower_pressure_stiffness_matches_brute_force():
    # The follower-pressure load p (x_l x x_theta) linearised in the harmonic form
    # against its direct evaluation on a 2D grid: virtual work of the load change
    # for two seeded random fields, Cartesian vectors, FD derivatives along l and theta.
    import dataclasses

    from rotornet_ctrl.net import STANDARD_NET, solve_coned_at_beta

    sol = solve_coned_at_beta(math.radians(20.0), STANDARD_NET)
    regions = vm._coned_regions(sol, 12, RATIO)[:1]          # the net only (no tabs)

    def no_p(reg):
        def coeffs(x):
            c = dict(reg.coeffs(x))
            c["pressure"] = np.zeros_like(c["pressure"])
            return c
        return dataclasses.replace(reg, coeffs=coeffs)

    mesh = build_mesh(regions)
    n = 1
    F = assemble([no_p(r) for r in regions], mesh, n).K - assemble(regions, mesh, n).K
    rng = np.random.default_rng(5)
    nd = F.shape[0]
    q1, q2 = rng.standard_normal(nd), rng.standard_normal(nd)
    fe = q1 @ F @ q2

    def nodal(q):
        full = np.zeros(3 * mesh.xi.size)
        full[3:] = q
        return full[0::3], full[1::3], full[2::3]

    c_net = regions[0].coeffs
    gx, gw = np.polynomial.legendre.leggauss(8)
    th = np.linspace(0, 2 * math.pi, 32, endpoint=False)
    dth, h = 2 * math.pi / len(th), 1e-6

    def cart(comp, theta):
        # (r, theta, z) components -> Cartesian
        cr, ct, cz = comp
        return np.stack([cr * np.cos(theta) - ct * np.sin(theta),
                         cr * np.sin(theta) + ct * np.cos(theta), cz])

    def u_of(q, lv, theta):
        U, V, W = nodal(q)
        cs, sn = np.cos(n * theta), np.sin(n * theta)
        return cart((_field(mesh, U, lv) * cs, -_field(mesh, V, lv) * sn,
                     _field(mesh, W, lv) * cs), theta)

    def x_of(lv, theta):
        c = c_net(lv)
        return cart((c["r"], 0 * lv, c["z"]), theta)

    brute = 0.0
    for _k, _nodes, a, b in mesh.elements:
        lq = 0.5 * (a + b) + 0.5 * (b - a) * gx
        wq = 0.5 * (b - a) * gw
        L, TH = np.meshgrid(lq, th, indexing="ij")
        Wt = wq[:, None] * dth
        x_l = (x_of(L + h, TH) - x_of(L - h, TH)) / (2 * h)
        x_t = (x_of(L, TH + h) - x_of(L, TH - h)) / (2 * h)
        u_l = (u_of(q2, L + h, TH) - u_of(q2, L - h, TH)) / (2 * h)
        u_t = (u_of(q2, L, TH + h) - u_of(q2, L, TH - h)) / (2 * h)
        p = c_net(L.ravel())["pressure"].reshape(L.shape) / (2 * math.pi)  # stored as 2 pi p
        df = p * (np.cross(u_l, x_t, axis=0) + np.cross(x_l, u_t, axis=0))
        brute += np.sum(Wt * (u_of(q1, L, TH) * df).sum(0))
    # The harmonic form is twice the theta-integral of the real fields' product over
    # 2 pi (average of cos^2 = 1/2) times 2 pi: fe = 2 * brute.  Quadrature/FD: 1e-6.
    assert abs(2 * brute - fe) < 1e-6 * abs(fe)
