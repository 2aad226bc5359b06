"""Equilibrium-glide guidance and the glide cases (CR-247 Section VII.D, eqs 54-58)."""

import json
import math

import numpy as np
import pytest

from rotornet_ctrl import units as un
from rotornet_ctrl.aero.table import aero_table
from rotornet_ctrl.cli import main
from rotornet_ctrl.entry import load_case
from rotornet_ctrl.guidance.glide import (fly_case, glide_entry_state, guided_summary,
                                          load_glide_spec, robustness_table)
from rotornet_ctrl.sizing import size_rotor, temperature_from_load_density

FT = un.FT


@pytest.fixture(scope="module")
def glide():
    case = load_case("cr247-glide")
    res, spec = fly_case(case)
    return case, res, spec, guided_summary(res, spec)


def _at_speed(res, speed):
    import numpy as np

    e = res.entry
    i = int(np.flatnonzero(e.u <= speed)[0])
    return e, i


def test_glide_holds_its_limits(glide):
    # Load: 5 % over N = 10 allowed, measured 9.75 g (-2.5 %): at the corner where the
    # temperature limit hands over to the load limit the lift must reverse through the
    # attitude response (the linear model's 9.7 s there, plus the 5 deg/s rate), and C_D
    # rises as the incidence falls; the predictive limiter keeps the margin of that lag.
    # Temperature: held on the limit by feedback; 2 degF (0.1 % of tau, 0.4 % of q).
    # Lift down above orbital speed; the most negative L/D lies between eq 55's -0.2
    # (N = 10: holding the glide at the design point needs that much lift down, and
    # less drag needs more) and the lift limit at 20 deg (-0.325): after the limiter's
    # pull-up at the start the slow loop (w tau held) captures from above the
    # reference: at 5.5 g and 37,600 ft/s eq 55 asks for -0.20 there and the loop adds
    # lift down to descend back to it (measured -0.297).
    _, _, spec, s = glide
    assert s["max_deceleration_g"] <= 1.05 * spec.max_load_factor
    assert s["max_temperature_degF"] <= un.K_to_degF(spec.max_temperature) + 2.0
    assert s["termination"].startswith("end speed")
    assert -0.3254 <= s["lift_to_drag_min"] <= -0.2
    res = glide[1]
    e = res.entry
    r = glide[0].planet.radius + e.h
    g = 9.80665 * (glide[0].planet.radius / r) ** 2
    superorbital = e.u**2 > g * r
    assert superorbital[0]
    # above orbital speed the glide flies lift down (eq 55), except where the predictive
    # limiter pulls up before a limit (measured: lift down 84 % of the superorbital time);
    # time-averaged, the flown L/D is eq 55's equilibrium value cos(theta)(g - u^2/r)/(D/m)
    # at the flown points: the glide starts and ends the superorbital part near level,
    # so the mean vertical acceleration is small (measured -0.144 against -0.135; 15 %)
    w = np.gradient(e.t)[superorbital]
    ld = res.lift_to_drag[superorbital]
    ld_eq = (np.cos(e.theta) * (g - e.u**2 / r) / e.deceleration)[superorbital]
    assert np.sum(w * (ld < 0)) / np.sum(w) >= 0.75
    assert np.sum(w * ld) / np.sum(w) == pytest.approx(np.sum(w * ld_eq) / np.sum(w), rel=0.15)


def test_glide_passes_45000_fts_where_eqs_54_58_say(glide):
    # Section VII.D: at 45,000 ft/s, N = 10: rho = 3e-9 slug/ft^3 (eq 28) at 306,000 ft,
    # rim at 1650 degF, R = 49 ft.  The closed forms take C_D = 1.75 and N exactly 10;
    # the flown point has C_D(alpha) a few % lower and N within 10 % of 10 (the loop still
    # correcting, see below), so the density is checked to 5 %, the altitude to 1000 ft (5 % of
    # density at a 20,000 ft scale height) and the temperature to 10 degF (tau ~ (N/C_D)^(1/8):
    # 7 % is 0.9 %, 19 degR, partly cancelled by the lower C_D).
    case, res, spec, s = glide
    e, i = _at_speed(res, 45000 * FT)
    rho_eq28 = 2 * 10 * case.weight / (1.75 * case.area * (45000 * FT) ** 2)
    assert rho_eq28 / un.SLUG_PER_FT3 == pytest.approx(3.0e-9, rel=0.01)
    assert e.rho[i] == pytest.approx(rho_eq28, rel=0.05)
    from scipy.optimize import brentq

    h28 = brentq(lambda h: case.atmosphere.density(h) - rho_eq28, 80e3, 100e3) / FT
    assert s["glide_altitude_ft"] == pytest.approx(h28, abs=1000)
    # the report's 306,000 ft is its own atmosphere's altitude of that density
    assert h28 == pytest.approx(306000, abs=1500)
    # eq 59 with the case's R = 49 ft (the report rounds eq 57's 48.1 ft up, which puts
    # N = 10 at 1636 degF, below the 1650 limit: the glide at 45,000 ft/s is load-limited)
    t59 = temperature_from_load_density(10 * case.weight / (1.75 * math.pi * case.radius**3),
                                        45000 * FT)
    assert un.K_to_degF(t59) == pytest.approx(1636, abs=1)
    # flown: N 2.8 % short of 10 there (the predictive limiter keeps a margin, below), which
    # is 0.35 % in tau (tau ~ N^(1/8)), 7 degR; the tolerance 15 degF allows N 5 % short
    # (0.64 %, 13.5 degR) plus 1.5 degF of C_D and R; measured 1628.4 against 1636 degF
    assert e.temperature[i] == pytest.approx(t59, abs=15 / 1.8)
    # N: the design point is the corner of min(D_T, D_N), and the reference sink rate is
    # blended over the last 0.3 in ln D before it (glide.py), so D there may be short of
    # N g by up to 1 - e^-0.3; the predictive limiter (glide.sink_rate_floor) also holds a
    # margin of its lag; measured 0.972 N, checked to 10 %
    assert e.deceleration[i] / 9.80665 == pytest.approx(10.0, rel=0.10)
    # eq 57 sizes R = 48 ft for these numbers (the report rounds to 49)
    r = size_rotor(4000 * un.LBF, 45000 * FT, 10, un.degF_to_K(1650), "silica", 5,
                   program="glide")
    assert r.radius / FT == pytest.approx(case.radius / FT, rel=0.03)


def test_entry_state_is_on_the_reference():
    # the case's entry state is glide_entry_state at its entry speed (file rounded to 1 ft,
    # 1e-4 deg)
    case = load_case("cr247-glide")
    spec = load_glide_spec(case)
    h, th = glide_entry_state(case, spec, aero_table(), case.entry.velocity)
    assert case.entry.altitude == pytest.approx(h, abs=1.0 * FT)
    assert math.degrees(case.entry.angle) == pytest.approx(math.degrees(th), abs=1e-4)


def test_lift_buys_load_on_table1():
    # the Table 1 vehicle with modest lift (|L/D| <= 0.16) against its ballistic entry
    case = load_case("cr247-table1-lift")
    ball = guided_summary(*fly_case(case, "none"))
    lift = guided_summary(*fly_case(case))
    assert lift["max_deceleration_g"] < 0.8 * ball["max_deceleration_g"]
    assert lift["max_temperature_degF"] < ball["max_temperature_degF"]
    # the incidence limit: the exact response never passes it; the flown overshoot is the
    # attitude state's integration error at rtol 1e-8, measured 2.6e-4 deg with steps
    # landing on the atmosphere's layers and the incidence's absolute tolerance rtol x 1 rad
    # (4e-5 deg with 1e-10 rad; against an rtol 1e-11 run, test_lifting): 1e-3 deg
    assert lift["max_angle_of_attack_deg"] <= 10.0 + 1e-3
    assert ball["lift_to_drag_max"] == 0.0


@pytest.mark.slow
def test_robustness_table_is_computed():
    # Same gains over density x 0.7-1.3 and entry angle +-0.5 deg (issue 11) from the case's
    # entry state (on the reference at 46,000 ft/s), with the attitude lag of the linear
    # model at each point (9.7 s at the glide's start).  Where the entry state is not
    # already over a limit (density <= 1), the predictive limiter holds the load to 5 %
    # (measured: -2.0 % at x 0.7, +3.8 % at +0.5 deg in the nominal air, which starts at
    # the temperature limit sinking 240 m/s; before the floor was fed forward +8.5 %) and
    # the rim temperature to 2 degF (measured +0.5 at +0.5 deg: the limit's own lag).  At
    # density x 1.3 the entry state, chosen on the nominal atmosphere, is over both limits
    # at t = 0 (temperature by 1.3^(1/8): +70 degF), so the excess there is measured
    # against what the allowed incidence can do (full lift up from t = 0, no lag).  0.7 at
    # -0.5 deg skips out: with the lift full down the vehicle cannot stay in the thin air
    # above orbital speed (a corridor limit).
    case = load_case("cr247-glide")
    rows = robustness_table(case, density_scales=(0.7, 1.0, 1.3), angle_offsets_deg=(-0.5, 0.5))
    assert len(rows) == 6
    for r in rows:
        assert math.isfinite(r["max_deceleration_g"])
        assert r["load_excess"] == pytest.approx(r["max_deceleration_g"] / 10.0 - 1.0)
        assert r["limits_held"] == (r["load_excess"] <= 0.01
                                    and r["temperature_excess_degF"] <= 2.0
                                    and not r["skipped_out"])
        # the bounds are computed exactly where the load is not held
        assert (r["full_lift_up_load_excess"] is None) == (r["load_excess"] <= 0)
        if r["density_scale"] <= 1.0 and not r["skipped_out"]:
            # on the reference at t = 0 (its brentq to 1e-3 m: 0.007 degF)
            assert r["initial_load_excess"] < 0 and r["initial_temperature_excess_degF"] <= 0.01
            assert r["load_excess"] <= 0.05
            assert r["temperature_excess_degF"] <= 2.0
        if r["density_scale"] == 1.3:
            assert r["initial_temperature_excess_degF"] == pytest.approx(
                (1650 + 459.67) * (1.3**0.125 - 1), abs=1.0)
            assert r["initial_load_excess"] > 0 and r["load_excess"] > 0
            assert 0 < r["full_lift_up_load_excess"] <= r["load_excess"]
    assert sum(r["skipped_out"] for r in rows) == 1


@pytest.mark.slow
def test_robustness_from_the_entry_interface():
    # The fair test: every run enters at the 400,000 ft interface at 48,000 ft/s (our
    # choice, glide.INTERFACE_*), at the angle from which the nominal vehicle passes the
    # design speed (45,000 ft/s) at the reference's altitude (interface_entry_state: brentq
    # to 1e-4 deg, and the glide altitude falls ~14,000 ft per degree: 2 ft; 20 ft allowed).
    # Density x 0.7-1.3 then acts over the whole descent, as it would, instead of putting
    # the vehicle off its reference at t = 0.
    from rotornet_ctrl.guidance.glide import interface_entry_state

    case = load_case("cr247-glide")
    st = interface_entry_state(case)
    assert st["altitude"] / FT == pytest.approx(400000.0)
    assert st["glide_altitude"] == pytest.approx(st["reference_altitude"], abs=20 * FT)
    assert 4.5 < math.degrees(st["angle"]) < 5.5
    rows = robustness_table(case, density_scales=(1.0,), angle_offsets_deg=(-0.5, 0.0, 0.5),
                            interface=st)
    by = {r["entry_angle_offset_deg"]: r for r in rows}
    for r in rows:  # every run starts far below both limits (0.1 g at 400,000 ft)
        assert r["initial_load_excess"] < -0.9
    # the interface state is computed, not asserted: the nominal passes 45,000 ft/s where the
    # reference is (summary to 1 ft against the brentq's own run)
    assert by[0.0]["glide_altitude_ft"] == pytest.approx(st["glide_altitude"] / FT, abs=1.0)
    # +0.5 deg: even full lift up from the interface (no lag) exceeds the load (measured
    # +46 %): the corridor's steep edge lies inside +0.5 deg, whatever the guidance
    assert by[0.5]["full_lift_up_load_excess"] > 0.2
    assert by[0.5]["load_excess"] >= by[0.5]["full_lift_up_load_excess"] - 0.02
    # -0.5 deg: the full-lift-up start that the shallow entry does not need leaves it
    # climbing above orbital speed: skip-out (measured 7.2 g at the pull-out)
    assert by[-0.5]["skipped_out"] and not by[-0.5]["limits_held"]
    # nominal: full lift up from the interface would hold the load (-5 %) but skips out;
    # the guidance's capped pull-up stays in at +12 % (stated in the report)
    assert not by[0.0]["skipped_out"]
    assert by[0.0]["full_lift_up_skips_out"] and by[0.0]["full_lift_up_load_excess"] < 0
    assert 0 < by[0.0]["load_excess"] < 0.2


def test_cli_guided_json(capsys):
    assert main(["simulate", "cr247-glide", "--guidance", "equilibrium-glide", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for k in ("max_deceleration_g", "max_temperature_degF", "glide_altitude_ft",
              "lift_to_drag_min", "lift_to_drag_max", "max_angle_of_attack_deg",
              "downrange_km", "crossrange_km"):
        assert isinstance(out[k], float)


def test_cli_aero_json(capsys):
    assert main(["aero", "--coning", "20", "--angle-of-attack", "15", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    (row,) = out["rows"]
    assert set(row) == {"angle_of_attack_deg", "CD", "CL", "lift_to_drag",
                        "center_of_pressure_over_R"}
    assert row["lift_to_drag"] == pytest.approx(0.249, abs=0.001)


def _bad_case(tmp_path, table, line):
    from importlib import resources

    text = (resources.files("rotornet_ctrl") / "cases" / "cr247-glide.toml").read_text()
    key = line.split("=")[0].strip()
    out, section = [], None
    for ln in text.splitlines():
        if ln.startswith("["):
            section = ln.strip("[]")
        if not (section == table and ln.split("=")[0].strip() == key):
            out.append(ln)
        if ln == f"[{table}]":
            out.append(line)
    p = tmp_path / "bad.toml"
    p.write_text("\n".join(out) + "\n")
    return p


@pytest.mark.parametrize("table,line,match", [
    ("guidance", 'max_angle_of_attack = "50 deg"', "max_angle_of_attack"),
    ("guidance", "damping_ratio = -1.0", "damping_ratio"),
    ("guidance", "gain = 3.0", "guidance.gain: unknown key"),
    ("guidance", 'kind = "bang-bang"', "guidance kind"),
    ("aerodynamics", 'model = "panel"', "aerodynamics.model"),
    ("guidance", 'max_temperature = "12 ft"', "guidance.max_temperature"),
])
def test_bad_guidance_parameters(tmp_path, table, line, match):
    with pytest.raises(ValueError, match=match):
        load_glide_spec(load_case(_bad_case(tmp_path, table, line)))


def test_bad_guidance_parameter_cli_one_line(tmp_path, capsys):
    p = _bad_case(tmp_path, "guidance", 'max_angle_of_attack = "50 deg"')
    assert main(["simulate", str(p), "--guidance", "equilibrium-glide", "--json"]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "max_angle_of_attack" in err and str(p) in err
    assert main(["simulate", "cr247-glide", "--guidance", "bang-bang"]) == 2
    assert "\n" not in capsys.readouterr().err.strip()


def test_bad_aero_parameters_one_line(capsys):
    assert main(["aero", "--coning", "70"]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "coning" in err
    assert main(["aero", "--coning", "10", "--angle-of-attack", "-5"]) == 2
    assert "angle_of_attack" in capsys.readouterr().err


def test_altitude_loop_margin():
    # python-control: the default gains keep a positive phase margin with the 4.24 s
    # attitude lag, and a faster loop (w = 0.4 rad/s; 0.3 rad/s with the former 5.25 s lag,
    # the margin crossing zero near 0.33 rad/s at 4.24 s) loses it (closed loop unstable) -
    # independent of the simulation: the closed-loop poles against the margin's verdict
    import dataclasses

    import numpy as np

    from rotornet_ctrl.guidance.glide import GlideSpec, loop_margins

    pm, wc, poles = loop_margins(GlideSpec())
    # 37.9 deg at tau = 4.24 s (b/R = 0.15; 32.6 deg at the former 5.25 s): the margin is
    # python-control's on the linear loop, pinned here to catch a change of the loop model
    assert pm == pytest.approx(37.9, abs=0.5)
    assert np.all(poles.real < 0)
    pm3, _, poles3 = loop_margins(dataclasses.replace(GlideSpec(), natural_frequency=0.4,
                                                      damping_ratio=0.7))
    assert pm3 < 0 and np.any(poles3.real > 0)


def test_cli_guidance_with_spin_control(capsys):
    # --spin-control alongside --guidance (issue 11: "the spin-control issue's controller
    # should run alongside"): one JSON object with the guided keys and the spin-control
    # keys; the spin keys are the closed loop's own summary (guidance.spin), flown by the
    # 3-DOF vehicle; the run holds the case's limits (8 g is beyond modest lift, see
    # test_lift_buys_load_on_table1, so only the spin limits are asserted)
    assert main(["simulate", "cr247-table1-lift", "--guidance", "none", "--spin-control",
                 "rim-rockets", "--json", "--quiet"]) == 0
    out = json.loads(capsys.readouterr().out)
    for k in ("max_deceleration_g", "max_temperature_degF", "lift_to_drag_max",
              "spin_control", "spin_impulse_N_m_s", "min_margin", "limits_kept"):
        assert k in out
    assert out["guidance"] == "none" and out["spin_control"] == "rim-rockets"
    assert out["lift_to_drag_max"] == 0.0 and out["spin_impulse_N_m_s"] > 0
    assert out["max_coning_deg"] <= 33.0 and out["limits_kept"] is True
    # files are still refused with --guidance (one line, exit 2)
    assert main(["simulate", "cr247-table1-lift", "--guidance", "none", "--out", "x"]) == 2
    assert "--out" in capsys.readouterr().err


def test_attitude_lag_schedule_against_the_linear_model(glide):
    # The lag flown at each point is tau_0 (rho u)_0/(rho u), calibrated at the entry state
    # (glide.attitude_reference).  Second path: the 8-DOF model's precession decay
    # (aero.trim.attitude_time_constant) at 12 points of the flown glide, the case's vehicle
    # at the flown coning, spin and speed.  Measured within 5 % from 9.8 s to 1.7 s (and on
    # cr247-table1-lift within 6 % from 2052 s to 1.3 s); checked to 8 %.  A single value
    # would not do: it varies 6x along this glide.
    from rotornet_ctrl.aero.trim import attitude_time_constant
    from rotornet_ctrl.dynamics import FlightCondition
    from rotornet_ctrl.flight_cases import case_vehicle
    from rotornet_ctrl.guidance.glide import attitude_reference

    case, res, spec, _ = glide
    assert spec.attitude_schedule
    tau0, flux0 = attitude_reference(case)
    veh, _ = case_vehicle(str(case.source))
    e = res.entry
    taus = []
    for i in np.linspace(0, len(e.t) - 1, 12).astype(int):
        cond = FlightCondition.from_trajectory_point(e, i, **veh.vehicle())
        tau = attitude_time_constant(cond)[0]
        assert tau0 * flux0 / (e.rho[i] * e.u[i]) == pytest.approx(tau, rel=0.08)
        taus.append(tau)
    assert max(taus) / min(taus) > 4
    # with w tau held the loop keeps the design phase margin wherever the scaling is
    # within its clamp: the margin depends on w tau only
    from dataclasses import replace

    from rotornet_ctrl.guidance.glide import loop_margins

    pm = loop_margins(spec)[0]
    s2 = replace(spec, attitude_time_constant=9.7,
                 natural_frequency=spec.natural_frequency * spec.attitude_time_constant / 9.7)
    assert loop_margins(s2)[0] == pytest.approx(pm, abs=1e-6)


def test_saturated_command_needs_no_limiter(monkeypatch):
    # The law stops before the predictive limiter when the command, sinking, is already
    # bounded 30 smoothing widths beyond the lift limit (EquilibriumGlide._law's cutoff:
    # the limiter can only raise it).  Second path: every evaluation of a table1-lift
    # flight, where the lift saturates upward, flown again through the full law; the
    # alpha command and the phase must be the same to the bit, and the early exit must
    # have been taken (about a quarter of the evaluations).
    from rotornet_ctrl.guidance.glide import _SMOOTH_LD, EquilibriumGlide

    calls = []
    control, law = EquilibriumGlide.control, EquilibriumGlide._law

    def capture(self, *args):
        calls.append((self, *args))
        return control(self, *args)

    monkeypatch.setattr(EquilibriumGlide, "control", capture)
    fly_case(load_case("cr247-table1-lift"))
    monkeypatch.setattr(EquilibriumGlide, "control", control)
    early = sinking = 0
    for self_, flight, _z, _cmd, _cd, _ld, a_drag, alpha, system in calls:
        if a_drag > 0.0:
            ld_max = self_._ld_max[1]
            early += law(self_, flight, a_drag, system, alpha, ld_max,
                         ld_max + 30.0 * _SMOOTH_LD + 1e-9)[2] is None
            # the bound itself (a cutoff of -inf returns it wherever the vehicle sinks)
            # is below the full law's command at every evaluation (1e-12: rounding)
            low = law(self_, flight, a_drag, system, alpha, ld_max, -math.inf)
            if low[2] is None:
                sinking += 1
                assert low[0] <= law(self_, flight, a_drag, system, alpha, ld_max)[0] + 1e-12
    quick = [control(*c) for c in calls]
    monkeypatch.setattr(EquilibriumGlide, "_law",
                        lambda self, f, a, s, al, lm, cutoff=None: law(self, f, a, s, al, lm))
    full = [control(*c) for c in calls]
    assert [q[1] for q in quick] == [f[1] for f in full]
    assert [q[3] for q in quick] == [f[3] for f in full]
    assert early > len(calls) // 10 and sinking > early
