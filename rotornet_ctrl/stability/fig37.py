"""The Fig 37 divergence boundary of the Rotornet model (CR-247 Section IX).

:func:`divergence_boundaries` searches the plane of coning angle and cg height,
one curve per hub radius, for the forward-whirl (static) divergence
(:func:`whirl_growth`), with our static column-load estimate
(:func:`static_divergence_cg_height`) and the closed form of
``derivations/README.md`` beside it.
"""

import dataclasses

import numpy as np

from rotornet_ctrl import dynamics
from rotornet_ctrl._validate import check_positive
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.stability import boundary as _bd
from rotornet_ctrl.stability import modes as _modes
from rotornet_ctrl.stability import naming as _naming
from rotornet_ctrl.stability import verdict as _verdict
from rotornet_ctrl.stability.rotornet import complex_matrix

__all__ = ["DivergenceCurve", "DivergenceBoundaries", "whirl_growth",
           "static_divergence_cg_height", "divergence_boundaries"]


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


def whirl_growth(conds, direction, threshold=None):
    """Largest growth rate of forward (or backward) whirl roots, minus a threshold.

    Parameters
    ----------
    conds : FlightCondition
        Flight conditions (batched).
    direction : {"forward", "backward"}
        ``forward``: roots turning with the spin plus the non-oscillating roots
        (``Im sgn(Omega) >= -NON_OSCILLATING_RATIO |Re|``,
        :mod:`rotornet_ctrl.stability.naming`); ``backward``: the rest.
    threshold : float or array_like, optional
        Subtracted growth rate (1/s); default ``naming.divergence_threshold`` of
        each condition's spin rate (1e-3 |Omega|).  In the Fig 37 plane the mild
        spiral grows at up to ~0.01 1/s (+0.0042 1/s at the default, 0.03 1/s within
        0.01 m of the coalescence at 25 deg, b/R = 0.15), the
        divergence, where two roots coalesce, as the square root of the distance
        past the coalescence, to ~1 1/s within 0.003 R of cg height; the boundary
        moves by less than the 0.001 R tolerance when the threshold doubles (a
        test checks this).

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
    # non-oscillating (naming.NON_OSCILLATING_RATIO) counts with the forward whirls: it
    # includes the slow backward drift of the divergent root (up to |Im| = 0.24 Re
    # past the boundary at 6-12 deg coning, rigid tilt), not the flap-only model's
    # backward-whirl instability (|Im| >= 5 Re)
    fwd = im >= -_naming.NON_OSCILLATING_RATIO * np.abs(w.real)
    sel = fwd if direction == "forward" else ~fwd
    # the structural neutral root (the ignorable lateral position's exact zero) is
    # left out, as by the verdict (stability.verdict), nothing else
    sel &= ~_verdict.neutral_mask(w, _verdict.ignorable_states(Ac))
    re = np.where(sel, w.real, -np.inf)
    out = re.max(axis=-1)
    if threshold is None:
        threshold = _naming.divergence_threshold(conds.spin_rate)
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
                          cg_tol_over_R=0.001, threshold=None):
    """Find the Fig 37 family: critical cg height against coning angle per hub radius.

    For each hub radius, the plane of coning angle (deg) and cg height aft of the
    hub plane (fraction of R) is searched (:func:`find_boundary`) for the
    forward-whirl divergence (:func:`whirl_growth`), every point rebalanced at
    the base spin rate (``FlightCondition.rebalanced``).  The curve is the first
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
        Growth rate (1/s) counted as divergence (default
        ``naming.divergence_threshold`` of the base spin rate, 1e-3 |Omega|).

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
    if threshold is None:
        threshold = float(_naming.divergence_threshold(base.spin_rate))
    curves = []
    for bR in sorted(radii):
        def ind(beta_deg, hR, bR=bR):
            c = base.rebalanced(coning=np.radians(beta_deg), cg_height=hR * R,
                           hub_radius=np.full(np.shape(beta_deg), bR * R))
            return whirl_growth(c, "forward", threshold)

        res = _bd.find_boundary(ind, coning_deg, cg_height_over_R, coning_tol_deg, cg_tol_over_R,
                                "coning", "cg height", "deg", "h/R")
        xs, ys = res.critical_y()
        sb = np.asarray(coning_deg, float)
        sc = base.rebalanced(coning=np.radians(sb), hub_radius=np.full(sb.shape, bR * R))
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
