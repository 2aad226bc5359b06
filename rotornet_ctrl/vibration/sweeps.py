"""Sweeps of the net's first modes over hub radius and coning angle (eq 62, Figs 33-36)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl.net import STANDARD_NET
from rotornet_ctrl.vibration.modes import (
    DEFAULT_N_ELEMENTS,
    eq62_frequency_per_rev,
    isotensoid_out_of_plane_exact,
    net_modes,
)

__all__ = ["HubSweep", "hub_radius_sweep", "ConingSweep", "coning_sweep",
           "hub_radius_for_frequency", "fig33_caption_comparison", "FIG33_MATCH_TOLERANCE"]


@dataclasses.dataclass(frozen=True)
class HubSweep:
    """First flat-net frequencies against hub radius, beside eq (62).

    Attributes
    ----------
    hub_radius_over_R : numpy.ndarray
        b/R values (dimensionless).
    eq62_per_rev : numpy.ndarray
        Eq (62), ``1 + b/(pi R)`` (cycles/rev).
    isotensoid_exact_per_rev : numpy.ndarray
        Exact first out-of-plane frequency of the flat untruncated isotensoid.
    isotensoid_out_of_plane_per_rev, isotensoid_in_plane_per_rev : numpy.ndarray
        FE first out-of-plane and in-plane frequencies, flat untruncated isotensoid.
    standard_out_of_plane_per_rev, standard_in_plane_per_rev : numpy.ndarray
        The same for the flat standard (truncated, tabbed) net.
    harmonic : int
        Circumferential harmonic n.
    """

    hub_radius_over_R: np.ndarray
    eq62_per_rev: np.ndarray
    isotensoid_exact_per_rev: np.ndarray
    isotensoid_out_of_plane_per_rev: np.ndarray
    isotensoid_in_plane_per_rev: np.ndarray
    standard_out_of_plane_per_rev: np.ndarray
    standard_in_plane_per_rev: np.ndarray
    harmonic: int


def hub_radius_sweep(hub_radii_over_R, harmonic=1, n_elements=DEFAULT_N_ELEMENTS):
    """Return the first flat-net frequencies over a set of hub radii (cycles/rev).

    Parameters
    ----------
    hub_radii_over_R : array_like
        b/R values (dimensionless), each in [0, 0.8].
    harmonic : int, optional
        Circumferential harmonic n.
    n_elements : int, optional
        Quadratic elements along the net.

    Returns
    -------
    HubSweep
    """
    b = np.atleast_1d(v.check_range("hub_radii_over_R", hub_radii_over_R, 0.0, 0.8))
    rows = []
    for bi in b:
        kw = {"harmonic": harmonic, "n_modes": 1, "n_elements": n_elements}
        iso = net_modes("isotensoid", float(bi), **kw)
        std = net_modes("standard", float(bi), **kw)
        rows.append((isotensoid_out_of_plane_exact(float(bi), harmonic),
                     iso.first_out_of_plane_per_rev, iso.first_in_plane_per_rev,
                     std.first_out_of_plane_per_rev, std.first_in_plane_per_rev))
    a = np.array(rows)
    return HubSweep(b, np.asarray(eq62_frequency_per_rev(b)), a[:, 0], a[:, 1], a[:, 2], a[:, 3],
                    a[:, 4], int(harmonic))


@dataclasses.dataclass(frozen=True)
class ConingSweep:
    """First modes of the coned standard net against hub coning angle.

    Attributes
    ----------
    coning_deg : numpy.ndarray
        Hub coning angles beta_b (deg).
    loading : numpy.ndarray
        Loading parameter B of eq (5) of each equilibrium.
    flapping_backward_per_rev, flapping_forward_per_rev : numpy.ndarray
        Lowest flapping (mostly normal) modes travelling backward / forward in the
        rotating frame (cycles/rev); at 0 deg both are the flat out-of-plane mode.
    tangential_per_rev : numpy.ndarray
        Lowest mostly in-surface mode (cycles/rev).
    hub_radius_over_R : float
        b/R.
    """

    coning_deg: np.ndarray
    loading: np.ndarray
    flapping_backward_per_rev: np.ndarray
    flapping_forward_per_rev: np.ndarray
    tangential_per_rev: np.ndarray
    hub_radius_over_R: float


def coning_sweep(coning_deg, hub_radius_over_R=None, n_elements=DEFAULT_N_ELEMENTS):
    """Return the first modes of the standard net over hub coning angles.

    Parameters
    ----------
    coning_deg : array_like
        Hub coning angles (deg), each in [0, 45]; 0 is computed at 0.001 deg so
        that the modes keep the coned classification (flapping/tangential, each
        split into backward and forward waves) continuous with the rest.
    hub_radius_over_R : float, optional
        b/R (dimensionless); the standard net's (0.15, Sections II and X) by default.
    n_elements : int, optional
        Quadratic elements along the net.

    Returns
    -------
    ConingSweep
    """
    if hub_radius_over_R is None:
        hub_radius_over_R = STANDARD_NET.hub_radius_over_R
    cd = np.atleast_1d(v.check_range("coning_deg", coning_deg, 0.0, 45.0, "deg"))
    rows = []
    for c in cd:
        # a flat net is the limit; a tiny coning keeps the coupled classification
        m = net_modes("standard", hub_radius_over_R, coning_deg=max(float(c), 1e-3), n_modes=8,
                      n_elements=n_elements)
        fb = [f for f, k, d in zip(m.frequencies_per_rev, m.kinds, m.directions, strict=True)
              if k == "flapping" and d == "backward"]
        ff = [f for f, k, d in zip(m.frequencies_per_rev, m.kinds, m.directions, strict=True)
              if k == "flapping" and d == "forward"]
        rows.append((m.loading, fb[0] if fb else math.nan, ff[0] if ff else math.nan,
                     m.first_tangential_per_rev))
    a = np.array(rows)
    if not np.all(np.isfinite(a)):
        from rotornet_ctrl.errors import ComputationError

        raise ComputationError("a flapping mode of one direction was not among the 8 lowest modes")
    return ConingSweep(cd, a[:, 0], a[:, 1], a[:, 2], a[:, 3], float(hub_radius_over_R))


def hub_radius_for_frequency(target_per_rev, net="standard", n_elements=DEFAULT_N_ELEMENTS,
                             tol=1e-5):
    """Return the hub radius b/R giving the flat net's first out-of-plane mode a frequency.

    Used to ask which hub gives the 1.26 cycles/rev of the report's Fig 33 caption.

    Parameters
    ----------
    target_per_rev : float
        Frequency (cycles/rev, rotating frame), in (1, first frequency at b/R = 0.8).
    net : {"standard", "isotensoid"}, optional
        The flat net.
    n_elements : int, optional
        Quadratic elements along the net.
    tol : float, optional
        Tolerance on b/R.

    Returns
    -------
    float
        b/R (dimensionless).

    Raises
    ------
    ValueError
        If the target is not bracketed by b/R in [0, 0.8].
    """
    from scipy.optimize import brentq

    f_t = v.check_finite("target_per_rev", target_per_rev)
    v.check_choice("net", net, ("standard", "isotensoid"))

    def f(b):
        return net_modes(net, b, n_modes=1, n_elements=n_elements).first_out_of_plane_per_rev - f_t

    hi = f(0.8)
    if f_t <= 1.0 or hi <= 0:
        raise ValueError(f"target_per_rev = {f_t:.6g} is outside the range (1, {hi + f_t:.6g}) "
                         f"that b/R in [0, 0.8] gives for net {net!r}")
    return float(brentq(f, 0.0, 0.8, xtol=tol))


#: Relative tolerance within which a model frequency "matches" the Fig 33 caption's
#: 1.26 cycles/rev: the caption's three digits are worth 0.4 %; the model's tab and
#: hub idealisations (not the report's, which are not described) are worth a few
#: percent; 5 % covers both and still separates the candidates (which differ by > 10 %).
FIG33_MATCH_TOLERANCE = 0.05


def fig33_caption_comparison(hub_radius_over_R=None, target_per_rev=1.26,
                             n_elements=DEFAULT_N_ELEMENTS, tol=1e-6):
    """Compare the Fig 33 caption's frequency with the first flat modes of Fig 33 and Fig 34.

    The transcription of CR-247 prints "omega_bar = 1.26 CYCLES/REV." under Fig 33
    (first out-of-plane mode of a flat isotensoid disk); it may belong to Fig 34
    (first in-plane mode).  At the given hub radius this computes, for the flat
    isotensoid and the standard net, the first out-of-plane frequency (independent
    of the fibre modulus) and the first in-plane frequency at the default
    E/s_ref, and the E/s_ref at which the in-plane mode would be at the target
    (the in-plane frequency rises monotonically with E/s_ref).

    Parameters
    ----------
    hub_radius_over_R : float, optional
        b/R (dimensionless); the standard net's (0.15, Sections II and X) by default.
    target_per_rev : float, optional
        The caption's frequency (cycles/rev, rotating frame).
    n_elements : int, optional
        Quadratic elements along the net.
    tol : float, optional
        Relative tolerance on the E/s_ref root.

    Returns
    -------
    dict
        ``hub_radius_over_R``, ``target_per_rev``, ``match_tolerance_rel``
        (:data:`FIG33_MATCH_TOLERANCE`); per net (``"standard"``, ``"isotensoid"``):
        ``out_of_plane_per_rev``, ``in_plane_per_rev``, ``modulus_over_stress``
        (the default E/s_ref), ``modulus_over_stress_for_in_plane`` (E/s_ref giving
        the target; None if not in [10, 1e5]); ``matches``: the ``"<net> <kind>"``
        entries within the tolerance at the default modulus; ``verdict``: one sentence.
    """
    import math

    from scipy.optimize import brentq

    from rotornet_ctrl.vibration.modes import DEFAULT_MODULUS_OVER_STRESS

    b = STANDARD_NET.hub_radius_over_R if hub_radius_over_R is None else hub_radius_over_R
    f_t = v.check_positive("target_per_rev", target_per_rev)
    out = {"hub_radius_over_R": float(b), "target_per_rev": float(f_t),
           "match_tolerance_rel": FIG33_MATCH_TOLERANCE}
    matches = []
    for net in ("standard", "isotensoid"):
        m = net_modes(net, b, n_modes=1, n_elements=n_elements)

        def g(log_e, net=net):
            return net_modes(net, b, n_modes=1, n_elements=n_elements,
                             modulus_over_stress=math.exp(log_e)).first_in_plane_per_rev - f_t

        lo, hi = math.log(10.0), math.log(1e5)
        e_t = float(math.exp(brentq(g, lo, hi, xtol=tol))) if g(lo) * g(hi) < 0 else None
        out[net] = {"out_of_plane_per_rev": float(m.first_out_of_plane_per_rev),
                    "in_plane_per_rev": float(m.first_in_plane_per_rev),
                    "modulus_over_stress": float(DEFAULT_MODULUS_OVER_STRESS),
                    "modulus_over_stress_for_in_plane": e_t}
        for kind in ("out_of_plane", "in_plane"):
            if abs(out[net][f"{kind}_per_rev"] / f_t - 1.0) <= FIG33_MATCH_TOLERANCE:
                matches.append(f"{net} {kind.replace('_', '-')}")
    out["matches"] = matches
    iso, std = out["isotensoid"], out["standard"]
    out["verdict"] = (
        f"At b/R = {b:g} neither first mode is at {f_t:g} cycles/rev within "
        f"{FIG33_MATCH_TOLERANCE:.0%}" if not matches else
        f"At b/R = {b:g} within {FIG33_MATCH_TOLERANCE:.0%} of {f_t:g}: {', '.join(matches)}"
    ) + (
        f": the out-of-plane mode (Fig 33, independent of the fibre modulus) is at "
        f"{iso['out_of_plane_per_rev']:.3f} (isotensoid) and {std['out_of_plane_per_rev']:.3f} "
        f"(standard net), so {f_t:g} cannot be Fig 33's at this hub; the in-plane mode "
        f"(Fig 34) is at {iso['in_plane_per_rev']:.3f} and {std['in_plane_per_rev']:.3f} for "
        f"E/s_ref = {DEFAULT_MODULUS_OVER_STRESS:g} and would be at {f_t:g} for E/s_ref = "
        + (f"{iso['modulus_over_stress_for_in_plane']:.0f}"
           if iso["modulus_over_stress_for_in_plane"] else "(none)")
        + " (isotensoid) or "
        + (f"{std['modulus_over_stress_for_in_plane']:.0f}"
           if std["modulus_over_stress_for_in_plane"] else "(none)")
        + " (standard): the caption could be Fig 34's, for a fibre modulus the report does "
          "not state.")
    return out
