"""Isotensoid filamentary disk: fibre paths, mass, stress, truncation and tip tabs.

NASA CR-247 (Kyser 1965), Section III, Figs 4-6 and eqs (1)-(3), (21), (47).

The net is a bonded two-family array of fibres at +-gamma to the radius, pinned at
the intersections.  In the flat disk every fibre is a circular arc of diameter
``R_ref`` through the origin, tangent to the rim, and

    sin(gamma) = r / R_ref,   l = R_ref * gamma

with ``l`` the fibre arc length from the origin (the material coordinate used by
the coned solver too, see :mod:`rotornet_ctrl.net.coned`).  With ``a_f`` the total
fibre cross-section radiating from the origin and ``rho_e`` the effective density
(fibre plus matrix, eq 2):

* mass per unit radius ``dm/dr = rho_e a_f / cos(gamma)`` (mass per unit fibre length
  ``rho_e a_f``);
* areal density ``mu = rho_e a_f / (2 pi r cos(gamma))``;
* meridional force ``2 pi r N_s = s a_f cos(gamma)``; hoop ``N_theta = N_s tan^2(gamma)``.

These give the uniform stress of eq (3) for the flat untruncated disk.

The "standard net" of Section III is truncated at ``gamma_tip = 70 deg``
(truncation radius ``a = R_ref sin 70 deg = 0.94 R_ref``) and carries tip tabs of
the net's areal density at ``a`` that extend the radius by 5 %: the report's
effective radius ``R = 1.05 a``.  All lengths here are nondimensional: radii over
``R_ref`` (``*_over_Rref``) or over the effective radius ``R`` (``*_over_R``);
masses over ``rho_e a_f R_ref`` unless said otherwise.

The tabs are modelled as sectors of uniform areal density ``mu_t`` filling the
annulus ``a <= r <= R`` in the flat disk (so the flat-disk area is ``pi R^2``,
which is how the report defines ``R``, eq 2), carrying no hoop stress: their
centrifugal load is passed radially to the rim of the net.  ``mu_t = mu(a)`` by
default; a ``tip_mass_ratio`` overrides it.  With ``tab_radius_increase = 0`` the
tip mass is a ring of point masses at ``r = a`` (the tip-mass model of sources.md).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl.constants import G0

__all__ = [
    "NetDesign",
    "STANDARD_NET",
    "fibre_path",
    "fibre_length",
    "fibre_length_to_radius",
    "isotensoid_weight",
    "isotensoid_mass",
    "isotensoid_stress",
    "isotensoid_inertia_over_mR2",
    "CylinderDevelopment",
    "cylinder_development",
    "uniform_tip_mass_ratio",
    "rim_stress_from_tip_mass_ratio",
    "truncated_disk_stress",
]

# Gauss-Legendre nodes for the smooth integrals over the fibre angle gamma
# (integrands are sin^k(gamma): 64 nodes are exact to rounding for k <= 20).
_GL_X, _GL_W = np.polynomial.legendre.leggauss(64)


def _gl(f, lo, hi):
    x = 0.5 * (hi - lo) * _GL_X + 0.5 * (hi + lo)
    return 0.5 * (hi - lo) * float(np.dot(_GL_W, f(x)))


# ---------------------------------------------------------------------------
# Isotensoid (untruncated) closed forms
# ---------------------------------------------------------------------------


def fibre_path(r_ref, gamma_end=math.pi / 2, phase=0.0, n=200):
    """Return one fibre path of the flat isotensoid disk (Fig 4).

    The path is the circle of diameter ``r_ref`` through the origin, in polar form
    ``r = r_ref sin(phi)`` with the polar angle ``phi`` (from the path's tangent at
    the origin) equal to the fibre angle ``gamma``.  The outbound half, from the
    origin to ``r = r_ref sin(gamma_end)``, is returned; the return half (``phi``
    from ``pi - gamma_end`` to ``pi``) is its mirror image.

    Parameters
    ----------
    r_ref : float
        Reference (isotensoid outside) radius R_ref (m, or any length unit).
    gamma_end : float, optional
        Fibre angle to the meridian at the end of the path (rad), in (0, pi/2];
        ``pi/2`` for the untruncated disk, ``gamma_tip`` for a truncated one.
    phase : float, optional
        Polar angle of the path's tangent at the origin (rad).
    n : int, optional
        Number of points.

    Returns
    -------
    x, y : numpy.ndarray
        Cartesian coordinates (same unit as ``r_ref``).

    Examples
    --------
    >>> x, y = fibre_path(1.0)
    >>> round(float(np.hypot(x[-1], y[-1])), 12)
    1.0
    """
    r_ref = v.check_positive("r_ref", r_ref)
    gamma_end = v.check_range("gamma_end", gamma_end, 0.0, math.pi / 2, "rad", lo_open=True)
    phase = v.check_finite("phase", phase, "rad")
    phi = np.linspace(0.0, gamma_end, int(n))
    r = r_ref * np.sin(phi)
    return r * np.cos(phi + phase), r * np.sin(phi + phase)


def fibre_length(r_ref):
    """Return the fibre length from the origin to the rim, ``(pi/2) R_ref`` (eq 1).

    Parameters
    ----------
    r_ref : float or array_like
        Reference radius R_ref (m).

    Returns
    -------
    float or numpy.ndarray
        Fibre length l_f (m).

    Examples
    --------
    >>> round(fibre_length(2.0), 6)
    3.141593
    """
    return math.pi / 2 * v.check_positive("r_ref", r_ref, "m")


def fibre_length_to_radius(r, r_ref):
    """Return the fibre arc length from the origin to radius ``r``, ``R_ref asin(r/R_ref)``.

    Parameters
    ----------
    r : float or array_like
        Radius (m), 0 <= r <= R_ref.
    r_ref : float
        Reference radius R_ref (m).

    Returns
    -------
    float or numpy.ndarray
        Arc length l (m).
    """
    r_ref = v.check_positive("r_ref", r_ref, "m")
    r = v.check_range("r", r, 0.0, r_ref, "m")
    return r_ref * np.arcsin(np.asarray(r) / r_ref) if np.ndim(r) else r_ref * math.asin(r / r_ref)


def isotensoid_mass(rho, a_f, r_ref):
    """Return the mass of the isotensoid disk, ``rho a_f (pi/2) R_ref`` (eq 2 form).

    Parameters
    ----------
    rho : float
        Fibre (or effective) density (kg/m^3).
    a_f : float
        Total structural cross-section of the fibres radiating from the origin (m^2).
    r_ref : float
        Reference radius R_ref (m).

    Returns
    -------
    float
        Mass (kg).
    """
    rho = v.check_positive("rho", rho, "kg/m^3")
    a_f = v.check_positive("a_f", a_f, "m^2")
    return rho * a_f * fibre_length(r_ref)


def isotensoid_weight(rho_f, a_f, r_ref, g=G0):
    """Return the weight of the isotensoid disk, ``W_ref = rho_f g a_f (pi/2) R_ref`` (eq 1).

    Parameters
    ----------
    rho_f : float
        Fibre mass density (kg/m^3).
    a_f : float
        Total fibre cross-section radiating from the origin (m^2).
    r_ref : float
        Reference radius R_ref (m).
    g : float, optional
        Gravitational acceleration (m/s^2), standard gravity by default.

    Returns
    -------
    float
        Weight W_ref (N).

    Examples
    --------
    >>> round(isotensoid_weight(2000.0, 1e-4, 10.0, g=10.0), 6)
    31.415927
    """
    g = v.check_positive("g", g, "m/s^2")
    return isotensoid_mass(rho_f, a_f, r_ref) * g


def isotensoid_stress(rho, omega, r_ref):
    """Return the uniform fibre stress of the isotensoid disk, ``0.5 rho (omega R_ref)^2`` (eq 3).

    Parameters
    ----------
    rho : float or array_like
        Fibre density (kg/m^3); use the effective density rho_e when the matrix
        and parasitic mass load the fibres too.
    omega : float or array_like
        Spin rate (rad/s).
    r_ref : float or array_like
        Reference radius R_ref (m).

    Returns
    -------
    float or numpy.ndarray
        Stress s_ref (Pa).

    Examples
    --------
    >>> isotensoid_stress(2000.0, 10.0, 3.0)
    900000.0
    """
    rho = v.check_positive("rho", rho, "kg/m^3")
    omega = v.check_nonnegative("omega", omega, "rad/s")
    r_ref = v.check_positive("r_ref", r_ref, "m")
    return 0.5 * rho * (omega * r_ref) ** 2


def isotensoid_inertia_over_mR2():
    """Return I / (m R_ref^2) of the untruncated isotensoid disk: exactly 1/2 (eq 21).

    Computed by quadrature of ``r^2 dm`` with ``r = R_ref sin(gamma)``,
    ``dm = rho a_f R_ref d(gamma)`` (closed form: (pi/4)/(pi/2) = 1/2).

    Returns
    -------
    float
        The ratio (dimensionless).
    """
    return _gl(lambda g: np.sin(g) ** 2, 0.0, math.pi / 2) / (math.pi / 2)


@dataclasses.dataclass(frozen=True)
class CylinderDevelopment:
    """The cylinder into which the isotensoid disk deforms without fibre strain (Fig 5).

    Attributes
    ----------
    radius_over_Rref : float
        Cylinder radius over R_ref: ``sin(45 deg)`` for the square fibre pattern.
    length_over_Rref : float
        Cylinder length (between hub edge and rim edge) over R_ref:
        ``(pi/2) cos(45 deg)``.
    circumference_over_Rref : float
        Length of the flat development (the unrolled circumference) over R_ref.
    helix_angle : float
        Fibre angle to the cylinder's generators (rad), 45 deg.
    area_over_Rref2 : float
        Area over R_ref^2: ``(pi/2) pi`` (eq 47).
    turns_per_fibre : float
        Azimuth swept by one fibre from hub edge to rim edge, in turns (1/4).
    """

    radius_over_Rref: float
    length_over_Rref: float
    circumference_over_Rref: float
    helix_angle: float
    area_over_Rref2: float
    turns_per_fibre: float


def cylinder_development(helix_angle=math.pi / 4):
    """Return the cylindrical geodesic development of the isotensoid disk (Fig 5).

    Pinned intersections keep ``d(theta)/dl = 1/R_ref`` and ``sin(gamma) = r/R_ref``
    in every shape; on a cylinder of radius ``r_c`` the fibres are helices at the
    constant angle ``gamma = asin(r_c/R_ref)`` and the fibre length ``(pi/2) R_ref``
    spans an axial length ``(pi/2) R_ref cos(gamma)``.  The square pattern of the
    report's flat development is ``gamma = 45 deg``; its area is the largest any
    shape of the net can have, ``(pi/2) pi R_ref^2`` (eq 47).

    Parameters
    ----------
    helix_angle : float, optional
        Fibre angle to the generators (rad), in (0, pi/2); 45 deg for the report's
        square fibre pattern.

    Returns
    -------
    CylinderDevelopment

    Examples
    --------
    >>> c = cylinder_development()
    >>> round(c.area_over_Rref2 / (math.pi**2 / 2), 12)
    1.0
    """
    g = v.check_range("helix_angle", helix_angle, 0.0, math.pi / 2, "rad",
                      lo_open=True, hi_open=True)
    rc = math.sin(g)
    length = math.pi / 2 * math.cos(g)
    circ = 2 * math.pi * rc
    return CylinderDevelopment(rc, length, circ, g, circ * length, 0.25)


# ---------------------------------------------------------------------------
# Truncated disk with tip masses (Fig 6): closed form of sources.md
# ---------------------------------------------------------------------------


def uniform_tip_mass_ratio(gamma_tip):
    """Return the uniform-stress point tip mass (at r = a) over the truncated fibre mass.

    ``M omega^2 a = s_ref a_f cos(gamma_tip)`` with ``s_ref = rho omega^2 R_ref^2/2``
    and truncated fibre mass ``rho a_f R_ref (pi/2 - gamma_tip)``.

    Parameters
    ----------
    gamma_tip : float
        Fibre angle at the truncation radius (rad), in (0, pi/2).

    Returns
    -------
    float
        Tip mass / truncated fibre mass (dimensionless).

    Examples
    --------
    >>> round(uniform_tip_mass_ratio(math.radians(70)), 3)
    0.521
    """
    g = v.check_range("gamma_tip", gamma_tip, 0.0, math.pi / 2, "rad", lo_open=True, hi_open=True)
    return math.cos(g) / (2 * math.sin(g) * (math.pi / 2 - g))


def rim_stress_from_tip_mass_ratio(tip_mass_ratio, gamma_tip):
    """Return the rim stress over s_ref set by point tip masses at the truncation radius.

    ``s_a / s_ref = M omega^2 a / (s_ref a_f cos(gamma_tip))``: the ratio of the tip
    force to that of the truncated fibre it replaces.

    Parameters
    ----------
    tip_mass_ratio : float
        Tip mass over truncated fibre mass (dimensionless, >= 0).
    gamma_tip : float
        Fibre angle at the truncation radius (rad), in (0, pi/2).

    Returns
    -------
    float
        s_a / s_ref (dimensionless).
    """
    ratio = v.check_nonnegative("tip_mass_ratio", tip_mass_ratio)
    return ratio / uniform_tip_mass_ratio(gamma_tip)


def truncated_disk_stress(r_over_Rref, gamma_tip, rim_stress_ratio):
    """Return the fibre stress along the flat truncated disk, s(r)/s_ref (Fig 6).

    Closed form (sources.md, "Isotensoid net"), for the fixed geometry
    ``sin(gamma) = r/R_ref`` truncated at ``a = R_ref sin(gamma_tip)`` with rim
    stress ``s_a``::

        s/s_ref = [ (s_a/s_ref)(1 - a^2) + (a^2 - r^2) ] / (1 - r^2)    (r, a over R_ref)

    Uniform (= s_ref) when ``s_a = s_ref`` (tip force equal to the truncated
    fibre's); higher at the rim for heavier tips, lower for lighter; at the centre
    ``(s_a/s_ref)(1 - a^2) + a^2``, close to s_ref for a near R_ref.

    Parameters
    ----------
    r_over_Rref : float or array_like
        Radius over R_ref, in [0, a/R_ref].
    gamma_tip : float
        Fibre angle at the truncation radius (rad), in (0, pi/2).
    rim_stress_ratio : float
        Rim stress s_a / s_ref (dimensionless, >= 0).

    Returns
    -------
    float or numpy.ndarray
        s / s_ref (dimensionless).

    Examples
    --------
    >>> round(float(truncated_disk_stress(0.5, math.radians(70), 1.0)), 12)
    1.0
    """
    g = v.check_range("gamma_tip", gamma_tip, 0.0, math.pi / 2, "rad", lo_open=True, hi_open=True)
    a = math.sin(g)
    sa = v.check_nonnegative("rim_stress_ratio", rim_stress_ratio)
    x = v.check_range("r_over_Rref", r_over_Rref, 0.0, a * (1 + 1e-12))
    x = np.asarray(x, dtype=float)
    out = (sa * (1 - a * a) + (a * a - x * x)) / (1 - x * x)
    return float(out) if out.ndim == 0 else out


# ---------------------------------------------------------------------------
# Design of a truncated, tabbed net
# ---------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class NetDesign:
    """Geometry and mass distribution of a truncated, tabbed isotensoid net.

    Parameters
    ----------
    gamma_tip : float
        Fibre angle to the meridian at the truncation radius (rad), in (0, pi/2]:
        the truncation radius is ``a = R_ref sin(gamma_tip)``.  ``pi/2`` is the
        untruncated disk (then ``tab_radius_increase`` must be 0).
    tab_radius_increase : float
        Radial extent of the tip tabs as a fraction of the truncation radius
        (dimensionless, >= 0): effective radius ``R = a (1 + tab_radius_increase)``.
        0.05 for the standard net (Section III).
    hub_radius_over_R : float
        Hub clamp-ring radius over the effective radius, ``b/R`` (dimensionless),
        in [0, a/R).  Default 0.15: Section II's clamp ring has "a diameter of
        perhaps fifteen percent of the disk diameter" (Section X: "about fifteen
        percent of the rotor diameter"); a radius ratio equals the diameter ratio.
    tip_mass_ratio : float or None
        Tip mass over the mass of the truncated fibre (the part of the isotensoid
        beyond ``a``).  ``None`` (standard net): tabs of the net's areal density at
        the truncation radius, so the ratio follows from the geometry (0.40 for the
        standard net; the report quotes 0.44).  A number sets the tab areal density
        (or, with ``tab_radius_increase = 0``, a ring of point tip masses at ``a``).

    Notes
    -----
    Every method is nondimensional; see the module docstring for the scalings.
    """

    gamma_tip: float = math.radians(70.0)
    tab_radius_increase: float = 0.05
    hub_radius_over_R: float = 0.15
    tip_mass_ratio: float | None = None

    def __post_init__(self):
        g = v.check_range("gamma_tip", self.gamma_tip, 0.0, math.pi / 2, "rad", lo_open=True)
        object.__setattr__(self, "gamma_tip", float(g))
        t = v.check_range("tab_radius_increase", self.tab_radius_increase, 0.0, 1.0)
        object.__setattr__(self, "tab_radius_increase", float(t))
        if self.tip_mass_ratio is not None:
            x = float(v.check_nonnegative("tip_mass_ratio", self.tip_mass_ratio))
            object.__setattr__(self, "tip_mass_ratio", x)
        if g == math.pi / 2 and (t > 0 or (self.tip_mass_ratio or 0.0) > 0):
            raise ValueError(
                f"gamma_tip = {math.degrees(g):.6g} deg (untruncated disk) allows no tip tabs or "
                f"tip masses: tab_radius_increase = {t:.6g} and tip_mass_ratio = "
                f"{self.tip_mass_ratio!r} must be 0; the allowed gamma_tip range for a tabbed "
                f"net is (0, 90) deg"
            )
        a_over_R = 1.0 / (1.0 + t)
        b = v.check_range("hub_radius_over_R", self.hub_radius_over_R, 0.0, a_over_R,
                          hi_open=True)
        object.__setattr__(self, "hub_radius_over_R", float(b))

    # -- radii ------------------------------------------------------------
    def truncation_radius_over_Rref(self):
        """Return the truncation radius a / R_ref = sin(gamma_tip) (0.94 for the standard net)."""
        return math.sin(self.gamma_tip)

    def effective_radius_over_Rref(self):
        """Return the effective radius R/R_ref = (a/R_ref)(1 + tab_radius_increase)."""
        return self.truncation_radius_over_Rref() * (1.0 + self.tab_radius_increase)

    def hub_radius_over_Rref(self):
        """Return the hub clamp-ring radius b / R_ref."""
        return self.hub_radius_over_R * self.effective_radius_over_Rref()

    def hub_fibre_angle(self):
        """Return the fibre angle at the hub ring, gamma_b = asin(b/R_ref) (rad)."""
        return math.asin(self.hub_radius_over_Rref())

    # -- masses (over rho_e a_f R_ref) ------------------------------------
    def net_mass(self):
        """Return the truncated net's mass (origin to a) over rho_e a_f R_ref: gamma_tip."""
        return self.gamma_tip

    def truncated_fibre_mass(self):
        """Return the cut-off isotensoid mass beyond a, over rho_e a_f R_ref: pi/2 - gamma_tip."""
        return math.pi / 2 - self.gamma_tip

    def tab_areal_density(self):
        """Return the tab areal density mu_t over rho_e a_f / R_ref (dimensionless).

        The net's own areal density at the truncation radius is
        ``1/(2 pi (a/R_ref) cos(gamma_tip))`` in this scaling.
        """
        if self.tab_radius_increase == 0.0:
            return 0.0
        a = self.truncation_radius_over_Rref()
        if self.tip_mass_ratio is None:
            return 1.0 / (2 * math.pi * a * math.cos(self.gamma_tip))
        area = math.pi * (self.effective_radius_over_Rref() ** 2 - a * a)
        return self.tip_mass_ratio * self.truncated_fibre_mass() / area

    def tab_mass(self):
        """Return the tip (tab) mass over rho_e a_f R_ref."""
        if self.tab_radius_increase == 0.0:
            return (self.tip_mass_ratio or 0.0) * self.truncated_fibre_mass()
        a = self.truncation_radius_over_Rref()
        area = math.pi * (self.effective_radius_over_Rref() ** 2 - a * a)
        return self.tab_areal_density() * area

    def tab_mass_ratio(self):
        """Return tab mass / truncated fibre mass (the report quotes 0.44 for the standard net)."""
        cut = self.truncated_fibre_mass()
        if cut == 0.0:
            return 0.0
        return self.tab_mass() / cut

    def total_mass(self):
        """Return m_R = net + tabs, over rho_e a_f R_ref.

        Eq (2) approximates this by ``(pi/2) R/R_ref``; see :meth:`eq2_mass_ratio`.
        """
        return self.net_mass() + self.tab_mass()

    def eq2_mass_ratio(self):
        """Return the eq (2) mass ``rho_e a_f (pi/2) R`` over the actual m_R (dimensionless)."""
        return math.pi / 2 * self.effective_radius_over_Rref() / self.total_mass()

    def tab_radial_moment_over_Rref(self, k):
        """Return the integral of (r/R_ref)^k dm over the flat tabs, over rho_e a_f R_ref."""
        a = self.truncation_radius_over_Rref()
        if self.tab_radius_increase == 0.0:
            return self.tab_mass() * a**k
        rr = self.effective_radius_over_Rref()
        mu = self.tab_areal_density()
        if k == -2:
            return 2 * math.pi * mu * math.log(rr / a)
        return 2 * math.pi * mu * (rr ** (k + 2) - a ** (k + 2)) / (k + 2)

    def rim_stress_over_sref(self):
        """Return the flat-disk rim stress s_a/s_ref set by the tabs' centrifugal force.

        ``s_a a_f cos(gamma_tip) = omega^2 * integral r dm_tab``, scaled by
        ``s_ref = rho_e omega^2 R_ref^2 / 2``.  1 would be uniform stress.
        """
        return 2 * self.tab_radial_moment_over_Rref(1) / math.cos(self.gamma_tip) \
            if self.gamma_tip < math.pi / 2 else 1.0

    # -- distributions over the effective radius R --------------------------
    def mass_per_radius(self, r_over_R):
        """Return (dm/dr) / (m_R / R) of the flat net plus tabs at r/R.

        Net (r < a): ``rho_e a_f / cos(gamma)``, ``sin(gamma) = r/R_ref``; tabs
        (a < r <= R): ``2 pi r mu_t``.  Integrates to 1 over [0, 1].  The value
        at ``r = a`` exactly is the net's (left) value.  A ring of point tip masses
        (``tab_radius_increase = 0``) is a delta at ``a`` not represented here
        (it is included in :meth:`radial_moment`).

        Parameters
        ----------
        r_over_R : float or array_like
            Radius over the effective radius, in [0, 1].

        Returns
        -------
        float or numpy.ndarray
            Nondimensional mass per unit radius.

        Examples
        --------
        >>> from scipy.integrate import quad
        >>> d = STANDARD_NET
        >>> a = d.truncation_radius_over_Rref() / d.effective_radius_over_Rref()
        >>> tot = quad(d.mass_per_radius, 0, a)[0] + quad(d.mass_per_radius, a, 1)[0]
        >>> round(tot, 10)
        1.0
        """
        x = np.asarray(v.check_range("r_over_R", r_over_R, 0.0, 1.0), dtype=float)
        rr = self.effective_radius_over_Rref()
        a = self.truncation_radius_over_Rref()
        xr = x * rr  # r / R_ref
        m = self.total_mass()
        with np.errstate(divide="ignore", invalid="ignore"):
            net = 1.0 / np.sqrt(np.clip(1.0 - xr * xr, 0.0, None))
        tab = 2 * math.pi * xr * self.tab_areal_density()
        out = np.where(xr <= a, net, tab) * rr / m
        if not np.all(np.isfinite(out)):
            raise ValueError(
                "r_over_R = 1 is the rim of the untruncated isotensoid, where dm/dr is "
                "infinite (integrable); evaluate on [0, 1)"
            )
        return float(out) if out.ndim == 0 else out

    def radial_moment(self, k, b_over_R=None):
        """Return the radial mass moment outboard of the hub ring, integral_b^R r^k dm / (m_R R^k).

        Parameters
        ----------
        k : float
            Power of r (> -1 when b = 0).
        b_over_R : float, optional
            Inner limit over R; the design's hub ring ``hub_radius_over_R`` by
            default (0 for the whole net).

        Returns
        -------
        float
            The moment (dimensionless).  ``k = 0`` with ``b = 0`` gives 1.

        Examples
        --------
        >>> d = NetDesign(gamma_tip=math.pi / 2, tab_radius_increase=0.0, hub_radius_over_R=0.0)
        >>> round(d.radial_moment(2), 12)  # I = m R^2 / 2, eq (21)
        0.5
        """
        k = v.check_finite("k", k)
        b = self.hub_radius_over_R if b_over_R is None else b_over_R
        a_over_R = self.truncation_radius_over_Rref() / self.effective_radius_over_Rref()
        b = v.check_range("b_over_R", b, 0.0, 1.0)
        if b == 0.0 and k <= -1:
            raise ValueError(f"k = {k:.6g} with b_over_R = 0 diverges at the centre; need k > -1")
        rr = self.effective_radius_over_Rref()
        total = 0.0
        if b < a_over_R:
            g_b = math.asin(b * rr)
            total += _gl(lambda g: np.sin(g) ** k if k != 0 else np.ones_like(g), g_b,
                         self.gamma_tip)
        a = self.truncation_radius_over_Rref()
        if self.tab_radius_increase == 0.0:
            if b <= a_over_R:
                total += self.tab_mass() * a**k
        else:
            lo = max(b * rr, a)
            mu = self.tab_areal_density()
            if k == -2:
                total += 2 * math.pi * mu * math.log(rr / lo)
            else:
                total += 2 * math.pi * mu * (rr ** (k + 2) - lo ** (k + 2)) / (k + 2)
        return total / (self.total_mass() * rr**k)


#: The standard net of CR-247 Section III (Figs 7-12): truncated at gamma_tip = 70 deg
#: (a/R_ref = 0.94), tip tabs of the net's areal density at a adding 5 % of radius,
#: hub clamp ring b/R = 0.15 (diameter 15 % of the disk's, Sections II and X).
STANDARD_NET = NetDesign()
