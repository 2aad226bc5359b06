"""Net flutter: the coned spinning net's harmonics under Newtonian aerodynamics (issue 13).

CR-247 Section IX: "No analyses have been made of higher mode instabilities
(panel flutter) of the Rotornet."  Here every circumferential harmonic n of the
coned, prestressed, spinning membrane is analysed in the non-rotating frame, with
the Newtonian pressure on the perturbed membrane: the pressure stiffness of the
tilted normal (follower part and the cos^2 magnitude change, eq 4, a nonsymmetric
stiffness: the circulatory term that can feed a flutter) and the aerodynamic damping
of the normal velocity (``4 qbar cos(beta) / u`` per unit area and normal velocity).

* n >= 2: the hub held, which for these harmonics is exact (a rigid hub ring has no
  n >= 2 motion, so they load neither hub nor payload); model and shapes:
  :mod:`rotornet_ctrl.dynamics.membrane` (the vibration FE model's harmonic-n
  eigenvectors as a Ritz basis, the same d'Alembert linearisation as the flight
  model).
* n = 1: the flight model's harmonic (coupled there with payload and hub); held here,
  and its shapes beyond the flight model's retained set on their own
  (:func:`n1_beyond_retained`).
* n = 0 (:func:`axisymmetric_model`): the breathing / collective flapping modes at
  the FE model's full order, with the hub held or free: free, the hub ring (rigid,
  its radial breathing held) translates along the axis carrying the payload (the
  bearing is axially stiff) and turns about it with the hub body's polar inertia
  (the payload, on its bearing, does not turn).  An axisymmetric net motion can load
  no other hub freedom.  The spin-rate change is a structural zero (angular momentum
  is conserved: Newtonian pressure puts no torque on an axisymmetric net), the axial
  speed change the drag-derivative root.

Nondimensional parameters (Omega = m_R = R = 1): the coning angle beta_b (it fixes
the loading parameter B of eq 5 through the coned equilibrium, so qbar = B / 2 pi),
the advance ratio ``mu = u / (Omega R)`` (the damping is qbar/mu), the hub ratio
b/R and the fibre modulus over stress.  The growth rate over Omega of the least
stable root, over the harmonics, is the flutter margin (negative: stable).

Finding (``rotornet flutter``, notes): for n >= 2 every backward wave of the
centrifugally stiffened net is *supercritical* (its rotating-frame frequency is below
n Omega, e.g. the flat isotensoid's sqrt((k^2 + n^2)/2) < n for n >= 2), so it is
seen travelling forward in the fixed frame, and the Newtonian damping -- a
dissipation fixed in the air, not in the net -- destabilises it: the classic result
for spinning disks under stationary damping (Iwan & Moeller 1976, J. Appl. Mech.
43, "The stability of a spinning elastic disk with a transverse load system").  The
growth rate is proportional to the damping, qbar/u.  At n = 0 the waves stand in
both frames and the low modes decay.  At large n the critical shape becomes a
tip-tab mode (the tabs are fans of radial strips, with no circumferential
stiffness), so the critical structural damping creeps up with n, converged in mesh
and shapes: a property of the model, but far past the Newtonian validity limit
(:func:`newtonian_validity`, k Delta <= 1: n <= 2 at rho_inf/rho_s = 1/6), which every
result states beside the margin over all roots.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl.errors import ComputationError

from .membrane import _strain_only, kelvin_voigt, membrane_build

__all__ = ["FlutterResult", "held_net_roots", "flutter_map", "flutter_along",
           "critical_structural_damping", "critical_damping_along", "DEFAULT_HARMONICS",
           "AxisymmetricModel", "AXISYMMETRIC_HUBS", "axisymmetric_model", "axisymmetric_roots",
           "axisymmetric_wavenumbers", "NewtonianValidity", "newtonian_validity",
           "DEFAULT_SHOCK_DENSITY_RATIO", "n1_beyond_retained"]

#: Harmonics analysed by default (n = 0: :func:`axisymmetric_model`; n = 1 held, its
#: shapes beyond the flight model's: :func:`n1_beyond_retained`).
DEFAULT_HARMONICS = (0, 1, 2, 3, 4, 5)


def _modal(build, shapes=None):
    n = build.poly["M"].shape[-1] // 2
    sel = range(n - 3) if shapes is None else shapes
    keep = [3 + k for k in sel] + [n + 3 + k for k in sel]

    def sub(A):
        return A[np.ix_(keep, keep)]

    P = {k: sub(build.part(k, 0.0)) for k in ("M", "G", "K_cf", "K_strain", "K_aero", "D_aero")}
    return P


def _rotation(n_shapes):
    """J with (J q)_a = b, (J q)_b = -a over the held net's (a_1..a_N, b_1..b_N)."""
    z, e = np.zeros((n_shapes, n_shapes)), np.eye(n_shapes)
    return np.block([[z, e], [-e, z]])


def held_net_roots(build, advance_ratio=math.inf, load_factor=1.0, structural_damping=0.0,
                   shapes=None):
    """Return the held-hub roots of one build over the spin rate (non-rotating frame).

    Parameters
    ----------
    build : MembraneBuild
        A build (:func:`~rotornet_ctrl.dynamics.membrane.membrane_build`) of one harmonic.
    advance_ratio : float or array_like, optional
        u / (Omega R) (dimensionless, > 0); ``inf``: no aerodynamic damping.
    load_factor : float, optional
        Multiplies the dynamic pressure of the aerodynamic perturbation terms
        (1: the equilibrium's; 0: none, the vibration model's held net with the
        static pressure only in the prestress).
    structural_damping : float, optional
        zeta_s >= 0 (dimensionless), default 0: Kelvin-Voigt damping of the net's
        strain energy, acting on the *material* (rotating-frame) rate of the shapes:
        dissipation ``(1/2) eta eps'^T K_strain eps'`` with ``eta = 2 zeta_s / Omega``
        and ``eps' = q' + n Omega J q`` (the material at azimuth psi advances at
        Omega through the fixed multiblade field ``a cos n psi + b sin n psi``:
        ``d/dt + Omega d/dpsi``), so the damping is ``eta K_strain`` and a
        circulatory stiffness ``eta n Omega K_strain J``.  A mode restored by the
        strain stiffness alone at rotating frequency omega has damping ratio
        ``zeta_s omega / Omega`` (stiffness-proportional: zeta_s at 1/rev).
    shapes : sequence of int, optional
        The build's shapes to keep (0-based; all by default): a subset is the
        held net on those shapes alone (:func:`n1_beyond_retained`).

    Returns
    -------
    numpy.ndarray
        Roots s / Omega (..., 4 N) of the real first-order system: Re = growth
        rate over Omega, Im = whirl frequency over Omega in the fixed frame.
    """
    ns = build.poly["M"].shape[-1] // 2 - 3
    if shapes is not None:
        shapes = [int(k) for k in shapes]
        if not shapes or min(shapes) < 0 or max(shapes) >= ns or len(set(shapes)) != len(shapes):
            raise ValueError(f"shapes = {shapes!r}: distinct indices in [0, {ns}) required")
    P = _modal(build, shapes)
    mu = np.asarray(advance_ratio, dtype=float)
    if np.any(~(mu > 0)):
        raise ValueError(f"advance_ratio = {advance_ratio!r} must be > 0 (u / (Omega R))")
    zs = np.asarray(v.check_nonnegative("structural_damping", structural_damping), float)
    qbar = load_factor * build.loading / (2 * math.pi)
    K = P["K_cf"] + P["K_strain"] + qbar * P["K_aero"]
    C = P["G"] + (qbar / mu)[..., None, None] * P["D_aero"]
    if np.any(zs > 0):
        # Omega = 1 (nondimensional); the material rate q' + n J q
        Ks = P["K_strain"]
        d, kc = kelvin_voigt(Ks, build.harmonic * _rotation(Ks.shape[-1] // 2), zs)
        C, K = np.broadcast_arrays(C + d, K + kc)
    n = K.shape[-1]
    shape = C.shape[:-2]
    A = np.zeros(shape + (2 * n, 2 * n))
    A[..., :n, n:] = np.eye(n)
    A[..., n:, :n] = -np.linalg.solve(P["M"], K)
    A[..., n:, n:] = -np.linalg.solve(P["M"], C)
    ev = np.linalg.eigvals(A)
    if not np.all(np.isfinite(ev)):
        raise ComputationError("non-finite root of the held net")
    return ev


# ---------------------------------------------------------------------------
# Where Newtonian flow stops being valid
# ---------------------------------------------------------------------------

#: Density ratio across the normal shock, rho_inf / rho_s, by default: the strong-shock
#: limit (gamma - 1)/(gamma + 1) of a perfect gas with gamma = 1.4 (the package's other
#: shock-layer number, C_p,max = 1.84 of the tip vanes, is the same gas).  Equilibrium
#: air at entry speeds is denser behind the shock (about 1/10 to 1/15), which thins
#: the layer and raises the limit roughly in proportion; 1/6 is the conservative end.
DEFAULT_SHOCK_DENSITY_RATIO = 1.0 / 6.0
#: Lobb's stand-off correlation for spheres, Delta / D = 0.41 rho_inf / rho_s (quoted by
#: Shen & Wen 2018, Chinese J. Aeronautics 31(5) 990-996); at 1/6 it gives
#: Delta / R_n = 0.137, against Billig's 0.143 exp(3.24 / M^2) -> 0.143 for M -> inf
#: (Anderson, Hypersonic and High Temperature Gas Dynamics, Sec 5.4).
LOBB_STANDOFF_COEFFICIENT = 0.41


@dataclasses.dataclass(frozen=True)
class NewtonianValidity:
    """The harmonics and wavenumbers within Newtonian local-inclination theory.

    Newtonian (local-inclination) pressure is the thin-shock-layer limit: it assumes
    the shock layer thin against the body's lengths (NPTEL, Hypersonic
    Aerodynamics, Module 3 Lecture 10: "small shock layer thickness as compared
    with body radius").  For a surface wave of wavenumber k the subsonic layer
    behind the Rotornet's detached shock responds over a depth ~1/k: for
    ``k Delta << 1`` the layer and the shock follow the wave and the pressure is
    the local inclination's (the normal-velocity damping included, the layer's
    impact on the moving surface); for ``k Delta >~ 1`` the perturbation decays
    (as exp(-k y)) before it reaches the shock and the pressure is the
    subsonic layer's, which Newtonian theory does not give (less damping, an
    added-mass-like reaction).  The limit stated is ``k Delta = 1``: harmonic n
    with k = n / R (its circumferential wavelength 2 pi R / n at the tab tips,
    where the high harmonics' critical shapes lie), an n = 0 mode with its
    meridional wavenumber (:func:`axisymmetric_wavenumbers`).  The stand-off:
    Lobb's correlation on the flat face's effective nose radius,
    ``Delta = 2 x 0.41 eps R_eff``, ``R_eff = R / 0.56^2 = 3.19 R``
    (:func:`rotornet_ctrl.aero.heating.disk_effective_nose_radius`: the sphere with
    the flat disk's stagnation-point flow), the same for every coning angle below
    the 33 deg detachment limit (an estimate: the coned net is a shallow blunt
    cone whose face flow the report takes as the disk's).

    Attributes
    ----------
    shock_density_ratio : float
        eps = rho_inf / rho_s (dimensionless).
    standoff_over_R : float
        Delta / R (dimensionless).
    max_wavenumber_R : float
        k R at the limit, R / Delta (dimensionless).
    max_harmonic : int
        Largest circumferential harmonic n with n Delta / R <= 1.
    """

    shock_density_ratio: float
    standoff_over_R: float
    max_wavenumber_R: float
    max_harmonic: int

    def harmonic_valid(self, n):
        """Return True when harmonic n (>= 1) is within the limit (n = 0: per mode)."""
        return int(n) <= self.max_harmonic

    def as_dict(self):
        """Return a JSON-ready dict."""
        return {"shock_density_ratio": self.shock_density_ratio,
                "shock_standoff_over_R": self.standoff_over_R,
                "max_wavenumber_R": self.max_wavenumber_R,
                "max_harmonic": self.max_harmonic,
                "criterion": "k Delta <= 1 (k = n / R for harmonic n; the meridional "
                             "wavenumber of an n = 0 mode); Delta: Lobb's stand-off "
                             "0.82 eps on the flat face's effective nose radius 3.19 R"}


def newtonian_validity(shock_density_ratio=DEFAULT_SHOCK_DENSITY_RATIO):
    """Return the Newtonian validity limit in wavenumber and harmonic (:class:`NewtonianValidity`).

    Parameters
    ----------
    shock_density_ratio : float, optional
        rho_inf / rho_s across the normal shock (dimensionless, in (0, 1)).

    Returns
    -------
    NewtonianValidity

    Examples
    --------
    >>> nv = newtonian_validity()
    >>> round(nv.standoff_over_R, 3), nv.max_harmonic
    (0.436, 2)
    """
    from rotornet_ctrl.aero.heating import disk_effective_nose_radius

    eps = v.check_range("shock_density_ratio", shock_density_ratio, 0.0, 1.0, lo_open=True,
                        hi_open=True)
    delta = 2.0 * LOBB_STANDOFF_COEFFICIENT * eps * disk_effective_nose_radius()
    return NewtonianValidity(shock_density_ratio=float(eps), standoff_over_R=float(delta),
                             max_wavenumber_R=float(1.0 / delta),
                             max_harmonic=int(math.floor(1.0 / delta + 1e-12)))


@dataclasses.dataclass(frozen=True, eq=False)
class FlutterResult:
    """Flutter margins of the net over coning angle, advance ratio and harmonic.

    Attributes
    ----------
    coning_deg : numpy.ndarray
        Hub coning angles (deg), (nc,).
    loading : numpy.ndarray
        Loading parameter B of eq 5 at each coning angle, (nc,).
    advance_ratio : numpy.ndarray
        u / (Omega R), (nm,).
    harmonics : tuple of int
        Harmonics n analysed (0: :func:`axisymmetric_model`; n >= 1 hub held).
    hub_radius_over_R : float
        b/R of the net.
    growth_over_spin : numpy.ndarray
        Largest growth rate over Omega per (coning, advance ratio, harmonic),
        (nc, nm, nh), over every root but the structural zeros; > 0 unstable.
    frequency_over_spin : numpy.ndarray
        Fixed-frame whirl frequency over Omega of that root, same shape.
    valid_growth_over_spin : numpy.ndarray
        The same over the roots within the Newtonian validity limit
        (:class:`NewtonianValidity`); ``-inf`` where the harmonic has none.
    n_shapes : int
        Shapes per harmonic n >= 1.
    pressure_model : str
        "newtonian" (the flutter analysis) or "follower" (no aerodynamic terms).
    structural_damping : float
        zeta_s of the net's structural damping (:func:`held_net_roots`; 0: none).
    hub : str
        The hub at n = 0 ("held" or "free", :data:`AXISYMMETRIC_HUBS`).
    validity : NewtonianValidity or None
        The validity limit applied.
    """

    coning_deg: np.ndarray
    loading: np.ndarray
    advance_ratio: np.ndarray
    harmonics: tuple
    hub_radius_over_R: float
    growth_over_spin: np.ndarray
    frequency_over_spin: np.ndarray
    n_shapes: int
    pressure_model: str
    structural_damping: float = 0.0
    valid_growth_over_spin: np.ndarray = None
    hub: str = "held"
    validity: NewtonianValidity = None

    @property
    def margin(self):
        """Largest growth rate over Omega over the harmonics, (nc, nm) (< 0: stable)."""
        return self.growth_over_spin.max(axis=-1)

    @property
    def critical_harmonic(self):
        """Harmonic of the least stable root, (nc, nm)."""
        return np.asarray(self.harmonics)[np.argmax(self.growth_over_spin, axis=-1)]

    @property
    def valid_margin(self):
        """Largest growth rate over Omega of the roots within Newtonian validity, (nc, nm)."""
        return self.valid_growth_over_spin.max(axis=-1)

    @property
    def valid_critical_harmonic(self):
        """Harmonic of the least stable root within Newtonian validity, (nc, nm)."""
        return np.asarray(self.harmonics)[np.argmax(self.valid_growth_over_spin, axis=-1)]

    def as_dict(self):
        """Return a JSON-ready dict (lists; ``None`` where a harmonic has no valid root)."""
        return {"coning_deg": self.coning_deg.tolist(), "loading_B": self.loading.tolist(),
                "advance_ratio": self.advance_ratio.tolist(), "harmonics": list(self.harmonics),
                "hub_radius_over_R": self.hub_radius_over_R,
                "growth_over_spin": self.growth_over_spin.tolist(),
                "frequency_over_spin": self.frequency_over_spin.tolist(),
                "margin": self.margin.tolist(), "n_shapes": self.n_shapes,
                "pressure_model": self.pressure_model,
                "structural_damping": self.structural_damping,
                "valid_growth_over_spin": _none_inf(self.valid_growth_over_spin),
                "valid_margin": _none_inf(self.valid_margin),
                "valid_critical_harmonic": self.valid_critical_harmonic.tolist(),
                "hub_n0": self.hub,
                "validity": None if self.validity is None else self.validity.as_dict()}


def _none_inf(a):
    a = np.asarray(a, float)
    return np.where(np.isfinite(a), a, None).tolist()


@dataclasses.dataclass(frozen=True)
class _Options:
    """What one harmonic's roots need besides coning, advance ratio and damping."""

    design: object
    n_shapes: int
    pressure_model: str
    n_elements: int
    hub: str
    hub_mass_ratio: float
    hub_inertia_ratio: float
    validity: NewtonianValidity


def _options(design, n_shapes, pressure_model, n_elements, hub, hub_mass_ratio,
             hub_inertia_ratio, shock_density_ratio):
    from .membrane import DEFAULT_N_ELEMENTS

    v.check_choice("pressure_model", pressure_model, ("newtonian", "follower"))
    v.check_choice("hub", hub, AXISYMMETRIC_HUBS)
    ne = DEFAULT_N_ELEMENTS if n_elements is None else n_elements
    return _Options(design, n_shapes, pressure_model, ne, hub, hub_mass_ratio,
                    hub_inertia_ratio, newtonian_validity(shock_density_ratio))


def _check_harmonics(harmonics):
    hs = tuple(int(h) for h in harmonics)
    if not hs or any(h < 0 for h in hs) or any(int(h) != h for h in harmonics):
        raise ValueError(f"harmonics = {harmonics!r}: integers >= 0 required")
    return hs


def _harmonic_growth(coning_deg, n, mu, zeta, opt):
    """Growth, frequency and valid growth over the advance ratios (nm,), and B."""
    from rotornet_ctrl.stability.verdict import neutral_mask

    mu = np.asarray(mu, float)
    zeta = np.broadcast_to(np.asarray(zeta, float), mu.shape)
    if n == 0:
        m = axisymmetric_model(coning_deg, opt.design, hub=opt.hub,
                               hub_mass_ratio=opt.hub_mass_ratio if opt.hub == "free" else None,
                               hub_inertia_ratio=opt.hub_inertia_ratio if opt.hub == "free"
                               else None, pressure_model=opt.pressure_model,
                               n_elements=opt.n_elements)
        g, f, gv = (np.empty(mu.shape) for _ in range(3))
        for j in range(mu.size):
            ev, nz, vec = axisymmetric_roots(m, float(mu[j]), structural_damping=float(zeta[j]),
                                             return_vectors=True)
            live = ~neutral_mask(ev, nz)
            k = axisymmetric_wavenumbers(m, (ev, vec))
            re = np.where(live, ev.real, -np.inf)
            i = int(np.argmax(re))
            g[j], f[j] = ev[i].real, abs(ev[i].imag)
            ok = live & (k <= opt.validity.max_wavenumber_R)
            gv[j] = ev.real[ok].max() if np.any(ok) else -np.inf
        return g, f, gv, m.loading
    b = membrane_build(float(coning_deg), opt.design, n_shapes=opt.n_shapes, harmonic=n,
                       held_only=True, pressure_model=opt.pressure_model,
                       shape_source=opt.pressure_model, n_elements=opt.n_elements)
    # follower builds have no damping part (D_aero = 0): mu then does nothing
    ev = held_net_roots(b, mu, structural_damping=zeta)
    j = np.argmax(ev.real, axis=-1)
    pick = np.take_along_axis(ev, j[..., None], -1)[..., 0]
    g = pick.real
    gv = g if opt.validity.harmonic_valid(n) else np.full(g.shape, -np.inf)
    return g, np.abs(pick.imag), gv, b.loading


def flutter_map(coning_deg, advance_ratio, harmonics=DEFAULT_HARMONICS, design=None, *,
                n_shapes=4, pressure_model="newtonian", n_elements=None, structural_damping=0.0,
                hub="held", hub_mass_ratio=None, hub_inertia_ratio=None,
                shock_density_ratio=DEFAULT_SHOCK_DENSITY_RATIO):
    """Return the net's flutter margins over coning angle and advance ratio.

    Parameters
    ----------
    coning_deg : array_like
        Hub coning angles (deg), each in (0, 45].
    advance_ratio : array_like
        u / (Omega R) values (dimensionless, > 0; ``inf`` allowed: no damping).
    harmonics : sequence of int, optional
        Circumferential harmonics (>= 0; 0 is :func:`axisymmetric_model`'s).
    design : NetDesign, optional
        The net (its hub ratio); the standard net by default.
    n_shapes : int, optional
        Shapes per harmonic n >= 1 (the FE eigenvectors nearest zero).
    pressure_model : {"newtonian", "follower"}, optional
        Newtonian (the flutter analysis) or follower (the vibration model's preload).
    n_elements : int, optional
        FE elements (the membrane model's default).
    structural_damping : float, optional
        zeta_s (dimensionless, default 0): the net's structural damping ratio at
        1/rev (:func:`held_net_roots`, :func:`axisymmetric_roots`).
    hub, hub_mass_ratio, hub_inertia_ratio
        The hub at n = 0 (:func:`axisymmetric_model`; n >= 2 load no rigid hub
        motion, n = 1 is held here and coupled in the flight model).
    shock_density_ratio : float, optional
        rho_inf / rho_s of the validity limit (:func:`newtonian_validity`).

    Returns
    -------
    FlutterResult
    """
    cd = np.atleast_1d(np.asarray(coning_deg, dtype=float))
    if cd.ndim != 1 or np.any(~(cd > 0)) or np.any(cd > 45):
        raise ValueError(f"coning_deg = {coning_deg!r}: values in (0, 45] deg required")
    mu = np.atleast_1d(np.asarray(advance_ratio, dtype=float))
    if mu.ndim != 1 or np.any(~(mu > 0)):
        raise ValueError(f"advance_ratio = {advance_ratio!r}: values > 0 required")
    hs = _check_harmonics(harmonics)
    opt = _options(design, n_shapes, pressure_model, n_elements, hub, hub_mass_ratio,
                   hub_inertia_ratio, shock_density_ratio)
    growth = np.empty((len(cd), len(mu), len(hs)))
    freq = np.empty_like(growth)
    valid = np.empty_like(growth)
    loads = np.empty(len(cd))
    for i, c in enumerate(cd):
        for k, n in enumerate(hs):
            g, f, gv, loads[i] = _harmonic_growth(float(c), n, mu, structural_damping, opt)
            growth[i, :, k], freq[i, :, k], valid[i, :, k] = g, f, gv
    from rotornet_ctrl.net import STANDARD_NET

    bR = (STANDARD_NET if design is None else design).hub_radius_over_R
    return FlutterResult(coning_deg=cd, loading=loads, advance_ratio=mu, harmonics=hs,
                         hub_radius_over_R=float(bR), growth_over_spin=growth,
                         frequency_over_spin=freq, n_shapes=n_shapes,
                         pressure_model=pressure_model,
                         structural_damping=float(structural_damping),
                         valid_growth_over_spin=valid, hub=hub, validity=opt.validity)


def _samples(result, radius, n_points):
    beta = np.degrees(np.asarray(result.beta_b, float))
    idx = np.flatnonzero(beta > 1.0)
    if len(idx) < 2:
        raise ComputationError("the trajectory does not cone (beta_b <= 1 deg throughout)")
    if isinstance(n_points, bool) or not isinstance(n_points, int) or n_points < 2:
        raise ValueError(f"n_points = {n_points!r} must be an integer >= 2")
    pick = idx[np.unique(np.linspace(0, len(idx) - 1, n_points).round().astype(int))]
    mu = np.asarray(result.u, float)[pick] / (np.asarray(result.omega, float)[pick] * radius)
    return pick, beta[pick], mu


def flutter_along(result, radius, harmonics=DEFAULT_HARMONICS, design=None, *,
                  n_points=12, coning_step_deg=2.5, n_shapes=4, structural_damping=0.0,
                  hub="held", hub_mass_ratio=None, hub_inertia_ratio=None,
                  shock_density_ratio=DEFAULT_SHOCK_DENSITY_RATIO, n_elements=None):
    """Return the flutter margin along an entry trajectory (Newtonian).

    At ``n_points`` samples of the coned part of the trajectory (beta_b > 1 deg), the
    margin at the sample's coning angle and advance ratio u / (Omega R): the net
    built on a coning grid of ``coning_step_deg`` and the margin interpolated
    linearly in coning between the two neighbouring grid angles (the advance ratio
    exactly).

    Parameters
    ----------
    result : EntryResult
        Arrays ``t`` (s), ``beta_b`` (rad), ``omega`` (rad/s), ``u`` (m/s).
    radius : float
        Net effective radius R (m).
    harmonics, design, n_shapes, structural_damping, hub, hub_mass_ratio, \
hub_inertia_ratio, shock_density_ratio, n_elements
        As :func:`flutter_map`.
    n_points : int, optional
        Samples (>= 2).
    coning_step_deg : float, optional
        Coning grid step (deg, > 0).

    Returns
    -------
    dict
        ``t_s``, ``coning_deg``, ``advance_ratio``, ``margin`` (growth over Omega,
        < 0 stable, every root), ``critical_harmonic``, ``valid_margin`` and
        ``valid_critical_harmonic`` (the roots within the Newtonian validity limit;
        ``None``: no valid root), lists; ``stable_throughout`` (bool) and
        ``stable_within_validity`` (bool; ``None`` when no harmonic analysed is within
        the limit); ``validity`` (dict).
    """
    from rotornet_ctrl.stability.verdict import verdict

    step = v.check_positive("coning_step_deg", coning_step_deg)
    pick, bt, mu = _samples(result, radius, n_points)
    grid = np.arange(math.floor(bt.min() / step) * step, bt.max() + step, step)
    grid = grid[(grid > 0) & (grid <= 45.0)]
    # the samples' end angles on the grid too, so no sample is extrapolated
    grid = np.unique(np.concatenate([grid, [bt.min(), min(bt.max(), 45.0)]]))
    fm = flutter_map(grid, mu, harmonics, design, n_shapes=n_shapes, n_elements=n_elements,
                     structural_damping=structural_damping, hub=hub,
                     hub_mass_ratio=hub_mass_ratio, hub_inertia_ratio=hub_inertia_ratio,
                     shock_density_ratio=shock_density_ratio)
    margin, vmargin = np.empty(len(pick)), np.empty(len(pick))
    crit, vcrit = np.empty(len(pick), dtype=int), np.empty(len(pick), dtype=int)
    for j in range(len(pick)):
        margin[j] = np.interp(bt[j], grid, fm.growth_over_spin[:, j, :].max(axis=-1))
        gv = fm.valid_growth_over_spin[:, j, :].max(axis=-1)
        vmargin[j] = np.interp(bt[j], grid, gv) if np.all(np.isfinite(gv)) else -np.inf
        k = int(np.clip(np.searchsorted(grid, bt[j]), 0, len(grid) - 1))
        crit[j] = fm.critical_harmonic[k, j]
        vcrit[j] = fm.valid_critical_harmonic[k, j]
    # the verdict from the roots: the least stable root of each sample (the structural
    # zeros were left out per harmonic)
    stable = verdict(margin + 0j).stable
    # no harmonic analysed within the limit: no verdict within it (None), not "stable"
    vstable = bool(np.all(vmargin < 0)) if np.all(np.isfinite(vmargin)) else None
    return {"t_s": np.asarray(result.t, float)[pick].tolist(), "coning_deg": bt.tolist(),
            "advance_ratio": mu.tolist(), "margin": margin.tolist(),
            "critical_harmonic": crit.tolist(), "stable_throughout": stable,
            "valid_margin": _none_inf(vmargin), "valid_critical_harmonic": vcrit.tolist(),
            "stable_within_validity": vstable, "validity": fm.validity.as_dict()}


def critical_structural_damping(coning_deg, advance_ratio, harmonics=DEFAULT_HARMONICS,
                                design=None, *, n_shapes=4, n_elements=None, zeta_max=0.2,
                                tol=1e-5, hub="held", hub_mass_ratio=None,
                                hub_inertia_ratio=None,
                                shock_density_ratio=DEFAULT_SHOCK_DENSITY_RATIO):
    """Return the structural damping ratio the net needs to be flutter-free.

    Per coning angle, advance ratio and harmonic, the least zeta_s
    (:func:`held_net_roots`: stiffness-proportional fibre damping, zeta_s at 1/rev) at
    which no root grows, by bisection (the largest growth falls monotonically with
    zeta_s over the bracket, checked at its ends).  Without aerodynamic damping the
    held net is neutral, so this is the flutter boundary of the Newtonian damping
    against the net's own: for zeta_s below it the harmonic flutters.  At n = 0 it
    is judged on the roots within the Newtonian validity limit (the full FE order
    has radial waves far beyond it, :class:`NewtonianValidity`); for n >= 1 on every
    root of the retained shapes (the lowest radial ones).

    Parameters
    ----------
    coning_deg : array_like
        Hub coning angles (deg), in (0, 45].
    advance_ratio : array_like
        u / (Omega R) (dimensionless, > 0).
    harmonics : sequence of int
        Harmonics n >= 0.
    design, n_shapes, n_elements, hub, hub_mass_ratio, hub_inertia_ratio, \
shock_density_ratio
        As :func:`flutter_map`.
    zeta_max : float
        Upper end of the bracket (dimensionless); a harmonic still unstable there
        raises.
    tol : float
        Bisection tolerance on zeta_s (dimensionless).

    Returns
    -------
    numpy.ndarray
        zeta_s* (nc, nm, nh); 0 where the harmonic is stable without structural damping.
    """
    cd = np.atleast_1d(np.asarray(coning_deg, dtype=float))
    if cd.ndim != 1 or np.any(~(cd > 0)) or np.any(cd > 45):
        raise ValueError(f"coning_deg = {coning_deg!r}: values in (0, 45] deg required")
    mu = np.atleast_1d(np.asarray(advance_ratio, dtype=float))
    if mu.ndim != 1 or np.any(~(mu > 0)) or np.any(~np.isfinite(mu)):
        raise ValueError(f"advance_ratio = {advance_ratio!r}: finite values > 0 required")
    hs = _check_harmonics(harmonics)
    zmax = v.check_positive("zeta_max", zeta_max)
    tol = v.check_positive("tol", tol)
    opt = _options(design, n_shapes, "newtonian", n_elements, hub, hub_mass_ratio,
                   hub_inertia_ratio, shock_density_ratio)
    out = np.zeros((len(cd), len(mu), len(hs)))
    for i, c in enumerate(cd):
        for k, n in enumerate(hs):

            def growth(z, c=c, n=n):
                g, _, gv, _ = _harmonic_growth(float(c), n, mu, z, opt)
                return gv if n == 0 else g

            g0 = growth(np.zeros_like(mu))
            if not np.any(g0 > 0):
                continue
            if np.any(growth(np.full_like(mu, zmax)) > 0):
                raise ComputationError(f"harmonic {n} at {c} deg still flutters with "
                                       f"zeta_s = {zmax}: raise zeta_max")
            lo, hi = np.zeros_like(mu), np.full_like(mu, zmax)
            while np.any(hi - lo > tol):
                mid = 0.5 * (lo + hi)
                unstable = growth(mid) > 0
                lo = np.where(unstable, mid, lo)
                hi = np.where(unstable, hi, mid)
            out[i, :, k] = np.where(g0 > 0, hi, 0.0)
    return out


def critical_damping_along(result, radius, harmonics=DEFAULT_HARMONICS, design=None, *,
                           n_points=10, n_shapes=4, hub="held", hub_mass_ratio=None,
                           hub_inertia_ratio=None,
                           shock_density_ratio=DEFAULT_SHOCK_DENSITY_RATIO, n_elements=None):
    """Return the structural damping the net needs along an entry trajectory.

    At ``n_points`` samples of the coned part (beta_b > 1 deg, as
    :func:`flutter_along`), :func:`critical_structural_damping` at the sample's own
    coning angle and advance ratio u / (Omega R).

    Parameters
    ----------
    result : EntryResult
        Arrays ``t`` (s), ``beta_b`` (rad), ``omega`` (rad/s), ``u`` (m/s).
    radius : float
        Net effective radius R (m).
    harmonics, design, n_points, n_shapes, hub, hub_mass_ratio, hub_inertia_ratio, \
shock_density_ratio, n_elements
        As :func:`flutter_along`.

    Returns
    -------
    dict
        ``t_s``, ``coning_deg``, ``advance_ratio``, ``critical_structural_damping``
        (zeta_s*, dimensionless, the largest over the harmonics analysed),
        ``critical_harmonic``, ``valid_critical_structural_damping`` and
        ``valid_critical_harmonic`` (over the harmonics within the Newtonian validity
        limit; n = 0 always, judged per mode), lists;
        ``max_critical_structural_damping`` and
        ``max_valid_critical_structural_damping`` (floats).
    """
    pick, bt, mu = _samples(result, radius, n_points)
    bt = np.minimum(bt, 45.0)
    hs = _check_harmonics(harmonics)
    nv = newtonian_validity(shock_density_ratio)
    ok = np.array([n == 0 or nv.harmonic_valid(n) for n in hs])
    z, zv = np.empty(len(pick)), np.zeros(len(pick))
    crit, vcrit = np.empty(len(pick), dtype=int), np.empty(len(pick), dtype=int)
    for j in range(len(pick)):
        zz = critical_structural_damping([bt[j]], [mu[j]], hs, design, n_shapes=n_shapes,
                                         n_elements=n_elements, hub=hub,
                                         hub_mass_ratio=hub_mass_ratio,
                                         hub_inertia_ratio=hub_inertia_ratio,
                                         shock_density_ratio=shock_density_ratio)[0, 0]
        z[j] = zz.max()
        crit[j] = hs[int(np.argmax(zz))]
        if np.any(ok):
            zo = np.where(ok, zz, -1.0)
            zv[j] = zo.max()
            vcrit[j] = hs[int(np.argmax(zo))]
        else:
            vcrit[j] = -1
    return {"t_s": np.asarray(result.t, float)[pick].tolist(), "coning_deg": bt.tolist(),
            "advance_ratio": mu.tolist(), "critical_structural_damping": z.tolist(),
            "critical_harmonic": crit.tolist(),
            "max_critical_structural_damping": float(z.max()),
            "valid_critical_structural_damping": zv.tolist(),
            "valid_critical_harmonic": vcrit.tolist(),
            "max_valid_critical_structural_damping": float(zv.max()),
            "validity": nv.as_dict()}


def n1_beyond_retained(coning_deg, advance_ratio, design=None, *, retained=None, extra=None,
                       n_elements=None, structural_damping=0.0):
    """Return the held net's n = 1 roots on the shapes beyond the flight model's retained set.

    The flight model (:mod:`rotornet_ctrl.dynamics.membrane`) keeps the first
    ``retained`` n = 1 shapes coupled with payload and hub; the next ``extra`` shapes
    of the same Ritz sequence (the FE eigenvectors nearest zero, mass-orthonormal)
    are analysed here on their own with the hub held (their hub reactions, and
    their coupling to the retained shapes, are the truncation's), Newtonian
    stiffness and damping.

    Parameters
    ----------
    coning_deg : array_like
        Hub coning angles (deg), in (0, 45].
    advance_ratio : array_like
        u / (Omega R) (dimensionless, > 0).
    design : NetDesign, optional
        The net; the standard net by default.
    retained : int, optional
        Shapes the flight model keeps (its default, ``membrane.DEFAULT_N_SHAPES``).
    extra : int, optional
        Shapes beyond them (default: as many as retained).
    n_elements : int, optional
        FE elements (the membrane model's default).
    structural_damping : float, optional
        zeta_s (:func:`held_net_roots`).

    Returns
    -------
    dict
        ``coning_deg``, ``advance_ratio``, ``growth_over_spin`` (nc, nm) of the least
        stable root, ``frequency_over_spin`` (fixed frame), ``shape_frequencies_per_rev``
        (nc, extra: rotating frame, of the shapes beyond), ``retained``, ``extra``,
        ``stable`` (bool).
    """
    from .membrane import DEFAULT_N_ELEMENTS, DEFAULT_N_SHAPES

    cd = np.atleast_1d(np.asarray(coning_deg, dtype=float))
    if cd.ndim != 1 or np.any(~(cd > 0)) or np.any(cd > 45):
        raise ValueError(f"coning_deg = {coning_deg!r}: values in (0, 45] deg required")
    mu = np.atleast_1d(np.asarray(advance_ratio, dtype=float))
    if mu.ndim != 1 or np.any(~(mu > 0)):
        raise ValueError(f"advance_ratio = {advance_ratio!r}: values > 0 required")
    nr = DEFAULT_N_SHAPES if retained is None else retained
    ne_ = nr if extra is None else extra
    for name, val in (("retained", nr), ("extra", ne_)):
        v.check_int_at_least(name, val, 1)
    ne = DEFAULT_N_ELEMENTS if n_elements is None else n_elements
    g = np.empty((len(cd), len(mu)))
    f = np.empty_like(g)
    sf = []
    for i, c in enumerate(cd):
        b = membrane_build(float(c), design, n_shapes=nr + ne_, harmonic=1, held_only=True,
                           pressure_model="newtonian", shape_source="newtonian", n_elements=ne)
        ev = held_net_roots(b, mu, structural_damping=structural_damping,
                            shapes=range(nr, nr + ne_))
        j = np.argmax(ev.real, axis=-1)
        pick = np.take_along_axis(ev, j[..., None], -1)[..., 0]
        g[i], f[i] = pick.real, np.abs(pick.imag)
        sf.append(b.shape_frequencies_per_rev[2 * nr:2 * (nr + ne_)].tolist())
    return {"coning_deg": cd.tolist(), "advance_ratio": mu.tolist(),
            "growth_over_spin": g.tolist(), "frequency_over_spin": f.tolist(),
            "shape_frequencies_per_rev": sf, "retained": int(nr), "extra": int(ne_),
            "stable": bool(np.all(g < 0))}


# ---------------------------------------------------------------------------
# n = 0: the axisymmetric (breathing / collective flapping) modes, full FE order
# ---------------------------------------------------------------------------

#: Hub conditions of the n = 0 analysis.  "held": the hub ring clamped (the
#: vibration model's boundary).  "free": the hub ring rigid and free to translate
#: along the axis (carrying the payload, which the bearing ties to it axially) and
#: to turn about it (its own polar inertia; the payload does not turn, CR-247
#: Section IX's bearing).  These are the only hub freedoms an axisymmetric net
#: motion can load: a rigid ring has no other n = 0 motion, its radial breathing
#: is held (a rigid ring).
AXISYMMETRIC_HUBS = ("held", "free")


@dataclasses.dataclass(frozen=True, eq=False)
class AxisymmetricModel:
    """The coned net's n = 0 motion with the hub held or free (nondimensional).

    Units as :mod:`rotornet_ctrl.vibration.fem` (R_ref = Omega = rho_e a_f = 1); the
    roots over Omega do not depend on them.  Coordinates: the FE nodal fields of
    the net (radial U, tangential V, axial W), physical (``u_theta = V``: no phase
    convention is needed at n = 0 with damping), and for ``hub = "free"`` the hub's
    axial velocity and spin-rate perturbation (its position and angle are ignorable
    and left out; the net's fields are relative to them).

    Attributes
    ----------
    coning_deg, loading : float
        Hub coning angle (deg) and eq (5)'s B of the equilibrium.
    hub : str
        "held" or "free" (:data:`AXISYMMETRIC_HUBS`).
    M, G, K_struct, K_pressure, K_strain, D_unit : numpy.ndarray
        Mass, gyroscopic (Coriolis, skew), structural stiffness (prestress,
        fibre extension, centrifugal), the pressure's stiffness (follower part
        and, Newtonian, the cos^2 magnitude change), the strain-only stiffness
        (the Kelvin-Voigt damping's, relative to the hub's rigid motion) and the
        Newtonian damping at advance ratio u / (Omega R) = 1 (net, tabs and, hub
        free, the hub cap's drag change).
    rel : numpy.ndarray
        Indices of the coordinates whose positions are states (all but the free
        hub's ignorable axial position and spin angle, whose rates stay).
    dof : numpy.ndarray
        FE degree of freedom (``3 node + field``, field 0 U, 1 V, 2 W) of each of
        the ``rel`` coordinates (relative to the hub's rigid motion when free).
    node_slope, node_arc : numpy.ndarray
        Meridian slope beta (rad) and arc length from the hub ring (over R) at the
        FE nodes.
    pressure_model : str
        "newtonian" or "follower" (no magnitude change, no damping).
    n_elements : int
        FE elements along the net.
    net_axial_force : float
        Newtonian axial force of net and tabs (FE units): its ratio to the
        equilibrium's dynamic pressure and pi R^2 is the net's C_D.
    qbar : float
        The equilibrium's dynamic pressure (FE units).
    hub_mass_ratio, hub_inertia_ratio : float
        Free hub: axial mass over m_R and polar inertia over m_R R^2 (0 held).
    """

    coning_deg: float
    loading: float
    hub: str
    M: np.ndarray
    G: np.ndarray
    K_struct: np.ndarray
    K_pressure: np.ndarray
    K_strain: np.ndarray
    D_unit: np.ndarray
    rel: np.ndarray
    dof: np.ndarray
    node_slope: np.ndarray
    node_arc: np.ndarray
    pressure_model: str
    n_elements: int
    net_axial_force: float
    qbar: float
    hub_mass_ratio: float = 0.0
    hub_inertia_ratio: float = 0.0

    @property
    def harmonic(self):
        """Circumferential harmonic (0)."""
        return 0


def _damping_matrix(regions, mesh, u):
    """Newtonian damping of the normal velocity, whole ring, FE units (n = 0).

    Newtonian pressure ``p = rho (V_n)^2`` with the relative normal velocity
    ``V_n = (u e_z - x') . n``: its change ``dp = -(2 p / (u cos beta)) (x' . n)``
    (``cos beta = n . e_z``) acts along the normal on the area ``|N| dxi dtheta``,
    ``N = x_xi x x_theta = r (-g_z e_r + g_r e_z)``.  The spin's own velocity
    ``Omega e_z x x`` is tangent to every axisymmetric surface, so at n = 0 it adds
    no normal velocity: the rotating-frame rate is the whole of it.
    """
    from rotornet_ctrl.vibration import fem

    nn = len(mesh.xi)
    D = np.zeros((3 * nn, 3 * nn))
    gx, gw = np.polynomial.legendre.leggauss(5)
    N, _ = fem._shape(gx)
    force = 0.0
    for k, nodes, a, b in mesh.elements:
        jac = 0.5 * (b - a)
        xg = 0.5 * (a + b) + jac * gx
        c = regions[k].coeffs(xg)
        w = gw * jac
        r, gr, gz, p = c["r"], c["g_r"], c["g_z"], c["pressure"]
        gn = np.sqrt(gr * gr + gz * gz)
        cosb = gr / gn
        op = np.zeros((len(xg), 9))
        op[:, 0::3] = (-r * gz)[:, None] * N      # N . (U e_r): -r g_z U
        op[:, 2::3] = (r * gr)[:, None] * N       # N . (W e_z):  r g_r W
        coef = w * 2.0 * p / (u * cosb * r * gn)
        idx = (3 * nodes[:, None] + np.arange(3)[None, :]).ravel()
        D[np.ix_(idx, idx)] += op.T @ (op * coef[:, None])
        force += float(np.sum(w * p * r * gr))
    return D, force


@functools.lru_cache(maxsize=64)
def _axisymmetric_cached(design, coning_deg, hub, hub_mass_ratio, hub_inertia_ratio,
                         pressure_model, n_elements, modulus_over_stress):
    from rotornet_ctrl.vibration import fem
    from rotornet_ctrl.vibration import modes as vm

    rr = design.effective_radius_over_Rref()
    newton = pressure_model == "newtonian"
    if coning_deg > 0:
        sol = vm._coned_solution(design, beta=math.radians(coning_deg))
        regions = vm._coned_regions(sol, n_elements, modulus_over_stress, newton)
        B, cap_cd = sol.loading, sol.hub_cap_drag_coefficient
        p0 = 2.0 * B * design.total_mass() / rr
    else:
        regions = vm._flat_regions(design, n_elements, modulus_over_stress)
        B, cap_cd, p0 = 0.0, 2.0 * design.hub_radius_over_R ** 2, 0.0
    mesh = fem.build_mesh(regions)
    if vm._lumped(design, mesh):
        raise ValueError("design: point tip masses (tab_radius_increase = 0 with tip mass) are "
                         "not in the n = 0 model; allowed: a net with tabs or without tips")
    clamp = hub == "held"
    full = fem.assemble(regions, mesh, 0, 1.0, clamp=clamp)
    # without pressure: spinning (structure + centrifugal) and at rest (strain only)
    bare = [dataclasses.replace(r, coeffs=_strain_only(r.coeffs)) for r in regions]
    kst = fem.assemble(bare, mesh, 0, 1.0, clamp=clamp).K
    ks = fem.assemble(bare, mesh, 0, 0.0, clamp=clamp).K
    # physical coordinates at n = 0: the FE's u_theta = i V turns its real symmetric
    # Coriolis matrix H (coefficient of lambda) into the skew G of s (U rows: -H, V rows: +H)
    free = full.free
    field = free % 3
    sign = np.where(field == 1, 1.0, -1.0)
    G = sign[:, None] * full.H * (field[:, None] != field[None, :])
    if np.abs(full.H[(field[:, None] == field[None, :])]).max(initial=0.0) > 0:
        raise ComputationError("n = 0 Coriolis matrix couples a field with itself")
    uw = field != 1
    for A in (full.K, kst, ks, full.M):
        if np.abs(A[np.ix_(uw, ~uw)]).max(initial=0.0) > 1e-12 * np.abs(A).max():
            raise ComputationError("n = 0 stiffness or mass couples (U, W) with V")
    u_unit = rr                                  # u / (Omega R) = 1 in FE units
    D3, force = _damping_matrix(regions, mesh, u_unit)
    D = D3[np.ix_(free, free)] if newton else np.zeros_like(full.M)
    M, K_struct, K_p, K_s = full.M, kst, full.K - kst, ks
    mh = ih = 0.0
    if hub == "free":
        # the hub ring: U_0 held (rigid ring), V_0 = b phi, W_0 = zeta; the net's fields
        # relative to the hub's rigid rotation and translation (V = v + r phi, W = w + zeta)
        keep = free != 0
        r_node = mesh.r[free // 3]
        cols = np.flatnonzero(keep & (free != 1) & (free != 2))
        n_rel = len(cols)
        T = np.zeros((len(free), n_rel + 2))
        T[cols, np.arange(n_rel)] = 1.0
        T[field == 1, n_rel] = r_node[field == 1]            # phi: rigid rotation
        T[field == 2, n_rel + 1] = 1.0                       # zeta: rigid axial translation
        M, G, K_struct, K_p, K_s, D = (T.T @ A @ T for A in (M, G, K_struct, K_p, K_s, D))
        iphi, izeta = n_rel, n_rel + 1
        # rigid rotation and translation cost no energy and change no load: each column
        # is zero but for the rotation's own diagonal, the work of the ring's static
        # radial reaction on the exact rotation's second-order radial displacement
        # (-b phi^2 / 2), which the rigid hub ring's hoop force returns.  The columns
        # are checked (1e-6 of the largest entry: the rotation's nodal interpolant r_i
        # is not exactly rigid, and the fibre extension (E/s = 250) sees its
        # interpolation error) and then set to zero.  The rows stay: the drag change
        # of a deformed net pushes the hub (the zeta row of the pressure part).
        Ktot = K_struct + K_p
        scale = np.abs(Ktot).max()
        for j in (iphi, izeta):
            col = Ktot[:, j].copy()
            if j == iphi:
                col[iphi] = 0.0
            if np.abs(col).max() > 1e-6 * scale:
                raise ComputationError("the hub's rigid n = 0 motion is not a zero-energy mode "
                                       f"of the net (residual {np.abs(col).max() / scale:.2g})")
        for A in (K_struct, K_p):
            A[:, [iphi, izeta]] = 0.0
        # Kelvin-Voigt damping on the strain rate relative to the hub's rigid motion
        K_s[:, [iphi, izeta]] = 0.0
        K_s[[iphi, izeta], :] = 0.0
        mtot = design.total_mass()
        mh, ih = float(hub_mass_ratio), float(hub_inertia_ratio)
        M[izeta, izeta] += mh * mtot
        M[iphi, iphi] += ih * mtot * rr * rr
        if newton:
            # the flat hub cap (C_p = 2 on pi b^2): drag 2 qbar pi b^2 (1 - zeta'/u)^2
            qbar = p0 / (4.0 * math.pi)
            D[izeta, izeta] += 2.0 * qbar * math.pi * rr * rr * cap_cd / u_unit
        # the positions phi and zeta are ignorable (no force depends on them): the
        # first-order state keeps their rates only (:func:`axisymmetric_roots`)
        rel = np.setdiff1d(np.arange(M.shape[0]), [iphi, izeta])
        dof = free[cols]
    else:
        rel = np.arange(M.shape[0])
        dof = free
    # the reference meridian at the nodes: slope and arc length (for a mode's wavenumber)
    slope = np.empty(len(mesh.xi))
    for k, reg in enumerate(regions):
        sel = mesh.region_of_node == k
        c = reg.coeffs(mesh.xi[sel])
        slope[sel] = np.arctan2(c["g_z"], c["g_r"])
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(mesh.r), np.diff(mesh.z)))]) / rr
    return AxisymmetricModel(coning_deg=float(coning_deg), loading=float(B), hub=hub, M=M, G=G,
                             K_struct=K_struct, K_pressure=K_p, K_strain=K_s, D_unit=D,
                             rel=rel, dof=dof, node_slope=slope, node_arc=arc,
                             pressure_model=pressure_model,
                             n_elements=n_elements, net_axial_force=force,
                             qbar=p0 / (4.0 * math.pi), hub_mass_ratio=mh,
                             hub_inertia_ratio=ih)


def axisymmetric_model(coning_deg, design=None, *, hub="held", hub_mass_ratio=None,
                       hub_inertia_ratio=None, pressure_model="newtonian", n_elements=None,
                       modulus_over_stress=None):
    """Build the coned net's n = 0 model (cached; nondimensional, see :class:`AxisymmetricModel`).

    The vibration FE model at harmonic 0 (prestress, spin, Coriolis, fibre
    extension; quadratic elements, the full mesh, no modal reduction) with the
    Newtonian pressure on the perturbed membrane: the follower part and the cos^2
    magnitude change of eq 4 as stiffness, the normal-velocity term as damping
    (:func:`_damping_matrix`).

    Parameters
    ----------
    coning_deg : float
        Hub coning angle (deg), in [0, 45].
    design : NetDesign, optional
        The net (its b/R); the standard net by default.
    hub : {"held", "free"}, optional
        :data:`AXISYMMETRIC_HUBS`.
    hub_mass_ratio : float, optional
        ``hub = "free"``: the mass moving axially with the hub ring (payload, hub and
        the net inside the ring) over the net mass m_R (dimensionless, >= 0; required).
    hub_inertia_ratio : float, optional
        ``hub = "free"``: polar inertia turning with the hub ring (the hub's own and
        the inboard net's) over m_R R^2 (dimensionless, >= 0; required).
    pressure_model : {"newtonian", "follower"}, optional
        "follower": the vibration model's preload (no magnitude change, no damping).
    n_elements : int, optional
        FE elements along the net (>= 4); the membrane model's default.
    modulus_over_stress : float, optional
        Fibre modulus over s_ref (> 1); the vibration model's default.

    Returns
    -------
    AxisymmetricModel
    """
    from rotornet_ctrl.net import STANDARD_NET, NetDesign
    from rotornet_ctrl.vibration.modes import DEFAULT_MODULUS_OVER_STRESS

    from .membrane import DEFAULT_N_ELEMENTS, PRESSURE_MODELS

    design = STANDARD_NET if design is None else design
    if not isinstance(design, NetDesign):
        raise ValueError(f"design = {design!r} must be a NetDesign")
    cd = v.check_range("coning_deg", coning_deg, 0.0, 45.0, "deg")
    v.check_choice("hub", hub, AXISYMMETRIC_HUBS)
    v.check_choice("pressure_model", pressure_model, PRESSURE_MODELS)
    ne = DEFAULT_N_ELEMENTS if n_elements is None else n_elements
    v.check_int_at_least("n_elements", ne, 4)
    ratio = DEFAULT_MODULUS_OVER_STRESS if modulus_over_stress is None else \
        v.check_range("modulus_over_stress", modulus_over_stress, 1.0, math.inf, lo_open=True)
    if hub == "free":
        if hub_mass_ratio is None or hub_inertia_ratio is None:
            raise ValueError("hub = 'free' needs hub_mass_ratio and hub_inertia_ratio "
                             f"(got {hub_mass_ratio!r}, {hub_inertia_ratio!r})")
        mh = v.check_nonnegative("hub_mass_ratio", hub_mass_ratio)
        ih = v.check_nonnegative("hub_inertia_ratio", hub_inertia_ratio)
    else:
        mh = ih = 0.0
    return _axisymmetric_cached(design, float(cd), hub, float(mh), float(ih), pressure_model,
                                int(ne), float(ratio))


def axisymmetric_roots(model, advance_ratio=math.inf, load_factor=1.0, structural_damping=0.0,
                       return_vectors=False):
    """Return the n = 0 roots s / Omega and the number of structural zeros among them.

    Parameters
    ----------
    model : AxisymmetricModel
        From :func:`axisymmetric_model`.
    advance_ratio : float or array_like
        u / (Omega R) (dimensionless, > 0); ``inf``: no aerodynamic damping.
    load_factor : float, optional
        Multiplies the pressure's perturbation terms (stiffness and damping; 0: the
        static pressure only in the prestress).
    structural_damping : float, optional
        zeta_s >= 0 (dimensionless): Kelvin-Voigt damping ``2 zeta_s / Omega``
        times the strain stiffness (at n = 0 the material rate is the
        rotating-frame rate: no circulatory term), on the motion relative to the
        hub.
    return_vectors : bool, optional
        Also return the right eigenvectors (scalar advance ratio and damping only).

    Returns
    -------
    (numpy.ndarray, int) or (numpy.ndarray, int, numpy.ndarray)
        Roots (..., n_states), Re = growth rate over Omega, Im = frequency over Omega
        (at n = 0 the same in both frames); and the structural zeros: a free hub's
        spin-rate change (no torque on an axisymmetric net in Newtonian flow: the
        angular momentum is conserved) and, without damping, its axial speed change;
        with ``return_vectors`` the eigenvectors (n_states, n_states) too, over
        (positions of ``model.rel``, rates of every coordinate).
    """
    mu = np.asarray(advance_ratio, dtype=float)
    if np.any(~(mu > 0)):
        raise ValueError(f"advance_ratio = {advance_ratio!r} must be > 0 (u / (Omega R))")
    zs = np.asarray(v.check_nonnegative("structural_damping", structural_damping), float)
    lf = float(load_factor)
    m = model
    K = m.K_struct + lf * m.K_pressure
    C = m.G + (lf / mu)[..., None, None] * m.D_unit + kelvin_voigt(m.K_strain, None, zs)[0]
    C = np.broadcast_to(C, np.broadcast_shapes(C.shape, K.shape))
    n = K.shape[-1]
    rel = m.rel
    nr = len(rel)
    Minv = np.linalg.inv(m.M)
    shape = C.shape[:-2]
    A = np.zeros(shape + (nr + n, nr + n))
    A[..., np.arange(nr), nr + rel] = 1.0
    A[..., nr:, :nr] = -(Minv @ K)[:, rel]
    A[..., nr:, nr:] = -Minv @ C
    if return_vectors:
        if A.ndim != 2:
            raise ValueError("return_vectors needs a scalar advance_ratio and structural_damping")
        ev, vec = np.linalg.eig(A)
    else:
        ev = np.linalg.eigvals(A)
    if not np.all(np.isfinite(ev)):
        raise ComputationError("non-finite root of the n = 0 net")
    n_zero = 0
    if m.hub == "free":
        no_damping = (not np.any(m.D_unit)) or lf == 0.0 or np.all(np.isinf(mu))
        n_zero = 1 + int(no_damping)
    return (ev, n_zero, vec) if return_vectors else (ev, n_zero)


def axisymmetric_wavenumbers(model, roots_and_vectors):
    """Return each n = 0 mode's meridional wavenumber k R (dimensionless).

    The normal displacement ``u_n = -sin(beta) U + cos(beta) W`` of the mode's
    position part (relative to the hub) along the meridian, in the phase of its
    largest value: with z sign changes over the meridian length L (net and tabs,
    hub ring to tab tip), ``k = (z + 1/2) pi / L`` (a clamped-free string's
    (z + 1)-th mode).  A mode with no normal motion gets the wavenumber of its
    tangential field the same way.

    Parameters
    ----------
    model : AxisymmetricModel
    roots_and_vectors : (numpy.ndarray, numpy.ndarray)
        Roots (m,) and right eigenvectors (n_states, m) of the first-order system
        of :func:`axisymmetric_roots` (``return_vectors=True``).

    Returns
    -------
    numpy.ndarray
        k R per root (m,).
    """
    _, vecs = roots_and_vectors
    nr = len(model.rel)
    pos = vecs[:nr, :]
    node = model.dof // 3
    field = model.dof % 3
    nn = len(model.node_arc)
    L = float(model.node_arc[-1])
    out = np.empty(vecs.shape[1])
    for j in range(vecs.shape[1]):
        x = pos[:, j]
        ph = x[np.argmax(np.abs(x))]
        x = (x / ph).real if abs(ph) > 0 else x.real
        U, V, W = (np.zeros(nn) for _ in range(3))
        U[node[field == 0]] = x[field == 0]
        V[node[field == 1]] = x[field == 1]
        W[node[field == 2]] = x[field == 2]
        b = model.node_slope
        un = -np.sin(b) * U + np.cos(b) * W
        f = un if np.abs(un).max() >= 1e-3 * np.abs(x).max() else V
        f = f[1:]                                   # the ring node: held or the hub's
        big = np.abs(f).max()
        sig = f[np.abs(f) > 1e-3 * big]
        z = int(np.count_nonzero(np.diff(np.sign(sig)) != 0))
        out[j] = (z + 0.5) * math.pi / L
    return out
