"""Coned equilibrium of the spinning net under Newtonian pressure (CR-247 Figs 7-12, eqs 4-7).

Model (DESIGN.md, "Net (Section III)")
--------------------------------------
Intersections are pinned and fibre lengths fixed, so in every shape
``sin(gamma) = r/R_ref`` and, with the fibre arc length ``l`` as material
coordinate, the meridian arc ``ds = cos(gamma) dl``.  With ``T = 2 pi r N_s =
s a_f cos(gamma)`` the total meridional force, ``N_theta = N_s tan^2(gamma)`` and
mass ``rho_e a_f`` per unit fibre length, the axisymmetric membrane equations with
centrifugal load and Newtonian pressure ``p = rho u^2 cos^2(beta)`` (eq 4, beta the
angle between the rotation plane and the meridian tangent, z downstream) are::

    dr/dl = cos(gamma) cos(beta)          dz/dl = cos(gamma) sin(beta)
    dT/dl = cos(beta) [T tan^2(gamma) cos(gamma)/r - rho_e a_f omega^2 r]
    T dbeta/dl = sin(beta) [rho_e a_f omega^2 r - T tan^2(gamma) cos(gamma)/r]
                 - 2 pi r p cos(gamma)

(the pressure has no component along the meridian, so the tension gradient is
that of the flat disk, Section III).  Scaled by ``s_ref a_f`` with
``s_ref = rho_e (omega R_ref)^2 / 2`` (eq 3 with the effective density: the fibres
carry the matrix too) and lengths by ``R_ref``, the pressure enters only through
``B`` of eq (5), ``p = B omega^2 m_R cos^2(beta) / (pi R)``, ``m_R`` the actual
mass of net plus tabs.

Boundary conditions: clamped at the hub ring, ``r(l_b) = b``, ``z(l_b) = 0``, with
``l_b = R_ref asin(b/R_ref)`` the flat-disk material point there.  At the rim
``l = R_ref gamma_tip`` the net carries the tip tabs, modelled as straight strips
continuing the rim tangent (a membrane rim cannot take a kink); their centrifugal
force ``omega^2 integral r dm_tab`` and the Newtonian force on their (flat-disk)
area ``pi (R^2 - a^2)`` are resolved along and normal to the tangent: two
conditions.  The tabs' own curvature (strips 5 % of R long) is neglected.

Drag: the axial force at the hub, eq (6) ``F_b = s_b a_f sin(beta_b) cos(gamma_b)``,
referred to ``q pi R^2`` gives the net's ``C_D``; an independent quadrature of the
Newtonian pressure over the solved shape (net plus tabs) gives it again and the
two agree to solver tolerance.  Eq (7) drops ``cos(gamma_b)`` and overstates it by
``1/cos(gamma_b) - 1``.  The hub (nose) cap, ``r < b``, is a flat face normal to
the flow (C_p = 2); :attr:`ConedSolution.drag_coefficient` includes it (flat limit
2, the Newtonian flat disk of radius R), :attr:`ConedSolution.drag_coefficient_net`
does not (flat limit ``2 (1 - (b/R)^2)``).

The equations are solved with :func:`scipy.integrate.solve_bvp`; B = 0 is the
flat disk (beta = 0 is an exact solution) with the truncated-disk stress of
Fig 6.  For a table the hub angle is prescribed and B solved for (B is then an
unknown parameter of the BVP), with continuation in beta_b.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy.integrate import solve_bvp

from rotornet_ctrl import _validate as v
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.net.geometry import STANDARD_NET, NetDesign, truncated_disk_stress

__all__ = [
    "loading_parameter",
    "ConedSolution",
    "solve_coned",
    "solve_coned_at_beta",
    "BVP_TOL",
]

#: solve_bvp tolerance (relative residual of the collocation); the hub-force and
#: pressure-integral drag agree to about this.
BVP_TOL = 1e-8

_N_NODES = 41
_N_QUAD = 801  # Simpson points for the independent pressure quadrature


def loading_parameter(density, velocity, spin_rate, radius, rotor_mass):
    """Return the loading parameter B = rho u^2 pi R^2 / (omega^2 R m_R) of eq (5).

    Parameters
    ----------
    density : float or array_like
        Free-stream density rho (kg/m^3).
    velocity : float or array_like
        Flight speed u (m/s).
    spin_rate : float or array_like
        Spin rate omega (rad/s), > 0.
    radius : float or array_like
        Effective disk radius R, tabs included (m), > 0.
    rotor_mass : float or array_like
        Rotor (net plus tabs) mass m_R (kg), > 0; the tables use the actual mass.

    Returns
    -------
    float or numpy.ndarray
        B (dimensionless).

    Examples
    --------
    >>> round(loading_parameter(1e-6, 7000.0, 10.0, 10.0, 30.0), 6)
    0.513127
    """
    rho = v.check_nonnegative("density", density, "kg/m^3")
    u = v.check_nonnegative("velocity", velocity, "m/s")
    w = v.check_positive("spin_rate", spin_rate, "rad/s")
    R = v.check_positive("radius", radius, "m")
    m = v.check_positive("rotor_mass", rotor_mass, "kg")
    return rho * u**2 * math.pi * R**2 / (w**2 * R * m)


@dataclasses.dataclass(frozen=True)
class _Consts:
    x_b: float      # b / R_ref
    lam_b: float    # l_b / R_ref
    lam_t: float    # gamma_tip
    rr: float       # R / R_ref
    m_hat: float    # m_R / (rho_e a_f R_ref)
    mt: float       # tab mass
    s1: float       # first moment of tab mass about the rim, along the tab
    s2: float       # second moment
    tab_len: float  # tab length over R_ref
    tab_area: float  # tab area over R_ref^2


def _consts(design: NetDesign) -> _Consts:
    a = design.truncation_radius_over_Rref()
    rr = design.effective_radius_over_Rref()
    x_b = design.hub_radius_over_Rref()
    L = rr - a
    if design.tab_radius_increase == 0.0:
        mt, s1, s2, area = design.tab_mass(), 0.0, 0.0, 0.0
    else:
        mu = design.tab_areal_density()
        # sector tabs: mass per unit length 2 pi mu (a + xi), xi in [0, L]
        mt = 2 * math.pi * mu * (a * L + L * L / 2)
        s1 = 2 * math.pi * mu * (a * L**2 / 2 + L**3 / 3)
        s2 = 2 * math.pi * mu * (a * L**3 / 3 + L**4 / 4)
        area = math.pi * (rr * rr - a * a)
    return _Consts(x_b, math.asin(x_b), design.gamma_tip, rr, design.total_mass(),
                   mt, s1, s2, L, area)


def _rhs_factory(c: _Consts, B_fixed):
    def fun(lam, y, p=None):
        B = B_fixed if p is None else p[0]
        x, _z, beta, T = y
        cg = np.sqrt(1.0 - x * x)
        cb, sb = np.cos(beta), np.sin(beta)
        K = 4.0 * B * c.m_hat / c.rr
        hoop = T * x / cg  # T tan^2(gamma) cos(gamma) / r, scaled
        cent = 2.0 * x     # rho_e a_f omega^2 r, scaled
        dx = cg * cb
        dz = cg * sb
        dT = cb * (hoop - cent)
        dbeta = (sb * (cent - hoop) - K * x * cg * cb * cb) / T
        return np.vstack([dx, dz, dbeta, dT])

    return fun


def _tip_residual(c: _Consts, B, yt):
    x, _z, beta, T = yt
    cb, sb = math.cos(beta), math.sin(beta)
    P = 2.0 * B * c.m_hat * cb * cb * c.tab_area / (math.pi * c.rr)  # normal force on tabs
    cent = 2.0 * (c.mt * x + cb * c.s1)  # radial centrifugal force of the tabs
    # along the rim tangent: T = cent cos(beta) - P sin(beta) + P... resolved:
    # forces on the rim from the tabs: (F_r, F_z) = (cent - P sin b, P cos b)
    tang = T - (cent * cb)  # F_r cos b + F_z sin b = cent cos b
    norm = P - cent * sb    # F_z cos b - F_r sin b = P - cent sin b
    return tang, norm


@dataclasses.dataclass(frozen=True)
class ConedSolution:
    """Equilibrium of the coned net for one loading parameter B.

    Distributions are over the net from the hub ring to the rim (tabs excluded),
    lengths over the effective radius R.  The mass per unit fibre length is
    uniform (``rho_e a_f``), so with ``l`` over R as here
    ``dm / m_R = dl * design.effective_radius_over_Rref() / design.total_mass()``.
    The tabs are straight strips from the rim along ``beta_rim`` to
    (``tab_tip_r``, ``tab_tip_z``).

    Attributes
    ----------
    design : NetDesign
        The net.
    loading : float
        Loading parameter B of eq (5) (dimensionless), with m_R the actual mass of
        net plus tabs.
    l : numpy.ndarray
        Fibre arc length from the origin over R (material coordinate).
    r : numpy.ndarray
        Distance from the spin axis over R.
    z : numpy.ndarray
        Axial deflection (downstream positive) from the hub-ring plane over R.
    beta : numpy.ndarray
        Local coning angle: angle between the rotation plane and the meridian
        tangent (rad).
    gamma : numpy.ndarray
        Fibre angle to the meridian, asin(r/R_ref) (rad).
    tension : numpy.ndarray
        Fibre stress s / s_ref (dimensionless), s_ref = rho_e (omega R_ref)^2 / 2.
    pressure : numpy.ndarray
        Newtonian pressure coefficient C_p = p / (rho u^2 / 2) = 2 cos^2(beta) (eq 4).
    beta_hub : float
        Hub coning angle beta_b (rad).
    beta_rim : float
        Coning angle at the rim and along the tabs (rad).
    tab_tip_r, tab_tip_z : float
        Position of the tab tips over R.
    cos_gamma_hub : float
        cos(gamma_b) at the hub ring (dimensionless).
    hub_stress_over_sref : float
        s_b / s_ref (dimensionless).
    rim_stress_over_sref : float
        Stress at the rim of the net over s_ref.
    drag_coefficient : float
        C_D referred to pi R^2, net plus tabs plus the flat hub cap (flat limit 2).
    drag_coefficient_net : float
        C_D of net plus tabs from the hub force, eq (6) with cos(gamma_b)
        (flat limit 2 (1 - (b/R)^2)).
    drag_coefficient_pressure : float
        C_D of net plus tabs from quadrature of the Newtonian pressure over the
        solved shape (independent of the tension solution).
    drag_coefficient_eq7 : float
        The eq (7) value (drops cos(gamma_b)): drag_coefficient_net / cos(gamma_b).
    hub_cap_drag_coefficient : float
        The flat hub cap's share, 2 (b/R)^2.
    rc_over_r : float
        Coned outer radius (tab tips) over R.
    ic_over_i : float
        Spin moment of inertia of the coned net over the flat one, from
        integral r^2 dm of this solution (whole net, the part under the hub cap
        flat, plus tabs).
    ic_over_i_eq22 : float
        The report's estimate (eq 22 with erratum E3): (R_c/R)^2.
    inertia_over_mR2 : float
        I_c / (m_R R^2) (dimensionless).
    hub_force_axial : float
        Axial hub force F_b over s_ref a_f (dimensionless).
    hub_force_radial : float
        Radial (inward) pull on the hub ring, T_b cos(beta_b), over s_ref a_f.
    """

    design: NetDesign
    loading: float
    l: np.ndarray
    r: np.ndarray
    z: np.ndarray
    beta: np.ndarray
    gamma: np.ndarray
    tension: np.ndarray
    pressure: np.ndarray
    beta_hub: float
    beta_rim: float
    tab_tip_r: float
    tab_tip_z: float
    cos_gamma_hub: float
    hub_stress_over_sref: float
    rim_stress_over_sref: float
    drag_coefficient: float
    drag_coefficient_net: float
    drag_coefficient_pressure: float
    drag_coefficient_eq7: float
    hub_cap_drag_coefficient: float
    rc_over_r: float
    ic_over_i: float
    ic_over_i_eq22: float
    inertia_over_mR2: float
    hub_force_axial: float
    hub_force_radial: float


def _flat_guess(c: _Consts, design: NetDesign, lam):
    x = np.sin(lam)
    sa = design.rim_stress_over_sref()
    s = truncated_disk_stress(np.minimum(x, math.sin(design.gamma_tip)), design.gamma_tip, sa)
    T = s * np.sqrt(1 - x * x)
    return np.vstack([x, np.zeros_like(x), np.zeros_like(x), T])


def _inertia(c: _Consts, xs_net, lam, beta_t, x_t):
    """Integral of (r/R_ref)^2 dm over rho_e a_f R_ref^3: hub part flat, net, tabs."""
    # under the cap: flat, x = sin(lambda), 0..lam_b: integral sin^2 = lam/2 - sin(2 lam)/4
    inner = c.lam_b / 2 - math.sin(2 * c.lam_b) / 4
    net = _simpson(xs_net**2, lam)
    cb = math.cos(beta_t)
    tabs = c.mt * x_t**2 + 2 * x_t * cb * c.s1 + cb * cb * c.s2
    return inner + net + tabs


def _simpson(f, x):
    n = len(x)
    if n % 2 == 0:
        raise ValueError("Simpson's rule needs an odd number of points")
    h = (x[-1] - x[0]) / (n - 1)
    return h / 3 * (f[0] + f[-1] + 4 * f[1:-1:2].sum() + 2 * f[2:-1:2].sum())


def _package(design, c, sol, B) -> ConedSolution:
    lam = np.linspace(c.lam_b, c.lam_t, _N_QUAD)
    x, z, beta, T = sol.sol(lam)
    cg = np.sqrt(1 - x * x)
    rr = c.rr
    beta_b, T_b = float(beta[0]), float(T[0])
    beta_t, x_t, z_t = float(beta[-1]), float(x[-1]), float(z[-1])
    cos_gb = math.sqrt(1 - c.x_b**2)
    # independent quadrature of the Newtonian pressure (axial component) over the shape
    cp = 2 * np.cos(beta) ** 2
    net_axial = _simpson(cp * np.cos(beta) * 2 * math.pi * x * cg, lam)  # over R_ref^2
    tab_axial = 2 * math.cos(beta_t) ** 3 * c.tab_area
    cd_pressure = (net_axial + tab_axial) / (math.pi * rr * rr)
    F_b = T_b * math.sin(beta_b)
    if B > 0:
        cd_hub = F_b / (B * rr * c.m_hat)
    else:
        # B = 0: the hub force and the pressure both vanish; their ratio is the
        # flat-disk limit, which the pressure quadrature gives directly.
        cd_hub = cd_pressure
    cap = 2 * design.hub_radius_over_R**2
    I_flat = design.radial_moment(2, 0.0) * c.m_hat * rr * rr
    I_c = _inertia(c, x, lam, beta_t, x_t)
    L = c.tab_len
    rc = (x_t + L * math.cos(beta_t)) / rr
    out = ConedSolution(
        design=design,
        loading=float(B),
        l=lam / rr,
        r=x / rr,
        z=z / rr,
        beta=beta,
        gamma=np.arcsin(x),
        tension=T / cg,
        pressure=cp,
        beta_hub=beta_b,
        beta_rim=beta_t,
        tab_tip_r=rc,
        tab_tip_z=(z_t + L * math.sin(beta_t)) / rr,
        cos_gamma_hub=cos_gb,
        hub_stress_over_sref=T_b / cos_gb,
        rim_stress_over_sref=float(T[-1] / cg[-1]),
        drag_coefficient=cd_hub + cap,
        drag_coefficient_net=cd_hub,
        drag_coefficient_pressure=cd_pressure,
        drag_coefficient_eq7=cd_hub / cos_gb,
        hub_cap_drag_coefficient=cap,
        rc_over_r=rc,
        ic_over_i=I_c / I_flat,
        ic_over_i_eq22=rc * rc,
        inertia_over_mR2=I_c / (c.m_hat * rr * rr),
        hub_force_axial=F_b,
        hub_force_radial=T_b * math.cos(beta_b),
    )
    for f in dataclasses.fields(out):
        val = getattr(out, f.name)
        if isinstance(val, np.floating):
            val = float(val)
            object.__setattr__(out, f.name, val)
        if isinstance(val, (float, np.ndarray)) and not np.all(np.isfinite(val)):
            raise ComputationError(f"coned-net solution has a non-finite {f.name} (B = {B:.6g})")
    return out


def _check_design(design):
    if not isinstance(design, NetDesign):
        raise ValueError(f"design = {design!r} is not a NetDesign")
    if design.tab_mass() <= 0.0:
        raise ValueError(
            f"design.tip_mass_ratio = {design.tip_mass_ratio!r}: the coned net needs tip "
            f"mass > 0 (the rim tension is set by the tips); allowed: tip_mass_ratio > 0 or None"
        )


def _bvp(fun, bc, lam, y0, p=None, tol=BVP_TOL):
    kw = {} if p is None else {"p": p}
    sol = solve_bvp(fun, bc, lam, y0, tol=tol, max_nodes=20000, **kw)
    if sol.status != 0:
        raise ComputationError(f"coned-net BVP did not converge: {sol.message}")
    if np.any(sol.y[3] <= 0):
        raise ComputationError("coned-net BVP converged to a solution with non-positive tension")
    return sol


def solve_coned(loading, design=STANDARD_NET, *, guess=None):
    """Solve the coned equilibrium of the net for a loading parameter B (Figs 7-9).

    Parameters
    ----------
    loading : float
        Loading parameter B = rho u^2 pi R^2 / (omega^2 R m_R) of eq (5)
        (dimensionless, >= 0); m_R is the actual mass of net plus tabs (eq 2's
        ``rho_e a_f (pi/2) R`` is 14 % more for the standard net).  For the
        standard net equilibria are found up to B of about 2.5 (beta_b about
        70 deg); beyond, a rim boundary layer defeats the solver
        (ComputationError).
    design : NetDesign, optional
        The net (the standard net of Section III by default).
    guess : ConedSolution, optional
        A nearby solution to start from (continuation); the flat disk otherwise,
        with continuation in B from 0 when B is large.

    Returns
    -------
    ConedSolution

    Raises
    ------
    ValueError
        For a negative or non-finite B or a design without tip mass.
    ComputationError
        If the boundary-value problem does not converge.

    Examples
    --------
    >>> s = solve_coned(0.0)
    >>> round(s.beta_hub, 12), round(s.drag_coefficient, 9)
    (0.0, 2.0)
    """
    B = v.check_nonnegative("loading", loading)
    _check_design(design)
    c = _consts(design)
    lam = np.linspace(c.lam_b, c.lam_t, _N_NODES)
    if guess is None:
        # continuation in B from the flat disk, in steps of 30 % in B (about
        # 3-5 deg of beta_b) above B = 0.05
        y = _flat_guess(c, design, lam)
        n = 1 if B <= 0.05 else int(math.ceil(math.log(B / 0.05) / math.log(1.3))) + 1
        steps = [B] if n == 1 else list(np.geomspace(0.05, B, n))
        sol = None
        for Bk in steps:
            try:
                sol = _solve_fixed(c, Bk, lam, y)
            except ComputationError as exc:
                raise ComputationError(
                    f"{exc} (continuation reached B = {Bk:.4g} of {B:.4g}; for the standard net "
                    f"equilibria converge up to B of about 2.5, beta_b about 70 deg, where a "
                    f"boundary layer forms at the rim)"
                ) from None
            lam, y = sol.x, sol.y
        return _package(design, c, sol, B)
    lam_g = guess.l * c.rr
    xg = guess.r * c.rr
    y = np.vstack([xg, guess.z * c.rr, guess.beta, guess.tension * np.sqrt(1 - xg**2)])
    idx = np.linspace(0, len(lam_g) - 1, _N_NODES).astype(int)
    return _package(design, c, _solve_fixed(c, B, lam_g[idx], y[:, idx]), B)


def _solve_fixed(c, B, lam, y):
    fun = _rhs_factory(c, B)

    def bc(ya, yb):
        tang, norm = _tip_residual(c, B, yb)
        return np.array([ya[0] - c.x_b, ya[1], tang, norm])

    return _bvp(fun, bc, lam, y)


def solve_coned_at_beta(beta_hub, design=STANDARD_NET, *, guess=None):
    """Solve the coned equilibrium for a prescribed hub coning angle, B unknown.

    The table builder's form of :func:`solve_coned`: ``beta(l_b) = beta_hub`` is
    a fifth boundary condition and B an unknown parameter of the BVP.

    Parameters
    ----------
    beta_hub : float
        Hub coning angle beta_b (rad), in [0, pi/2).
    design : NetDesign, optional
        The net.
    guess : ConedSolution, optional
        A nearby solution (continuation in beta_b); a small-angle start otherwise.

    Returns
    -------
    ConedSolution
        With ``loading`` the B that produces ``beta_hub``.

    Raises
    ------
    ComputationError
        If no equilibrium is found (for example beyond the largest hub angle the
        Newtonian load can produce).
    """
    bh = v.check_range("beta_hub", beta_hub, 0.0, math.pi / 2, "rad", hi_open=True)
    _check_design(design)
    c = _consts(design)
    if bh == 0.0:
        return solve_coned(0.0, design)
    if guess is None:
        guess = solve_coned(0.0, design)
        # continuation in beta_b from the flat disk, 2 deg steps
        for b in np.arange(math.radians(2.0), bh, math.radians(2.0)):
            guess = _solve_beta(design, c, float(b), guess)
    return _solve_beta(design, c, bh, guess)


def _solve_beta(design, c, bh, guess):
    fun = _rhs_factory(c, None)
    rr = c.rr
    lam = guess.l * rr
    idx = np.linspace(0, len(lam) - 1, _N_NODES).astype(int)
    x = guess.r * rr
    y = np.vstack([x, guess.z * rr, guess.beta, guess.tension * np.sqrt(1 - x * x)])[:, idx]
    lam = lam[idx]
    if guess.beta_hub > 0:
        # scale the shape's angles toward the target: a better start than the old shape
        y[2] *= bh / guess.beta_hub
        B0 = guess.loading * (bh / guess.beta_hub)
    else:
        y[2] = bh * (1 - (lam - lam[0]) / (lam[-1] - lam[0])) * 0.5 + 0.5 * bh
        B0 = 0.1 * bh
    B0 = max(B0, 1e-6)

    def bc(ya, yb, p):
        tang, norm = _tip_residual(c, p[0], yb)
        return np.array([ya[0] - c.x_b, ya[1], ya[2] - bh, tang, norm])

    sol = _bvp(fun, bc, lam, y, p=np.array([B0]))
    B = float(sol.p[0])
    if B <= 0:
        raise ComputationError(
            f"no equilibrium with positive B at beta_hub = {math.degrees(bh):.4g} deg")
    return _package(design, c, sol, B)
