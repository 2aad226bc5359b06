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

:func:`fly_pulsed` flies the relay in the nonlinear entry simulator itself
(:class:`~rotornet_ctrl.actuators.PulsedRimRockets`), through the entry runner's
one integration loop: the relay's state (valves shut or open each way) and its
pulse timer are discrete states (:class:`Relay`, the runner's switching hook)
changed only at events located in the integration (the error crossing a
threshold, the minimum on-time running out), the integration restarted from the
event with the new valve state; every firing stays on at least t_min = I_bit / F
and so delivers at least the minimum impulse bit.  :func:`flown_limit_cycle` measures the flown
cycle (amplitude and period) to set beside the describing function's.
"""

import dataclasses
import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from rotornet_ctrl import _validate as v
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.guidance import spin as sp

__all__ = ["relay_describing_function", "LimitCycle", "limit_cycle", "simulate_relay_loop",
           "RelaySpinController", "Relay", "PulsedRun", "fly_pulsed", "flown_limit_cycle",
           "predicted_limit_cycle", "RelayCycleCheck", "relay_cycle_check"]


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


# -- the relay flown in the entry simulator -----------------------------------------
class RelaySpinController(sp.SpinController):
    """:class:`~rotornet_ctrl.guidance.spin.SpinController` with a relay for its PI loops.

    The torque comes from on/off rockets whose valve state the event loop of
    :func:`fly_pulsed` sets from the spin-rate error :meth:`relay_error`:
    ``omega_lo - omega`` in constraint mode (one-sided: fire to spin up when the
    coning nears its limit), ``omega_program - omega`` in program mode (both ways).
    The PI integrators stay at zero (their rates are zero); the spin impulse and the
    propellant are integrated as before.
    """

    name = "spin-control-relay"
    # The entry's own absolute tolerance on every state, not the throttled loop's
    # per-state scales (SpinController.tolerances): those buy speed where a smooth
    # demand rides the lag, while here every switching restarts the integration anyway,
    # and with them a pulse's tail-off undershoots zero (a braking torque of 5e-5 N m)
    # and F x on-time x R drifts from the ODE's impulse by 1e-7 instead of 1e-11.
    per_state_tolerances = False
    stiff_solver = None  # DOP853 throughout: every switching restarts it anyway
    hold_drive_modes = False  # its relay is the switching (fly_pulsed)

    def demand(self, flight, z, i_eff, k, friction_torque, vehicle_rates, beta=None,
               mass_ratio=1.0, mass_rate=0.0):
        """No continuous demand: the relay state drives the rockets."""
        return 0.0, 0.0, 0.0, False

    def relay_error(self, flight, omega, mass_ratio=1.0):
        """Spin-rate error e = omega_ref - omega (rad/s) the relay switches on.

        ``mass_ratio``: the rotor's rim-loaded mass ratio (``rotor_mass_ratio``).
        """
        ref = (self.omega_low(flight, mass_ratio) if self.mode == "constraint"
               else self.omega_program(flight, mass_ratio))
        return ref - omega


@dataclasses.dataclass(frozen=True)
class PulsedRun:
    """An entry flown with on/off rim rockets (SI).

    Attributes
    ----------
    closed : ClosedLoopResult
        The run and its costs (``rotornet_ctrl.guidance.spin``), the issue's keys.
    pulses : numpy.ndarray
        One row per firing: on time (s), off time (s), direction (+1 spins up).
    switch_times : numpy.ndarray
        Every valve switching event (s).
    hysteresis : float
        Relay threshold h (rad/s).
    min_on_time : float
        Least on-time enforced (s) = min impulse bit / F.
    system, solution : object
        The integrated ``EntrySystem`` and its dense output (for :meth:`error_at`).
    """

    closed: object
    pulses: np.ndarray
    switch_times: np.ndarray
    hysteresis: float
    min_on_time: float
    system: object
    solution: object

    def error_at(self, t):
        """Relay error omega_ref - omega (rad/s) at times ``t`` (s, array)."""
        ctl = self.system.program
        out = []
        for tt in np.atleast_1d(np.asarray(t, dtype=float)):
            x = self.solution(tt)
            out.append(ctl.relay_error(self.system.flight_point(tt, x), x[4],
                                       ctl.rotor_mass_ratio(x[4:][ctl._ia])))
        return np.array(out)

    def pulse_impulses(self):
        """Thrust impulse of each firing (N s): F x on-time (the lag conserves the area)."""
        act = self.closed.controller.actuator
        return act.max_thrust * (self.pulses[:, 1] - self.pulses[:, 0])


class Relay:
    """The on/off rockets' discrete state, switched by the entry runner's events.

    The runner's switching hook (``entry.runner._integrate(..., switching=...)``):
    :meth:`start` and :meth:`switch` set the valve state ``u`` (-1 firing down, 0
    shut, +1 firing up; ``actuator.relay``) and the pulse clock (the current
    firing's on time), and return the guard whose crossing is the next switching:

    * firing and the minimum on-time not yet run out: the timer, t - (t_on + t_min);
    * firing up (+F): the error falling to -h;
    * shut (one-sided) or firing down (two-sided): the error rising to +h.

    When the timer runs out the thresholds are re-checked at once (an error that
    crossed while the timer ran switches there).  A threshold crossing switches
    without re-evaluating the error (the runner located it to round-off).  The
    firings and switching times are kept in :attr:`pulses` and :attr:`switches`.

    Parameters
    ----------
    system : EntrySystem
        The closed-loop system (its program a :class:`RelaySpinController`).
    actuator : PulsedRimRockets
        The rockets whose ``relay`` is set.
    hysteresis : float
        Threshold h on the spin-rate error (rad/s), > 0.
    two_sided : bool
        +-F (program tracking) instead of +F/off (constraint mode).
    max_switches : int
        More switchings than this raise ComputationError.
    """

    def __init__(self, system, actuator, hysteresis, two_sided, max_switches):
        self.system, self.actuator = system, actuator
        self.h, self.two_sided = hysteresis, two_sided
        self.t_min = actuator.min_on_time
        self.max_switches = int(max_switches)
        self.u, self.t_on, self.holding = 0, None, False
        self.pulses, self.switches = [], []

    def error(self, t, x):
        """Spin-rate error omega_ref - omega (rad/s) at (t, x)."""
        ctl = self.system.program
        return ctl.relay_error(self.system.flight_point(t, x), x[4],
                               ctl.rotor_mass_ratio(x[4:][ctl._ia]))

    def _set(self, u, t):
        """Switch the valves to ``u`` at ``t`` (s), closing the firing that ends."""
        if self.u != 0:
            self.pulses.append((self.t_on, t, self.u))
        self.u, self.t_on = u, (t if u != 0 else None)
        self.actuator.relay = u
        self.switches.append(t)
        if len(self.switches) > self.max_switches:
            raise ComputationError(f"more than {self.max_switches} relay switchings "
                                   f"(t = {t:.6g} s); raise the hysteresis")

    def _shut_or_reverse(self, t):
        self._set(-1 if self.two_sided else 0, t)

    def start(self, t, x):
        """Set the valves at the first point; return the first guard.

        Fire if the error is past +h (two-sided: fire toward the error).
        """
        e = self.error(t, x)
        u = 1 if e >= self.h or (self.two_sided and e >= 0.0) else (-1 if self.two_sided
                                                                       else 0)
        self.u, self.t_on = u, (t if u != 0 else None)
        self.actuator.relay = u
        return self._guard(t, x)

    def switch(self, t, x):
        """At a located guard crossing: the new valve state and the next guard."""
        if not self.holding:  # a threshold crossing
            if self.u == 1:
                self._shut_or_reverse(t)
            else:  # shut or firing down: the error rose to +h
                self._set(1, t)
        return self._guard(t, x)

    def _held(self, t):
        return self.u != 0 and t - self.t_on < self.t_min * (1.0 - 1e-9)

    def _guard(self, t, x):
        if not self._held(t):  # the threshold crossed while the timer ran: switch at once
            e = self.error(t, x)
            if self.u == 1 and e <= -self.h:
                self._shut_or_reverse(t)
            elif self.u == -1 and e >= self.h:
                self._set(1, t)
            elif self.u == 0 and e >= self.h:
                self._set(1, t)
        self.holding = self._held(t)
        if self.holding:
            t_release = self.t_on + self.t_min
            return (lambda tt, xx: tt - t_release), 1
        if self.u == 1:
            return (lambda tt, xx: self.error(tt, xx) + self.h), -1
        return (lambda tt, xx: self.error(tt, xx) - self.h), 1

    def finish(self, t):
        """End of the run at ``t`` (s): close a firing still on; the valves shut."""
        if self.u != 0:
            self.pulses.append((self.t_on, t, self.u))
        self.u, self.t_on = 0, None
        self.actuator.relay = 0


def fly_pulsed(case, actuator, hysteresis, *, mode="constraint", omega0=None, friction=None,
               hold_trajectory=False, max_switches=20000, progress=None, **controller_options):
    """Fly ``case`` with on/off rim rockets driven by a relay with hysteresis.

    The relay: constraint mode, fire (+F) once e >= h and shut once e <= -h;
    program mode, +F once e >= h and -F once e <= -h.  A firing is not ended (or
    reversed) before the minimum on-time ``actuator.min_on_time``: the timer's
    expiry is an event, and the threshold is re-checked there.  The entry runner
    flies it (its switching hook, :class:`Relay`): each event restarts the
    integration with the new valve state, the runner's limit events kept, each
    ending the run with its reason.

    Parameters
    ----------
    case : EntryCase
        The case.
    actuator : PulsedRimRockets
        The on/off rockets (its ``relay`` is reset to 0 and set here).
    hysteresis : float
        Switching threshold h on the spin-rate error (rad/s), > 0.
    mode, omega0, friction, hold_trajectory, progress, **controller_options
        As for ``guidance.spin.run_closed_loop``.
    max_switches : int
        Refuse to go on after this many switchings (ComputationError).

    Returns
    -------
    PulsedRun
    """
    from rotornet_ctrl.actuators import PulsedRimRockets
    from rotornet_ctrl.entry import runner

    if not isinstance(actuator, PulsedRimRockets):
        raise ValueError(f"actuator = {actuator.name!r}: fly_pulsed needs PulsedRimRockets")
    h = v.check_positive("hysteresis", hysteresis, "rad/s")
    system = sp.closed_loop_system(case, actuator, mode=mode, omega0=omega0, friction=friction,
                                   hold_trajectory=hold_trajectory,
                                   controller_class=RelaySpinController, **controller_options)
    relay = Relay(system, actuator, h, mode == "program", max_switches)
    try:
        rows, sol, kind, reason = runner._integrate(case, system, progress, switching=relay)
        relay.finish(rows[-1]["t"])  # a firing still on at the end closes there
    finally:
        actuator.relay = 0
    table = np.array(relay.pulses, dtype=float).reshape(-1, 3)
    closed = dataclasses.replace(sp._closed_loop_result(case, system, rows, sol, kind, reason),
                                 pulses=table, relay_hysteresis=h)
    return PulsedRun(closed, table, np.array(relay.switches), h, relay.t_min, system, sol)


def flown_limit_cycle(run, t0, t1):
    """(amplitude rad/s, period s) of the relay error's cycle flown between ``t0`` and ``t1`` (s).

    Amplitude: half the peak-to-peak error (sampled at 4000 points); period: twice
    the median time between switchings (two-sided relay) or the median time
    between firings' starts (one-sided).
    """
    sw = run.switch_times[(run.switch_times >= t0) & (run.switch_times <= t1)]
    if len(sw) < 6:
        raise ComputationError(f"only {len(sw)} switchings in [{t0:.4g}, {t1:.4g}] s")
    ee = run.error_at(np.linspace(sw[0], sw[-1], 4000))
    amplitude = 0.5 * float(np.max(ee) - np.min(ee))
    if run.closed.controller.mode == "program":
        period = 2.0 * float(np.median(np.diff(sw)))
    else:
        starts = run.pulses[(run.pulses[:, 0] >= t0) & (run.pulses[:, 0] <= t1), 0]
        period = float(np.median(np.diff(starts)))
    return amplitude, period


def predicted_limit_cycle(case, run, t):
    """Describing-function limit cycle of a flown relay run's loop linearised at ``t`` (s).

    The loop of :func:`limit_cycle`: a = d(omega')/d(omega) from ``control.linearize``
    of the simulator at the flown state (``guidance.spin.linearize_spin_plant``; a
    positive value, the plant's slow drift, is taken as 0), b = 1/I_eff at the flown
    coning with the rim propellant then on board (the flown plant's inertia), the
    rockets' lag, torque F R and the run's hysteresis.

    Parameters
    ----------
    case : EntryCase
        The case flown.
    run : PulsedRun
        The run (:func:`fly_pulsed`).
    t : float
        Time of the linearisation (s).

    Returns
    -------
    LimitCycle
    """
    x = run.solution(t)
    ctl = run.closed.controller
    act = ctl.actuator
    a = float(sp.linearize_spin_plant(case, x[:5]).A[4, 4])
    beta = ctl.command(run.system.flight_point(t, x), x[4:]).beta
    b = 1.0 / ctl.effective_inertia(beta, act.rim_mass(x[4:][ctl._ia]))[0]
    return limit_cycle(min(a, 0.0), b, act.lag, act.max_thrust * act.rotor_radius,
                       run.hysteresis)


@dataclasses.dataclass(frozen=True)
class RelayCycleCheck:
    """The relay's limit cycle flown against the describing function's (SI).

    Attributes
    ----------
    run : PulsedRun
        The flown run.
    window : tuple
        (t0, t1) of the measured cycle (s).
    amplitude, period : float
        Flown cycle (rad/s, s; :func:`flown_limit_cycle`).
    predicted : LimitCycle
        The describing function's at the window's middle (:func:`predicted_limit_cycle`).
    """

    run: object
    window: tuple
    amplitude: float
    period: float
    predicted: LimitCycle

    def summary(self):
        """Dict of the comparison (SI floats)."""
        amp, per = float(self.predicted.amplitude), float(self.predicted.period)
        return {"thrust_N": self.run.closed.controller.actuator.max_thrust,
                "hysteresis_rad_s": self.run.hysteresis, "window_s": list(self.window),
                "flown_amplitude_rad_s": self.amplitude, "flown_period_s": self.period,
                "describing_function_amplitude_rad_s": amp,
                "describing_function_period_s": per,
                "amplitude_ratio": self.amplitude / amp, "period_ratio": self.period / per}


def relay_cycle_check(case, thrust=600.0, hysteresis=0.02, window=(1.5, 4.0)):
    """Fly the two-sided relay early in the entry and set its cycle beside the prediction.

    Program tracking (+-F on omega_program - omega) over the first ``window[1]`` s of
    ``case``, where the net is nearly flat and the loop is the modulator's linearised
    one; on/off rockets of ``thrust`` (N) with 0.2 kg of rim propellant and a 0.1 N s
    bit (so the bit does not shape the cycle).  The flown cycle is measured over
    ``window`` (s), the describing function's at its middle.

    Parameters
    ----------
    case : EntryCase
        The case (normally cr247-fig19).
    thrust : float
        Rocket thrust F (N), > 0.
    hysteresis : float
        Relay threshold (rad/s), > 0.
    window : tuple of float
        (t0, t1) (s), 0 <= t0 < t1.

    Returns
    -------
    RelayCycleCheck
    """
    from rotornet_ctrl.actuators import PulsedRimRockets

    t0, t1 = (float(w) for w in window)
    if not 0.0 <= t0 < t1:
        raise ValueError(f"window = {window!r} s: need 0 <= t0 < t1")
    short = dataclasses.replace(case, end=dataclasses.replace(case.end, max_time=t1))
    act = PulsedRimRockets(case.radius, thrust, propellant_load=0.2, min_impulse_bit=0.1)
    run = fly_pulsed(short, act, hysteresis, mode="program")
    amp, period = flown_limit_cycle(run, t0, t1)
    pred = predicted_limit_cycle(short, run, 0.5 * (t0 + t1))
    return RelayCycleCheck(run, (t0, t1), amp, period, pred)
