"""A payload that spins with the rotor (CR-247 Section XI's Mars probe, ``cr247-mars``).

The case says ``[spin_control] payload_spins_with_rotor = true``.  The case service
gives its vehicle the payload's polar inertia C_P, the membrane model carries the
payload's gyroscopic term C_P Omega, and the models whose payload is despun by
construction (the rigid-net 8-DOF model, the nonlinear flight model, the
augmentation loop) refuse the case instead of analysing a despun payload.
"""

import numpy as np
import pytest

from rotornet_ctrl import dynamics, flight_cases
from rotornet_ctrl.cli import main
from rotornet_ctrl.dynamics import membrane as mb

MARS, FIG17 = "cr247-mars", "cr247-fig17"


@pytest.fixture(scope="module")
def mars_peak():
    """The Mars probe at its peak deceleration (one membrane build, cached)."""
    return flight_cases.case_condition(MARS, net_model="membrane")


def _expected_polar_inertia(case):
    # Independent of flight_cases' constant: report_default's payload is a uniform
    # cylinder of radius 0.9 m (its docstring), polar inertia m r^2 / 2, scaled to the
    # case like every inertia (x mu lambda^2: mass and length scale of case_vehicle).
    base = dynamics.FlightCondition.report_default()
    veh, _ = flight_cases.case_vehicle(case)
    m0 = float(base.payload_mass + base.hub_mass + base.net_mass)
    mu = float(veh.payload_mass + veh.hub_mass + veh.net_mass) / m0
    lam = float(veh.net_radius / base.net_radius)
    return float(base.payload_mass) * 0.9**2 / 2 * mu * lam**2


def test_case_service_gives_the_spinning_payload_for_mars_only(mars_peak):
    cond, src = mars_peak
    assert flight_cases.payload_spins(MARS) and not flight_cases.payload_spins(FIG17)
    # to 1e-12: the same product of the same floats in another order
    assert float(cond.payload_spin_inertia) == pytest.approx(_expected_polar_inertia(MARS),
                                                             rel=1e-12)
    assert "payload spinning with the rotor" in src.describe()
    fig, fsrc = flight_cases.case_condition(FIG17, net_model="membrane")
    assert float(fig.payload_spin_inertia) == 0.0
    assert "spinning" not in fsrc.describe()
    # the whole window carries it too (tune's and the report's path)
    cset = flight_cases.case_condition_set(MARS, n_points=3)
    assert np.allclose(cset.condition.payload_spin_inertia, float(cond.payload_spin_inertia),
                       rtol=1e-12, atol=0)
    # and the membrane model built from the condition (the one path every command takes)
    assert mb.vehicle_arguments(cond)["payload_spin_inertia"] == cond.payload_spin_inertia
    assert mb.vehicle_arguments(fig)["payload_spin_inertia"] == 0.0


def test_gyroscopic_matrix_gains_exactly_the_payload_spin_term(mars_peak):
    # G(spinning) - G(despun) = C_P Omega on the payload tilts alone (alpha_x, alpha_y),
    # skew; every other entry of every matrix unchanged.  Tolerance 1e-12 relative to
    # C_P Omega (one product; the rest is the same sum with one term added).
    cond, _ = mars_peak
    lm = mb.membrane_condition_matrices(cond)
    lm0 = mb.membrane_condition_matrices(cond.replace(payload_spin_inertia=0.0))
    cw = _expected_polar_inertia(MARS) * float(cond.spin_rate)
    dG = lm.G - lm0.G
    ax, ay = lm.coordinates.index("alpha_x"), lm.coordinates.index("alpha_y")
    assert abs(abs(dG[ax, ay]) - cw) < 1e-12 * cw
    assert dG[ay, ax] == pytest.approx(-dG[ax, ay], rel=1e-15)
    rest = dG.copy()
    rest[ax, ay] = rest[ay, ax] = 0.0
    assert np.abs(rest).max() < 1e-12 * cw
    for k in ("M", "D", "K"):
        assert np.array_equal(getattr(lm, k), getattr(lm0, k)), k
    # the mount turns with hub and payload: its damper adds Omega c_h J on the hub tilts
    # alone (the rotating-frame rate), nothing else
    ch = float(cond.hub_damping) * float(cond.spin_rate)
    gx, gy = lm.coordinates.index("gamma_x"), lm.coordinates.index("gamma_y")
    dK = lm.Kc - lm0.Kc
    assert dK[gx, gy] == pytest.approx(ch, rel=1e-12)
    assert dK[gy, gx] == pytest.approx(-ch, rel=1e-12)
    dK[gx, gy] = dK[gy, gx] = 0.0
    assert np.abs(dK).max() < 1e-12 * ch


@pytest.mark.parametrize("whirl_over_spin", [0.5, 2.0])
def test_rotating_mount_damper_is_internal_damping(mars_peak, whirl_over_spin):
    # The limiting case of a Jeffcott rotor with rotating (internal) damping (Kimball
    # 1924): the hub alone (no polar inertia, so no gyroscopic stiffening), on the mount
    # spring k and damper c, the payload held by a huge inertia and the net, air and
    # deceleration taken away.  With the payload spinning the mount turns with the hub
    # and the hub tilt obeys I s^2 + c s + k - i c Omega = 0: the forward whirl grows
    # below the threshold Omega > omega_n = sqrt(k / I) and decays above it.  The roots
    # against that closed form to 1e-8 of Omega (the held payload's 1e9 kg m^2 leaves
    # couplings of 1e-10); despun (c on the fixed-frame rate) it always decays.
    cond, _ = mars_peak
    build = mb._condition_build(cond)
    Om = float(cond.spin_rate)
    I_h = 0.2
    k = I_h * (whirl_over_spin * Om) ** 2
    c = 0.05 * 2 * np.sqrt(k * I_h)
    kw = mb.vehicle_arguments(cond)
    kw.update(payload_mass=1e9, payload_inertia=1e9, hub_mass=1.0, hub_transverse_inertia=I_h,
              hub_polar_inertia=0.0, hub_stiffness=k, hub_damping=c, cg_height=0.0,
              net_mass=1e-12, dynamic_pressure=0.0, deceleration=0.0, structural_damping=0.0)
    for spin, shift in ((float(cond.payload_spin_inertia), -1j * c * Om), (0.0, 0.0)):
        kw["payload_spin_inertia"] = spin
        w = mb.complex_eigenvalues(mb.membrane_matrices(build, **kw))
        want = np.roots([I_h, c, k + shift])
        for z in want:
            assert np.abs(w - z).min() < 1e-8 * Om
        fwd = want[np.argmax(want.imag)]
        if spin > 0:
            assert (fwd.real > 0) == (whirl_over_spin < 1)
        else:
            assert fwd.real < 0


def test_spinning_payload_alone_nutates_forward_at_C_over_A_times_spin(mars_peak):
    # The limiting case of a rigid spinning body: the Mars case's own payload (its
    # mass, pitch inertia I_P and the C_P the case service gives it, at the case's spin
    # rate) with the net, hub, air and deceleration taken away.  A free symmetric top
    # nutates forward (with the spin) at (C / A) Omega: the complex-form root
    # s = +i (C_P / I_P) Omega, to 1e-9 of Omega (the net's mass is 1e-12 of it).
    cond, _ = mars_peak
    kw = mb.vehicle_arguments(cond)
    kw.update(hub_mass=0.0, hub_transverse_inertia=0.0, hub_polar_inertia=0.0,
              hub_stiffness=0.0, hub_damping=0.0, net_mass=1e-12 * float(cond.payload_mass),
              dynamic_pressure=0.0, deceleration=0.0, cg_height=0.0, structural_damping=0.0)
    build = mb._condition_build(cond)
    Mc, Cc, _, _, _ = mb.complex_matrices(mb.membrane_matrices(build, **kw))
    i = mb.complex_coordinates(build.coordinates).index("A")
    s = -Cc[i, i] / Mc[i, i]          # the payload-attitude row: (I s + C_c) A = 0
    Om = float(cond.spin_rate)
    want = _expected_polar_inertia(MARS) / float(cond.payload_inertia) * Om
    assert abs(s.real) < 1e-9 * Om
    assert s.imag == pytest.approx(want, abs=1e-9 * Om)     # positive: forward whirl


def test_rigid_net_model_refuses_a_spinning_payload(mars_peak, capsys):
    with pytest.raises(ValueError, match=r"cr247-mars.*payload_spins_with_rotor.*"
                                         r"--net-model membrane"):
        flight_cases.case_condition(MARS, net_model="rigid")
    cond, _ = mars_peak
    # the 8-DOF model itself never analyses it as despun, whoever calls it
    for fn in (dynamics.matrices, dynamics.complex_form, dynamics.first_order):
        with pytest.raises(ValueError, match="payload_spin_inertia"):
            fn(cond)
    code = main(["stability", MARS, "--net-model", "rigid"])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1
    for word in ("cr247-mars", "payload_spins_with_rotor", "--net-model membrane"):
        assert word in err


def test_stability_without_flag_analyses_the_spinning_payload(capsys):
    # The default net model is the membrane: with no flag the spinning payload is
    # analysed (never a despun one, silently).
    import json

    code = main(["stability", MARS, "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0
    assert out["net_model"] == "membrane" and out["payload_spins_with_rotor"]


def test_spiral_point_is_refused_for_a_spinning_payload(capsys):
    # The spiral point is the rigid cone's (a flight condition picked by the report's
    # model), and that model cannot analyse a payload spinning with the rotor: refused
    # with one line naming the key and what to give instead, whatever model is asked.
    for extra in ([], ["--net-model", "membrane"]):
        code = main(["stability", MARS, "--at", "spiral", *extra])
        err = capsys.readouterr().err.strip()
        assert code == 2
        assert len(err.splitlines()) == 1
        assert "payload_spins_with_rotor" in err and "--at peak-deceleration" in err


def test_cli_says_the_payload_spins(mars_peak, capsys):
    import json

    cond, _ = mars_peak
    code = main(["stability", MARS, "--net-model", "membrane", "--json", "--fail-unstable"])
    out = json.loads(capsys.readouterr().out)
    assert out["payload_spins_with_rotor"] is True
    assert out["payload_spin_inertia_kg_m2"] == pytest.approx(float(cond.payload_spin_inertia),
                                                              rel=1e-12)
    assert "payload spinning with the rotor" in out["condition_source"]
    assert code == (0 if out["stable"] else 3)     # the exit code is the roots' verdict
    main(["stability", MARS, "--net-model", "membrane"])
    text = capsys.readouterr().out
    assert "payload spinning with the rotor" in text
    main(["stability", FIG17, "--net-model", "membrane"])
    assert "payload despun" in capsys.readouterr().out


@pytest.mark.parametrize("argv", [
    ["stability", MARS, "--net-model", "membrane", "--gains", "reports/augmentation_gains.toml"],
    ["augment", MARS, "--net-model", "membrane", "--gain", "0.05", "--phase", "-90"],
    ["augment-map", MARS, "--net-model", "membrane", "--out", "unused-dir"],
    ["tune", MARS, "--net-model", "membrane", "--points", "2"],
])
def test_loop_commands_refuse_a_spinning_payload(argv, capsys, tmp_path, monkeypatch):
    # The gyro/actuator loop is modelled on a despun payload: one line, exit 2, before
    # any model is built.
    from pathlib import Path

    if "--gains" in argv:
        src = Path(__file__).resolve().parents[1] / "reports" / "augmentation_gains.toml"
        if not src.exists():
            pytest.skip("reports/augmentation_gains.toml is not in this checkout")
        argv = [str(src) if a == "reports/augmentation_gains.toml" else a for a in argv]
    monkeypatch.chdir(tmp_path)
    code = main(argv)
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1
    assert "cr247-mars" in err and "spins with the rotor" in err


def test_nonlinear_flight_model_refuses_a_spinning_payload():
    with pytest.raises(ValueError, match="cr247-mars.*despun"):
        flight_cases.case_flight(MARS)


def test_lifting_run_needs_no_attitude_model_without_lift(capsys):
    # The 3-DOF run's attitude lag is the 8-DOF model's (despun) precession: refused
    # when the run has a lift source, not needed at zero incidence (guidance none, no
    # offset: the incidence stays 0, so the run is what it was with any lag).
    code = main(["simulate", MARS, "--guidance", "equilibrium-glide"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1 and "spins with the rotor" in err
    import json

    assert main(["simulate", MARS, "--guidance", "none", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["max_angle_of_attack_deg"] == 0.0 and out["lift_to_drag_max"] == 0.0
