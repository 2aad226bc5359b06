"""Stability analyses of the 8-DOF Rotornet model (CR-247 Section IX, Fig 37).

Built on :mod:`rotornet_ctrl.dynamics` (the linear gyroscopic model: per plane the
payload's lateral translation, the payload's pitch, the hub's tilt relative to the
payload and the net's tilt relative to the hub; two planes coupled by the spin).

* :func:`analyse` - every mode of one flight condition, named by its shape.
* :func:`gain_locus`, :func:`parameter_sweep`, :func:`campbell_sweep` - root loci.
* :func:`divergence_boundaries` - the Fig 37 boundary in the plane of coning
  angle and cg height, one curve per hub radius, with the static estimate.
* :func:`mode_sweep` - one named mode (the spiral) against a parameter.

Mode names (by shape, not by list position; see :func:`name_modes`)
-------------------------------------------------------------------
``lateral position (neutral)``
    the exact zero root of the free lateral position (no force depends on it).
``path (artefact, u fixed)``
    the real root near ``-N g / u`` that appears because the flight speed is held
    fixed in the linear model: a direction-of-flight relaxation, not a mode of the
    vehicle; named, never hidden, and left out of stability measures.
``spiral``
    the slow backward whirl of the whole vehicle (mostly lateral translation with
    attitude, small relative motion of net and payload) - CR-247's "mild spiral
    instability".
``nutation``, ``precession``
    the payload-attitude whirls (with the net's tilt relative to the hub, its
    regressive flap, taking 10-40 % of their energy; with rigid net tilt the
    precession's net share rises to 0.6-0.85 at 25-30 deg coning: the net
    precessing on the hub), forward and backward; the model has two roots per
    complex coordinate, so the net's regressive flap is not a separate root.  As
    the cg moves aft, the nutation slows and takes on translation (rigid tilt,
    25 deg: 7.8 rad/s at h = 0, 2.2 rad/s and 94 % translation at 0.5 m).
``divergence (growing)``, ``divergence (decaying)``
    two slow roots once they have coalesced (equal frequency within 5 % of their
    modulus, real parts of opposite sign and nearly equal size): the violent
    divergence of CR-247 Fig 37.  With flap-only net tilt the nutation and the
    precession coalesce at a forward whirl (~0.085 /rev at 25 deg), the root left
    is named spiral; with rigid net tilt the spiral and the nutation coalesce near
    zero frequency (a static divergence, below 1 % of the spin), and the root left,
    carrying the net's tilt, is named precession (rule in :func:`name_modes`).
``net flapping progressive``
    net tilt relative to the hub, forward whirl (the ``(1 + nu)`` flap whirl,
    ~2 cycles/rev in the non-rotating frame).
``hub tilt forward``, ``hub tilt backward``
    hub tilt relative to the payload on its spring.
"""

import dataclasses
import math

import numpy as np
from scipy.optimize import linear_sum_assignment

from rotornet_ctrl import dynamics
from rotornet_ctrl._validate import check_finite, check_positive
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.stability import boundary as _bd
from rotornet_ctrl.stability import loci as _loci
from rotornet_ctrl.stability import modes as _modes

__all__ = [
    "MODE_NAMES",
    "NEUTRAL",
    "PATH",
    "RotornetModes",
    "DivergenceCurve",
    "DivergenceBoundaries",
    "ModeSweep",
    "coordinate_families",
    "name_modes",
    "analyse",
    "complex_matrix",
    "gain_locus",
    "parameter_sweep",
    "campbell_sweep",
    "whirl_growth",
    "static_divergence_cg_height",
    "divergence_boundaries",
    "rebalanced",
    "conditions_along",
    "path_root",
    "vehicle_kwargs",
    "complex_families",
    "SWEEP_PARAMETERS",
    "DIVERGENCE_GROWTH_THRESHOLD",
    "NOT_MODES",
    "mode_sweep",
]

NEUTRAL = "lateral position (neutral)"
PATH = "path (artefact, u fixed)"
MODE_NAMES = (
    NEUTRAL,
    PATH,
    "spiral",
    "nutation",
    "precession",
    "divergence (growing)",
    "divergence (decaying)",
    "net flapping progressive",
    "hub tilt forward",
    "hub tilt backward",
)
#: Roots that are not modes of the vehicle; left out of stability measures.
NOT_MODES = (NEUTRAL, PATH)


@dataclasses.dataclass(frozen=True)
class RotornetModes:
    """All modes of one flight condition.

    Attributes
    ----------
    condition : rotornet_ctrl.dynamics.FlightCondition
        The flight condition (scalar fields).
    eigenvalues : numpy.ndarray, shape (16,), complex
        Roots of the real 16-state form (1/s), sorted.
    eigenvalues_complex_form : numpy.ndarray, shape (8,), complex
        Roots of the complex 8-state form (1/s); ``Im > 0`` whirls with the spin.
    modes : tuple of Mode
        One per complex-form root, named by shape.
    spin_rate : float
        Spin rate (rad/s).
    forms_agree : float
        Largest distance (1/s) between the real-form roots and the complex-form
        roots with their conjugates (a consistency check, ~1e-12 relative).
    """

    condition: object
    eigenvalues: np.ndarray
    eigenvalues_complex_form: np.ndarray
    modes: tuple
    spin_rate: float
    forms_agree: float

    def mode(self, name):
        """Return the mode called ``name``."""
        for m in self.modes:
            if m.name == name:
                return m
        raise ValueError(f"mode = {name!r} is not one of {', '.join(m.name for m in self.modes)}")

    @property
    def vehicle_modes(self):
        """The modes that are modes of the vehicle (not the neutral/path roots)."""
        return tuple(m for m in self.modes if m.name not in NOT_MODES)

    @property
    def unstable(self):
        """Vehicle modes with a positive growth rate."""
        return tuple(m for m in self.vehicle_modes if m.growth_rate_per_s > 0)

    def plot(self, ax=None, **kwargs):
        """The roots in the root plane, one marker per named mode.

        A thin call into :mod:`rotornet_ctrl.plots` (matplotlib is imported only
        now); ``ax`` and ``kwargs`` go to plot_modes.  Returns the figure.
        """
        from rotornet_ctrl.plots import stability as _plots

        return _plots.plot_modes(self, ax=ax, **kwargs)


@dataclasses.dataclass(frozen=True)
class DivergenceCurve:
    """One Fig 37 curve: critical cg height against coning angle at one hub radius.

    Attributes
    ----------
    hub_radius_over_R : float
        Hub radius b/R.
    coning_deg : numpy.ndarray
        Coning angles (deg) at which a critical cg height was found.
    cg_height_over_R : numpy.ndarray
        Critical cg height above the hub plane h/R (unstable above), within
        ``cg_tol_over_R`` of the indicator's zero.
    static_coning_deg, static_cg_height_over_R : numpy.ndarray
        Our static estimate from the model's stiffness (column load against the
        net's hub stiffness, :func:`static_divergence_cg_height`) (deg, h/R).
    formula_coning_deg, formula_cg_height_over_R : numpy.ndarray
        The closed-form estimate of ``derivations/README.md``,
        ``h_c = (1/2) b cot(beta)`` (ring tension against column load, no coning
        softening) (deg, h/R), where it falls inside the searched range.
    boundary : StabilityBoundary
        The full search result (grid, both line families).
    """

    hub_radius_over_R: float
    coning_deg: np.ndarray
    cg_height_over_R: np.ndarray
    static_coning_deg: np.ndarray
    static_cg_height_over_R: np.ndarray
    formula_coning_deg: np.ndarray
    formula_cg_height_over_R: np.ndarray
    boundary: object

    def along_coning(self):
        """Return boundary points bisected along coning (within ``0.1 deg``).

        On each cg-height grid line, every stable-to-unstable crossing with
        increasing coning angle.

        Returns
        -------
        (numpy.ndarray, numpy.ndarray)
            Coning angles (deg) and cg heights (h/R), sorted by cg height.
        """
        b = self.boundary
        sel = (b.along == "x") & b.unstable_above
        order = np.argsort(b.y[sel], kind="stable")
        return b.x[sel][order], b.y[sel][order]


@dataclasses.dataclass(frozen=True)
class DivergenceBoundaries:
    """The Fig 37 family of divergence boundaries.

    Attributes
    ----------
    curves : tuple of DivergenceCurve
        One per hub radius, in increasing b/R.
    coning_tol_deg, cg_tol_over_R : float
        Bisection tolerances (deg, fraction of R).
    indicator : str
        What the indicator measures (the rank of the real part used).
    static_source : str
        Where the static estimate comes from.
    """

    curves: tuple
    coning_tol_deg: float
    cg_tol_over_R: float
    indicator: str
    static_source: str

    def as_dict(self):
        """JSON-ready dict (the ``rotornet boundary`` output)."""
        return {
            "coning_tolerance_deg": self.coning_tol_deg,
            "cg_height_tolerance_over_R": self.cg_tol_over_R,
            "indicator": self.indicator,
            "static_estimate_source": self.static_source,
            "curves": [
                {
                    "hub_radius_over_R": c.hub_radius_over_R,
                    "points": [
                        {"coning_deg": float(a), "cg_height_over_R": float(h)}
                        for a, h in zip(c.coning_deg, c.cg_height_over_R, strict=False)
                    ],
                    "static_estimate": [
                        {"coning_deg": float(a), "cg_height_over_R": float(h)}
                        for a, h in zip(c.static_coning_deg, c.static_cg_height_over_R,
                                        strict=True)
                    ],
                    "points_along_coning": [
                        {"coning_deg": float(a), "cg_height_over_R": float(h)}
                        for a, h in zip(*c.along_coning(), strict=True)
                    ],
                    "half_b_cot_beta_estimate": [
                        {"coning_deg": float(a), "cg_height_over_R": float(h)}
                        for a, h in zip(c.formula_coning_deg, c.formula_cg_height_over_R,
                                        strict=True)
                    ],
                }
                for c in self.curves
            ],
        }

    def plot(self, ax=None, **kwargs):
        """Fig 37: critical cg height against coning angle, one curve per hub radius.

        A thin call into :func:`rotornet_ctrl.plots.stability.plot_divergence_boundary`
        (matplotlib is imported only now); ``ax`` and ``kwargs`` go to it.
        Returns the figure.
        """
        from rotornet_ctrl.plots import stability as _plots

        return _plots.plot_divergence_boundary(self, ax=ax, **kwargs)


@dataclasses.dataclass(frozen=True)
class ModeSweep:
    """One named mode against a parameter.

    Attributes
    ----------
    mode_name : str
        The mode followed.
    parameter : str
        Parameter swept.
    unit : str
        Unit of ``values`` (report-friendly: deg, rpm, h/R, b/R).
    values : numpy.ndarray
        Parameter values.
    growth_rate_per_s : numpy.ndarray
        ``Re(lambda)`` of the mode (1/s).
    frequency_per_rev : numpy.ndarray
        Signed ``Im(lambda) / omega`` (cycles/rev; + forward whirl).
    nominal_value : float or None
        The nominal parameter value (marked on plots).
    locus : ParameterLocus
        All branches of the sweep.
    """

    mode_name: str
    parameter: str
    unit: str
    values: np.ndarray
    growth_rate_per_s: np.ndarray
    frequency_per_rev: np.ndarray
    nominal_value: float | None
    locus: object

    def plot(self, fig=None):
        """Growth rate of the mode against the parameter (one panel).

        A thin call into :func:`rotornet_ctrl.plots.stability.plot_spiral`
        (matplotlib is imported only now).  Returns the figure.
        """
        from rotornet_ctrl.plots import stability as _plots

        return _plots.plot_spiral([self], fig=fig)


# --- coordinates and the complex form ---------------------------------------------

# Coordinate-name prefixes of dynamics.COORDINATES (x_p, alpha_x, gamma_x, eta_x, and
# the y plane): payload lateral translation, payload tilt, hub tilt relative to the
# payload, net flap (multiblade tilt) relative to the hub.
_FAMILY_PREFIX = (("x_p", "translation"), ("y_p", "translation"), ("alpha", "attitude"),
                  ("gamma", "hub"), ("eta", "net"))


def coordinate_families(names):
    """Group coordinate names into translation, attitude, hub and net families.

    Parameters
    ----------
    names : sequence of str
        Coordinate names (``dynamics.COORDINATES`` or the complex-form ones).

    Returns
    -------
    dict
        ``{"translation": [...], "attitude": [...], "hub": [...], "net": [...]}``.

    Raises
    ------
    ComputationError
        If a name fits no family or a family is empty (the model's coordinates
        changed; the naming must be revisited, not guessed).

    Examples
    --------
    >>> coordinate_families(["x_p", "alpha_x", "gamma_x", "eta_x"])["hub"]
    ['gamma_x']
    """
    fam = {"translation": [], "attitude": [], "hub": [], "net": []}
    for n in names:
        low = str(n).lower()
        for prefix, f in _FAMILY_PREFIX:
            if low.startswith(prefix) or low.startswith(prefix.upper()):
                fam[f].append(n)
                break
        else:
            raise ComputationError(f"coordinate {n!r} fits none of translation/attitude/hub/net")
    empty = [k for k, v in fam.items() if not v]
    if empty:
        raise ComputationError(f"no coordinate found for {', '.join(empty)} among {list(names)}")
    return fam


# Scores of each name for a root with features (shares of translation T, attitude A,
# hub H and net N energy; forward/backward whirl; real; frequency f in cycles/rev).
# Each root gets one name by an assignment that maximises the summed score: the
# names follow the shapes, not the list order.  The weights only rank shapes: a
# whirl direction (0.5) outweighs a small difference of energy share, and the
# dominant family (share ~0.5-1) outweighs the direction.
def _scores(feat, path_root, neutral_tol):
    lam = feat["lam"]
    T, A, H, N = feat["T"], feat["A"], feat["H"], feat["N"]
    fwd, bwd, real = feat["fwd"], feat["bwd"], feat["real"]
    f = np.minimum(feat["f"], 5.0)
    big = -100.0
    neutral = np.where(np.abs(lam) <= neutral_tol, 10.0, big)
    if path_root is not None and path_root < 0:
        rel = np.abs(np.log(np.maximum(np.abs(lam), 1e-300) / abs(path_root)))
        path = np.where(real & (np.abs(lam) > neutral_tol) & (lam.real < 0),
                        5.0 - np.minimum(rel, 4.0) + T, big)
    else:
        path = np.where(real & (np.abs(lam) > neutral_tol), 1.0 + T, big)
    osc = ~real
    return {
        NEUTRAL: neutral,
        PATH: path,
        "spiral": np.where(osc, T + 0.5 * bwd - 0.05 * f, T - 1.0),
        "nutation": np.where(osc, A + 0.5 * fwd + 0.1 * f, big),
        "precession": np.where(osc, A + 0.5 * bwd + 0.3 * T, big),
        "net flapping progressive": np.where(osc, N + 0.5 * fwd, big),
        "hub tilt forward": np.where(osc, H + 0.5 * fwd, big),
        "hub tilt backward": np.where(osc, H + 0.5 * bwd, big),
    }


def name_modes(recs, families, path_root=None, neutral_tol=None):
    """Name complex-form modes by their shapes (one name each, by assignment).

    Parameters
    ----------
    recs : sequence of Mode
        Complex-form mode records (whirl ``forward``/``backward``/``real``).
    families : dict
        From :func:`coordinate_families` (complex coordinate names).
    path_root : float, optional
        Expected path-artefact root ``-N g / u`` (1/s).
    neutral_tol : float, optional
        ``|lambda|`` (1/s) below which a root is the neutral position root
        (default ``1e-9`` of the largest ``|lambda|``).

    Returns
    -------
    list of Mode
        The records renamed, in the order given.  With the eight roots of the
        Rotornet model the names are those of :data:`MODE_NAMES`; a root left
        without a name (more roots than names) keeps ``"mode k"``.
    """
    lam = np.array([m.eigenvalue for m in recs], complex)
    if neutral_tol is None:
        neutral_tol = 1e-9 * max(float(np.abs(lam).max()), 1e-300)
    # "Non-oscillating" for naming: less than 1/(8 pi) cycle per e-folding time.  The
    # complex form has no conjugate symmetry, so its real roots carry a small
    # imaginary part, not roundoff-small: the path root is ~1e-2 of its real part at
    # the default but 0.11 of it (-0.0840 + 0.0094i 1/s, against -N g/u = -0.0859)
    # at the cr247-fig17 spiral-only point (t = 91.5 s, 4.4 deg coning), where a
    # bound of 0.1 left it unnamed ("mode 2").  0.25 takes it; every whirl the model
    # names has |Im| > 2 |Re| (the coalesced divergence pairs are found by
    # _coalesced_pair whatever their frequency).
    nonosc = (np.abs(lam.imag) <= 0.25 * np.abs(lam.real)) | (np.abs(lam) <= neutral_tol)
    feat = {
        "lam": lam,
        "T": np.array([m.energy(families["translation"]) for m in recs]),
        "A": np.array([m.energy(families["attitude"]) for m in recs]),
        "H": np.array([m.energy(families["hub"]) for m in recs]),
        "N": np.array([m.energy(families["net"]) for m in recs]),
        "fwd": np.array([m.whirl == "forward" for m in recs], float) * ~nonosc,
        "bwd": np.array([m.whirl == "backward" for m in recs], float) * ~nonosc,
        "real": nonosc,
        "f": np.array([m.frequency_per_rev or 0.0 for m in recs]),
    }
    pair = _coalesced_pair(lam, neutral_tol)
    sc = _scores(feat, path_root, neutral_tol)
    if pair is not None:
        # The coalesced pair takes the divergence names; of the three slow whirls
        # (spiral, nutation, precession) one root is left, a backward whirl.  It is
        # named "spiral" here and renamed below by its shape if it carries the
        # precession's relative motion.
        sc.pop("nutation")
        sc.pop("precession")
        for k in sc:
            sc[k] = sc[k].copy()
            sc[k][list(pair)] = -100.0
    labels = list(sc)
    S = np.stack([sc[k] for k in labels], axis=1)  # (n_roots, n_labels)
    rows, cols = linear_sum_assignment(-S)
    out = list(recs)
    for r, c in zip(rows, cols, strict=True):
        if S[r, c] > -50.0:
            out[r] = dataclasses.replace(recs[r], name=labels[c])
    if pair is not None:
        g, d = pair
        out[g] = dataclasses.replace(recs[g], name="divergence (growing)")
        out[d] = dataclasses.replace(recs[d], name="divergence (decaying)")
        # Which two of the three slow whirls coalesced depends on the model: with
        # flap-only net tilt the left-over root is a whole-vehicle whirl (net share
        # <= 0.04 over 10-30 deg and h/R 0-0.25 at report_default), the spiral;
        # with rigid net tilt at 25-30 deg coning it is the backward whirl with the
        # net precessing on the hub (net share 0.3-0.85, continuous with the
        # precession below the boundary).  Spiral: small relative motion (net share
        # < 0.1 where it is named uncoalesced); precession: net share 0.2-0.8 at
        # these conditions; 0.15 separates them.
        for i, m in enumerate(out):
            if m.name == "spiral" and feat["N"][i] >= _LEFTOVER_PRECESSION_NET_SHARE:
                out[i] = dataclasses.replace(m, name="precession")
    # A non-oscillating root has no whirl direction, whatever the sign of its small Im.
    return [dataclasses.replace(m, whirl="real") if nonosc[i] else m for i, m in enumerate(out)]


#: Net-tilt energy share above which the slow whirl left beside a coalesced pair is
#: the precession rather than the spiral (see :func:`name_modes`).
_LEFTOVER_PRECESSION_NET_SHARE = 0.15


def _coalesced_pair(lam, neutral_tol):
    """Return the indices (growing, decaying) of a coalesced root pair, or None.

    After two roots of a (nearly) Hamiltonian system collide they share one
    frequency and split into ``+sigma`` and ``-sigma``: ``Im`` equal within 5 %
    of the pair's modulus, real parts of opposite sign and nearly equal size
    (within 10 %), ``|Re|`` above the divergence threshold.  The largest such
    split is returned.
    """
    best = None
    n = lam.size
    for i in range(n):
        for j in range(n):
            a, b = lam[i], lam[j]
            if i == j or a.real <= 0 or b.real >= 0 or min(abs(a), abs(b)) <= neutral_tol:
                continue
            mod = max(abs(a), abs(b))
            if abs(a.imag - b.imag) > 0.05 * mod:
                continue
            if abs(a.real + b.real) > 0.1 * max(a.real, -b.real):
                continue
            if min(a.real, -b.real) <= DIVERGENCE_GROWTH_THRESHOLD:
                continue
            if best is None or a.real > lam[best[0]].real:
                best = (i, j)
    return best


# --- the model's complex form ---------------------------------------------------------

def complex_families():
    """Families of the complex coordinates ``dynamics.COMPLEX_COORDINATES``.

    The complex coordinate ``j`` is ``x + i y`` of the real coordinates ``j`` and
    ``j + 4`` of ``dynamics.COORDINATES``; its family is theirs.
    """
    real = coordinate_families(dynamics.COORDINATES)
    out = {k: [] for k in real}
    for j, cname in enumerate(dynamics.COMPLEX_COORDINATES):
        for k, members in real.items():
            if dynamics.COORDINATES[j] in members:
                out[k].append(cname)
    return out


def _complex_block(X):
    """``P + iQ`` of a real two-plane matrix ``[[P, -Q], [Q, P]]`` (..., 2n, 2n)."""
    n = X.shape[-1] // 2
    return X[..., :n, :n] + 1j * X[..., n:, :n]


def complex_matrix(cond):
    """Complex 8-state matrix of the model and its mass diagonal (vectorised).

    The same construction as ``dynamics.complex_form`` (each real 8 x 8 matrix
    has the two-plane block form ``[[P, -Q], [Q, P]]``, so the complex form acts
    on ``X = x + i y`` with ``P + iQ``), done here from one
    ``dynamics.matrices`` call so that the mass diagonal (for the energy shares
    of the mode shapes) comes with it.  A test compares it with
    ``dynamics.complex_form``.

    Parameters
    ----------
    cond : rotornet_ctrl.dynamics.FlightCondition
        Flight condition; array fields give a batch.

    Returns
    -------
    A : numpy.ndarray, shape (..., 8, 8), complex
        State matrix over ``dynamics.COMPLEX_STATE_NAMES`` (1/s, 1/s^2 blocks).
    mass_diag : numpy.ndarray, shape (..., 4)
        Diagonal of the complex mass matrix (kg; kg m^2).
    """
    lm = dynamics.matrices(cond)
    M = _complex_block(np.asarray(lm.M, float))
    A = _modes.first_order_form(M, _complex_block(np.asarray(lm.velocity, float)),
                                _complex_block(np.asarray(lm.stiffness, float)))
    return A, np.real(np.diagonal(M, axis1=-2, axis2=-1))


def path_root(cond):
    """Return the path-artefact root ``-a_d / u`` (1/s) of a flight condition (vectorised).

    With the flight speed ``u`` held fixed in the linear model, a lateral
    velocity perturbation decays as the deceleration ``a_d = N g`` turns the
    velocity vector: a real root near ``-N g / u`` that is not a vehicle mode.
    """
    return -np.asarray(cond.deceleration, float) / np.asarray(cond.speed, float)


def _scalar(x, name):
    a = np.asarray(x, float)
    if a.ndim:
        raise ValueError(f"{name} has shape {a.shape}; a single flight condition is required")
    return float(a)


def vehicle_kwargs(cond):
    """Return the ``from_equilibrium`` keyword arguments of ``cond``'s vehicle (SI).

    The net-tilt kinematics (``net_tilt``) goes with the vehicle, so a rebalanced
    condition keeps the model of its base.
    """
    return dict(speed=cond.speed, payload_mass=cond.payload_mass,
                payload_inertia=cond.payload_inertia, cg_height=cond.cg_height,
                hub_radius=cond.hub_radius, hub_stiffness=cond.hub_stiffness,
                hub_damping=cond.hub_damping, hub_polar_inertia=cond.hub_polar_inertia,
                hub_transverse_inertia=cond.hub_transverse_inertia, hub_mass=cond.hub_mass,
                net_mass=cond.net_mass, net_radius=cond.net_radius, design=cond.design,
                net_tilt=cond.net_tilt)


def rebalanced(cond, coning=None, spin_rate=None, cg_height=None, hub_radius=None):
    """Return the steady state with some parameters changed, the rest of ``cond`` kept.

    The dynamic pressure and deceleration are solved again for the new cone
    (``FlightCondition.from_equilibrium``): at a fixed spin rate a larger coning
    angle needs a larger dynamic pressure and gives a larger deceleration.  A
    new hub radius scales the hub's polar and transverse inertias as ``b^2`` (the
    hub as a ring at the clamp radius, the assumption of ``report_default``).
    Arguments broadcast (vectorised builds).

    Parameters
    ----------
    cond : FlightCondition
        The base condition.
    coning : float or array_like, optional
        Coning angle (rad).
    spin_rate : float or array_like, optional
        Spin rate (rad/s).
    cg_height : float or array_like, optional
        Payload cg aft of the hub plane (m).
    hub_radius : float or array_like, optional
        Hub ring radius (m).

    Returns
    -------
    FlightCondition
    """
    kw = vehicle_kwargs(cond)
    if cg_height is not None:
        kw["cg_height"] = cg_height
    if hub_radius is not None:
        b0 = np.asarray(cond.hub_radius, float)
        b = np.asarray(hub_radius, float)
        ratio2 = (b / b0) ** 2 if np.all(b0 > 0) else 1.0
        kw["hub_radius"] = b
        kw["hub_polar_inertia"] = np.asarray(cond.hub_polar_inertia) * ratio2
        kw["hub_transverse_inertia"] = np.asarray(cond.hub_transverse_inertia) * ratio2
    beta = cond.coning if coning is None else coning
    om = cond.spin_rate if spin_rate is None else spin_rate
    return dynamics.FlightCondition.from_equilibrium(beta, om, **kw)


def analyse(cond):
    """Every mode of one flight condition, named by its shape.

    Parameters
    ----------
    cond : rotornet_ctrl.dynamics.FlightCondition
        A single flight condition (SI).

    Returns
    -------
    RotornetModes

    Raises
    ------
    ValueError
        For a batched condition.
    ComputationError
        If the real 16-state and complex 8-state roots disagree by more than
        ``1e-6`` of the largest root (then they are not the same model).
    """
    if cond.shape != ():
        raise ValueError(f"cond has batch shape {cond.shape}; analyse() needs a single flight "
                         "condition (use whirl_growth or parameter_sweep for batches)")
    omega = _scalar(cond.spin_rate, "spin_rate")
    A16, _, _ = dynamics.first_order(cond)
    w16 = _modes.eigenvalues(A16)
    Ac, mdiag = complex_matrix(cond)
    w, v = _modes.eigen(Ac)
    both = np.concatenate([w, w.conj()])
    cost = np.abs(w16[:, None] - both[None, :])
    r, c = linear_sum_assignment(cost)
    agree = float(cost[r, c].max())
    # Eigenvalues of a 16 x 16 matrix with entries spanning ~1e5 are good to
    # ~1e-10 of the largest; 1e-6 flags a genuine mismatch, never roundoff.
    if agree > 1e-6 * float(np.abs(w16).max()):
        raise ComputationError(f"real and complex forms disagree by {agree:.3g} 1/s")
    names = tuple(dynamics.COMPLEX_COORDINATES)
    recs = _modes.modes_from_eigen(w, v, names, omega=omega, mass_diag=mdiag, complex_form=True)
    named = name_modes(recs, complex_families(), path_root=float(path_root(cond)))
    order = {n: i for i, n in enumerate(MODE_NAMES)}
    named.sort(key=lambda m: (order.get(m.name, len(order)), m.frequency_rad_s))
    return RotornetModes(cond, w16, np.sort_complex(w), tuple(named), omega, agree)


def _namer(omega, mdiag, path):
    names = tuple(dynamics.COMPLEX_COORDINATES)
    fam = complex_families()

    def namer(w, v):
        recs = [_modes.mode_record(w[k], v[:, k], names, omega, mdiag, complex_form=True,
                                   name=f"mode {k + 1}") for k in range(len(w))]
        return [m.name for m in name_modes(recs, fam, path_root=path)]

    return namer


# --- loci -----------------------------------------------------------------------------

#: Sweepable parameters: name -> (unit shown, factor from the shown unit to SI or
#: "R" for a fraction of the net radius, rebalanced() keyword).
SWEEP_PARAMETERS = {
    "coning": ("deg", math.pi / 180.0, "coning"),
    "spin": ("rpm", 2.0 * math.pi / 60.0, "spin_rate"),
    "cg_height": ("h/R", "R", "cg_height"),
    "hub_radius": ("b/R", "R", "hub_radius"),
}


def conditions_along(base, parameter, values):
    """Rebalanced conditions with one parameter set to ``values`` (shown units).

    Parameters
    ----------
    base : FlightCondition
        Base condition.
    parameter : {"coning", "spin", "cg_height", "hub_radius"}
        Parameter (units deg, rpm, fraction of R, fraction of R).
    values : array_like
        Values in those units.

    Returns
    -------
    FlightCondition
        Batched over ``values``.
    """
    if parameter not in SWEEP_PARAMETERS:
        raise ValueError(f"parameter = {parameter!r} is not one of "
                         f"{', '.join(map(repr, SWEEP_PARAMETERS))}")
    _, factor, key = SWEEP_PARAMETERS[parameter]
    vals = np.asarray(check_finite(parameter, values), float)
    si = vals * (float(base.net_radius) if factor == "R" else factor)
    return rebalanced(base, **{key: si})


def parameter_sweep(base, parameter, values, reference=None):
    """Roots of the complex form against one parameter, branches named by shape.

    Parameters
    ----------
    base : FlightCondition
        Base condition (rebalanced at every value, see :func:`rebalanced`).
    parameter : {"coning", "spin", "cg_height", "hub_radius"}
        The parameter (deg, rpm, h/R, b/R).
    values : array_like
        Its values, increasing.
    reference : float, optional
        Value at which the branches are named (default: the base condition's
        own value, added to the sweep when it is not among ``values``, so that
        the names are those of the base condition and not of a neighbour that
        may lie across a coalescence).

    Returns
    -------
    ParameterLocus
        ``complex_form=True``; ``spin_rate`` per value.
    """
    vals = np.asarray(values, float)
    if reference is None:
        _, factor, key = SWEEP_PARAMETERS[parameter]
        reference = float(getattr(base, key)) / (float(base.net_radius) if factor == "R"
                                                 else factor)
        if vals.ndim == 1 and not np.any(np.isclose(vals, reference, rtol=1e-12, atol=0.0)):
            vals = np.sort(np.append(vals, reference))
    conds = conditions_along(base, parameter, vals)
    ri = int(np.argmin(np.abs(vals - reference)))
    Ac, mdiag = complex_matrix(conds)
    omega = np.broadcast_to(np.asarray(conds.spin_rate, float), vals.shape)
    prt = np.broadcast_to(path_root(conds), vals.shape)
    namer = _namer(float(omega[ri]), mdiag[ri], float(prt[ri]))
    return _loci.parameter_locus(lambda _: Ac, vals, parameter, SWEEP_PARAMETERS[parameter][0],
                                 spin_rate=omega, namer=namer, reference_index=ri,
                                 complex_form=True)


def campbell_sweep(base, spin_rpm):
    """Campbell sweep: roots against spin rate (rpm) at the base coning angle.

    Returns
    -------
    ParameterLocus
        ``parameter = "spin"``, values in rpm, ``spin_rate`` in rad/s.
    """
    vals = np.asarray(check_positive("spin_rpm", spin_rpm, "rpm"), float)
    return parameter_sweep(base, "spin", vals)


def gain_locus(cond, gains, phase=0.0):
    """Root locus of the gyro-to-hub-moment loop against the actuator gain.

    The loop is ``u = -k R(phase) y``: the hub moments (N m, ``dynamics.INPUTS``)
    fed back from the gyro's payload attitude (rad, ``dynamics.OUTPUTS``) through
    the plane rotation ``R(phase)`` (the complex gain ``k e^{i phase}``).

    Parameters
    ----------
    cond : FlightCondition
        A single flight condition.
    gains : array_like
        Gains ``k`` (N m/rad), starting at 0 for the open-loop poles.
    phase : float, optional
        Phase of the complex gain (rad), positive in the spin direction.

    Returns
    -------
    RootLocus
    """
    sys = dynamics.state_space(cond)
    return _loci.gain_root_locus(sys, gains, _loci.plane_rotation(phase),
                                 inputs=list(dynamics.INPUTS), outputs=list(dynamics.OUTPUTS))


# --- the Fig 37 divergence boundary ---------------------------------------------------

#: Growth rate (1/s) above which a root counts as diverging for the boundary search.
#: In the Fig 37 plane (report_default's spin rate) the mild spiral grows at up to
#: ~0.003-0.006 1/s (doubling in minutes; +0.0035 1/s at the default); the divergence of
#: Fig 37 appears where two roots coalesce and its growth rises as the square root of
#: the distance past the coalescence, to ~1 1/s within 0.003 R of cg height.  A
#: threshold between the two (here 0.05 1/s, doubling in 14 s) separates them; the
#: boundary found moves by less than the 0.001 R tolerance between 0.05 and 0.1 1/s
#: (a test and the report check this).
DIVERGENCE_GROWTH_THRESHOLD = 0.05


def whirl_growth(conds, direction, threshold=DIVERGENCE_GROWTH_THRESHOLD):
    """Largest growth rate of forward (or backward) whirl roots, minus a threshold.

    Parameters
    ----------
    conds : FlightCondition
        Flight conditions (batched).
    direction : {"forward", "backward"}
        ``forward``: roots turning with the spin plus the non-oscillating roots
        (``Im sgn(Omega) >= -0.5 |Re|``); ``backward``: the rest.
    threshold : float, optional
        Subtracted growth rate (1/s).

    Returns
    -------
    numpy.ndarray
        Indicator (1/s): > 0 where such a root grows faster than ``threshold``.
    """
    if direction not in ("forward", "backward"):
        raise ValueError(f"direction = {direction!r} is not one of 'forward', 'backward'")
    Ac, _ = complex_matrix(conds)
    w = _modes.eigenvalues(Ac)
    sgn = np.sign(np.asarray(conds.spin_rate, float))[..., None]
    im = w.imag * sgn
    # Non-oscillating includes a slow backward drift of the divergent root: with rigid
    # net tilt past the boundary at 6-12 deg coning it is up to |Im| = 0.24 Re (at
    # 6 deg, h = 0.45 R), which a bound of 0.1 |Re| counted as a backward whirl
    # (the indicator fell back below zero above the boundary).  The backward-whirl
    # instability of the flap-only model with the cg forward has |Im| >= 5 Re:
    # 0.5 |Re| separates the two.
    fwd = im >= -0.5 * np.abs(w.real)
    sel = fwd if direction == "forward" else ~fwd
    # the neutral lateral-position root (exactly 0) is no mode
    sel &= np.abs(w) > 1e-9 * np.abs(w).max(axis=-1, keepdims=True)
    re = np.where(sel, w.real, -np.inf)
    out = re.max(axis=-1)
    return np.where(np.isneginf(out), -1.0, out) - threshold


def static_divergence_cg_height(conds):
    """Estimate the critical cg height (m) statically: column load against hub stiffness.

    Our derivation (no estimate was exposed by :mod:`rotornet_ctrl.dynamics`): in
    the slow divergence the spinning net keeps its plane (gyroscopic rigidity, the
    shape of the diverging root has eta ~ -alpha) while the payload and the hub,
    rigid with it, tilt by alpha against it.  The static stiffness of that motion,
    ``k(h) = v^T K v`` for ``v = (x_p, alpha, gamma, eta) = (0, 1, 0, -1)`` in one
    plane (K the model's symmetric stiffness: centrifugal tension at the hub ring,
    static aerodynamic load, deceleration field and hub spring), is the net's
    spin-induced stiffness on the hub (grows with b) minus the column load of the
    payload (``a_d m_P h``, grows with h).  K is linear in h, so ``k(h) = 0`` is
    solved exactly from ``k(0)`` and ``k(1 m)``.

    Parameters
    ----------
    conds : FlightCondition
        Flight conditions (batched); their own cg heights are ignored.

    Returns
    -------
    numpy.ndarray
        Critical cg height aft of the hub plane (m).
    """
    v = np.array([0.0, 1.0, 0.0, -1.0])

    def k_of(h):
        lm = dynamics.matrices(conds.replace(cg_height=np.zeros(conds.shape) + h))
        K = np.asarray(lm.K)[..., :4, :4]
        return np.einsum("i,...ij,j->...", v, K, v)

    k0 = k_of(0.0)
    k1 = k_of(1.0)
    slope = k1 - k0
    if np.any(slope >= 0):
        raise ComputationError("the static stiffness does not fall with cg height: no column load")
    return -k0 / slope


def divergence_boundaries(base, hub_radii_over_R=(0.05, 0.075, 0.10, 0.15), quick=False,
                          coning_deg=None, cg_height_over_R=None, coning_tol_deg=0.1,
                          cg_tol_over_R=0.001, threshold=DIVERGENCE_GROWTH_THRESHOLD):
    """Find the Fig 37 family: critical cg height against coning angle per hub radius.

    For each hub radius, the plane of coning angle (deg) and cg height aft of the
    hub plane (fraction of R) is searched (:func:`find_boundary`) for the
    forward-whirl divergence (:func:`whirl_growth`), every point rebalanced at
    the base spin rate (:func:`rebalanced`).  The curve is the first
    stable-to-unstable crossing with increasing cg height on each coning line.

    Parameters
    ----------
    base : FlightCondition
        Base condition (payload, hub, net, spin rate, speed).
    hub_radii_over_R : sequence of float
        Hub radii b/R.
    quick : bool, optional
        Coarser grid (the tolerances stay).
    coning_deg, cg_height_over_R : array_like, optional
        Grid lines (deg, h/R); defaults 3-40 deg by 1 (2.5 quick) and
        -0.25-0.45 by 0.0025 (0.01 quick).  On every coning line of 4-25 deg
        (b/R = 0.075, both net-tilt kinematics, 0.0005 R scan) the indicator
        changes sign once; the "narrow band" seen earlier at low coning was the
        divergent root drifting backward, now counted (:func:`whirl_growth`).
    coning_tol_deg, cg_tol_over_R : float, optional
        Bisection tolerances (deg, fraction of R).
    threshold : float, optional
        Growth rate (1/s) counted as divergence.

    Returns
    -------
    DivergenceBoundaries
    """
    radii = [float(check_positive("hub_radii_over_R", r)) for r in hub_radii_over_R]
    if not radii:
        raise ValueError("hub_radii_over_R is empty; give at least one b/R")
    if coning_deg is None:
        coning_deg = np.arange(3.0, 40.0 + 1e-9, 2.5 if quick else 1.0)
    if cg_height_over_R is None:
        cg_height_over_R = np.arange(-0.25, 0.45 + 1e-9, 0.01 if quick else 0.0025)
    R = float(base.net_radius)
    curves = []
    for bR in sorted(radii):
        def ind(beta_deg, hR, bR=bR):
            c = rebalanced(base, coning=np.radians(beta_deg), cg_height=hR * R,
                           hub_radius=np.full(np.shape(beta_deg), bR * R))
            return whirl_growth(c, "forward", threshold)

        res = _bd.find_boundary(ind, coning_deg, cg_height_over_R, coning_tol_deg, cg_tol_over_R,
                                "coning", "cg height", "deg", "h/R")
        xs, ys = res.critical_y()
        sb = np.asarray(coning_deg, float)
        sc = rebalanced(base, coning=np.radians(sb), hub_radius=np.full(sb.shape, bR * R))
        sh = static_divergence_cg_height(sc) / R
        lo, hi = np.min(cg_height_over_R), np.max(cg_height_over_R)
        inside = (sh >= lo) & (sh <= hi)
        # derivations/README.md: h_c = (1/2) b cot(beta) (ring tension F_t b cos(beta)/2
        # against N m_P g h with F_t sin(beta) = N m_P g)
        fh = 0.5 * bR / np.tan(np.radians(sb))
        fin = (fh >= lo) & (fh <= hi)
        curves.append(DivergenceCurve(bR, xs, ys, sb[inside], sh[inside], sb[fin], fh[fin], res))
    return DivergenceBoundaries(
        tuple(curves), float(coning_tol_deg), float(cg_tol_over_R),
        f"largest growth rate of forward-whirl and non-oscillating roots > {threshold:g} 1/s",
        "ours: rigid-generator net held in space against the payload's tilt; "
        "k(h) = v^T K v = 0 with v = (0, 1, 0, -1) (see static_divergence_cg_height)",
    )


# --- one named mode against a parameter -----------------------------------------------

def mode_sweep(base, parameter, values, mode="spiral"):
    """Growth rate and frequency of one named mode against a parameter.

    Parameters
    ----------
    base : FlightCondition
        Base condition (rebalanced at every value).
    parameter : {"coning", "spin", "cg_height", "hub_radius"}
        The parameter (deg, rpm, h/R, b/R).
    values : array_like
        Its values.
    mode : str, optional
        Mode name (named at the value nearest the base, then tracked).

    Returns
    -------
    ModeSweep
    """
    loc = parameter_sweep(base, parameter, values)
    br = loc.branch(mode)
    unit, factor, key = SWEEP_PARAMETERS[parameter]
    nominal = float(getattr(base, key)) / (float(base.net_radius) if factor == "R" else factor)
    return ModeSweep(mode, parameter, unit, loc.values, br.real,
                     br.imag / np.abs(loc.spin_rate), nominal, loc)
