"""Names of the Rotornet model's roots by their shapes, with the thresholds named once.

One mode namer (:func:`name_modes`) for every analysis (``stability.rotornet.
analyse``, the sweeps, the trajectory series, the closed-loop modes of
:mod:`rotornet_ctrl.augmentation`).  A name describes a shape; it never decides
stability (:mod:`rotornet_ctrl.stability.verdict` does, from the roots).

Thresholds (each used everywhere its question is asked)
-------------------------------------------------------
:data:`NON_OSCILLATING_RATIO`
    ``|Im| <= 0.5 |Re|``: a root that turns less than 1/(4 pi) cycle per e-folding
    time is non-oscillating (no whirl direction).  Scale-free (a ratio of the
    root's own parts).  Why 0.5: the complex form has no conjugate symmetry, so a
    real root carries a small Im (the path root: 0.12 |Re| at the cr247-fig17
    spiral-only point; the divergent root drifting backward past the Fig 37
    boundary at 6-12 deg coning, b/R = 0.075: up to 0.24 |Re|), while every whirl
    the model names has ``|Im| > 2 |Re|`` and the flap-only model's backward-whirl
    instability ``|Im| >= 5 |Re|``.  At b/R = 0.15 the divergent pair itself whirls
    faster just past the coalescence (+1.89 + 1.25i 1/s at 1.1 m, 25 deg; +2.91 +
    1.93i at the cr247-fig17 30.4 deg point), which this ratio counts as
    oscillating: the pair is named by :func:`name_modes`'s coalescence test, and
    ``augmentation.plant.spiral_point`` asks for growth below the divergence
    threshold besides.  (The code had 0.1, 0.25, 0.5 and 1.0 for this
    one question.)
:data:`DIVERGENCE_GROWTH_PER_RAD`
    a coalesced pair is the Fig 37 divergence when it grows faster than
    ``1e-3 |Omega|`` (e-folding within 1000 rad of spin, ~160 revolutions):
    relative to the spin, the model's time scale (at report_default's 46.6 rad/s:
    0.047 1/s, doubling in 15 s; the mild spiral grows at 0.0042 1/s there, up to
    ~0.01 1/s in its band,
    the divergence at ~1 1/s within 0.003 R of cg height past the coalescence).
:data:`COALESCENCE_FREQUENCY_RTOL`, :data:`COALESCENCE_SYMMETRY_RTOL`
    a coalesced pair shares its frequency within 5 % of its modulus and its real
    parts are opposite within 10 % (a nearly Hamiltonian pair ``+-sigma``).
:data:`LEFTOVER_PRECESSION_NET_SHARE`
    0.15 net-tilt energy share: the slow whirl left beside a coalesced pair is
    the precession above it, the spiral below.
The mode records' own roundoff bound (``stability.modes._REAL_ROOT_RTOL``,
1e-7 of the modulus) is LAPACK's, not a physics threshold.

Mode names (by shape, not by list position; see :func:`name_modes`)
-------------------------------------------------------------------
``lateral position (neutral)``
    the exact zero root of the free lateral position (no force depends on it).
``path (artefact, u fixed)``
    the real root near ``-N g / u`` that appears because the flight speed is held
    fixed in the linear model: a direction-of-flight relaxation, not a mode of the
    vehicle; named, never hidden, and never left out of the verdict (a label
    decides nothing: :mod:`rotornet_ctrl.stability.verdict` judges the roots).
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
    25 deg, b/R = 0.15: 11.0 rad/s and 3 % translation at h = 0, 4.8 rad/s and
    58 % translation at the default 0.9 m).
``divergence (growing)``, ``divergence (decaying)``
    two slow roots once they have coalesced (equal frequency within 5 % of their
    modulus, real parts of opposite sign and nearly equal size): the violent
    divergence of CR-247 Fig 37.  With flap-only net tilt the nutation and the
    precession coalesce at a forward whirl (~0.07 /rev at 25 deg, b/R = 0.15), the
    root left is named spiral; with rigid net tilt the spiral and the nutation
    coalesce at a small frequency (a static divergence: 2.8 % of the spin at the
    onset, 25 deg, b/R = 0.15, below 1 % at twice the critical cg height), and the root left,
    carrying the net's tilt, is named precession (rule in :func:`name_modes`).
``net flapping progressive``
    net tilt relative to the hub, forward whirl (the ``(1 + nu)`` flap whirl,
    ~2 cycles/rev in the non-rotating frame).
``hub tilt forward``, ``hub tilt backward``
    hub tilt relative to the payload on its spring.
"""

import dataclasses

import numpy as np
from scipy.optimize import linear_sum_assignment

from rotornet_ctrl import dynamics
from rotornet_ctrl.errors import ComputationError

__all__ = ["NEUTRAL", "PATH", "MODE_NAMES", "NOT_MODES", "NON_OSCILLATING_RATIO",
           "DIVERGENCE_GROWTH_PER_RAD", "COALESCENCE_FREQUENCY_RTOL",
           "COALESCENCE_SYMMETRY_RTOL", "LEFTOVER_PRECESSION_NET_SHARE", "non_oscillating",
           "divergence_threshold", "coordinate_families", "complex_families", "name_modes"]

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
#: Labels of roots that are not modes of the vehicle (for display order only; the
#: stability verdict never looks at labels: :mod:`rotornet_ctrl.stability.verdict`).
NOT_MODES = (NEUTRAL, PATH)


#: ``|Im| <= NON_OSCILLATING_RATIO |Re|``: non-oscillating (module doc).
NON_OSCILLATING_RATIO = 0.5
#: Divergence growth per radian of spin (growth rate / |Omega|) (module doc).
DIVERGENCE_GROWTH_PER_RAD = 1e-3
#: Coalesced pair: equal frequency within this fraction of its modulus.
COALESCENCE_FREQUENCY_RTOL = 0.05
#: Coalesced pair: real parts opposite within this fraction.
COALESCENCE_SYMMETRY_RTOL = 0.1


def non_oscillating(lam):
    """True where a root (1/s) is non-oscillating: ``|Im| <= NON_OSCILLATING_RATIO |Re|``."""
    lam = np.asarray(lam, complex)
    return np.abs(lam.imag) <= NON_OSCILLATING_RATIO * np.abs(lam.real)


def divergence_threshold(spin_rate):
    """Growth rate (1/s) above which a coalesced pair is the divergence (vectorised).

    ``DIVERGENCE_GROWTH_PER_RAD * |spin_rate|`` (spin rate in rad/s).
    """
    return DIVERGENCE_GROWTH_PER_RAD * np.abs(np.asarray(spin_rate, float))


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


def name_modes(recs, families, spin_rate, path_root=None, neutral_tol=None):
    """Name complex-form modes by their shapes (one name each, by assignment).

    Parameters
    ----------
    recs : sequence of Mode
        Complex-form mode records (whirl ``forward``/``backward``/``real``).
    families : dict
        From :func:`coordinate_families` (complex coordinate names).
    spin_rate : float
        Spin rate (rad/s): sets the divergence threshold (:func:`divergence_threshold`).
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
    # non-oscillating: NON_OSCILLATING_RATIO (module doc); the coalesced divergence
    # pairs are found by _coalesced_pair whatever their frequency
    nonosc = non_oscillating(lam) | (np.abs(lam) <= neutral_tol)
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
    pair = _coalesced_pair(lam, neutral_tol, float(divergence_threshold(spin_rate)))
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
            if m.name == "spiral" and feat["N"][i] >= LEFTOVER_PRECESSION_NET_SHARE:
                out[i] = dataclasses.replace(m, name="precession")
    # A non-oscillating root has no whirl direction, whatever the sign of its small Im.
    return [dataclasses.replace(m, whirl="real") if nonosc[i] else m for i, m in enumerate(out)]


#: Net-tilt energy share above which the slow whirl left beside a coalesced pair is
#: the precession rather than the spiral (see :func:`name_modes`).
LEFTOVER_PRECESSION_NET_SHARE = 0.15


def _coalesced_pair(lam, neutral_tol, growth_threshold):
    """Return the indices (growing, decaying) of a coalesced root pair, or None.

    After two roots of a (nearly) Hamiltonian system collide they share one
    frequency and split into ``+sigma`` and ``-sigma``: ``Im`` equal within 5 %
    of the pair's modulus, real parts of opposite sign and nearly equal size
    (within 10 %), ``|Re|`` above ``growth_threshold`` (1/s).  The largest such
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
            if abs(a.imag - b.imag) > COALESCENCE_FREQUENCY_RTOL * mod:
                continue
            if abs(a.real + b.real) > COALESCENCE_SYMMETRY_RTOL * max(a.real, -b.real):
                continue
            if min(a.real, -b.real) <= growth_threshold:
                continue
            if best is None or a.real > lam[best[0]].real:
                best = (i, j)
    return best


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


