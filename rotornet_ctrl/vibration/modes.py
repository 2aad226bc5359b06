"""Vibration modes of the spinning net, one harmonic at a time (CR-247 Figs 33-36, eq 62).

The finite-element model is described in :mod:`rotornet_ctrl.vibration.fem`.  This
module builds the reference (prestressed) state of a net, flat or coned, solves
the modes and classifies them.

Reference states
----------------
* Flat net (closed form, Section III and sources.md "Isotensoid net"): fibre arc
  length ``l = R_ref gamma``, ``r = R_ref sin(gamma)``, fibre stress uniform for the
  untruncated isotensoid (eq 3) or the truncated-disk closed form
  (:func:`rotornet_ctrl.net.truncated_disk_stress`) with the rim stress set by the
  tip tabs (:meth:`rotornet_ctrl.net.NetDesign.rim_stress_over_sref`).
* Coned net: the axisymmetric equilibrium under Newtonian pressure from
  :func:`rotornet_ctrl.net.solve_coned` / :func:`~rotornet_ctrl.net.solve_coned_at_beta`
  (arrays over ``l``: ``r, z, beta``, fibre stress, pressure).
* Tip tabs (standard net): straight strips continuing the rim tangent, as in the
  coned solver, each a fan of radial strings of the net's areal density at the
  rim, its tension the centrifugal load of the tab outboard (no hoop stress);
  their extension stiffness is taken as that of the net's fibres (``E a_f``;
  it matters only for the fibre-stretching modes far above those reported).

Frequencies are in cycles per revolution in the rotating frame (``lambda/omega``).
For a flat net the out-of-plane (``w``) and in-plane (``u_r, u_theta``) problems
are uncoupled (Section IX); the out-of-plane modes are standing waves, the in-plane
ones travel (the Coriolis force splits each into a backward and a forward wave).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy.interpolate import CubicSpline

from rotornet_ctrl import _validate as v
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.net import STANDARD_NET, NetDesign, truncated_disk_stress
from rotornet_ctrl.vibration.fem import Region, assemble, build_mesh, solve_quadratic

__all__ = [
    "NetModes",
    "net_modes",
    "eq62_frequency_per_rev",
    "isotensoid_out_of_plane_exact",
    "ISOTENSOID_NET",
    "DEFAULT_MODULUS_OVER_STRESS",
    "DEFAULT_N_ELEMENTS",
]

#: Fibre modulus over the reference stress s_ref, E / s_ref (dimensionless).
#: Fused silica E ~ 72 GPa (10.5 Msi) [M] against the working strength of about
#: 40 ksi (275 MPa) that the report's glide example implies for silica at
#: temperature (sources.md, "Fibre strength", cross-check [C]): E/s ~ 260; 250
#: is used.  The low (trellis) modes hardly depend on it; fibre-stretching modes
#: scale as sqrt(E/s).
DEFAULT_MODULUS_OVER_STRESS = 250.0

#: Default number of quadratic elements along the net (mesh convergence: the
#: first modes change by < 1e-6 relative from 48 to 96 elements, tests).
DEFAULT_N_ELEMENTS = 48

#: The flat untruncated isotensoid net (no tips), hub ring as the standard net's.
ISOTENSOID_NET = NetDesign(gamma_tip=math.pi / 2, tab_radius_increase=0.0,
                           hub_radius_over_R=STANDARD_NET.hub_radius_over_R)

_KINDS_FLAT = ("out-of-plane", "in-plane")
_KINDS_CONED = ("flapping", "tangential")


def eq62_frequency_per_rev(hub_radius_over_R):
    """Return eq (62), the first out-of-plane frequency ``1 + (1/pi) b/R`` (cycles/rev).

    Parameters
    ----------
    hub_radius_over_R : float or array_like
        Hub radius over disk radius, b/R (dimensionless), in [0, 1).

    Returns
    -------
    float or numpy.ndarray
        Frequency in cycles per revolution (rotating frame).

    Examples
    --------
    >>> round(eq62_frequency_per_rev(0.1), 6)
    1.031831
    """
    b = v.check_range("hub_radius_over_R", hub_radius_over_R, 0.0, 1.0, hi_open=True)
    return 1.0 + np.asarray(b) / math.pi if np.ndim(b) else 1.0 + b / math.pi


def isotensoid_out_of_plane_exact(hub_radius_over_R, harmonic=1, mode=0):
    """Return the exact out-of-plane frequency of the flat untruncated isotensoid (cycles/rev).

    In the fibre angle ``gamma = l/R`` the out-of-plane energy of the flat
    isotensoid (uniform stress, eq 3) becomes, exactly,
    ``lambda^2 = (1/2) int (W'^2 + n^2 W^2) d(gamma) / int W^2 d(gamma)``
    (mass ``rho_e a_f`` per unit fibre length; ``N_r r dr`` and ``N_theta dr / r``
    both turn into ``s a_f d(gamma)/(2 pi R)``).  Clamped at ``gamma_b = asin(b/R)``
    and free at the rim ``gamma = pi/2``, ``W = sin(k (gamma - gamma_b))`` with
    ``k = (2 m + 1) pi / (pi - 2 gamma_b)``, so ``(lambda/omega)^2 = (k^2 + n^2)/2``.
    At b = 0, n = 1, m = 0: ``W = sin(gamma) = r/R``, the rigid tilt, at exactly
    1/rev; for small b, ``1 + b/(pi R) + O(b^2)``, which is eq (62).

    Parameters
    ----------
    hub_radius_over_R : float
        b/R (dimensionless), in [0, 1).
    harmonic : int, optional
        Circumferential harmonic n (>= 0).
    mode : int, optional
        Radial mode index m (0 = first).

    Returns
    -------
    float
        Frequency in cycles per revolution (rotating frame).

    Examples
    --------
    >>> isotensoid_out_of_plane_exact(0.0)
    1.0
    >>> round(isotensoid_out_of_plane_exact(0.01), 6), round(eq62_frequency_per_rev(0.01), 6)
    (1.003209, 1.003183)
    """
    b = v.check_range("hub_radius_over_R", hub_radius_over_R, 0.0, 1.0, hi_open=True)
    n = _check_int("harmonic", harmonic, 0)
    m = _check_int("mode", mode, 0)
    k = (2 * m + 1) * math.pi / (math.pi - 2.0 * math.asin(b))
    return math.sqrt(0.5 * (k * k + n * n))


def _check_int(name, value, lo):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{name} = {value!r} is not an integer; an integer >= {lo} is required")
    if value < lo:
        raise ValueError(f"{name} = {value!r} must be an integer >= {lo}")
    return int(value)


@dataclasses.dataclass(frozen=True)
class NetModes:
    """Vibration modes of the spinning net for one circumferential harmonic.

    Attributes
    ----------
    net : str
        "standard", "isotensoid" or "custom" (a NetDesign given).
    design : NetDesign
        The net (hub ring included).
    hub_radius_over_R : float
        Hub clamp-ring radius over the effective disk radius, b/R.
    coning_deg : float
        Hub coning angle beta_b (deg); 0 for the flat net.
    loading : float
        Loading parameter B of eq (5) of the coned equilibrium (0 flat).
    harmonic : int
        Circumferential harmonic n (displacements vary as cos/sin of n theta).
    coned : bool
        True when the reference shape is coned (coupled problem).
    frequencies_per_rev : numpy.ndarray
        Mode frequencies, cycles per revolution in the rotating frame, ascending
        within the list (flat: out-of-plane and in-plane merged).
    kinds : tuple of str
        Per mode: "out-of-plane" or "in-plane" (flat net); "flapping" (mostly
        normal to the coned surface) or "tangential" (mostly in it) when coned.
    directions : tuple of str
        Per mode: "standing" (no Coriolis coupling: the backward and forward
        waves coincide), "backward" (the wave pattern travels against the spin in
        the rotating frame) or "forward".
    growth_over_spin : numpy.ndarray
        Per mode, growth rate over the spin rate (-Im(lambda)/omega); 0 for a
        neutrally stable mode, > 0 an instability (reported, not hidden).
    normal_fraction : numpy.ndarray
        Per mode, the share of the modal kinetic energy in motion normal to the
        reference surface (1 for a flat out-of-plane mode).
    r_over_R, z_over_R : numpy.ndarray
        Radial grid of the shapes (node positions in the reference shape) over R;
        the last points are on the tip tabs for the standard net.
    shapes : numpy.ndarray
        Shape (n_modes, 3, n_points): radial U, tangential V, axial W amplitudes
        (normalised to a largest |component| of 1, the largest positive).  The
        physical motion is ``u_r = U cos(n theta + lambda t)``,
        ``u_theta = -V sin(n theta + lambda t)``, ``u_z = W cos(n theta + lambda t)``,
        ``lambda = +-2 pi f`` (backward +, forward -, standing either).
    on_tab : numpy.ndarray
        Boolean, per grid point: on a tip tab.
    fibre_azimuth : numpy.ndarray
        Per grid point, the azimuth (rad) a fibre of the + family has advanced from
        the origin to reach it, ``l / R_ref`` on the net (pinned kinematics) and the
        rim value on the tabs (radial strips): with it a plot draws the fibres.
    n_elements : int
        Quadratic elements along the net.
    modulus_over_stress : float
        Fibre modulus over s_ref, E/s_ref.
    pressure_model : str
        "follower" or "newtonian" (see :func:`net_modes`; no effect on a flat net).
    """

    net: str
    design: NetDesign
    hub_radius_over_R: float
    coning_deg: float
    loading: float
    harmonic: int
    coned: bool
    frequencies_per_rev: np.ndarray
    kinds: tuple
    directions: tuple
    growth_over_spin: np.ndarray
    normal_fraction: np.ndarray
    r_over_R: np.ndarray
    z_over_R: np.ndarray
    shapes: np.ndarray
    on_tab: np.ndarray
    fibre_azimuth: np.ndarray
    n_elements: int
    modulus_over_stress: float
    pressure_model: str = "follower"

    def _first(self, kind):
        sel = [i for i, k in enumerate(self.kinds) if k == kind]
        if not sel:
            raise ComputationError(f"no {kind} mode among the {len(self.kinds)} modes computed")
        return float(self.frequencies_per_rev[sel[0]])

    def index_of_first(self, kind):
        """Return the list index of the lowest mode of ``kind``."""
        v.check_choice("kind", kind, _KINDS_CONED if self.coned else _KINDS_FLAT)
        return [i for i, k in enumerate(self.kinds) if k == kind][0]

    @property
    def first_out_of_plane_per_rev(self):
        """Lowest out-of-plane frequency of the flat net (cycles/rev)."""
        if self.coned:
            raise ValueError("coning_deg > 0: the coned net's modes are coupled; use "
                             "first_flapping_per_rev")
        return self._first("out-of-plane")

    @property
    def first_in_plane_per_rev(self):
        """Lowest in-plane frequency of the flat net (cycles/rev)."""
        if self.coned:
            raise ValueError("coning_deg > 0: the coned net's modes are coupled; use "
                             "first_tangential_per_rev")
        return self._first("in-plane")

    @property
    def first_flapping_per_rev(self):
        """Lowest flapping (mostly normal) frequency (cycles/rev); out-of-plane when flat."""
        return self._first("flapping" if self.coned else "out-of-plane")

    @property
    def first_tangential_per_rev(self):
        """Lowest mostly in-surface frequency (cycles/rev); the in-plane one when flat."""
        return self._first("tangential" if self.coned else "in-plane")


# ---------------------------------------------------------------------------
# Reference states
# ---------------------------------------------------------------------------


def _const(x, val):
    return np.full_like(np.asarray(x, dtype=float), val)


def _flat_regions(design, n_el, ratio):
    """Flat net (closed form) and tabs, nondimensional (R_ref = omega = rho_e a_f = 1)."""
    gt = design.gamma_tip
    lb = design.hub_fibre_angle()
    untruncated = gt >= math.pi / 2
    sa = 1.0 if untruncated else design.rim_stress_over_sref()

    def net(lf):
        lf = np.asarray(lf, dtype=float)
        r, cg = np.sin(lf), np.cos(lf)
        if untruncated:
            sig = np.ones_like(lf)
        else:
            sig = truncated_disk_stress(np.minimum(r, math.sin(gt)), gt, sa)
        zero = np.zeros_like(lf)
        return _net_coeffs(lf, r, zero, cg, np.ones_like(lf), zero, sig, zero, ratio)

    regions = [Region(lb, gt, net, n_el, 1.0, "net")]
    regions += _tab_regions(design, n_el, ratio, math.sin(gt), 0.0, 0.0, 0.0)
    return regions


def _net_coeffs(lf, r, z, cg, cb, sb, sigma, pressure, ratio, dpressure=None):
    sg = r
    return {
        "dpressure": np.zeros_like(lf) if dpressure is None else dpressure,
        "r": r, "z": z, "m": _const(lf, 1.0),
        # total fibre tension s a_f over rho_e a_f omega^2 R_ref^2 = (s/s_ref)/2
        "tension": 0.5 * sigma,
        "stiffness": _const(lf, 0.5 * ratio),
        "alpha": _const(lf, 1.0), "c": _const(lf, 1.0),
        "t_r": cg * cb, "t_theta": sg, "t_z": cg * sb,
        "g_r": cg * cb, "g_z": cg * sb,
        "pressure": pressure,
    }


def _tab_regions(design, n_el, ratio, x_t, z_t, beta_t, p_tab, newtonian=False):
    """Tip tabs: straight strips from the rim along its tangent (angle beta_t)."""
    if design.tab_radius_increase == 0.0:
        return []
    a = design.truncation_radius_over_Rref()
    L = design.effective_radius_over_Rref() - a
    mu = design.tab_areal_density()
    cb, sb = math.cos(beta_t), math.sin(beta_t)

    def tab(zeta):
        zeta = np.asarray(zeta, dtype=float)
        r = x_t + zeta * cb
        m = 2 * math.pi * mu * (a + zeta)
        # centrifugal load outboard, resolved along the strip:
        # cb * int_zeta^L 2 pi mu (a + s)(x_t + s cb) ds
        def prim(s):
            return a * x_t * s + (x_t + a * cb) * s * s / 2 + cb * s**3 / 3

        tension = cb * 2 * math.pi * mu * (prim(L) - prim(zeta))
        return {
            "r": r, "z": z_t + zeta * sb, "m": m, "tension": tension,
            "stiffness": _const(zeta, 0.5 * ratio),
            "alpha": _const(zeta, 1.0), "c": _const(zeta, 0.0),
            "t_r": _const(zeta, cb), "t_theta": _const(zeta, 0.0), "t_z": _const(zeta, sb),
            "g_r": _const(zeta, cb), "g_z": _const(zeta, sb),
            "pressure": _const(zeta, p_tab),
            "dpressure": _const(zeta, 2.0 * p_tab * math.tan(beta_t) if newtonian else 0.0),
        }

    n_tab = max(2, int(round(n_el * L / (design.gamma_tip - design.hub_fibre_angle()))) + 1)
    return [Region(0.0, L, tab, n_tab, 1.0, "tab")]


def _coned_regions(sol, n_el, ratio, newtonian=False):
    """Coned net from a ConedSolution (arrays over l, lengths over R) and its tabs."""
    design = sol.design
    rr = design.effective_radius_over_Rref()
    lf = sol.l * rr
    # Pressure of eq (5): p = B omega^2 m_R cos^2(beta) / (pi R); times 2 pi for the
    # whole ring, nondimensional with R_ref = omega = rho_e a_f = 1.
    p0 = 2.0 * sol.loading * design.total_mass() / rr
    sp = {name: CubicSpline(lf, arr) for name, arr in
          (("r", sol.r * rr), ("z", sol.z * rr), ("beta", sol.beta), ("s", sol.tension))}

    def net(x):
        x = np.asarray(x, dtype=float)
        r = sp["r"](x)
        beta = sp["beta"](x)
        cb, sb = np.cos(beta), np.sin(beta)
        cg = np.sqrt(1.0 - r * r)
        p = p0 * cb * cb
        dp = 2.0 * p * np.tan(beta) if newtonian else None
        return _net_coeffs(x, r, sp["z"](x), cg, cb, sb, sp["s"](x), p, ratio, dp)

    regions = [Region(float(lf[0]), float(lf[-1]), net, n_el, 1.0, "net")]
    bt = sol.beta_rim
    regions += _tab_regions(design, n_el, ratio, float(sol.r[-1] * rr), float(sol.z[-1] * rr),
                            bt, p0 * math.cos(bt) ** 2, newtonian)
    return regions


def _lumped(design, mesh):
    # A ring of point tip masses at the rim (tab_radius_increase = 0, tip_mass_ratio > 0)
    if design.tab_radius_increase == 0.0 and design.tab_mass() > 0.0:
        last_net = int(np.flatnonzero(mesh.region_of_node == 0)[-1])
        return [(last_net, design.tab_mass())]
    return []


# ---------------------------------------------------------------------------
# Solve and classify
# ---------------------------------------------------------------------------


def _resolve_net(net, hub_radius_over_R):
    if isinstance(net, NetDesign):
        name, base = "custom", net
    else:
        v.check_choice("net", net, ("standard", "isotensoid"))
        name = net
        base = STANDARD_NET if net == "standard" else ISOTENSOID_NET
    if hub_radius_over_R is None:
        b = base.hub_radius_over_R
    else:
        a_over_R = base.truncation_radius_over_Rref() / base.effective_radius_over_Rref()
        b = v.check_range("hub_radius_over_R", hub_radius_over_R, 0.0, 0.9 * a_over_R)
    design = dataclasses.replace(base, hub_radius_over_R=float(b))
    return name, design


def net_modes(net="standard", hub_radius_over_R=None, coning_deg=0.0, loading=None, harmonic=1,
              n_modes=6, n_elements=DEFAULT_N_ELEMENTS,
              modulus_over_stress=DEFAULT_MODULUS_OVER_STRESS, pressure_model="follower"):
    """Compute the vibration modes of the spinning net for one circumferential harmonic.

    Parameters
    ----------
    net : {"standard", "isotensoid"} or NetDesign, optional
        "standard": the truncated, tabbed net of Section III (gamma_tip = 70 deg,
        tabs adding 5 % of radius); "isotensoid": the flat untruncated isotensoid
        disk without tips; or any :class:`~rotornet_ctrl.net.NetDesign`.
    hub_radius_over_R : float, optional
        Hub clamp-ring radius over the effective disk radius, b/R (dimensionless),
        in [0, 0.9 a/R]; the design's own (0.15, Sections II and X) by default.
    coning_deg : float, optional
        Hub coning angle beta_b of the coned equilibrium (deg), in [0, 45]; 0 for
        the flat net.  Give this or ``loading``.
    loading : float, optional
        Loading parameter B of eq (5) (dimensionless, >= 0) instead of
        ``coning_deg``.
    harmonic : int, optional
        Circumferential harmonic n (>= 0); 1 is the tilting family of Figs 33-36.
    n_modes : int, optional
        Modes kept: for the flat net this many of each kind (out-of-plane and
        in-plane), for the coned net this many in all (>= 1).
    n_elements : int, optional
        Quadratic elements along the net (>= 4).
    modulus_over_stress : float, optional
        Fibre modulus over the reference stress s_ref (dimensionless, > 1).
    pressure_model : {"follower", "newtonian"}, optional
        Coned net only.  "follower" (default): the static pressure is a preload of
        fixed magnitude along the moving normal (Section IX's "work done against
        static preloads"; the report's vibration analysis has no aerodynamic
        influence coefficients).  "newtonian": adds the quasi-steady change of the
        Newtonian pressure with the tilt of the normal (eq 4), a nonsymmetric
        aerodynamic stiffness (no aerodynamic damping).

    Returns
    -------
    NetModes
        Frequencies (cycles/rev, rotating frame), kinds, directions and shapes.

    Raises
    ------
    ValueError
        For a bad parameter (the message names it), or a coned untruncated net
        (the coned solver needs tip mass).
    ComputationError
        If the coned equilibrium or the eigen solution fails.

    Examples
    --------
    >>> m = net_modes("isotensoid", hub_radius_over_R=0.0, n_modes=2)
    >>> round(m.first_out_of_plane_per_rev, 6)
    1.0
    """
    name, design = _resolve_net(net, hub_radius_over_R)
    n = _check_int("harmonic", harmonic, 0)
    n_modes = _check_int("n_modes", n_modes, 1)
    n_el = _check_int("n_elements", n_elements, 4)
    ratio = v.check_range("modulus_over_stress", modulus_over_stress, 1.0, math.inf, lo_open=True)
    v.check_choice("pressure_model", pressure_model, ("follower", "newtonian"))
    if loading is not None and coning_deg not in (0, 0.0, None):
        raise ValueError(f"coning_deg = {coning_deg!r} and loading = {loading!r}: give one of them")
    sol = None
    if loading is not None:
        B = v.check_nonnegative("loading", loading)
        if B > 0:
            sol = _coned_solution(design, loading=B)
    else:
        cd = v.check_range("coning_deg", 0.0 if coning_deg is None else coning_deg,
                           0.0, 45.0, "deg")
        if cd > 0:
            sol = _coned_solution(design, beta=math.radians(cd))
    if sol is None:
        regions = _flat_regions(design, n_el, ratio)
        beta_b, B = 0.0, 0.0
    else:
        regions = _coned_regions(sol, n_el, ratio, pressure_model == "newtonian")
        beta_b, B = sol.beta_hub, sol.loading
    mesh = build_mesh(regions)
    mats = assemble(regions, mesh, n, 1.0, _lumped(design, mesh))
    if sol is None:
        lam, vecs, kinds = _solve_flat(mats, n_modes)
    else:
        lam, vecs, kinds = _solve_coned(mats, mesh, regions, n_modes)
    out = _package(name, design, beta_b, B, n, sol is not None, lam, vecs, kinds, mesh, regions,
                   n_el, ratio, mats)
    return dataclasses.replace(out, pressure_model=pressure_model)


def _coned_solution(design, beta=None, loading=None):
    from rotornet_ctrl.net import solve_coned, solve_coned_at_beta

    if design.tab_mass() <= 0.0:
        raise ValueError("net = 'isotensoid' (untruncated, no tips) has no coned equilibrium in "
                         "the coned solver (its rim tension is set by tip mass); allowed: "
                         "coning_deg = 0, or net = 'standard' or a NetDesign with tips")
    if beta is not None:
        return solve_coned_at_beta(beta, design)
    return solve_coned(loading, design)


def _free_fields(mats):
    field = mats.free % 3
    return field


def _solve_flat(mats, n_modes):
    field = _free_fields(mats)
    w = np.flatnonzero(field == 2)
    uv = np.flatnonzero(field != 2)
    # the flat problem separates exactly (no coupling entries): check, then split
    cross = np.abs(mats.K[np.ix_(w, uv)]).max() + np.abs(mats.M[np.ix_(w, uv)]).max()
    if cross > 1e-12 * np.abs(mats.K).max():
        raise ComputationError("flat-net matrices couple in-plane and out-of-plane motion")
    lam_w, q_w = solve_quadratic(mats.M[np.ix_(w, w)], mats.H[np.ix_(w, w)], mats.K[np.ix_(w, w)])
    lam_u, q_u = solve_quadratic(mats.M[np.ix_(uv, uv)], mats.H[np.ix_(uv, uv)],
                                 mats.K[np.ix_(uv, uv)], n_wanted=n_modes)
    nf = len(mats.free)
    out_lam, out_vec, kinds = [], [], []
    for lam, q, idx, kind in ((lam_w, q_w, w, "out-of-plane"), (lam_u, q_u, uv, "in-plane")):
        for j in range(min(n_modes, len(lam))):
            full = np.zeros(nf, dtype=complex)
            full[idx] = q[:, j]
            out_lam.append(lam[j])
            out_vec.append(full)
            kinds.append(kind)
    return np.array(out_lam), np.array(out_vec).T, kinds


def _solve_coned(mats, mesh, regions, n_modes):
    lam, q = solve_quadratic(mats.M, mats.H, mats.K, n_wanted=n_modes)
    lam, q = lam[:n_modes], q[:, :n_modes]
    return lam, q, [None] * len(lam)


def _package(name, design, beta_b, B, n, coned, lam, vecs, kinds, mesh, regions, n_el, ratio, mats):
    nn = mats.n_nodes
    # reference-surface normal at the nodes (for the energy split)
    beta_nodes = np.zeros(nn)
    for k, reg in enumerate(regions):
        sel = mesh.region_of_node == k
        c = reg.coeffs(mesh.xi[sel])
        beta_nodes[sel] = np.arctan2(c["g_z"], c["g_r"])
    shapes, normal_frac, freqs, dirs, growth, kinds_out = [], [], [], [], [], []
    for j in range(len(lam)):
        full = np.zeros(3 * nn, dtype=complex)
        full[mats.free] = vecs[:, j]
        # eigenvectors of real matrices at a real eigenvalue are real up to a phase
        ph = full[np.argmax(np.abs(full))]
        full = (full / ph).real if abs(ph) > 0 else full.real
        U, V, W = full[0::3], full[1::3], full[2::3]
        un = -np.sin(beta_nodes) * U + np.cos(beta_nodes) * W
        qf = full[mats.free]
        mq = mats.M @ qf
        total = float(qf @ mq)
        un_full = np.zeros(3 * nn)
        un_full[0::3] = -np.sin(beta_nodes) * un
        un_full[2::3] = np.cos(beta_nodes) * un
        unf = un_full[mats.free]
        frac = float(unf @ (mats.M @ unf)) / total if total > 0 else 0.0
        sh = np.vstack([U, V, W])
        big = sh.ravel()[np.argmax(np.abs(sh))]
        sh = sh / big
        kind = kinds[j]
        if kind is None:
            kind = "flapping" if frac > 0.5 else "tangential"
        lr = float(lam[j].real)
        if kind == "out-of-plane":
            direction = "standing"
        else:
            direction = "backward" if lr > 0 else "forward"
        freqs.append(abs(lr))
        growth.append(-float(lam[j].imag) + 0.0)
        shapes.append(sh)
        normal_frac.append(frac)
        dirs.append(direction)
        kinds_out.append(kind)
    order = np.argsort(freqs, kind="stable")
    on_tab = np.array([regions[k].name == "tab" for k in mesh.region_of_node])
    rr = design.effective_radius_over_Rref()
    arr = lambda seq: np.asarray(seq)[order]  # noqa: E731
    freqs_a = arr(freqs)
    if not np.all(np.isfinite(freqs_a)):
        raise ComputationError("non-finite modal frequency")
    return NetModes(
        net=name, design=design, hub_radius_over_R=design.hub_radius_over_R,
        coning_deg=math.degrees(beta_b), loading=float(B), harmonic=n, coned=coned,
        frequencies_per_rev=freqs_a, kinds=tuple(arr(kinds_out)), directions=tuple(arr(dirs)),
        growth_over_spin=arr(growth), normal_fraction=arr(normal_frac),
        r_over_R=mesh.r / rr, z_over_R=mesh.z / rr, shapes=np.asarray(shapes)[order],
        on_tab=on_tab,
        fibre_azimuth=np.where(on_tab, regions[0].xi1, mesh.xi),
        n_elements=n_el, modulus_over_stress=float(ratio),
    )
