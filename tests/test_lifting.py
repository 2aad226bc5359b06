"""3-DOF lifting entry over a spherical planet (rotornet_ctrl.entry.lifting)."""

import math

import numpy as np
import pytest

from rotornet_ctrl.aero.table import aero_table
from rotornet_ctrl.entry import load_case, simulate
from rotornet_ctrl.entry import programs as pg
from rotornet_ctrl.entry.lifting import simulate_lifting
from rotornet_ctrl.entry.rotor import RotorModel


@pytest.fixture(scope="module")
def case():
    return load_case("cr247-table1")


def _close(a, b, rel):
    assert a == pytest.approx(b, rel=rel)


def test_zero_lift_is_the_planar_simulator(case):
    # Same equations, same integrator (DOP853, rtol 1e-8); the 3-DOF state has four more
    # components in the error norm, so the steps differ: agreement to 1e-6 (100 x rtol).
    p = simulate(case)
    q = simulate_lifting(case).entry
    assert q.termination_kind == p.termination_kind
    for a, b in ((q.max_deceleration.value, p.max_deceleration.value),
                 (q.max_temperature.value, p.max_temperature.value),
                 (q.range[-1], p.range[-1]), (q.t[-1], p.t[-1])):
        _close(a, b, 1e-6)
    # where the peaks are (refined on the dense output, 1e-6 s)
    _close(q.max_deceleration.h, p.max_deceleration.h, 1e-6)
    _close(q.max_temperature.u, p.max_temperature.u, 1e-6)


def test_in_plane_lift_is_the_planar_simulator(case):
    # constant L/D = 0.1 from the program (no aerodynamic table): the planar eq 14 lift term
    rotor = RotorModel(case.rotor)
    p = simulate(case, pg.ConstantDrag(rotor, 1.75, 0.1))
    q = simulate_lifting(case, pg.ConstantDrag(rotor, 1.75, 0.1)).entry
    _close(q.max_deceleration.value, p.max_deceleration.value, 1e-6)
    _close(q.range[-1], p.range[-1], 1e-6)


def test_energy_budget_with_banked_lift(case):
    # Non-rotating planet: lift does no work, so u^2/2 - g0 rp^2/r + drag work is constant.
    # Tolerance 1e-7 of |E|: integration error at rtol 1e-8 over ~500 steps.
    res = simulate_lifting(case, aero=aero_table(), alpha0=math.radians(10.0),
                           bank=math.radians(60.0), track_drag_work=True)
    e = res.entry
    mu = case.planet.surface_gravity * case.planet.radius**2
    energy = e.u**2 / 2 - mu / (case.planet.radius + e.h) + res.drag_work
    assert np.max(np.abs(energy - energy[0])) < 1e-7 * abs(energy[0])
    assert res.crossrange[-1] > 10e3            # banked lift turns the path
    assert abs(res.psi[-1]) > math.radians(5.0)


def test_zero_lift_on_a_tilted_great_circle(case):
    # Heading 30 deg off the reference circle, no lift: the path is a great circle, so
    # its great-circle distance from the start equals the planar range (spherical
    # kinematics of downrange/crossrange); tolerance 1e-6 as above.
    p = simulate(case)
    q = simulate_lifting(case, heading0=math.radians(30.0))
    rp = case.planet.radius
    lam = q.entry.range[-1] / rp
    chi = q.crossrange[-1] / rp
    dist = rp * math.acos(math.cos(chi) * math.cos(lam))
    assert dist == pytest.approx(p.range[-1], rel=1e-6)
    # spherical sine rule on the right triangle: sin(chi) = sin(d/rp) sin(psi0)
    assert math.sin(chi) == pytest.approx(math.sin(dist / rp) * 0.5, rel=1e-6)


def test_bad_lifting_parameters(case):
    with pytest.raises(ValueError, match="alpha0"):
        simulate_lifting(case, aero=aero_table(), alpha0=math.radians(60.0))
    with pytest.raises(ValueError, match="attitude_time_constant"):
        simulate_lifting(case, attitude_time_constant=0.0)


def test_spin_control_alongside_zero_lift_is_the_planar_closed_loop():
    # The spin-control issue's controller flown by the 3-DOF vehicle (guidance none, no
    # lift: incidence 0) against the same controller in its own planar closed loop
    # (guidance.spin.run_closed_loop): same equations, so the same run to 1e-5 (the
    # zero-lift tolerance of 1e-6 above, relaxed 10 x: C_D here is the aerodynamic
    # table's at alpha = 0, the coned table's to 20 BVP_TOL, and the controller's PI
    # states join the error norm).  The costs (impulse, least margin) are read from the
    # controller's states at their place in each state vector.
    from rotornet_ctrl.actuators import make_actuator
    from rotornet_ctrl.guidance.glide import fly_case_with_spin_control
    from rotornet_ctrl.guidance.spin import run_closed_loop

    c = load_case("cr247-table1-lift")
    act = make_actuator("rim-rockets", c.radius)
    lift, spec, cl = fly_case_with_spin_control(c, act, "none")
    ref = run_closed_loop(c, make_actuator("rim-rockets", c.radius))
    assert spec.kind == "none" and np.all(lift.alpha == 0.0)
    assert cl.entry is lift.entry
    assert lift.entry.termination_kind == ref.entry.termination_kind
    for a, b in ((lift.entry.max_deceleration.value, ref.entry.max_deceleration.value),
                 (lift.entry.max_temperature.value, ref.entry.max_temperature.value),
                 (lift.entry.range[-1], ref.entry.range[-1]),
                 (cl.max_coning_deg, ref.max_coning_deg)):
        _close(a, b, 1e-5)
    # the least margin is the minimum over the history rows, which fall at other times in
    # the two runs (0.5 s apart at most): the sampling alone moves it by up to
    # (0.25 s)^2 |m''| / 2, measured 1.2e-5 relative here: 5e-5
    _close(cl.min_margin, ref.min_margin, 5e-5)
    assert cl.spin_impulse_N_m_s == pytest.approx(ref.spin_impulse_N_m_s, rel=1e-4, abs=1e-3)
    assert cl.holds == ref.holds


def test_the_runner_flies_the_lifting_programs_own_tolerances(monkeypatch):
    # The incidence's tolerance reaches the integrator only through the runner's
    # per-state hook (a program flagged per_state_tolerances): a guided flight must ask
    # its program for them, and integrate with them.  (A merge once dropped the flag,
    # and the tight-run comparison below could not see it: the flight was still right.)
    from rotornet_ctrl.entry import lifting, runner
    from rotornet_ctrl.guidance.glide import fly_case

    asked, used = [], []
    own = lifting._Composite.tolerances

    def spy(self, rtol, atol):
        out = own(self, rtol, atol)
        asked.append(out[1])
        return out

    class Dop(runner.DOP853):  # the runner's solver, recording the tolerances it gets
        def __init__(self, *args, **kw):
            used.append(np.atleast_1d(kw["atol"]))
            super().__init__(*args, **kw)

    monkeypatch.setattr(lifting._Composite, "tolerances", spy)
    monkeypatch.setattr(runner, "DOP853", Dop)
    case = load_case("cr247-table1-lift")
    fly_case(case)
    assert asked, "the runner never asked the lifting program for its tolerances"
    assert asked[0][7] == case.rtol * lifting.ALPHA_TOLERANCE_SCALE
    assert used and all(a.shape == asked[0].shape and a[7] == asked[0][7] for a in used)


@pytest.mark.parametrize("name, kw", [("cr247-table1-lift", {}), ("cr247-glide", {}),
                                      ("cr247-table1-lift", {"guidance": "none",
                                                             "cg_offset": (0.01, 0.3)})])
def test_incidence_tolerance_against_a_tight_run(name, kw):
    # The incidence's absolute tolerance is rtol x 1 rad (lifting.ALPHA_TOLERANCE_SCALE)
    # instead of 1e-10 rad: the flown runs at the cases' rtol 1e-8 against the same runs
    # at rtol 1e-11.  Measured: peaks within 3.2e-7 relative (the cg-offset run's load;
    # 2.6e-7 with 1e-10 rad on table1-lift), range and end time within 1.4e-7; the
    # incidence overshoot of its limit 2.6e-4 deg (test_glide's bound 1e-3 deg).  Bound
    # 1e-6 relative: 100 x rtol, as the zero-lift comparison above.  The glide altitude is
    # interpolated linearly between history rows, which fall elsewhere in the two runs:
    # 2.3e-6 (0.7 ft; 2.9e-6 with 1e-10 rad, 1.7e-6 between two rtol 1e-11 runs): 1e-5.
    import dataclasses

    from rotornet_ctrl.entry.lifting import ALPHA_TOLERANCE_SCALE
    from rotornet_ctrl.guidance.glide import fly_case, guided_summary

    assert ALPHA_TOLERANCE_SCALE == 1.0
    base = load_case(name)
    tight = dataclasses.replace(base, rtol=1e-11)
    a, b = (guided_summary(*fly_case(c, **kw)) for c in (base, tight))
    for key in ("max_deceleration_g", "max_temperature_degF", "downrange_km"):
        _close(a[key], b[key], 1e-6)
    _close(a["glide_altitude_ft"], b["glide_altitude_ft"], 1e-5)
    assert a["max_angle_of_attack_deg"] == pytest.approx(b["max_angle_of_attack_deg"],
                                                         abs=1e-3)
