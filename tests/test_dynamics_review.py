"""Review checks of the 8-DOF model against hand results derived independently of it.

Each expected value is written out here from first principles (a hinge-moment
balance, a kinetic energy, rigid-body inertia, the ring-tension argument of
``derivations/README.md``), not taken from the derivation's matrices.  The
conditions are steady states of the model itself (hinge balance solved for the
dynamic pressure), because the stiffness about a state that is not an
equilibrium depends on how the coordinates are parametrised at second order.
"""

import math

import numpy as np
import pytest

from rotornet_ctrl import dynamics as dyn
from rotornet_ctrl.dynamics import _generated as gen
from rotornet_ctrl.errors import OffEquilibriumWarning

ETA = dyn.COORDINATES.index("eta_x")
ETA_Y = dyn.COORDINATES.index("eta_y")
# payload + hub tilted together about the payload cg (x_p = 0, alpha = 1, gamma = 0)
# while the net keeps its absolute attitude (eta = -1): the hub tilts under a held net
HUB_UNDER_HELD_NET = np.array([0.0, 1.0, 0.0, -1.0])


def _balanced(base, **changes):
    """``base`` with ``changes`` and the dynamic pressure that balances the hinge moments.

    Built as a flap-only condition (never checked) and given back its net tilt at the
    end, so a rigid-tilt result is checked once: hinge balanced, axial force balanced
    only if the deceleration still matches the drag (it does not where a test sets it to
    0 on purpose; that condition warns, OffEquilibriumWarning, naming the axial force).
    """
    cond = base.replace(net_tilt="flap", **changes)
    cf, ha, hd, _ = gen.equilibrium_terms(*cond.generated_arguments())
    q = -(cf + float(cond.deceleration) * hd) / ha
    return cond.replace(dynamic_pressure=float(q), net_tilt=base.net_tilt)


def _balanced_axially_off(base, **changes):
    """:func:`_balanced` for a rigid-tilt state whose deceleration is set off the drag."""
    with pytest.warns(OffEquilibriumWarning, match="axial-force") as rec:
        cond = _balanced(base, **changes)
    assert all("hinge-moment" not in str(w.message) for w in rec)
    return cond


def _hand_hinge_moment(cond, theta):
    """Collective hinge moment of the whole net at generator angle theta (N m).

    Written from the forces on one generator (positive: increases the coning):
    centrifugal Omega^2 r dm at arm s sin(theta) (r = b + s cos theta), Newtonian
    pressure 2 qbar cos^2(theta) on the windward cone, area r ds dpsi, arm s, and
    the deceleration field a_d dm along +Z at arm s cos(theta); over 2 pi azimuth.
    """
    om, q, a = (float(x) for x in (cond.spin_rate, cond.dynamic_pressure, cond.deceleration))
    b = float(cond.hub_radius)
    _, mn1, mn2 = (float(x) for x in cond.net_moments)
    _, a1, a2, _ = (float(x) for x in cond.area_moments)
    c, s = math.cos(theta), math.sin(theta)
    centrifugal = -om**2 * s * (b * mn1 + c * mn2)
    pressure = 2 * math.pi * 2 * q * c**2 * (b * a1 + c * a2)
    deceleration = -a * mn1 * c
    return centrifugal + pressure + deceleration


@pytest.mark.parametrize("beta_deg, b_over_R", [(10, 0.075), (25, 0.075), (25, 0.2), (30, 0.15)])
def test_aero_on_cyclic_flap_stiffness_equals_hand_hinge_derivative(beta_deg, b_over_R):
    """Flap-only net, hub and payload held: K[eta, eta] = (k_coll - Omega^2 Mn2) / 2.

    k_coll = -dH/dtheta of the hand hinge moment (centrifugal + Newtonian + the
    deceleration field) is the rotating-frame stiffness of a generator; the cyclic
    (cos psi) pattern carries half of it, and the non-rotating frame subtracts the
    1/rev term Omega^2 M_eta = Omega^2 Mn2 / 2.  This is the aerodynamic flap
    stiffness the review asked about: it is in the model, with the right sign (at
    25 deg the cyclic flap is 1.15/rev with aerodynamics, 0.86/rev without).
    Tolerance 1e-7: central differences with step 1e-5 rad (truncation ~1e-11,
    rounding ~1e-10 relative).
    """
    base = dyn.FlightCondition.report_default(coning=math.radians(beta_deg), net_tilt="flap")
    cond = _balanced(base, hub_radius=b_over_R * float(base.net_radius))
    beta = float(cond.coning)
    assert abs(_hand_hinge_moment(cond, beta)) < 1e-9 * abs(
        float(cond.spin_rate) ** 2 * float(cond.net_moments[2]))
    d = 1e-5
    k_coll = -(_hand_hinge_moment(cond, beta + d) - _hand_hinge_moment(cond, beta - d)) / (2 * d)
    om2_mn2 = float(cond.spin_rate) ** 2 * float(cond.net_moments[2])
    lm = dyn.matrices(cond)
    assert lm.stiffness[ETA, ETA] == pytest.approx((k_coll - om2_mn2) / 2, rel=1e-7)
    # the cyclic flap of the two planes is isotropic: no cross stiffness eta_x -> eta_y
    assert abs(lm.stiffness[ETA_Y, ETA]) < 1e-9 * om2_mn2


@pytest.mark.parametrize("beta_deg", [10.0, 25.0, 40.0])
def test_hub_on_axis_newtonian_flap_frequency_is_one_plus_sin_squared(beta_deg):
    """b = 0, no deceleration, pressure balancing the centrifugal moment: nu^2 = 1 + sin^2 beta.

    Hand result: H = -Omega^2 I sin(t) cos(t) + K cos^3(t) (the cone's area element
    r = s cos t carries one cos t beyond the pressure's cos^2 t), K = Omega^2 I
    tan(beta) / cos(beta) at the balance, so -dH/dt = Omega^2 I (cos 2beta + 3 sin^2
    beta) = Omega^2 I (1 + sin^2 beta).  (With an area fixed in t the same steps give
    exactly 1/rev.)  Either way the Newtonian stiffness lifts the coned flap above
    the centrifugal-only sqrt(cos 2 beta).  Tolerance 1e-10: closed form, rounding only.
    """
    base = dyn.FlightCondition.report_default(coning=math.radians(beta_deg), net_tilt="flap")
    cond = _balanced(base, hub_radius=0.0, deceleration=0.0)
    lm = dyn.matrices(cond)
    om = float(cond.spin_rate)
    nu2 = 1 + lm.stiffness[ETA, ETA] / (lm.M[ETA, ETA] * om**2)
    assert nu2 == pytest.approx(1 + math.sin(math.radians(beta_deg)) ** 2, rel=1e-10)


@pytest.mark.parametrize("b_over_R", [0.0, 0.075, 0.2])
def test_centrifugal_stiffness_of_the_held_net_from_the_kinetic_energy(b_over_R):
    """Flap-only net: the Omega^2 part of the hub-under-held-net stiffness.

    Hand result: the spin velocity Omega dr/dpsi of a generator flapping beta +
    eta cos psi has |dr/dpsi|^2 = (b + s cos theta)^2 + s^2 eta^2 sin^2 psi; its
    psi-average is quadratic in eta with coefficient (Omega^2/4)(2 Mn2 sin^2 beta
    - b cos beta Mn1) in T, i.e. a stiffness Omega^2 (b cos beta Mn1 / 2 - Mn2
    sin^2 beta).  The hub tilt itself does not change |dr/dpsi|.  This is the
    "coning softening" (-Omega^2 Mn2 sin^2 beta) against the ring term.
    Tolerance 1e-12: exact expression, rounding only.
    """
    base = dyn.FlightCondition.report_default(net_tilt="flap")
    cond = base.replace(hub_radius=b_over_R * float(base.net_radius))
    lm = dyn.matrices(cond)
    k = HUB_UNDER_HELD_NET @ lm.parts["K_inertia"][:4, :4] @ HUB_UNDER_HELD_NET
    om, b, beta = float(cond.spin_rate), float(cond.hub_radius), float(cond.coning)
    _, mn1, mn2 = (float(x) for x in cond.net_moments)
    hand = om**2 * (b * math.cos(beta) * mn1 / 2 - mn2 * math.sin(beta) ** 2)
    assert k == pytest.approx(hand, rel=1e-12)


@pytest.mark.parametrize("beta_deg", [10.0, 25.0])
def test_rigid_tilt_net_on_the_axis_is_a_gimbal(beta_deg):
    """Rigid-tilt net, b = 0, balanced, cg on the hub: the hub tilts freely under a held net.

    With b = 0 the (nearly) rigid tilt is exact: a rigid cone pivoted at its apex,
    whose geometry, pressure and kinetic energy do not change when the hub turns
    under it, so the stiffness is zero (flap-only instead: -(1/2) Omega^2 Mn2
    sin^2 beta, the hub pushed away from the net).  Its inertia is the rigid cone's:
    transverse about the apex Mn2 (cos^2 beta / 2 + sin^2 beta), gyroscopic term
    Omega x the polar Mn2 cos^2 beta.  Tolerance 1e-9 of Omega^2 Mn2 (rounding of
    terms of that size that cancel).
    """
    base = dyn.FlightCondition.report_default(coning=math.radians(beta_deg), cg_height=0.0,
                                              net_tilt="rigid")
    cond = _balanced_axially_off(base, hub_radius=0.0, deceleration=0.0)
    lm = dyn.matrices(cond)
    om, beta = float(cond.spin_rate), float(cond.coning)
    mn2 = float(cond.net_moments[2])
    scale = om**2 * mn2
    k = HUB_UNDER_HELD_NET @ lm.stiffness[:4, :4] @ HUB_UNDER_HELD_NET
    assert abs(k) < 1e-9 * scale
    assert lm.M[ETA, ETA] == pytest.approx(mn2 * (math.cos(beta) ** 2 / 2 + math.sin(beta) ** 2),
                                           rel=1e-12)
    assert lm.G[ETA_Y, ETA] == pytest.approx(-om * mn2 * math.cos(beta) ** 2, rel=1e-12)
    flap = dyn.matrices(cond.replace(net_tilt="flap"))
    k_flap = HUB_UNDER_HELD_NET @ flap.stiffness[:4, :4] @ HUB_UNDER_HELD_NET
    assert k_flap == pytest.approx(-0.5 * scale * math.sin(beta) ** 2, rel=1e-9)


@pytest.mark.parametrize("beta_deg", [10.0, 25.0])
def test_rigid_tilt_hub_stiffness_is_the_ring_tension_term(beta_deg):
    """Rigid-tilt net: hub stiffness under a held net -> (1/2) b F_r as b -> 0.

    Ring argument (README, "Static estimate"): hinge forces of total radial pull F_r
    fixed in direction, hinge points moved axially by -theta b cos psi, give the
    restoring moment (1/2) F_r b theta.  F_r by hand: centrifugal Omega^2 (b Mn0 +
    cos beta Mn1) outward less the pressure's inward 4 pi qbar cos^2 sin beta (b A0 +
    cos beta A1).  (Only the radial pull enters; the rigid generator's hinge force
    is not along the generator, so F_t cos beta from the axial balance is 13-15 %
    high here.)  The ratio model / hand is 1 + O(b / R) (0.99 at b/R = 0.005);
    Richardson extrapolation from b/R = 0.005 and 0.0025 removes the linear term;
    tolerance 2e-3 for the O((b/R)^2) remainder.
    """
    base = dyn.FlightCondition.report_default(coning=math.radians(beta_deg), cg_height=0.0,
                                              net_tilt="rigid")

    def ratio(b_over_R):
        cond = _balanced_axially_off(base, hub_radius=b_over_R * float(base.net_radius),
                                     deceleration=0.0)
        lm = dyn.matrices(cond)
        k = HUB_UNDER_HELD_NET @ lm.stiffness[:4, :4] @ HUB_UNDER_HELD_NET
        om, q, b, beta = (float(x) for x in (cond.spin_rate, cond.dynamic_pressure,
                                             cond.hub_radius, cond.coning))
        mn0, mn1, _ = (float(x) for x in cond.net_moments)
        a0, a1, _, _ = (float(x) for x in cond.area_moments)
        f_r = (om**2 * (b * mn0 + math.cos(beta) * mn1)
               - 4 * math.pi * q * math.cos(beta) ** 2 * math.sin(beta)
               * (b * a0 + math.cos(beta) * a1))
        return k / (0.5 * b * f_r)

    r1, r2 = ratio(0.005), ratio(0.0025)
    assert 0.97 < r1 < 1.0
    assert 2 * r2 - r1 == pytest.approx(1.0, abs=2e-3)


def test_rigid_tilt_report_vehicle_stable_on_the_hub_plane_divergent_aft():
    """The report's vehicle at 25 deg: rigid-tilt net stable for h = 0, divergent at h = 2 m.

    CR-247 Section IX: the violent divergence "occurs at high coning angles when the
    center of gravity of the payload is located off of the hub plane", offset by hub
    radius.  At the report's b/R = 0.15 (b = 1.154 m) the static estimate
    (1/2) b cot(beta) = 1.24 m lies between 0 and 2 m (the model's boundary is 1.05 m,
    derivations/README.md; 1 m, the former b/R = 0.075 test point, is now inside it).
    The flap-only net diverges at both.  Thresholds: the translation root is exactly
    0 (|Re| < 1e-9 Omega); the divergence grows at > 0.1 Omega (measured 0.17 Omega
    rigid, 0.30 Omega flap at 2 m).
    """
    for tilt, stable_at_zero in (("rigid", True), ("flap", False)):
        cond = dyn.FlightCondition.report_default(net_tilt=tilt)
        assert float(cond.hub_radius / cond.net_radius) == pytest.approx(0.15, rel=1e-12)
        om = float(cond.spin_rate)
        top = [dyn.complex_form(cond.replace(cg_height=h)).eigenvalues().real.max()
               for h in (0.0, 2.0)]
        assert (top[0] < 1e-9 * om) == stable_at_zero
        assert top[1] > 0.1 * om


def test_net_tilt_is_validated():
    with pytest.raises(ValueError, match="net_tilt"):
        dyn.FlightCondition.report_default(net_tilt="membrane")
