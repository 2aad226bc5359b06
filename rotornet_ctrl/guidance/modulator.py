"""On/off rim rockets: a relay-with-hysteresis modulator and its limit cycle (issue 10).

Rim rockets that can only be on or off (thrust +F or -F about the spin axis, in
opposed pairs) are driven by a relay with hysteresis on the spin-rate error
e = omega_ref - omega, the simplest modulator:

    u = +1 once e >= +h,   u = -1 once e <= -h   (u held in between),

torque T_c = u F R through the thruster lag.  Around a point of the entry the spin
plant is omega' = a omega + b T (``spin.design_points``: a, b from control.linearize)
and the thrust builds up with lag tau, so the loop is the relay against

    G(s) = b / ((s - a)(tau s + 1)).

A relay with hysteresis has the describing function (Gelb & Vander Velde,
*Multiple-Input Describing Functions and Nonlinear System Design*, McGraw-Hill 1968,
ch. 2; Slotine & Li, *Applied Nonlinear Control*, 1991, Sec. 5.3)

    N(A) = (4 M / (pi A)) exp(-j asin(h / A)),   A >= h,

and the predicted limit cycle solves 1 + N(A) G(j w) = 0: |G(j w)| = pi A / (4 M) and
arg G(j w) = -pi + asin(h / A).  :func:`simulate_relay_loop` integrates the same loop
exactly (piecewise, switching on events) to check amplitude and period.  The minimum
impulse bit F t_min sets the least on-time; :func:`limit_cycle` reports the
predicted half-period beside it.
"""

import dataclasses
import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from rotornet_ctrl import _validate as v
from rotornet_ctrl.errors import ComputationError

__all__ = ["relay_describing_function", "LimitCycle", "limit_cycle", "simulate_relay_loop"]


def relay_describing_function(amplitude, level, hysteresis):
    """N(A) of a relay of output +-``level`` with hysteresis half-width ``hysteresis``.

    Parameters
    ----------
    amplitude : float
        Input amplitude A (the error's unit), >= hysteresis.
    level : float
        Relay output M (N m).
    hysteresis : float
        Switching threshold h (the error's unit), >= 0.

    Returns
    -------
    complex
    """
    a = v.check_positive("amplitude", amplitude)
    if hysteresis > a:
        raise ValueError(f"amplitude = {a:.6g} must be >= hysteresis = {hysteresis:.6g}")
    return (4.0 * level / (math.pi * a)) * complex(math.cos(math.asin(hysteresis / a)),
                                                   -hysteresis / a)


@dataclasses.dataclass(frozen=True)
class LimitCycle:
    """A limit cycle of the relay loop (SI).

    Attributes
    ----------
    amplitude : float
        Spin-rate error amplitude (rad/s).
    frequency : float
        Angular frequency (rad/s).
    period : float
        2 pi / frequency (s).
    half_period : float
        Time each thruster pair burns per cycle (s).
    """

    amplitude: float
    frequency: float
    period: float
    half_period: float


def _g(w, a, b, lag):
    s = 1j * w
    return b / ((s - a) * (lag * s + 1.0))


def limit_cycle(a, b, lag, torque, hysteresis):
    """Describing-function prediction of the relay loop's limit cycle.

    Parameters
    ----------
    a : float
        d(omega')/d(omega) (1/s), <= 0 (friction damps).
    b : float
        d(omega')/dT (1/(kg m^2)), > 0.
    lag : float
        Thrust lag (s), > 0.
    torque : float
        Relay torque F R (N m), > 0.
    hysteresis : float
        Switching threshold on the spin-rate error (rad/s), > 0.

    Returns
    -------
    LimitCycle
    """
    v.check_positive("b", b)
    v.check_positive("lag", lag, "s")
    v.check_positive("torque", torque, "N m")
    v.check_positive("hysteresis", hysteresis, "rad/s")
    if a > 0:
        raise ValueError(f"a = {a!r} 1/s: the open-loop spin plant must not be unstable")

    def amp(w):  # |G| = pi A / (4 M)  ->  A = 4 M |G| / pi
        return 4.0 * torque * abs(_g(w, a, b, lag)) / math.pi

    def phase_eq(w):
        amp_w = amp(w)
        if amp_w < hysteresis:
            return math.nan
        return np.angle(_g(w, a, b, lag)) + math.pi - math.asin(hysteresis / amp_w)

    # arg G runs from ~0 (w << |a|) to -pi (w >> 1/lag); asin(h/A) grows as A falls
    # with w: scan for the first sign change where A >= h
    ws = np.geomspace(1e-4, 1e4, 4000) / lag
    vals = [phase_eq(w) for w in ws]
    for i in range(len(ws) - 1):
        f0, f1 = vals[i], vals[i + 1]
        if math.isfinite(f0) and math.isfinite(f1) and f0 > 0 >= f1:
            w = brentq(phase_eq, ws[i], ws[i + 1], xtol=1e-12, rtol=1e-12)
            return LimitCycle(amp(w), w, 2 * math.pi / w, math.pi / w)
    raise ComputationError("no limit cycle: the relay's hysteresis exceeds what the loop "
                           f"can reach (h = {hysteresis:.4g} rad/s, F R = {torque:.4g} N m)")


def simulate_relay_loop(a, b, lag, torque, hysteresis, t_end=None, omega_error0=None):
    """Integrate the relay loop exactly: switching at the thresholds, linear in between.

    States: spin-rate error e = omega_ref - omega (rad/s, reference held) and thrust
    torque T (N m); e' = a e - b T (the reference constant, and the plant's own decay
    about it), T' = (u F R - T)/lag.  Returns (amplitude, period) of the last cycles
    (rad/s, s) after the transient.

    Parameters
    ----------
    a, b, lag, torque, hysteresis : float
        As for :func:`limit_cycle`.
    t_end : float, optional
        Simulated time (s); default 60 predicted periods.
    omega_error0 : float, optional
        Initial error (rad/s); default 2 h.
    """
    pred = limit_cycle(a, b, lag, torque, hysteresis)
    t_end = 60.0 * pred.period if t_end is None else float(t_end)
    x = np.array([2.0 * hysteresis if omega_error0 is None else float(omega_error0), 0.0])
    u = 1.0 if x[0] >= hysteresis else -1.0
    t = 0.0
    ts, es, switches = [], [], []
    while t < t_end:
        def rhs(_t, y, u=u):
            return [a * y[0] - b * y[1], (u * torque - y[1]) / lag]

        def ev(_t, y, u=u):
            return y[0] + u * hysteresis  # u=+1 drives e down to -h, u=-1 up to +h
        ev.terminal = True
        ev.direction = -u
        sol = solve_ivp(rhs, (t, t_end), x, events=ev, rtol=1e-10, atol=1e-12,
                        max_step=pred.period / 20)
        ts.append(sol.t)
        es.append(sol.y[0])
        t, x = float(sol.t[-1]), sol.y[:, -1]
        if sol.status == 1:
            switches.append(t)
            u = -u
        else:
            break
    tt, ee = np.concatenate(ts), np.concatenate(es)
    if len(switches) < 12:
        raise ComputationError(f"relay loop switched only {len(switches)} times in {t_end:.3g} s")
    sw = np.array(switches[len(switches) // 2:])
    period = 2.0 * float(np.median(np.diff(sw)))
    late = tt >= sw[0]
    amplitude = 0.5 * float(np.max(ee[late]) - np.min(ee[late]))
    return amplitude, period
