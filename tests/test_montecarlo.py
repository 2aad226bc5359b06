"""Monte Carlo runner (issue 14): dispersions parsed, drawn, applied and read back.

The physics checks use ``tests/data/mc_short.toml``: a straight-line (no gravity,
flat planet) constant-C_D entry through an exponential atmosphere, for which the
Allen-Eggers solution is exact: the deceleration peaks where
rho* = m sin(gamma) / (C_D A H), i.e. at h* = H ln(rho_0 C_D A H / (m sin gamma)), and
its value a_max = u0^2 sin(gamma) / (2 e H) depends on neither the density scale, the
mass nor C_D.  So a density factor k moves h* by +H ln k, a C_D factor by +H ln k, a
mass change m -> m' by -H ln(m'/m).  Each run takes ~10 ms.
"""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from rotornet_ctrl.entry import load_case, simulate
from rotornet_ctrl.entry.dispatch import run_case, spin_settings
from rotornet_ctrl.montecarlo import dispersions as dsp
from rotornet_ctrl.montecarlo import prepare_study
from rotornet_ctrl.montecarlo.runner import build_sample, nominal_aero_table, read_back, run_sample

DATA = Path(__file__).parent / "data"
SHORT = str(DATA / "mc_short.toml")
H = 7000.0  # the case's scale height (m)


@pytest.fixture(scope="module")
def short():
    return load_case(SHORT)


@pytest.fixture(scope="module")
def nominal(short):
    return simulate(short)


def _fixed(value):
    """A distribution that draws exactly ``value`` (uniform on [value, value])."""
    return {"distribution": "uniform", "low": value, "high": value}


def _sample(case, disp, stability=False):
    study = prepare_study(case, 1, 0, disp, stability_check=stability)
    draws = dsp.draw_values(study.dispersions, 0, 0)
    model = build_sample(study, draws)
    run = run_case(model.case, spin=study.spin, actuator=model.actuator, omega0=model.omega0,
                   controller_class=model.controller_class)
    return study, model, run, read_back(study, model, run)


# -- the closed form first: the test case is what the docstring says -----------------
def test_short_case_is_allen_eggers(short, nominal):
    m, gam = short.mass, short.entry.angle
    h_star = H * math.log(1.225 * 1.75 * short.area * H / (m * math.sin(gam)))
    a_max = short.entry.velocity**2 * math.sin(gam) / (2 * math.e * H)
    # 1e-3 m: the peak is refined on the dense output (xatol 1e-6 s at ~3 km/s); the
    # entry at 130 km starts at rho/rho* = 3e-5, not at rho = 0 as the closed form does
    assert nominal.max_deceleration.h == pytest.approx(h_star, abs=0.01)
    assert nominal.max_deceleration.value == pytest.approx(a_max, rel=1e-4)
    assert nominal.termination_kind == "end-speed"


# -- each dispersion reaches the physics ---------------------------------------------
@pytest.mark.parametrize("key,k", [("density_scale", 1.3), ("drag_coefficient_scale", 0.8)])
def test_density_and_cd_scale_move_the_peak_by_H_ln_k(short, nominal, key, k):
    _, model, run, back = _sample(short, {key: _fixed(k)})
    assert back[f"disp_{key}"] == pytest.approx(k, rel=1e-15)
    dh = run.entry.max_deceleration.h - nominal.max_deceleration.h
    assert dh == pytest.approx(H * math.log(k), abs=0.02)  # 2 x the closed-form agreement
    assert run.entry.max_deceleration.value == pytest.approx(
        nominal.max_deceleration.value, rel=2e-4)


def test_cd_scale_reaches_the_hub_force(short, nominal):
    # constant-cd holds the same coning with both C_D's scaled: at a given (rho, u) the
    # hub stress (eq 6: hub force = drag) is k times; here at the entry point
    _, model, run, _ = _sample(short, {"drag_coefficient_scale": _fixed(0.8)})
    assert run.entry.beta_b[0] == pytest.approx(nominal.beta_b[0], rel=1e-12)
    assert run.entry.hub_stress[0] == pytest.approx(0.8 * nominal.hub_stress[0], rel=1e-9)
    assert run.entry.drag_coefficient[0] == pytest.approx(0.8 * 1.75, rel=1e-12)


def test_masses_move_the_peak_by_minus_H_ln_mass_ratio(short, nominal):
    dp, dr = 100.0, 5.0  # kg
    _, model, run, back = _sample(short, {"payload_mass": _fixed(f"{dp} kg"),
                                          "rotor_mass": _fixed(f"{dr} kg")})
    assert back["disp_payload_mass"] == pytest.approx(dp, rel=1e-12)
    assert back["disp_rotor_mass"] == pytest.approx(dr, rel=1e-12)
    assert model.case.rotor.mass == pytest.approx(short.rotor.mass + dr, rel=1e-15)
    ratio = (short.mass + dp + dr) / short.mass
    dh = run.entry.max_deceleration.h - nominal.max_deceleration.h
    assert dh == pytest.approx(-H * math.log(ratio), abs=0.02)


def test_entry_speed_and_angle_follow_a_max(short, nominal):
    du, dg = 200.0, math.radians(-5.0)
    _, model, run, back = _sample(short, {"entry_velocity": _fixed(f"{du} m/s"),
                                          "entry_angle": _fixed(f"{math.degrees(dg)} deg")})
    assert back["disp_entry_velocity"] == pytest.approx(du, rel=1e-9)
    assert back["disp_entry_angle"] == pytest.approx(dg, rel=1e-9)
    u0, g0 = short.entry.velocity, short.entry.angle
    ratio = ((u0 + du) / u0) ** 2 * math.sin(g0 + dg) / math.sin(g0)
    # closed form a_max ~ u0^2 sin(gamma); 2e-4: twice its agreement with the runs
    assert run.entry.max_deceleration.value / nominal.max_deceleration.value == \
        pytest.approx(ratio, rel=2e-4)
    assert run.entry.u[0] == u0 + du and run.entry.theta[0] == g0 + dg


def test_strength_scale_scales_one_plus_margin(short, nominal):
    # constant C_D: the trajectory and the hub stress do not depend on the strength, so
    # s_ult / s_b = 1 + margin scales by exactly k (to the strength curve's rounding)
    k = 0.7
    _, model, run, back = _sample(short, {"strength_scale": _fixed(k)})
    assert back["disp_strength_scale"] == pytest.approx(k, rel=1e-15)
    np.testing.assert_allclose(1 + run.entry.margin, k * (1 + nominal.margin), rtol=1e-9)


def test_density_perturbation_reaches_the_density_and_moves_the_peak(short, nominal):
    # a correlation length far above the trajectory's 100 km makes delta(h) nearly a
    # constant delta0: then it acts as a density scale e^delta0, moving h* by H delta
    disp = {"density_perturbation": {"sigma": 0.2, "correlation_length": "1e9 m"}}
    _, model, run, back = _sample(short, disp)
    atm = model.case.atmosphere
    delta = back["disp_density_perturbation"]
    h = run.entry.max_deceleration.h
    assert atm.density(h) == pytest.approx(short.atmosphere.density(h) * math.exp(delta),
                                           rel=1e-12)
    assert abs(delta) > 0.01  # the drawn sigma = 0.2 process, not a zero
    dh = h - nominal.max_deceleration.h
    # the path is not quite constant over the altitudes flown: the density lies between
    # e^min(delta) and e^max(delta) times the nominal there, so the peak moves by
    # H delta to within H (max - min) of the path over those altitudes
    y = np.array([atm.perturbation(x) for x in np.linspace(run.entry.h.min(),
                                                            run.entry.h.max(), 401)])
    assert dh == pytest.approx(H * delta, abs=H * (y.max() - y.min()) + 0.02)
    assert abs(dh) > 10 * H * (y.max() - y.min())


def test_gauss_markov_covariance_is_the_models_at_the_grid_lags():
    # the path's covariance is sum_j w_j cos(k_j tau) (its frequencies are independent):
    # exactly sigma^2 exp(-|tau|/L) at tau = n L/4, within 0.05 sigma^2 in between, and
    # no wavenumber above the grid's Nyquist pi/dx = 4 pi/L
    sigma, ell = 0.1, 8000.0
    p = dsp.gauss_markov_path(np.random.default_rng(0), sigma, ell, 0.0, 80e3)
    assert p.dx == pytest.approx(ell / dsp.NODES_PER_CORRELATION_LENGTH, rel=1e-15)
    k, w = p.wavenumbers, p.weights
    lags = np.arange(len(p.y)) * p.dx
    cov = np.cos(np.multiply.outer(lags, k)) @ w
    # 1e-12: FFT round-off on values of order sigma^2
    np.testing.assert_allclose(cov, sigma**2 * np.exp(-lags / ell), rtol=0, atol=1e-12 * sigma**2)
    assert cov[dsp.NODES_PER_CORRELATION_LENGTH] / sigma**2 == pytest.approx(math.exp(-1.0),
                                                                             rel=1e-12)
    tau = np.linspace(0.0, 80e3, 8001)
    dev = np.cos(np.multiply.outer(tau, k)) @ w - sigma**2 * np.exp(-tau / ell)
    assert np.max(np.abs(dev)) < 0.05 * sigma**2  # the docstring's bound (0.047 computed)
    assert k.max() <= math.pi / p.dx


def test_gauss_markov_path_is_its_smooth_polynomial():
    sigma = 0.05
    p = dsp.gauss_markov_path(np.random.default_rng(3), sigma, 9144.0, -2000.0, 123920.0)
    x = np.linspace(p.x0, p.x1, 3001)
    exact = p.exact(x)
    # the quintic pieces on a dx/4 grid: within 1e-5 sigma of the polynomial (measured
    # 1.3e-6 sigma); the nodes are the polynomial's values there (FFT round-off)
    assert np.max(np.abs([p.value(v) for v in x] - exact)) < 1e-5 * sigma
    np.testing.assert_allclose(p.y, p.exact(p.x0 + np.arange(len(p.y)) * p.dx), atol=1e-14)
    # its slope is the polynomial's: Re sum (2 - [j = 0]) i k_j Y_j e^(i k_j x), to 1e-5 of
    # the slope scale sigma k_max (the pieces' error, measured 6e-6)
    k = p.wavenumbers
    wts = np.r_[1.0, np.full(len(k) - 1, 2.0)] * p._amps * 1j * k
    slope = np.real(np.exp(1j * np.multiply.outer(x - p.x0, k)) @ wts)
    assert np.max(np.abs([p.deriv(v) for v in x] - slope)) < 1e-5 * sigma * k.max()
    for v in x[1:-1:97]:
        assert p.value_and_deriv(v) == (p.value(v), p.deriv(v))
    # C2: value, slope and curvature of neighbouring pieces agree where they join
    c = np.array(p._coef)
    powers = np.arange(c.shape[1])
    right = [c[:-1] @ np.ones_like(powers), c[:-1] @ powers, c[:-1] @ (powers * (powers - 1))]
    left = [c[1:, 0], c[1:, 1], 2.0 * c[1:, 2]]
    for a, b in zip(right, left, strict=True):
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-12 * sigma)


def test_gauss_markov_paths_realise_the_covariance():
    # 4000 drawn paths, read at points off the nodes (x_i = 0.37 dx + 3 i L) and one
    # correlation length above them: the sample variance and lag-L covariance against
    # the model's sigma^2 and sigma^2 e^-1.  Tolerance 4 standard errors of the pooled
    # estimators, computed exactly for Gaussian paths (Isserlis) from the covariance
    sigma, ell, n = 0.1, 8000.0, 4000
    lo, hi = 0.0, 200e3
    xa = 0.37 * ell / dsp.NODES_PER_CORRELATION_LENGTH + 3.0 * ell * np.arange(8)
    xb = xa + ell
    vals = np.array([[p.value(v) for v in np.r_[xa, xb]] for p in
                     (dsp.gauss_markov_path(np.random.default_rng(i), sigma, ell, lo, hi)
                      for i in range(n))])
    a, b = vals[:, :len(xa)], vals[:, len(xa):]
    p0 = dsp.gauss_markov_path(np.random.default_rng(0), sigma, ell, lo, hi)

    def cov(u, v):
        return np.cos(np.multiply.outer(np.subtract.outer(u, v), p0.wavenumbers)) @ p0.weights
    caa, cbb, cab, cba = cov(xa, xa), cov(xb, xb), cov(xa, xb), cov(xb, xa)
    # var of mean_i X_i^2 is 2 mean_ij C_ij^2; of mean_i X_i Y_i, mean_ij (C_ij D_ij + E_ij F_ij)
    se_var = math.sqrt(2.0 * np.mean(caa**2) / n)
    se_lag = math.sqrt(np.mean(caa * cbb + cab * cba) / n)
    assert np.mean(a**2) == pytest.approx(sigma**2, abs=4 * se_var)
    assert np.mean(a * b) == pytest.approx(sigma**2 * math.exp(-1.0), abs=4 * se_lag)
    assert 4 * se_lag < 0.1 * sigma**2 * math.exp(-1.0)  # the check has teeth: < 10 %


def test_spin_decay_initial_spin_offset(tmp_path):
    text = Path(SHORT).read_text().replace('kind = "constant-cd"\ndrag_coefficient = 1.75',
                                           'kind = "spin-decay"\ninitial_spin_rate = "120 rpm"')
    path = tmp_path / "sd.toml"
    path.write_text(text)
    case = load_case(path)
    dw = 5.0 * math.pi / 30.0
    _, model, run, back = _sample(case, {"initial_spin_rate": _fixed("5 rpm")})
    assert run.entry.omega[0] == case.program.initial_spin_rate + dw
    assert back["disp_initial_spin_rate"] == pytest.approx(dw, rel=1e-12)


@pytest.fixture(scope="module")
def spin_case(tmp_path_factory):
    text = Path(SHORT).read_text().replace(
        'kind = "constant-cd"\ndrag_coefficient = 1.75',
        'kind = "spin-decay"\ninitial_spin_rate = "60 rpm"') + \
        '\n[spin_control]\nactuator = "hub-motor"\nmax_torque = "1100 N*m"\n'
    path = tmp_path_factory.mktemp("spin") / "spin.toml"
    path.write_text(text)
    return load_case(path)


@pytest.fixture(scope="module")
def spin_nominal(spin_case):
    return run_case(spin_case)


def test_actuator_authority_and_sign_reach_the_loop(spin_case, spin_nominal):
    cl0 = spin_nominal.closed_loop
    assert cl0.peak_drive_torque_N_m > 500.0  # the loop works the motor
    _, model, run, back = _sample(spin_case, {"actuator_authority": _fixed(0.4),
                                              "actuator_sign": {"probability_reversed": 1.0}})
    cl = run.closed_loop
    assert back["disp_actuator_authority"] == pytest.approx(0.4, rel=1e-15)
    assert back["disp_actuator_sign"] == -1.0
    act = cl.controller.actuator
    assert act.inner.authority == pytest.approx(440.0, rel=1e-15)
    # the torque the rotor got is minus what the wrapped motor delivers at the same
    # states (the controller commands the motor as if its polarity were right)
    for i in (1, len(cl.entry.t) // 2, len(cl.entry.t) - 1):
        xa = cl.states[i, cl.controller._ia]
        assert cl.drive_torque[i] == -act.inner.torque(None, cl.states[i, 0], xa)
    # and at most the reduced authority
    assert max(cl.peak_drive_torque_N_m, cl.peak_braking_torque_N_m) <= 440.0 * (1 + 1e-12)
    assert run.entry.omega[-1] != spin_nominal.entry.omega[-1]


def test_spin_loop_initial_spin_offset(spin_case):
    _, model, run, back = _sample(spin_case, {"initial_spin_rate": _fixed("10 rpm")})
    dw = 10.0 * math.pi / 30.0
    assert model.omega0_rule == spin_case.program.initial_spin_rate
    assert run.entry.omega[0] == pytest.approx(spin_case.program.initial_spin_rate + dw,
                                               rel=1e-15)
    assert back["disp_initial_spin_rate"] == pytest.approx(dw, rel=1e-12)


def test_cg_height_reaches_the_stability_check(short):
    from rotornet_ctrl.flight_cases import case_vehicle
    from rotornet_ctrl.stability.trajectory import trajectory_modes

    study = prepare_study(short, 1, 0, {"cg_height": _fixed("0.3 m")}, stability_check=True)
    row = run_sample(study, 0)
    assert row["disp_cg_height"] == pytest.approx(0.3, rel=1e-12)
    # a second path: the check recomputed with the case vehicle at the new cg height
    base, _ = case_vehicle(SHORT)
    veh, _ = case_vehicle(SHORT, cg_height=float(base.cg_height) + 0.3)
    ts = trajectory_modes(simulate(short), n_points=12, vehicle=veh)
    assert row["max_growth_rate_1_s"] == float(np.max(ts.max_growth_rate_per_s))
    row0 = run_sample(prepare_study(short, 1, 0, {}, stability_check=True), 0)
    assert row0["max_growth_rate_1_s"] != row["max_growth_rate_1_s"]


# -- zero dispersion is the nominal run, bit for bit ---------------------------------
def test_zero_dispersion_reproduces_the_nominal_run(short, nominal):
    zero = {k: {"distribution": "normal", "sigma": 0.0} for k in (
        "density_scale", "entry_velocity", "entry_angle", "payload_mass", "rotor_mass",
        "drag_coefficient_scale", "strength_scale")}
    zero["density_perturbation"] = {"sigma": 0.0, "correlation_length": "10 km"}
    _, model, run, back = _sample(short, zero)
    for name in ("t", "h", "u", "theta", "deceleration", "temperature", "omega", "beta_b",
                 "hub_stress", "margin"):
        assert np.array_equal(getattr(run.entry, name), getattr(nominal, name)), name
    assert run.entry.summary() == nominal.summary()
    assert all(v == (1.0 if "scale" in k else 0.0) for k, v in back.items())


# -- seeds --------------------------------------------------------------------------
def test_sample_seed_is_the_spawned_child():
    n, seed = 7, 1234
    children = np.random.SeedSequence(seed).spawn(n)
    keys = list(dsp.DISPERSION_KEYS)
    for i in (0, 3, 6):
        kids = children[i].spawn(len(keys))
        for k in (0, 5):
            a = dsp.sample_seed(seed, i, keys[k]).generate_state(4)
            assert np.array_equal(a, kids[k].generate_state(4))


def test_draws_are_reproducible_and_independent_of_other_keys(short):
    d1 = dsp.parse_dispersions({"density_scale": {"distribution": "normal", "sigma": 0.1}})
    d2 = dsp.parse_dispersions({"density_scale": {"distribution": "normal", "sigma": 0.1},
                                "entry_angle": {"distribution": "normal", "sigma": 1.0}})
    for i in range(5):
        a = dsp.draw_values(d1, 9, i)["density_scale"]
        assert a == dsp.draw_values(d1, 9, i)["density_scale"]
        assert a == dsp.draw_values(d2, 9, i)["density_scale"]
    assert dsp.draw_values(d1, 9, 0) != dsp.draw_values(d1, 9, 1)


def test_truncated_normal_stays_inside():
    (d,) = dsp.parse_dispersions({"entry_angle": {"distribution": "truncated-normal",
                                                  "sigma": 1.0, "low": -0.5, "high": 2.0}})
    x = np.array([d.draw(np.random.default_rng(i)) for i in range(400)])
    assert x.min() >= math.radians(-0.5) and x.max() <= math.radians(2.0)
    assert x.min() < math.radians(-0.4) and x.max() > math.radians(1.5)  # not clipped to one


@pytest.mark.parametrize("a,b", [(-0.5, 2.0), (-3.0, 3.0), (4.0, 9.0), (-9.0, -5.0)])
def test_truncated_normal_is_scipys_truncnorm(a, b):
    # the inverse-CDF draw against scipy.stats.truncnorm(a, b): a Kolmogorov-Smirnov test
    # of 4000 draws (p > 1e-3: a false alarm once in 1000 runs; the seeds are fixed) and
    # the mean within 4 standard errors; far tails (4..9, -9..-5) included
    from scipy import stats

    # (built directly: a case file's mean must lie inside [low, high])
    d = dsp.Distribution("density_scale", "truncated-normal", mean=10.0, sigma=1.0,
                         low=10.0 + a, high=10.0 + b)
    x = np.array([d.draw(np.random.default_rng(i)) for i in range(4000)]) - 10.0
    ref = stats.truncnorm(a, b)
    assert stats.kstest(x, ref.cdf).pvalue > 1e-3
    assert x.mean() == pytest.approx(ref.mean(), abs=4 * ref.std() / math.sqrt(x.size))
    assert a <= x.min() and x.max() <= b


# -- bad specs: one line naming key, value, what is allowed --------------------------
@pytest.mark.parametrize("table,words", [
    ({"density_scal": {"distribution": "normal", "sigma": 1}}, ["density_scal", "expected one of"]),
    ({"density_scale": {"distribution": "gauss", "sigma": 1}}, ["distribution", "'gauss'",
                                                                "truncated-normal"]),
    ({"density_scale": {"distribution": "normal"}}, ["sigma", "missing"]),
    ({"density_scale": {"distribution": "normal", "sigma": -1}}, ["sigma", "-1", ">= 0"]),
    ({"density_scale": {"distribution": "uniform", "low": -1, "high": 2}}, ["factor", "> 0"]),
    ({"entry_velocity": {"distribution": "normal", "sigma": "3 kg"}}, ["entry_velocity.sigma",
                                                                        "ft/s"]),
    ({"entry_angle": {"distribution": "uniform", "low": 2, "high": 1}}, ["low", "high"]),
    ({"entry_angle": {"distribution": "truncated-normal", "sigma": 1, "low": 1, "high": 2}},
     ["mean", "[low, high]"]),
    ({"density_scale": {"distribution": "normal", "sigma": 1, "width": 2}}, ["width", "unknown"]),
    ({"density_perturbation": {"sigma": 0.1}}, ["correlation_length", "missing"]),
    ({"actuator_sign": {"probability_reversed": 1.5}}, ["probability_reversed", "[0, 1]"]),
    ({"cg_lateral_offset": {"distribution": "normal", "sigma": "3 kg"}},
     ["cg_lateral_offset.sigma", "ft"]),
    ({"sensor_noise": {"distribution": "normal", "sigma": 0.1}}, ["sensor_noise.distribution",
                                                                 "correlation_time"]),
    ({"density_scale": 1.1}, ["density_scale", "inline table"]),
])
def test_bad_specs_one_line(table, words):
    with pytest.raises(ValueError) as err:
        dsp.parse_dispersions(table, "case.toml")
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith("case.toml: dispersions.")
    for w in words:
        assert w in msg


def test_case_file_dispersions_parsed_and_refused(tmp_path, short):
    good = Path(SHORT).read_text() + ('\n[dispersions]\ndensity_scale = '
                                      '{ distribution = "normal", sigma = 0.1 }\n')
    p = tmp_path / "g.toml"
    p.write_text(good)
    case = load_case(p)
    assert case.dispersions == (dsp.Distribution("density_scale", "normal", mean=1.0,
                                                 sigma=0.1),)
    p.write_text(good.replace("density_scale =", "density_skale ="))
    with pytest.raises(ValueError, match=r"g\.toml: dispersions\.density_skale: .*unknown key"):
        load_case(p)


def test_unapplied_dispersions_are_refused(short):
    for disp, word in (({"cg_height": _fixed(0.1)}, "stability check"),
                       ({"actuator_authority": _fixed(1.0)}, "no spin actuator"),
                       ({"initial_spin_rate": _fixed(1.0)}, "no initial spin rate")):
        with pytest.raises(ValueError, match=word):
            prepare_study(short, 2, 0, disp)


def test_failed_sample_is_recorded_with_its_reason(short):
    # a negative entry speed cannot run at all: a failed row, with its reason
    study = prepare_study(short, 1, 0, {"entry_velocity": _fixed("-25000 ft/s")})
    row = run_sample(study, 0)
    assert row["status"] == "failed" and "speed" in row["reason"]
    assert math.isnan(row["max_deceleration_g"])
    assert row["disp_entry_velocity"] == pytest.approx(-25000 * 0.3048)


def test_spin_settings_are_the_cli_s(spin_case):
    kind, mode, act, ctl = spin_settings(spin_case)
    assert (kind, mode, act, ctl) == ("hub-motor", "constraint", {"max_torque": 1100.0}, {})


# -- the command line ----------------------------------------------------------------
@pytest.mark.parametrize("extra,word", [
    (["--n", "0"], "--n"),
    (["--n", "2", "--workers", "2", "--scheduler", "tcp://x:1"], "not allowed with"),
    (["--n", "2", "--scheduler", "localhost"], "tcp://"),
])
def test_cli_bad_input_exit_2_one_line(tmp_path, capsys, extra, word):
    from rotornet_ctrl.cli import main

    code = main(["montecarlo", SHORT, "--seed", "1", "--out", str(tmp_path / "o"), *extra])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1 and word in err


def test_cli_bad_dispersion_in_case_file(tmp_path, capsys):
    from rotornet_ctrl.cli import main

    p = tmp_path / "bad.toml"
    p.write_text(Path(SHORT).read_text() + '\n[dispersions]\nentry_angle = '
                 '{ distribution = "normal", sigma = "1 m" }\n')
    code = main(["montecarlo", str(p), "--n", "2", "--seed", "1", "--out",
                 str(tmp_path / "o")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1 and "dispersions.entry_angle.sigma" in err
    assert not (tmp_path / "o").exists()  # refused before anything was written


def test_missing_pyarrow_says_which_extra(tmp_path, capsys, monkeypatch):
    import sys

    from rotornet_ctrl.cli import main

    monkeypatch.setitem(sys.modules, "pyarrow", None)  # import pyarrow -> ImportError
    code = main(["montecarlo", SHORT, "--n", "2", "--seed", "1", "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip()
    assert code == 1 and err == ('rotornet: computation failed: pyarrow is not installed: '
                                 'pip install "rotornet_ctrl[montecarlo]"')


def test_sensor_lag_reaches_the_augmented_check(short, tmp_path):
    # the stability check with a gains file closes the augmentation loop; the sample's
    # sensor lag adds to the file's gyro lag.  Second path: closed_loop_modes (root
    # tracking from zero gain) at the same frozen points with the lag added by hand.
    from rotornet_ctrl import dynamics
    from rotornet_ctrl.augmentation.gains_file import write_gains
    from rotornet_ctrl.augmentation.loop import AugmentationGains
    from rotornet_ctrl.augmentation.plant import closed_loop_modes
    from rotornet_ctrl.montecarlo.runner import stability_indices

    g = AugmentationGains(gain=0.5, phase=math.radians(-60.0), gyro_lag=0.01)
    path = write_gains(tmp_path / "g.toml", g)
    study = prepare_study(short, 1, 0, {"sensor_lag": _fixed("0.02 s")}, stability_check=True,
                          gains=path)
    row = run_sample(study, 0)
    assert row["status"] == "ok", row["reason"]
    assert row["disp_sensor_lag"] == pytest.approx(0.02, rel=1e-12)
    res = simulate(short)
    veh = study.stability_vehicle.vehicle()
    lagged = dataclasses.replace(g, gyro_lag=0.03)
    ref = [closed_loop_modes(dynamics.FlightCondition.from_trajectory_point(res, int(i), **veh),
                             lagged, net_model="rigid") for i in stability_indices(res)]
    # the same roots by two paths: to the eigen-solver's rounding
    assert row["max_growth_rate_1_s"] == pytest.approx(max(m.max_growth_rate for m in ref),
                                                       rel=1e-9, abs=1e-12)
    assert row["worst_damping"] == pytest.approx(min(m.worst_damping_ratio for m in ref),
                                                 rel=1e-9, abs=1e-12)
    row0 = run_sample(prepare_study(short, 1, 0, {}, stability_check=True, gains=path), 0)
    assert row0["max_growth_rate_1_s"] != row["max_growth_rate_1_s"]
    with pytest.raises(ValueError, match="gains file"):
        prepare_study(short, 1, 0, {"sensor_lag": _fixed(0.01)}, stability_check=True)


def test_sensor_noise_reaches_the_loop(spin_case, spin_nominal):
    # The controller's loops see omega + n(t): its demand at a state equals the plain
    # controller's demand at the measured rate (exactly), and the flown spin history
    # moves by an amount of the order of the noise.  A correlation time far beyond the
    # run makes n(t) nearly a constant bias b.
    from rotornet_ctrl.guidance.spin import SpinController

    _, model, run, back = _sample(spin_case, {"sensor_noise": {"sigma": "3 rpm",
                                                               "correlation_time": "1e9 s"}})
    cl = run.closed_loop
    ctl = cl.controller
    noise = ctl.sensor_noise
    b = noise.value(0.0)
    assert abs(b) > 0.05  # rad/s: a draw of the 3 rpm (0.31 rad/s) process, not zero
    assert back["disp_sensor_noise"] == pytest.approx(abs(b), rel=1e-3)
    from rotornet_ctrl.entry.runner import build_system

    system = build_system(model.case, ctl)
    i = len(run.entry.t) // 3
    t = float(run.entry.t[i])
    z = np.array(cl.states[i])
    x = np.concatenate([[run.entry.u[i], run.entry.theta[i], run.entry.h[i],
                         run.entry.range[i]], z])
    fp, cmd, a_drag, _ = system.evaluate(t, x)
    vr = system.vehicle_rates(t, fp, a_drag, cmd)
    i_eff, k = ctl.effective_inertia(cmd.beta, ctl.actuator.rim_mass(z[ctl._ia]))
    tf = ctl.torque(fp, z[0])
    zm = z.copy()
    zm[0] += noise.value(t)
    assert ctl.demand(fp, z, i_eff, k, tf, vr) == SpinController.demand(ctl, fp, zm, i_eff, k,
                                                                        tf, vr)
    n = min(len(run.entry.t), len(spin_nominal.entry.t))
    w_nom = np.interp(run.entry.t[:n], spin_nominal.entry.t, spin_nominal.entry.omega)
    assert np.max(np.abs(run.entry.omega[:n] - w_nom)) > 0.1 * abs(b)


# -- guidance (3-DOF lifting) runs are dispersed too ----------------------------------
@pytest.fixture(scope="module")
def lift_case():
    return load_case("cr247-table1-lift")


def _guided(case, disp, guidance="equilibrium-glide"):
    study = prepare_study(case, 1, 0, disp, guidance=guidance)
    model = build_sample(study, dsp.draw_values(study.dispersions, 0, 0))
    run = run_case(model.case, spin=study.spin, guidance=guidance, aero=model.aero)
    return study, model, run, read_back(study, model, run)


def test_guided_zero_dispersion_is_the_guided_nominal_run(lift_case):
    zero = {k: {"distribution": "normal", "sigma": 0.0} for k in (
        "density_scale", "entry_velocity", "entry_angle", "payload_mass",
        "drag_coefficient_scale", "strength_scale")}
    zero["density_perturbation"] = {"sigma": 0.0, "correlation_length": "10 km"}
    _, model, run, back = _guided(lift_case, zero)
    nominal = run_case(lift_case, guidance="equilibrium-glide")
    assert run.guided is not None and any(run.guided[0].phase)  # the guidance flew
    for name in ("t", "h", "u", "deceleration", "beta_b", "drag_coefficient", "margin"):
        assert np.array_equal(getattr(run.entry, name), getattr(nominal.entry, name)), name
    assert np.array_equal(run.guided[0].alpha, nominal.guided[0].alpha)
    assert run.summary() == nominal.summary()
    assert all(v == (1.0 if "scale" in k else 0.0) for k, v in back.items())


def test_each_dispersion_reaches_the_lifting_model(lift_case):
    # every history row of the guided run is checked against the lifting model's own
    # equations with the dispersed values put in by hand: density 1.1 rho_1962 e^delta,
    # C_D 0.9 times the nominal Newtonian table's at the row's (beta_b, |alpha|), drag
    # acceleration 0.5 rho u^2 A C_D / m with the dispersed mass, the entry state, and
    # the strength 0.95 times the nominal material's at the row's temperature
    k_rho, k_cd, k_s, dm_p, dm_r, du, dg = 1.1, 0.9, 0.95, 20.0, 1.0, 30.0, math.radians(0.1)
    disp = {"density_scale": _fixed(k_rho), "drag_coefficient_scale": _fixed(k_cd),
            "strength_scale": _fixed(k_s), "payload_mass": _fixed(f"{dm_p} kg"),
            "rotor_mass": _fixed(f"{dm_r} kg"), "entry_velocity": _fixed(f"{du} m/s"),
            "entry_angle": _fixed("0.1 deg"),
            "density_perturbation": {"sigma": 0.05, "correlation_length": "30000 ft"}}
    _, model, run, back = _guided(lift_case, disp)
    e, lift = run.entry, run.guided[0]
    atm = model.case.atmosphere
    base = lift_case.atmosphere
    delta = np.array([atm.perturbation(h) for h in e.h])
    assert np.ptp(delta) > 0.02  # a drawn path, not a constant
    # 1e-12: the same floating-point formula evaluated twice
    np.testing.assert_allclose(e.rho, k_rho * np.array([base.density(h) for h in e.h])
                               * np.exp(delta), rtol=1e-12)
    table = nominal_aero_table(lift_case)
    cd_nom = np.array([table.at_coning(float(b)).drag(abs(float(a)))
                       for b, a in zip(e.beta_b, lift.alpha, strict=True)])
    # the scaled table's splines are k times the nominal's (linear in the data): 1e-12
    np.testing.assert_allclose(e.drag_coefficient, k_cd * cd_nom, rtol=1e-12)
    assert np.ptp(lift.alpha) > math.radians(1.0)  # incidence flown, not only alpha = 0
    m = lift_case.mass + dm_p + dm_r
    np.testing.assert_allclose(e.deceleration, 0.5 * e.rho * e.u**2 * lift_case.area
                               * e.drag_coefficient / m, rtol=1e-12)
    assert e.u[0] == lift_case.entry.velocity + du and e.theta[0] == lift_case.entry.angle + dg
    from rotornet_ctrl.entry.rotor import RotorModel

    nominal_rotor = RotorModel(lift_case.rotor)
    s_nom = np.array([nominal_rotor.ultimate_strength(t) for t in e.temperature])
    np.testing.assert_allclose(e.ultimate_strength, k_s * s_nom, rtol=1e-9)  # curve rounding
    assert back["disp_drag_coefficient_scale"] == pytest.approx(k_cd, rel=1e-12)
    assert back["disp_density_scale"] == k_rho and back["disp_strength_scale"] == k_s
    assert back["disp_payload_mass"] == pytest.approx(dm_p, rel=1e-12)
    h_pk = e.max_deceleration.h
    assert back["disp_density_perturbation"] == atm.perturbation(h_pk)


def test_cd_scale_keeps_the_lift_to_drag_of_the_table(lift_case):
    from rotornet_ctrl.montecarlo.runner import scaled_aero_table

    table = nominal_aero_table(lift_case)
    sc = scaled_aero_table(table, 0.8)
    for b, a in ((0.3, 0.05), (0.5, 0.12)):
        assert sc.value("drag", b, a) == pytest.approx(0.8 * table.value("drag", b, a),
                                                       rel=1e-12)
        assert sc.value("lift", b, a) == pytest.approx(0.8 * table.value("lift", b, a),
                                                       rel=1e-12)
        assert sc.value("lift_to_drag_ratio", b, a) == table.value("lift_to_drag_ratio", b, a)
        assert sc.value("center_of_pressure", b, a) == table.value("center_of_pressure", b, a)
    assert scaled_aero_table(table, 1.0) is table


def test_guided_study_records_its_guidance(lift_case, tmp_path):
    from rotornet_ctrl.montecarlo import read_results, run_montecarlo

    disp = {"density_scale": {"distribution": "normal", "sigma": 0.05}}
    run_montecarlo(lift_case, 2, 3, tmp_path / "g", dispersions=disp, guidance="none")
    manifest, table = read_results(tmp_path / "g")
    assert manifest["guidance"] == "none"
    assert table.column("status").to_pylist() == ["ok", "ok"]
    row = run_sample(prepare_study(lift_case, 2, 3, disp, guidance="none"), 1)
    assert row["max_deceleration_g"] == table.column("max_deceleration_g")[1].as_py()
    with pytest.raises(ValueError, match="guidance"):
        prepare_study(lift_case, 1, 0, disp, guidance="glide")
