"""The violent instability (CR-247 Section IX, Fig 37) against its static estimate.

Static estimate (derivations/README.md, "Static estimate of the violent
instability"): the column load N m_P g h on the payload tilted about the hub
against the hub stiffness of the ring tension, (1/2) F_t b cos(beta) with
F_t sin(beta) = N m_P g, gives h_c = (1/2) b cot(beta) -- independent of N and
Omega, growing linearly with b.  The model's boundary is found by scanning the cg
height; the tests pin down what the README reports, for the default rigid-tilt net
(CR-247 Section IX) and for the flap-only net kept for comparison: the boundary
grows with b (flap-only: slope within 20 % of (1/2) cot(beta); rigid tilt: within
12 % below the estimate with the rigid generators' actual radial hinge pull), the
model's boundary sits at its own zero-stiffness (det K = 0) point, the mode is born
at a slow whirl frequency, the boundary does not depend on the spin rate, and only
the flap-only net diverges with the cg on the hub plane.
"""

import math

import numpy as np
import pytest

from rotornet_ctrl import dynamics as dyn

BASE = dyn.FlightCondition.report_default(cg_height=0.0)
R = float(BASE.net_radius)
HS = np.linspace(-8.0, 8.0, 1601)


def _condition(beta_deg, b_over_R, h, spin=None, net_tilt="rigid"):
    kw = {f: getattr(BASE, f) for f in (
        "payload_mass", "payload_inertia", "hub_stiffness", "hub_damping",
        "hub_polar_inertia", "hub_transverse_inertia", "hub_mass", "net_mass",
        "net_radius", "design")}
    return dyn.FlightCondition.from_equilibrium(
        math.radians(beta_deg), BASE.spin_rate if spin is None else spin,
        speed=BASE.speed, hub_radius=b_over_R * R, cg_height=h, net_tilt=net_tilt, **kw)


def violent_boundary(beta_deg, b_over_R, spin=None, net_tilt="rigid"):
    """Return (h_c, onset whirl frequency) of the violent mode from a scan in h.

    The violent root grows as sqrt(h - h_c) past a coalescence; h_c is extrapolated
    from sigma^2, linear in h near the onset, using the first scan points where the
    growth exceeds 0.02 Omega (the mild spiral mode stays below 1e-4 Omega).
    """
    c = _condition(beta_deg, b_over_R, HS, spin, net_tilt)
    ev = dyn.complex_form(c).eigenvalues()
    ev = np.where(np.abs(ev) < 1e-9, -np.inf + 0j, ev)  # the exact translation root
    top = np.take_along_axis(ev, np.argmax(ev.real, -1)[:, None], -1)[:, 0]
    om = float(c.spin_rate)
    j = int(np.argmax(top.real > 0.02 * om))
    assert j > 0, "unstable over the whole scan"
    s1, s2 = top.real[j] ** 2, top.real[j + 3] ** 2
    hc = HS[j] - s1 * (HS[j + 3] - HS[j]) / (s2 - s1)
    return hc, top.imag[j]


def static_boundary(beta_deg, b_over_R):
    """Return h where det of the displacement matrix over (alpha, gamma, eta) changes sign."""
    c = _condition(beta_deg, b_over_R, HS)
    det = np.linalg.det(dyn.matrices(c).stiffness[:, 1:4, 1:4])
    k = np.flatnonzero(np.sign(det[:-1]) != np.sign(det[1:]))
    assert len(k) == 1
    k = k[0]
    return HS[k] - det[k] * (HS[k + 1] - HS[k]) / (det[k + 1] - det[k])


def test_default_condition_is_rigid_tilt():
    assert BASE.net_tilt == "rigid"


@pytest.mark.parametrize("beta_deg", [10.0, 15.0, 20.0])
def test_flap_only_critical_height_grows_with_hub_radius_like_the_estimate(beta_deg):
    """Flap-only net (``net_tilt="flap"``, kept for comparison)."""
    bR = np.array([0.10, 0.15, 0.20, 0.25, 0.30])
    hc = np.array([violent_boundary(beta_deg, x, net_tilt="flap")[0] for x in bR])
    assert np.all(np.diff(hc) > 0)  # the deleterious cg height is offset by a larger hub
    slope = np.polyfit(bR * R, hc, 1)[0]
    est = 0.5 / math.tan(math.radians(beta_deg))
    # measured 0.84-0.88 of the estimate (README table); 20 % is the claim
    assert 0.8 < slope / est < 1.0
    # the offset: the model's boundary lies below the estimate at every b
    assert np.all(hc < 0.5 * bR * R / math.tan(math.radians(beta_deg)))


def _ring_pull_estimate(beta_deg, b_over_R):
    """(1/2) b F_r / (a_d m_P) (m): the static estimate with the model's ring pull.

    The estimate's F_t cos(beta) (a pure tension, F_t sin(beta) = N m_P g) replaced by
    the radial pull F_r that the rigid generators actually put on the hub ring, from
    the steady state by hand: centrifugal Omega^2 (b Mn0 + cos(beta) Mn1) less the
    radial component of the Newtonian pressure 2 qbar cos^2(beta) on the area
    2 pi (b A0 + cos(beta) A1), sin(beta) of it.  (The rigid generators carry shear,
    so their hinge force is not along the generator: F_r = 0.84-0.91 F_t cos(beta).)
    """
    c = _condition(beta_deg, b_over_R, 0.0)
    be, om = float(c.coning), float(c.spin_rate)
    q, a_d, b = float(c.dynamic_pressure), float(c.deceleration), float(c.hub_radius)
    Mn0, Mn1, _ = (float(x) for x in c.net_moments)
    A0, A1 = float(c.area_moments[0]), float(c.area_moments[1])
    F_r = (om**2 * (b * Mn0 + math.cos(be) * Mn1)
           - 2 * q * math.cos(be) ** 2 * math.sin(be) * 2 * math.pi * (b * A0 + math.cos(be) * A1))
    return 0.5 * b * F_r / (a_d * float(c.payload_mass))


@pytest.mark.parametrize("beta_deg", [10.0, 20.0, 30.0])
def test_rigid_tilt_critical_height_against_the_ring_pull_estimate(beta_deg):
    """Rigid tilt (the default): no coning softening, so the static estimate holds.

    With the (nearly) rigid tilt the hub turns under a held net against the ring
    term alone (the flap-only coning softening is gone, ``tests/test_dynamics.py``),
    so the estimate needs no correction beyond using the real ring pull F_r: the
    model's h_c lies 2-8 % below (1/2) b F_r / (a_d m_P) (measured at beta = 10-30
    deg, b/R = 0.1-0.3; ``derivations/out/divergence_boundary.csv``).  The gap grows
    with b: the finite hub spring k_h (h_static < h_locked) and, at low coning, the
    gyroscopic coupling (onset below the static point) lower h_c, while the hub-locked
    static point lies above the estimate there (terms beyond first order in b).
    Bound: within 12 % below, at every b (the estimate is first order in b).  Against the plain (1/2) b cot(beta) the slope is 0.75-0.81
    (F_r / (F_t cos beta) = 0.84-0.91 times the hub-spring softening).
    """
    bR = np.array([0.10, 0.15, 0.20, 0.25, 0.30])
    hc = np.array([violent_boundary(beta_deg, x)[0] for x in bR])
    assert np.all(hc > 0)              # positive at every b: stable on the hub plane
    assert np.all(np.diff(hc) > 0)     # the deleterious cg height is offset by a larger hub
    est = np.array([_ring_pull_estimate(beta_deg, x) for x in bR])
    assert np.all((hc / est > 0.88) & (hc / est < 1.0))
    slope = np.polyfit(bR * R, hc, 1)[0]
    assert 0.7 < slope / (0.5 / math.tan(math.radians(beta_deg))) < 0.85


@pytest.mark.parametrize("beta_deg, b_over_R", [(10.0, 0.1), (15.0, 0.2), (20.0, 0.3)])
def test_boundary_is_quasi_static(beta_deg, b_over_R):
    """The violent mode sets in where the stiffness loses definiteness (det K = 0).

    It is born as a coalescence of two slow whirl roots (frequency a few % of
    Omega, not zero: gyroscopic coupling), within 0.1 R of the static point in h.
    """
    hc, freq = violent_boundary(beta_deg, b_over_R)
    hs = static_boundary(beta_deg, b_over_R)
    assert abs(hc - hs) < 0.1 * R
    om = float(BASE.spin_rate)
    assert 0.0 < abs(freq) < 0.06 * om


def _locked_static(c):
    """h where det of the hub-locked displacement matrix over (alpha, eta) changes sign."""
    lk = dyn.hub_locked(dyn.matrices(c))
    det = np.linalg.det(lk.stiffness[:, 1:3, 1:3])
    k = np.flatnonzero(np.sign(det[:-1]) != np.sign(det[1:]))[0]
    return HS[k] - det[k] * (HS[k + 1] - HS[k]) / (det[k + 1] - det[k])


def test_locked_hub_static_boundary_independent_of_spin_rate():
    """With the hub locked every stiffness scales as Omega^2, so h_c cannot depend on it.

    Centrifugal terms ~ Omega^2; qbar ~ Omega^2 (hinge balance) and a_d ~ qbar.  The
    finite hub spring k_h does not scale, which is why the flexible-hub boundary
    moves with Omega (a softer hub, relative to the spin stiffness, lowers h_c).
    """
    c1 = _condition(15.0, 0.2, HS)
    c2 = _condition(15.0, 0.2, HS, spin=2 * float(BASE.spin_rate))
    h1, h2 = _locked_static(c1), _locked_static(c2)
    # rounding only (the interpolation is linear between the same scan points)
    assert h2 == pytest.approx(h1, abs=1e-9)
    # the flexible hub's boundary lies below the locked one and approaches it as
    # the spin stiffness falls relative to k_h (lower spin)
    flex_fast = static_boundary(15.0, 0.2)
    assert flex_fast < h1


@pytest.mark.parametrize("net_tilt, h, b_over_R", [("rigid", 1.0, 0.075), ("flap", 0.5, 0.15)])
def test_high_coning_is_violently_unstable_and_low_coning_is_not(net_tilt, h, b_over_R):
    """Fig 37's trend: at fixed cg height and hub radius, instability at high coning.

    Both kinematics, each at a cg height between its boundaries at 10 and 30 deg
    (rigid, b/R = 0.075: h_c = 1.46 and 0.42 m; flap, b/R = 0.15: h_c = 2.4 m at 10
    deg, unstable at any h at 30 deg).
    """
    hc_low = violent_boundary(10.0, b_over_R, net_tilt=net_tilt)[0]
    assert h < hc_low
    c = _condition(30.0, b_over_R, h, net_tilt=net_tilt)
    ev = dyn.complex_form(c).eigenvalues()
    assert ev.real.max() > 0.1 * float(c.spin_rate)


@pytest.mark.parametrize("beta_deg", [25.0, 30.0, 40.0])
def test_cg_on_hub_plane_diverges_only_with_flap_only_net(beta_deg):
    """cg on the hub plane (h = 0), b/R = 0.075, high coning.

    Flap-only: violently unstable (growth > 0.1 Omega; measured 0.19-0.31 Omega) --
    the coning softening -(1/2) Omega^2 Mn2 sin^2(beta) outweighs the ring term,
    which the report does not find.  Rigid tilt (the report's kinematics, CR-247
    Section IX: the violent instability occurs "when the center of gravity ... is
    located off of the hub plane"): every root but the exact translation root has a
    negative real part (measured max -3.6e-5 to -1.4e-4 Omega; compared with 0, the
    statement itself).
    """
    flap = _condition(beta_deg, 0.075, 0.0, net_tilt="flap")
    om = float(flap.spin_rate)
    assert dyn.complex_form(flap).eigenvalues().real.max() > 0.1 * om
    ev = dyn.complex_form(_condition(beta_deg, 0.075, 0.0)).eigenvalues()
    ev = ev[np.abs(ev) > 1e-9 * om]
    assert ev.real.max() < 0


def test_mild_spiral_mode_at_low_coning():
    """At low coning and cg in the hub plane a slow regressive whirl is barely unstable.

    CR-247: "a mild spiral instability ... relative motion between the rotor disk
    and the payload is small".  Growth below 1e-4 Omega; whirl against the spin.
    """
    c = _condition(5.0, 0.075, 0.0)
    cm = dyn.complex_form(c)
    w, V = np.linalg.eig(cm.A)
    w = np.where(np.abs(w) < 1e-9, -np.inf + 0j, w)
    k = int(np.argmax(w.real))
    om = float(c.spin_rate)
    assert 0 < w[k].real < 1e-4 * om
    assert w[k].imag < 0  # regressive (against the spin)
    alpha, gamma, eta = (abs(V[i, k]) for i in (1, 2, 3))
    # net tilt relative to the hub and hub tilt small beside the payload attitude
    assert gamma < 0.1 * alpha and eta < 0.5 * alpha
