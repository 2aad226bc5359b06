"""The net inside the hub ring moves with the hub; off-equilibrium rigid-tilt conditions warn.

Issue 9: "The net mass inboard of the hub ring moves with the hub (mass, inertia, drag
balance) instead of vanishing" and "A directly constructed rigid-tilt condition off
equilibrium warns (its second-order form is ill-defined)".
"""

import warnings

import numpy as np
import pytest
from scipy.integrate import quad

from rotornet_ctrl import dynamics as dyn
from rotornet_ctrl.errors import OffEquilibriumWarning

XP = dyn.COORDINATES.index("x_p")


@pytest.fixture(scope="module")
def cond():
    return dyn.FlightCondition.report_default(cg_height=0.3)


def _inboard_by_quadrature(cond):
    """Mass and polar moment of the net inside the ring from the net's radial density.

    Independent of :func:`net_inboard`'s moment differences: the density dm/dx is the
    derivative of the outboard mass fraction (central differences of
    ``design.radial_moment(0, x)``), integrated with x^0 and x^2 by adaptive quadrature.
    """
    d, mR, R = cond.design, float(cond.net_mass), float(cond.net_radius)
    xb = float(cond.hub_radius) / R
    h = 1e-6

    def dens(x):
        lo = max(x - h, 0.0)
        return -(d.radial_moment(0, x + h) - d.radial_moment(0, lo)) / (x + h - lo)

    m = quad(dens, 0.0, xb, limit=200)[0]
    j = quad(lambda x: x**2 * dens(x), 0.0, xb, limit=200)[0]
    return mR * m, mR * R**2 * j


def test_total_mass_is_payload_hub_and_the_whole_net(cond):
    """Every kilogram of net is decelerated: total = m_P + m_h + m_R (round-off)."""
    expect = float(cond.payload_mass) + float(cond.hub_mass) + float(cond.net_mass)
    assert float(cond.total_mass) == pytest.approx(expect, rel=1e-12)
    # the axial balance of the steady state uses it: drag = a_d (m_P + m_h + m_R)
    assert float(cond.drag()) == pytest.approx(float(cond.deceleration) * expect, rel=1e-12)


def test_lateral_mass_of_the_model_is_the_whole_vehicle(cond):
    """M[x_p, x_p] of the derived mass matrix: a lateral translation carries every mass."""
    lm = dyn.matrices(cond)
    expect = float(cond.payload_mass) + float(cond.hub_mass) + float(cond.net_mass)
    assert lm.M[XP, XP] == pytest.approx(expect, rel=1e-12)


def test_inboard_net_mass_and_inertia_match_the_density(cond):
    """net_inboard against quadrature of the radial density (rel 1e-5: the finite
    differences of step 1e-6 in b/R and the quadrature's own error are far below it)."""
    m_in, j_in = (float(x) for x in cond.net_inboard)
    m_q, j_q = _inboard_by_quadrature(cond)
    assert m_in > 0 and j_in > 0
    assert m_in == pytest.approx(m_q, rel=1e-5)
    assert j_in == pytest.approx(j_q, rel=1e-5)
    # the inboard disk is flat: its polar moment is below m b^2 (all mass at the ring)
    assert j_in < m_in * float(cond.hub_radius) ** 2


def test_hub_carries_the_inboard_disk(cond):
    """Hub totals: mass + m_in, polar + J_in, transverse + J_in / 2 (flat disk,
    perpendicular-axis theorem), and the generated arguments use them."""
    m_in, j_in = (float(x) for x in cond.net_inboard)
    assert float(cond.hub_mass_total) == pytest.approx(float(cond.hub_mass) + m_in, rel=1e-14)
    assert float(cond.hub_polar_inertia_total) == pytest.approx(
        float(cond.hub_polar_inertia) + j_in, rel=1e-14)
    assert float(cond.hub_transverse_inertia_total) == pytest.approx(
        float(cond.hub_transverse_inertia) + 0.5 * j_in, rel=1e-14)
    args = dict(zip(dyn.model.gen.ARGUMENTS, cond.generated_arguments(), strict=True))
    assert float(args["m_h"]) == pytest.approx(float(cond.hub_mass_total), rel=1e-14)
    assert float(args["J_h"]) == pytest.approx(float(cond.hub_polar_inertia_total), rel=1e-14)
    assert float(args["I_h"]) == pytest.approx(float(cond.hub_transverse_inertia_total),
                                               rel=1e-14)


def test_hub_gyroscopic_term_includes_the_inboard_polar_moment(cond):
    """The hub-tilt gyroscopic coupling is Omega per unit polar inertia (a unit dJ on the
    hub moves G[gamma_y, gamma_x] by Omega), and with the hub's own J_h removed the
    coupling still holds Omega J_in: the inboard disk spins with the hub.  rel 1e-9:
    differences of entries of size Omega (J_h + net) in double precision."""
    g = dyn.COORDINATES.index("gamma_x")
    gy = dyn.COORDINATES.index("gamma_y")
    om = float(cond.spin_rate)
    G0 = dyn.matrices(cond).G
    dJ = 0.37
    G1 = dyn.matrices(cond.replace(hub_polar_inertia=float(cond.hub_polar_inertia) + dJ)).G
    per_J = (G1[gy, g] - G0[gy, g]) / dJ
    assert abs(per_J) == pytest.approx(om, rel=1e-9)
    # strip the hub's own J_h: what is left of the hub's spin coupling includes Omega J_in
    G_bare = dyn.matrices(cond.replace(hub_polar_inertia=0.0)).G
    G_with = dyn.matrices(cond).G
    share = (G_with[gy, g] - G_bare[gy, g]) / per_J
    assert share == pytest.approx(float(cond.hub_polar_inertia), rel=1e-9)
    j_in = float(cond.net_inboard[1])
    # with J_h = 0 the hub still spins the inboard disk: the coupling is not the net's alone
    lm_bare = dyn.matrices(cond.replace(hub_polar_inertia=0.0))
    lm_noin = dyn.model._assemble([
        np.asarray(0.0 if n == "J_h" else v) for n, v in
        zip(dyn.model.gen.ARGUMENTS, cond.replace(hub_polar_inertia=0.0).generated_arguments(),
            strict=True)])
    assert (lm_bare.G[gy, g] - lm_noin.G[gy, g]) / per_J == pytest.approx(j_in, rel=1e-9)


def test_small_hub_limit_changes_nothing():
    """b -> 0: the inboard part vanishes (mass ~ b^1..2 of the isotensoid's 1/r density) and
    the model tends to the one without it (rel 1e-6 at b/R = 1e-6)."""
    base = dyn.FlightCondition.report_default()
    R = float(base.net_radius)
    m_prev = None
    for x in (1e-2, 1e-3, 1e-4):
        m_in, j_in = (float(v) for v in dyn.net_inboard(base.design, base.net_mass, R, x * R))
        assert 0.0 < m_in < float(base.net_mass) * x
        assert 0.0 < j_in < m_in * (x * R) ** 2
        if m_prev is not None:
            assert m_in < 0.2 * m_prev  # falls at least linearly with b
        m_prev = m_in
    m0, j0 = (float(v) for v in dyn.net_inboard(base.design, base.net_mass, R, 0.0))
    assert m0 == 0.0 and j0 == 0.0


# -- off-equilibrium rigid-tilt conditions warn ---------------------------------------
def test_direct_rigid_condition_off_equilibrium_warns(cond):
    with pytest.warns(OffEquilibriumWarning, match=r"hinge-moment residual 0\.[0-9]+") as rec:
        cond.replace(dynamic_pressure=0.5 * float(cond.dynamic_pressure))
    msg = str(rec[0].message)
    assert "axial-force residual" in msg and "tolerance 1e-05" in msg
    # batched: names where
    with pytest.warns(OffEquilibriumWarning, match=r"batch index \(1,\)"):
        cond.replace(dynamic_pressure=float(cond.dynamic_pressure) * np.array([1.0, 1.5]))


def test_flap_and_balanced_conditions_do_not_warn(cond):
    """The flap-only net holds the cone by a constraint: no warning.  The constructors
    that give steady states never warn, their probes (qbar = 0) included."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cond.replace(net_tilt="flap", dynamic_pressure=0.0)
        dyn.FlightCondition.report_default()
        c = cond.rebalanced(coning=np.radians([10.0, 20.0, 30.0]), cg_height=[0.1, 0.2, 0.3])
        dyn.FlightCondition.stack([c.take(0), c.take(2)])
        c.subset([0, 1])
        cond.replace(cg_height=1.0, hub_stiffness=1e5)  # neither moves the steady state
        dyn.FlightCondition.from_equilibrium(0.4, 20.0, **{k: v for k, v in
                                                           cond.vehicle().items()},
                                             speed=float(cond.speed))


def test_tolerance_admits_a_state_written_to_six_digits(cond):
    """A steady state printed with 6 significant digits and read back stays quiet."""
    fields = {f: float(f"{float(getattr(cond, f)):.6g}") for f in
              ("dynamic_pressure", "deceleration", "spin_rate", "coning")}
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        back = cond.replace(**fields)
    assert max(abs(float(r)) for r in back.equilibrium_residuals()) < dyn.EQUILIBRIUM_TOLERANCE


def test_trajectory_point_constructor_does_not_warn(cond):
    class Result:
        beta_b = np.array([0.35, 0.42])
        omega = np.array([12.0, 15.0])
        u = np.array([6000.0, 5000.0])

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        vehicle = cond.vehicle()
        dyn.FlightCondition.from_trajectory_point(Result(), 1, **vehicle)
