"""The augmentation loop on an independent plant with closed-form answers.

The plant is :class:`GyroTwoBodyPlant` (payload + spinning rotor on a hub joint); its
stiff-actuator closed loop reduces to a quadratic (a cubic with a gyro lag) whose
roots are known in closed form (module docstring of ``reference_plant``).
"""

import math
import warnings

import numpy as np
import pytest

from rotornet_ctrl.augmentation.loop import (
    AugmentationGains,
    closed_loop_eigenvalues,
    closed_loop_matrix,
    closed_loop_system,
    damping_ratio,
    open_loop_matrix,
    rotation_gain,
)
from rotornet_ctrl.augmentation.reference_plant import GyroTwoBodyPlant
from rotornet_ctrl.errors import ComputationError

PLANT = GyroTwoBodyPlant()


def _match(a, b):
    """Largest distance from each root of a to its nearest root of b (1/s)."""
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape
    return max(np.min(np.abs(b - x)) for x in a)


def _with_conjugates(w):
    return np.concatenate([w, np.conj(w)])


@pytest.mark.parametrize("gain", [0.0, 0.05, 0.7, 3.0])
@pytest.mark.parametrize("phase_deg", [-90.0, 0.0, 45.0, 90.0, 170.0])
def test_stiff_matches_closed_form(gain, phase_deg):
    A = gain * np.exp(1j * math.radians(phase_deg))
    w, _ = closed_loop_eigenvalues(PLANT.loop_plant(), gain, math.radians(phase_deg))
    # 1e-9 1/s: both are double-precision root finds of a well-conditioned quadratic
    # whose roots are of order 1-10 1/s.
    assert _match(w, PLANT.stiff_characteristic_roots(A)) < 1e-9


@pytest.mark.parametrize("lag", [0.02, 0.3])
def test_stiff_with_gyro_lag_matches_closed_form(lag):
    A = 0.8 * np.exp(1j * 1.2)
    w, _ = closed_loop_eigenvalues(PLANT.loop_plant(), 0.8, 1.2, gyro_lag=lag)
    assert _match(w, PLANT.stiff_characteristic_roots(A, lag)) < 1e-8


def test_zero_gain_series_is_open_loop_with_series_restraint():
    # With |A| = 0 the series actuator is only the spring/damper (k_s, c_s): the open
    # loop of the plant whose hub restraint is (k_s, c_s).
    ks, cs = 2.0e4, 80.0
    w, _ = closed_loop_eigenvalues(PLANT.loop_plant(), 0.0, 0.7, ks=ks, cs=cs)
    ol = np.linalg.eigvals(open_loop_matrix(PLANT.replace(k_h=ks, c_h=cs).loop_plant()))
    assert _match(w, ol) < 1e-10
    # and the real python-control plant's poles, independently built per plane
    real = PLANT.replace(k_h=ks, c_h=cs).state_space().poles()
    assert _match(_with_conjugates(w), real) < 1e-9


def test_zero_gain_stiff_is_hub_locked():
    # Stiff actuator at zero gain locks the hub: the quadratic with A = 0.
    w, _ = closed_loop_eigenvalues(PLANT.loop_plant(), 0.0, 0.0)
    assert _match(w, PLANT.stiff_characteristic_roots(0.0)) < 1e-10


@pytest.mark.parametrize("lag", [0.0, 0.1])
@pytest.mark.parametrize("series", [False, True])
def test_python_control_real_form_agrees_with_complex_numpy(series, lag):
    gain, phase = 0.6, math.radians(75.0)
    ks, cs = (1.5e4, 60.0) if series else (None, None)
    g = AugmentationGains(gain, phase, ks, cs, lag)
    plant = PLANT.replace(k_h=ks, c_h=cs) if series else PLANT
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a ComplexWarning would mean complex data leaked in
        cl = closed_loop_system(plant.state_space(), PLANT.real_spec(), g)
    w, _ = closed_loop_eigenvalues(PLANT.loop_plant(), gain, phase, ks, cs, lag)
    # 1e-8 1/s: eigenvalues of two different 8-12 state matrices of order 10-60 1/s.
    assert _match(_with_conjugates(w), cl.poles()) < 1e-8
    assert cl.nstates == 2 * len(w)
    assert all(isinstance(x, str) for x in cl.state_labels)


def test_series_stiff_limit_converges_to_stiff():
    # k_s -> infinity (with c_s growing in proportion, so the hub mode stays damped)
    # leaves the slow roots of the stiff actuator; the error falls like 1/k_s.
    gain, phase = 0.5, math.radians(90)
    stiff, _ = closed_loop_eigenvalues(PLANT.loop_plant(), gain, phase)
    errs = []
    for ks in (1e6, 1e7, 1e8):
        w, _ = closed_loop_eigenvalues(PLANT.loop_plant(), gain, phase, ks=ks, cs=ks * 2e-3)
        slow = w[np.argsort(np.abs(w))][:2]
        errs.append(_match(stiff, slow))
    assert errs[0] > errs[1] > errs[2]
    assert errs[2] < 1e-3 * np.max(np.abs(stiff))


def _precession_growth(w):
    # the regressive whirl: the root with negative frequency (it whirls against the spin)
    return np.max(np.where(w.imag < 0, w.real, -np.inf), axis=-1)


def test_phase_90_stabilises_the_regressive_whirl():
    # Closed form: neglecting inertia, Re s of the precession has the sign of
    # -(c_a + H |A| sin phi): the least gain to stabilise is at phi = +90 deg, about
    # -c_a / H.  Check the threshold at 90 deg within 20 % (the inertia term I s^2,
    # dropped in that estimate, shifts it by roughly I w^2 / k_a ~ 10 %).
    lp = PLANT.loop_plant()
    gains = np.linspace(0.0, 0.05, 501)
    w, _ = closed_loop_eigenvalues(lp, gains, math.pi / 2)
    stable = _precession_growth(w) < 0
    threshold = gains[np.argmax(stable)]
    assert stable[-1] and not stable[0]
    assert threshold == pytest.approx(-PLANT.c_a / PLANT.H, rel=0.2)
    # the most stabilising phase at a small gain is +90 deg (to the 1 deg grid)
    phases = np.radians(np.arange(0.0, 360.0, 1.0))
    w, _ = closed_loop_eigenvalues(lp, 0.01, phases)
    assert math.degrees(phases[np.argmin(_precession_growth(w))]) == pytest.approx(90.0, abs=1.0)
    # -90 deg (hub tilted behind the error in the spin sense) destabilises further
    w_m, _ = closed_loop_eigenvalues(lp, 0.05, -math.pi / 2)
    w_0, _ = closed_loop_eigenvalues(lp, 0.0, 0.0)
    assert _precession_growth(w_m) > _precession_growth(w_0) > 0


def test_vectorised_matches_loop():
    lp = PLANT.loop_plant()
    g = np.array([0.1, 0.5, 2.0])[:, None]
    p = np.radians([0.0, 90.0, 200.0])[None, :]
    F, _ = closed_loop_matrix(lp, g, p, ks=1e4, cs=30.0)
    assert F.shape == (3, 3, 4, 4)
    for i in range(3):
        for j in range(3):
            Fi, _ = closed_loop_matrix(lp, float(g[i, 0]), float(p[0, j]), ks=1e4, cs=30.0)
            np.testing.assert_allclose(F[i, j], Fi, rtol=0, atol=1e-12)


def test_rotation_gain_is_complex_multiplication():
    A = 1.7 * np.exp(0.4j)
    z = 0.3 - 0.8j
    out = rotation_gain(1.7, 0.4) @ np.array([z.real, z.imag])
    np.testing.assert_allclose(out, [(A * z).real, (A * z).imag], atol=1e-15)


def test_damping_ratio():
    np.testing.assert_allclose(damping_ratio([-3 + 4j]), [0.6])
    with pytest.raises(ComputationError):
        damping_ratio([0.0])


@pytest.mark.parametrize(
    "kwargs, word",
    [
        (dict(gain=-1.0, phase=0.0), "gain"),
        (dict(gain=1.0, phase=float("nan")), "phase"),
        (dict(gain=1.0, phase=0.0, ks=1.0), "cs"),
        (dict(gain=1.0, phase=0.0, ks=-1.0, cs=1.0), "ks"),
        (dict(gain=1.0, phase=0.0, gyro_lag=-0.1), "gyro_lag"),
    ],
)
def test_bad_gains(kwargs, word):
    with pytest.raises(ValueError, match=word):
        AugmentationGains(**kwargs)
    with pytest.raises(ValueError, match=word):
        closed_loop_matrix(PLANT.loop_plant(), **kwargs)


def test_bad_plant_signal_names():
    spec = PLANT.real_spec()
    bad = type(spec)(**{**spec.__dict__, "attitude_states": ("nope", "theta_p_2")})
    with pytest.raises(ValueError, match="nope"):
        closed_loop_system(PLANT.state_space(), bad, AugmentationGains(1.0, 0.0))


from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@settings(max_examples=25, deadline=None)
@given(gain=st.floats(0.0, 3.0), phase=st.floats(-math.pi, math.pi),
       ks=st.floats(1e3, 1e6), cs=st.floats(0.0, 1e3), lag=st.sampled_from([0.0, 0.02, 0.2]),
       stiff=st.booleans())
def test_real_and_complex_agree_for_any_gains(gain, phase, ks, cs, lag, stiff):
    ks_, cs_ = (None, None) if stiff else (ks, cs)
    g = AugmentationGains(gain, phase, ks_, cs_, lag)
    plant = PLANT if stiff else PLANT.replace(k_h=ks, c_h=cs)
    cl = closed_loop_system(plant.state_space(), PLANT.real_spec(), g)
    w, _ = closed_loop_eigenvalues(PLANT.loop_plant(), gain, phase, ks_, cs_, lag)
    both = _with_conjugates(w)
    # relative 1e-7 of the largest root: eigenvalues of different but equivalent
    # matrices whose entries span up to ~1e6 (k_s / I_r)
    assert _match(both, cl.poles()) < 1e-7 * max(1.0, np.max(np.abs(both)))
