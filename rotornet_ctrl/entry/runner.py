"""Integrate an entry case: vehicle equations + a program, events, peaks.

:func:`simulate` is a pure function of an :class:`~rotornet_ctrl.entry.case.EntryCase`
(and an optional program override), so runs can be farmed out.  The integrator is
scipy's DOP853 stepped by hand so that

* every accepted step is recorded (time histories at the integrator's own steps),
* events are located on the dense output (brentq) and end the run with a reason,
* a trajectory that leaves a model's range (atmosphere, net table, material) ends
  with that reason instead of an exception or NaN: the step is retried shorter
  until the boundary is bracketed within 1e-6 s,
* a run that does not finish within ``max_steps`` raises ComputationError,
* a hybrid system's discrete state (on/off rim rockets' valves and pulse timer,
  ``guidance.modulator``) switches at events located the same way, the integration
  restarted there (``_integrate``'s ``switching`` hook): one loop for every run,
* a program with a stiff phase (the spin controller while its actuator's lag is
  driven) is stepped there by a stiff method (LSODA), with DOP853 as its fallback
  (``_SolverChoice``); every other program by DOP853 alone.

:func:`spin_decay_along` is the report's Fig 19 computation: eq (20) integrated in
both directions from the maximum-temperature point of a stored trajectory, the
flight conditions held (not fed back).
"""

import bisect
import dataclasses
import math

import numpy as np
from scipy.integrate import DOP853, LSODA, OdeSolution, solve_ivp
from scipy.interpolate import CubicSpline
from scipy.optimize import brentq, minimize_scalar

from rotornet_ctrl.entry import programs as pg
from rotornet_ctrl.entry.dynamics import VehicleParams, _rates
from rotornet_ctrl.entry.result import HISTORY_FIELDS, EntryResult, Peak
from rotornet_ctrl.entry.rotor import LeftModelRange, RotorModel
from rotornet_ctrl.errors import ComputationError

__all__ = ["simulate", "spin_decay_along", "spin_decay_start", "build_system", "EntrySystem",
           "make_program", "limit_violation", "FAILURE_KINDS"]

_MIN_STEP = 1e-6  # s: how closely a model-range boundary is bracketed
#: a DOP853 trial step that left a model's range is retried at this fraction of it
#: (scipy's own step-size floor on a rejected step is 0.2, MIN_FACTOR)
_SHRINK_IN_PLACE = 0.2
_DT_OUT = 0.5  # s: largest spacing of the recorded histories
_MIN_ROW_GAP = 0.01  # s: history rows closer than this to the previous one replace it
_BREAK_FRAC = 1e-3  # an atmosphere breakpoint closer than this part of a step is reached


@dataclasses.dataclass
class EntrySystem:
    """A vehicle, its rotor and a program, closed into one ODE (built by :func:`build_system`).

    Attributes
    ----------
    vehicle : VehicleParams
        Vehicle and planet.
    rotor : RotorModel
        The rotor.
    program : Program
        The program flown.
    max_coning : float
        Shock-detachment limit on beta_b (rad), an event.
    """

    vehicle: VehicleParams
    rotor: RotorModel
    program: pg.Program
    max_coning: float

    def flight_point(self, t, x):
        """Return the :class:`FlightPoint` for state ``x`` (vehicle states first)."""
        # Python floats: scalar arithmetic on numpy scalars costs several times more
        if type(x) is np.ndarray:
            u, theta, h, s = x[:4].tolist()
        else:
            u, theta, h, s = x[0], x[1], x[2], x[3]
        if not (u > 0.0):
            raise LeftModelRange(f"speed {u:.4g} m/s is not positive")
        atm = self.vehicle.atmosphere
        try:
            fused = getattr(atm, "density_and_dlogrho_dh", None)
            if fused is not None:  # one layer look-up for both
                rho, dl = fused(h)
            else:  # a duck-typed model (density and dlogrho_dh only)
                rho = atm.density(h)
                dl = atm.dlogrho_dh(h)
        except ValueError as exc:
            raise LeftModelRange(str(exc)) from None
        temp = self.rotor.rim_temperature(rho, u)
        s_ult = self.rotor.ultimate_strength(temp)
        return pg.FlightPoint(t, u, theta, h, s, rho, dl, temp, s_ult,
                              self.vehicle.gravity_at(h))

    def command_at(self, t, x):
        """Flight point, command and drag acceleration D/m (m/s^2) at (t, x).

        Not cached between calls: a program's parameters may change between two calls
        at the same state (the spin plant's linearisation sets its drive input so).
        """
        fp = self.flight_point(t, x)
        cmd = self.program.command(fp, x[4:])
        a_drag = 0.5 * fp.rho * fp.u * fp.u * self.vehicle.area * cmd.drag_coefficient \
            / self.vehicle.mass
        return fp, cmd, a_drag

    def evaluate(self, t, x):
        """Flight point, command, drag acceleration and full state rates at (t, x)."""
        fp, cmd, a_drag = self.command_at(t, x)
        vr = self.vehicle_rates(t, fp, a_drag, cmd)
        zr = self.program.state_rates(fp, x[4:], cmd, vr)
        return fp, cmd, a_drag, list(vr) + list(zr)

    def vehicle_rates(self, t, fp, a_drag, cmd):
        """Rates of (u, theta, h, range) at a flight point: eqs (13)-(15) with lift.

        The one hook a held-trajectory run overrides (the trajectory prescribed, the
        spin and the controller states integrated along it).
        """
        return _rates(self.vehicle, fp.u, fp.theta, fp.h, a_drag, cmd.lift_to_drag)

    def rhs(self, t, x):
        """dx/dt of the closed system (vehicle states, then program states)."""
        return np.array(self.evaluate(t, x)[3])

    def record(self, t, x):
        """History row (dict of SI floats) at (t, x)."""
        fp, cmd, a_drag = self.command_at(t, x)  # the rates are not needed for a row
        s_b = self.rotor.hub_stress(cmd.omega, cmd.beta) if cmd.omega > 0 else 0.0
        margin = fp.ultimate_strength / s_b - 1.0 if s_b > 0 else math.inf
        return {"t": t, "h": fp.h, "u": fp.u, "theta": fp.theta, "range": fp.s,
                "deceleration": a_drag, "q": 0.5 * fp.rho * fp.u**2,
                "temperature": fp.temperature, "omega": cmd.omega, "beta_b": cmd.beta,
                "drag_coefficient": cmd.drag_coefficient, "hub_stress": s_b,
                "margin": margin, "ultimate_strength": fp.ultimate_strength,
                "rho": fp.rho, "torque": cmd.torque}


def _events(case, system):
    """(kind, reason, g(row), direction): the run ends when g crosses 0 in direction."""
    e = case.end
    return [
        ("end-speed", f"end speed reached (u <= {e.end_speed:.1f} m/s)",
         lambda r: r["u"] - e.end_speed, -1),
        ("ground", f"ground reached (h <= {e.floor_altitude:.1f} m)",
         lambda r: r["h"] - e.floor_altitude, -1),
        ("skip-out", f"skip-out (climbed back above {e.exit_altitude:.0f} m)",
         lambda r: r["h"] - e.exit_altitude - 1.0, +1),
        ("shock-detachment",
         f"hub coning passed the shock-detachment limit "
         f"({math.degrees(system.max_coning):.1f} deg)",
         lambda r: r["beta_b"] - system.max_coning, +1),
        ("hub-stress-ultimate", "hub stress reached the ultimate strength",
         lambda r: r["hub_stress"] - r["ultimate_strength"], +1),
        ("temperature-limit",
         f"rim temperature reached the limit of {system.rotor.material.name} "
         f"({system.rotor.temperature_limit:.1f} K"
         + (", its zero-strength temperature)"
            if system.rotor.temperature_limit == system.rotor.t_zero else ", the case's limit)"),
         lambda r: r["temperature"] - system.rotor.temperature_limit, +1),
    ]


def make_program(case, rotor, kind=None, *, initial_spin_rate=None, hub_stress=None):
    """Build the program object of ``kind`` (default the case's) for ``rotor``.

    Parameters
    ----------
    case : EntryCase
        The case (its ``program`` spec gives the parameters).
    rotor : RotorModel
        The rotor.
    kind : str, optional
        One of :data:`~rotornet_ctrl.entry.programs.PROGRAM_KINDS`.
    initial_spin_rate : float, optional
        Spin decay: omega at the start (rad/s), overriding the case.
    hub_stress : float, optional
        Constant stress: s_b (Pa), overriding the case.

    Returns
    -------
    Program
    """
    p = case.program
    kind = kind or p.kind
    if kind not in pg.PROGRAM_KINDS:
        raise ValueError(f"program = {kind!r} is not one of {', '.join(pg.PROGRAM_KINDS)}")
    if kind == "constant-cd":
        return pg.ConstantDrag(rotor, p.drag_coefficient, p.lift_to_drag)
    if kind == "constant-margin":
        return pg.ConstantMargin(rotor)
    if kind == "constant-stress":
        s = hub_stress if hub_stress is not None else p.hub_stress
        if s is None:
            raise ValueError("program constant-stress needs hub_stress (none given)")
        return pg.ConstantHubStress(rotor, s)
    w0 = initial_spin_rate if initial_spin_rate is not None else p.initial_spin_rate
    if w0 is None:
        raise ValueError("program spin-decay needs initial_spin_rate (none given)")
    return pg.SpinDecay(rotor, w0, friction=p.friction)


def build_system(case, program=None, rotor=None):
    """Assemble the :class:`EntrySystem` for a case.

    Parameters
    ----------
    case : EntryCase
        The case.
    program : Program or str, optional
        A program object, or a kind name (default: the case's program).
    rotor : RotorModel, optional
        Reuse a rotor model (default: built from the case).
    """
    rotor = rotor or RotorModel(case.rotor)
    vehicle = VehicleParams(case.mass, case.area, case.planet, case.atmosphere,
                            case.gravity, case.curvature)
    if not isinstance(program, pg.Program):
        program = make_program(case, rotor, program)
    return EntrySystem(vehicle, rotor, program, case.max_coning)


def _initial_state(case, system):
    e = case.entry
    x0 = [e.velocity, e.angle, e.altitude, 0.0]
    fp = system.flight_point(0.0, x0)
    return np.array(x0 + list(system.program.initial_state(fp)), dtype=float)


def _atol(n):
    base = [1e-6, 1e-11, 1e-4, 1e-3]
    return np.array(base + [1e-10] * (n - 4))


def _altitude_breaks(atmosphere):
    """Return the atmosphere's kink altitudes (m), sorted; () for a smooth or duck-typed model."""
    return tuple(sorted(float(b) for b in getattr(atmosphere, "breakpoints", ())))


def _next_break(breaks, x, f, h_step, frac):
    """(tau, altitude) of the next breakpoint crossing within about one step, or None.

    The density's derivative jumps at an atmosphere's layer boundaries, so the state's
    second derivative does: a DOP853 step across one is rejected again and again
    (its 8th-order error estimate sees the kink) until it is a small fraction of the
    natural step.  A step is instead ended on the boundary (Hairer, Norsett & Wanner,
    Solving ODEs I, II.6: integrate piecewise-smooth right-hand sides up to each
    discontinuity and restart there).  The crossing time is predicted from the
    altitude's Taylor series to second order: h' = -u sin(theta) (eq 15) and
    h'' = -(u' sin(theta) + u cos(theta) theta'), from the rates ``f`` of the state
    ``x`` (u, theta, h first).  Over a long step that misses by metres; the step after
    the landing then aims again from close by, where the prediction is exact to far
    below the tolerances.  A crossing closer than ``frac`` of the step counts as reached.
    Only the steps' placement changes, not the equations.
    """
    h, hd = float(x[2]), float(f[2])
    st, ct = math.sin(x[1]), math.cos(x[1])
    hdd = -(float(f[0]) * st + float(x[0]) * ct * float(f[1]))
    i = bisect.bisect_left(breaks, h)
    best = None
    for hb in breaks[max(i - 1, 0):i + 1]:
        dh = hb - h
        # smallest tau > 0 of hd tau + hdd tau^2 / 2 = dh (the stable quadratic formula)
        disc = hd * hd + 2.0 * hdd * dh
        if disc < 0.0:
            continue
        q = -(hd + math.copysign(math.sqrt(disc), hd))
        for tau in ((-2.0 * dh / q) if q != 0.0 else math.inf,
                    (q / hdd) if hdd != 0.0 else math.inf):
            if frac * h_step < tau < 1.5 * h_step and (best is None or tau < best[0]):
                best = (tau, hb)
    return best


def _integrate(case, system, progress=None, switching=None):
    """Step the closed system; return (rows, OdeSolution, kind, reason).

    ``switching`` (optional) is a hybrid system's discrete part (on/off rim rockets'
    relay and pulse timer, ``guidance.modulator``): an object with
    ``start(t, x)`` and ``switch(t, x)``, each returning the next *switching guard*
    ``(g, direction)`` (``g(t, x)`` a float; the event is g crossing 0 from below
    for direction +1, from above for -1) or None for no further switching.
    ``start`` is called at the first point, ``switch`` at each located crossing,
    after which the integration restarts there with the discrete state it set (see
    :func:`_switch_time`).  The limit events keep their reasons throughout.
    """
    x = _initial_state(case, system)
    t = 0.0
    t_end = case.end.max_time
    rtol = case.rtol
    atol = _atol(x.size)
    if getattr(system.program, "per_state_tolerances", False):
        # a program's per-state tolerances for its own states (an explicit flag)
        rtol, atol = system.program.tolerances(rtol, atol)
    choice = _SolverChoice.of(system)  # None: DOP853 throughout (every other program)
    events = _events(case, system)
    rows = [system.record(t, x)]
    g_prev = [g(rows[0]) for _, _, g, _ in events]
    for (ek, er, _, d), g0 in zip(events, g_prev, strict=True):
        if d > 0 and g0 > 0:  # a limit already passed at entry: the run cannot start
            return rows, None, ek, f"{er} at entry (t = 0)"
    ts, interps = [t], []
    max_step = np.inf
    first_step = None
    h_probe = 1.0
    u0, u_end = case.entry.velocity, case.end.end_speed
    solver = None
    kind = reason = None
    # steps end on the atmosphere's layer boundaries only when the case asks (a cheaper
    # and slightly more accurate run; its history rows fall at other times)
    breaks = (_altitude_breaks(system.vehicle.atmosphere)
              if getattr(case, "land_on_breakpoints", True) else ())
    aim = h_free = None
    landed = False  # the last step was shortened to end on a breakpoint
    guard = switching.start(t, x) if switching is not None else None
    for _ in range(case.max_steps):
        try:
            if solver is None:
                if choice is None:
                    solver = DOP853(system.rhs, t, x, t_end, rtol=rtol, atol=atol,
                                    max_step=max_step, first_step=first_step)
                else:
                    solver = choice.make(t, x, t_end, rtol, atol, max_step, first_step)
            if breaks and type(solver) is DOP853:
                if not landed:  # the step size the solver chose, before any shortening
                    h_free = solver.h_abs
                aim = _next_break(breaks, solver.y, solver.f, h_free, _BREAK_FRAC)
                solver.t_bound = t_end if aim is None else min(t_end, t + aim[0])
            elif breaks and choice is not None:  # the stiff method lands on them too
                h_free = choice.aim_at_break(solver, breaks, t, t_end)
            msg = solver.step()
        except LeftModelRange as exc:
            # A trial evaluation probed beyond a model's range: retry shorter from the
            # last accepted point until the boundary is bracketed within _MIN_STEP.
            # DOP853's accepted point is untouched by a failed trial stage, so it retries
            # in place with a shorter trial step (no restart, no new first evaluation);
            # below _MIN_STEP, or for another solver, the solver is rebuilt shorter.
            if type(solver) is DOP853 and solver.h_abs * _SHRINK_IN_PLACE >= _MIN_STEP:
                solver.h_abs *= _SHRINK_IN_PLACE
                continue
            if solver is not None and solver.step_size:
                h_probe = min(h_probe, solver.step_size)
            h_probe /= 8.0
            if h_probe < _MIN_STEP:
                kind, reason = "left-model", f"left the model's range: {exc}"
                break
            max_step = first_step = h_probe
            solver = None
            continue
        if solver.status == "failed" and choice is not None and choice.failed(t):
            solver = None  # the stiff method gave up: the fallback restarts here
            continue
        if solver.status == "failed":
            raise ComputationError(f"case {case.name!r}: integrator failed at t = {t:.6g} s: {msg}")
        t_new, x_new = solver.t, solver.y.copy()
        if not np.all(np.isfinite(x_new)):
            raise ComputationError(f"case {case.name!r}: non-finite state at t = {t_new:.6g} s")
        dense = solver.dense_output()
        t_sw = _switch_time(guard, t, t_new, dense) if guard is not None else None
        if t_sw is not None:  # a discrete state switches inside the step: end it there
            t_new, x_new = t_sw, dense(t_sw)
        end_row = system.record(t_new, x_new)
        # histories: points inside long steps (every _DT_OUT s) and the step end; events
        # are checked on every one of them, so that an excursion shorter than the step
        # (coning past the limit and back) is not missed
        n_sub = min(int((t_new - t) / _DT_OUT), 200)
        sub_t = [t + (t_new - t) * k / (n_sub + 1) for k in range(1, n_sub + 1)]
        # the dense output at all the sub-sample times in one (vectorised) call
        sub_x = dense(np.array(sub_t)).T if sub_t else ()
        new_rows = [system.record(tk, xk) for tk, xk in zip(sub_t, sub_x, strict=True)]
        new_rows.append(end_row)
        hit = None
        t_left = t
        for row in new_rows:
            g_new = [g(row) for _, _, g, _ in events]
            for i, (ek, er, g, d) in enumerate(events):
                a, b = g_prev[i], g_new[i]
                if (d > 0 and a < 0 <= b) or (d < 0 and a > 0 >= b):
                    def gfun(tt, g=g, dense=dense):
                        return g(system.record(tt, dense(tt)))
                    try:
                        te = brentq(gfun, t_left, row["t"], xtol=1e-10, rtol=1e-12)
                    except (ValueError, LeftModelRange):
                        te = row["t"]
                    if hit is None or te < hit[0]:
                        hit = (te, ek, er)
            if hit is not None:
                break
            if breaks and len(rows) > 1 and row["t"] - rows[-1]["t"] < _MIN_ROW_GAP:
                # a step that landed on an atmosphere breakpoint and the sliver after it
                # end milliseconds apart: keep the later row only (its events were
                # checked above), since a cubic spline through the history (the held
                # runs) would oscillate between near-coincident knots
                rows.pop()
            rows.append(row)
            g_prev, t_left = g_new, row["t"]
        if hit is not None:
            te = hit[0]
            if te > rows[-1]["t"]:
                rows.append(system.record(te, dense(te)))
            ts.append(max(te, t + 1e-12))
            interps.append(dense)
            kind, reason = hit[1], hit[2]
            break
        ts.append(t_new)
        interps.append(dense)
        t, x = t_new, x_new
        h_probe = max(solver.step_size, _MIN_STEP) if solver.step_size else h_probe
        landed = False
        if t_sw is not None:
            # the right-hand side changes here: restart the integration from the event
            # with the new discrete state (Hairer, Norsett & Wanner, Solving ODEs I,
            # II.6), first trying the step the solver proposed (its error control
            # shortens it if the new state needs; measured against a fresh initial-step
            # choice: fewer steps, and no larger error against an rtol 1e-11 run)
            guard = switching.switch(t, x)
            h_prop = getattr(solver, "h_abs", None) or solver.step_size  # LSODA: none
            max_step, first_step, solver = np.inf, min(h_prop, t_end - t), None
        elif max_step < np.inf:  # recovered from a probe past a boundary: free the step again
            max_step, first_step, solver = np.inf, h_probe, None
        elif solver.status == "finished" and t < t_end:
            # the step ended on an atmosphere breakpoint: restart there with the step
            # size the solver had before the step was shortened to land on it
            first_step, solver, landed = min(h_free, t_end - t), None, True
        if choice is not None and solver is not None and choice.restart_wanted(t, x, solver):
            max_step, first_step, solver, landed = np.inf, None, None, False
        if progress is not None:
            progress(min(max((u0 - x[0]) / max(u0 - u_end, 1e-9), 0.0), 1.0))
        if t >= t_end:
            kind, reason = "end-time", f"end time reached (t = {t_end:.0f} s)"
            break
    else:
        raise ComputationError(
            f"case {case.name!r}: did not finish within {case.max_steps} integrator steps "
            f"(t = {t:.6g} s, h = {x[2]:.6g} m, u = {x[0]:.6g} m/s)")
    sol = OdeSolution(np.array(ts), interps) if interps else None
    return rows, sol, kind, reason


#: the stiff methods a program may name (measured on the Fig 19 loops, CPU against
#: the constant-margin run: LSODA 6.0/7.7/14.4x for motor/rockets/vanes, scipy's BDF
#: 9.5/10.7/17.3x, Radau 13.4/14.6/24.4x, DOP853 alone 8.4/11.2/21.7x)
_STIFF_METHODS = {"LSODA": LSODA}


class _SolverChoice:
    """Which scipy solver steps a program's system now: DOP853, or a stiff method.

    A program with a stiff phase (``stiff_solver`` names the method, ``"LSODA"``, and
    ``stiff_phase(flight, z, rates)`` says when; the spin
    controller while an actuator's 0.1-s lag is driven, ``guidance.spin``) is stepped
    by that method there and by DOP853 elsewhere.  Only the steps change, never the
    equations: each solver integrates the same right-hand side, and the choice is made
    between accepted steps (the integration restarted from the accepted point).
    Fallback: a stiff method whose accepted steps collapse below ``_STALL_STEP``
    ``_STALL_COUNT`` times in a row, or that fails, hands over to DOP853 (which pays a
    rejection cascade at a switch of the right-hand side and goes on) for
    ``_FALLBACK_TIME`` of flight before the choice is made again.
    """

    _STALL_STEP = 1e-5  # s
    _STALL_COUNT = 8
    _FALLBACK_TIME = 1.0  # s
    _CHECK_EVERY = 8
    _BREAK_REACHED = 1e-3  # m: a layer boundary this close counts as landed on

    def __init__(self, system, method):
        self.system = system
        self.method = _STIFF_METHODS[method]
        self.stiff = False
        self.stalls = self.steps = 0
        self.fallback_until = -math.inf
        self.fallbacks = 0

    @classmethod
    def of(cls, system):
        """The choice for ``system``, or None when its program has no stiff phase."""
        method = getattr(system.program, "stiff_solver", None)
        if method is None or type(system).evaluate is not EntrySystem.evaluate:
            return None  # the planar layout only (vehicle states first, then the program's)
        return cls(system, method)

    def _wanted(self, t, x, rates=None):
        if t < self.fallback_until:
            return False
        if rates is None:
            fp, _, _, rates = self.system.evaluate(t, x)
        else:
            fp = self.system.flight_point(t, x)
        return bool(self.system.program.stiff_phase(fp, x[4:], rates[4:]))

    def make(self, t, x, t_end, rtol, atol, max_step, first_step):
        """A new solver from (t, x): the stiff method in a stiff phase, else DOP853."""
        self.stiff = self._wanted(t, x)
        self.stalls = self.steps = 0
        if not self.stiff:
            return DOP853(self.system.rhs, t, x, t_end, rtol=rtol, atol=atol,
                          max_step=max_step, first_step=first_step)
        return self.method(self.system.rhs, t, x, t_end, rtol=rtol, atol=atol,
                           max_step=max_step)

    def failed(self, t):
        """The stiff method failed at ``t``: fall back (True), or not ours (False)."""
        if not self.stiff:
            return False
        self.fallback_until, self.fallbacks = t + self._FALLBACK_TIME, self.fallbacks + 1
        return True

    def aim_at_break(self, solver, breaks, t, t_end):
        """End the stiff method's next step on a layer boundary ahead; return its step (s).

        At a layer boundary the density's slope jumps, and with it the controller's
        feedforward (d ln rho/dh): the actuator's rate jumps (by ~2000 N m/s for the Fig
        19 motor).  A multistep method (LSODA) that steps across it collapses to
        1e-7-s steps; its step is instead ended on the boundary (LSODA's critical time)
        and the method restarted there, as DOP853's steps are landed (``_next_break``).
        The crossing is predicted to first order, h' = -u sin(theta).  (Measured on the
        Fig 19 loops: fewer right-hand sides than stepping across, 1652 against 2039 for
        the motor; the restart just short of the boundary still collapses and hands over
        to DOP853 by the fallback, and a landing just past it, approached in two steps,
        cost more: each landing restarts LSODA at order 1.)
        """
        h_last = solver.step_size or 1e-3
        # scipy's LSODA keeps its critical time in the wrapped integrator's rwork (private:
        # where a scipy release moves it, the steps are not aimed, only the cost rises)
        rwork = getattr(getattr(getattr(solver, "_lsoda_solver", None), "_integrator", None),
                        "rwork", None)
        if rwork is None:
            return h_last
        x = solver.y
        h, hd = float(x[2]), -float(x[0]) * math.sin(float(x[1]))
        i = bisect.bisect_left(breaks, h)
        hb = breaks[i - 1] if hd < 0.0 and i > 0 else (
            breaks[i] if hd > 0.0 and i < len(breaks) else None)
        if hb is None or abs(hb - h) < self._BREAK_REACHED:
            return h_last
        tau = (hb - h) / hd
        if 0.0 < tau < 3.0 * h_last and t + tau < t_end:
            solver.t_bound = t + tau
            rwork[0] = t + tau  # LSODA's critical time (itask 5)
        return h_last

    def restart_wanted(self, t, x, solver):
        """After an accepted step: whether to restart with the other solver."""
        if not self.stiff:  # DOP853's rates at the step's end (first same as last)
            return self._wanted(t, x, solver.f)
        self.steps += 1
        if solver.step_size < self._STALL_STEP:
            self.stalls += 1
            if self.stalls >= self._STALL_COUNT:
                return self.failed(t)
        else:
            self.stalls = 0
        # the stiff method is valid in either phase: the phase is looked at every
        # _CHECK_EVERY steps only (an evaluation of the right-hand side each)
        return self.steps % self._CHECK_EVERY == 0 and not self._wanted(t, x)


def _switch_time(guard, t0, t1, dense):
    """First time in (t0, t1] where a switching guard crosses 0 in its direction, or None.

    The guard ``(g, direction)`` is sampled on the step's dense output at the step's
    end and every ``_DT_OUT`` s inside it (as the histories and the limit events are),
    the crossing located by brentq to round-off (a pulse timer's expiry ``t - t_off``
    to a few ulp of t).  A guard already at 0 at ``t0`` does not fire (the crossing
    must start strictly on the far side), so the state set at one switching cannot
    switch again at the same instant.
    """
    g, d = guard
    n_sub = min(int((t1 - t0) / _DT_OUT), 200)
    ta, ga = t0, g(t0, dense(t0))
    for j in range(1, n_sub + 2):
        tb = t1 if j == n_sub + 1 else t0 + (t1 - t0) * j / (n_sub + 1)
        gb = g(tb, dense(tb))
        if (d > 0 and ga < 0 <= gb) or (d < 0 and ga > 0 >= gb):
            te = tb if gb == 0.0 else brentq(lambda tt: g(tt, dense(tt)), ta, tb, xtol=1e-14,
                                             rtol=4 * np.finfo(float).eps)
            return max(te, float(np.nextafter(t0, np.inf)))  # the history's times increase
        ta, ga = tb, gb
    return None


def _peak(system, rows, sol, key):
    vals = np.array([r[key] for r in rows])
    i = int(np.argmax(vals))
    row = rows[i]
    interior = 0 < i < len(rows) - 1
    if interior and sol is not None:
        # refine on the dense output between the neighbouring steps
        ta, tb = rows[i - 1]["t"], rows[i + 1]["t"]
        try:
            res = minimize_scalar(lambda tt: -system.record(tt, sol(tt))[key], bounds=(ta, tb),
                                  method="bounded", options={"xatol": 1e-6})
            cand = system.record(float(res.x), sol(float(res.x)))
            if cand[key] >= row[key]:
                row = cand
        except LeftModelRange:
            pass
    return Peak(key, row[key], row["t"], row["h"], row["u"], row["theta"], row["deceleration"],
                row["temperature"], row["beta_b"], row["omega"], interior)


def _result(case, system, rows, sol, kind, reason, program_text=None):
    arrays = {name: np.array([r[name] for r in rows], dtype=float) for name, _ in HISTORY_FIELDS}
    peaks = {k: _peak(system, rows, sol, key) for k, key in
             (("max_temperature", "temperature"), ("max_deceleration", "deceleration"),
              ("max_coning", "beta_b"))}
    return EntryResult(case.name, program_text or system.program.describe(), reason, kind,
                       **arrays, **peaks)


def simulate(case, program=None, *, progress=None, **program_options):
    """Run an entry case.

    Parameters
    ----------
    case : EntryCase
        The case (``rotornet_ctrl.entry.load_case``).
    program : str or Program, optional
        Program kind (``"constant-cd"``, ``"constant-margin"``, ``"spin-decay"``,
        ``"constant-stress"``) or a program object; default the case's.
    progress : callable, optional
        Called with the fraction of the speed lost so far (0-1).
    **program_options
        ``initial_spin_rate`` (rad/s), ``hub_stress`` (Pa), ``hold_trajectory`` (bool).

    Returns
    -------
    EntryResult
        Histories, peaks, termination reason.

    Notes
    -----
    Spin decay without a given initial spin rate starts from the constant-margin
    spin rate at the maximum-temperature point (Section VI): with
    ``hold_trajectory`` (the case's ``trajectory = "held"``) this is the report's
    Fig 19 computation (:func:`spin_decay_along`); otherwise eq (20) is integrated
    back along the constant-margin trajectory to the entry point and the coupled
    run starts from that spin rate.  Constant stress without a given hub stress
    holds s_b at the working stress at the constant-margin maximum temperature
    (the lightest constant-stress design, Section VII.C).
    """
    if isinstance(program, pg.Program):
        system = build_system(case, program)
        rows, sol, kind, reason = _integrate(case, system, progress)
        return _result(case, system, rows, sol, kind, reason)
    kind = program or case.program.kind
    pg_ = case.program
    hold = program_options.pop("hold_trajectory", None)
    hold = pg_.trajectory == "held" if hold is None else bool(hold)
    rotor = RotorModel(case.rotor)
    w0 = program_options.pop("initial_spin_rate", None)
    s_b = program_options.pop("hub_stress", None)
    if program_options:
        raise ValueError(f"unknown program option(s): {', '.join(sorted(program_options))}")
    if kind == "spin-decay" and (w0 is None and pg_.initial_spin_rate is None or hold):
        cm = simulate(case, "constant-margin", progress=progress)
        if hold:
            return spin_decay_along(case, cm, rotor=rotor, friction=pg_.friction)
        w0 = spin_decay_start(case, cm, rotor=rotor, friction=pg_.friction)
    if kind == "constant-stress" and s_b is None and pg_.hub_stress is None:
        cm = simulate(case, "constant-margin")
        s_b = rotor.working_stress(cm.max_temperature.value)
    prog = make_program(case, rotor, kind, initial_spin_rate=w0, hub_stress=s_b)
    system = build_system(case, prog, rotor)
    rows, sol, kind_, reason = _integrate(case, system, progress)
    return _result(case, system, rows, sol, kind_, reason)


def _scalar_ppoly(pp):
    """Return ``f(t) -> list of floats``: a vector-valued scipy PPoly at a scalar ``t``.

    The same numbers as ``[float(a) for a in pp(t)]`` to the bit (tested): the
    interval as ``PPoly`` finds it (the end intervals extrapolate) and the polynomial
    summed in its order, sum of c_k s^k from the constant term up with s = t - x_i,
    without the per-call overhead of the array path (3x faster; the held spin decay
    evaluates its flight spline at every right-hand side).
    """
    xs = pp.x.tolist()
    last = len(xs) - 2
    # coefs[i][j]: interval i, component j, constant term first (PPoly stores the
    # highest power first along axis 0)
    coefs = np.asarray(pp.c, dtype=float)[::-1].transpose(1, 2, 0).tolist()

    def f(t):
        i = bisect.bisect_right(xs, t) - 1
        i = 0 if i < 0 else (last if i > last else i)
        s = t - xs[i]
        out = []
        for cs in coefs[i]:
            res, z = 0.0, 1.0
            for ck in cs:
                res = res + ck * z
                z *= s
            out.append(res)
        return out

    return f


def spin_decay_start(case, trajectory, *, rotor=None, friction=True, rtol=1e-9):
    """Spin rate (rad/s) at the entry of the held spin decay along ``trajectory`` (Fig 19).

    ``spin_decay_along(case, trajectory, ...).omega[0]`` to the bit, computed by its
    backward leg alone (eq 20 from the maximum-temperature point back to the first
    point, or to where the coning leaves the net table): the coupled spin-decay run's
    start (Section VI).  Arguments as for :func:`spin_decay_along`.
    """
    return spin_decay_along(case, trajectory, rotor=rotor, friction=friction, rtol=rtol,
                            _start_only=True)


def spin_decay_along(case, trajectory, *, rotor=None, friction=True, t_start=None,
                     omega_start=None, rtol=1e-9, _start_only=False):
    """Spin decay along a stored trajectory, integrated both ways (Fig 19).

    Eq (20) with the coned inertia and the friction torque of eq (26), flight
    conditions (rho, u and their rates) taken from ``trajectory`` and held: the
    coning changes C_D but the trajectory is not recomputed, as in the report.

    Parameters
    ----------
    case : EntryCase
        The case (rotor, atmosphere).
    trajectory : EntryResult
        The stored trajectory (normally the constant-margin run).
    rotor : RotorModel, optional
        Rotor model (default from the case).
    friction : bool, optional
        Include the friction torque (default True).
    t_start : float, optional
        Start time (s); default the maximum-temperature time.
    omega_start : float, optional
        Spin rate there (rad/s); default the trajectory's spin rate at ``t_start``.
    rtol : float, optional
        Relative tolerance of the eq (20) integration (DOP853); absolute 1e-3 of it
        on omega (rad/s).

    Returns
    -------
    EntryResult
        The trajectory's flight histories with the spin-decay rotor histories
        (omega, beta_b, C_D(beta_b), hub stress, margin); the termination reason
        is the trajectory's, or the net table's limit if coning leaves it.
    """
    rotor = rotor or RotorModel(case.rotor)
    tr = trajectory
    keep = np.concatenate([[True], np.diff(tr.t) > 1e-9])
    tt = tr.t[keep]
    if tt.size < 2:
        raise ComputationError(f"case {case.name!r}: the stored {tr.program} trajectory ended "
                               f"at once ({tr.termination}); no spin decay along it")
    # one vector-valued spline of the stored flight: h, u, theta, D/m, range
    spline = CubicSpline(tt, np.vstack([tr.h[keep], tr.u[keep], tr.theta[keep],
                                        tr.deceleration[keep], tr.range[keep]]), axis=1)
    if t_start is None:  # the peak as refined on the dense output, with its spin rate
        t0, w_at = tr.max_temperature.t, tr.max_temperature.omega
    else:
        t0 = float(t_start)
        w_at = float(np.interp(t0, tt, tr.omega[keep]))
    w0 = w_at if omega_start is None else float(omega_start)
    prog = pg.SpinDecay(rotor, w0, friction=friction)
    atm = case.atmosphere
    g_of = VehicleParams(case.mass, case.area, case.planet, atm, case.gravity,
                         case.curvature).gravity_at

    at, rate_at = _scalar_ppoly(spline), _scalar_ppoly(spline.derivative())

    def flight(t):
        h, u, th, decel, rng = at(t)
        rho = atm.density(h)
        temp = rotor.rim_temperature(rho, u)
        fp = pg.FlightPoint(t, u, th, h, rng, rho, atm.dlogrho_dh(h), temp,
                            rotor.ultimate_strength(temp), g_of(h))
        return fp, decel

    def rhs(t, z):
        # rates of u and h from the same spline that gives u(t), h(t) (and so beta_b(t)):
        # then H = I_c omega is conserved to integrator tolerance without friction
        fp, _ = flight(t)
        cmd = prog.command(fp, z)
        dh, du = rate_at(t)[:2]
        return [prog.omega_rate(cmd.beta, z[0], cmd.torque, fp.dlogrho_dh * dh, du / fp.u)]

    def beta_limit(t, z):
        fp, _ = flight(t)
        return rotor.loading.y[-1] - rotor.loading_parameter(fp.rho, fp.u, z[0])
    beta_limit.terminal = True
    beta_limit.direction = -1

    def row(t, w):
        fp, decel = flight(t)
        cmd = prog.command(fp, [w])
        s_b = rotor.hub_stress(w, cmd.beta)
        return {"t": t, "h": fp.h, "u": fp.u, "theta": fp.theta, "range": fp.s,
                "deceleration": decel, "q": 0.5 * fp.rho * fp.u**2,
                "temperature": fp.temperature, "omega": w, "beta_b": cmd.beta,
                "drag_coefficient": cmd.drag_coefficient, "hub_stress": s_b,
                "margin": fp.ultimate_strength / s_b - 1.0,
                "ultimate_strength": fp.ultimate_strength, "rho": fp.rho,
                "torque": cmd.torque}

    reason, kind = tr.termination, tr.termination_kind
    rows_b, rows_f = [], []
    sols = []
    legs = ((tt[0], rows_b),) if _start_only else ((tt[0], rows_b), (tt[-1], rows_f))
    for t_end, out in legs:
        if abs(t_end - t0) < 1e-12:
            continue
        sol = solve_ivp(rhs, (t0, t_end), [w0], method="DOP853", rtol=rtol, atol=1e-3 * rtol,
                        events=beta_limit, dense_output=True)
        if sol.status == -1:
            raise ComputationError(f"spin decay along {case.name!r} failed: {sol.message}")
        t_stop = sol.t[-1]
        if _start_only:  # the first row's spin rate (spin_decay_start)
            return float(sol.sol(t_stop)[0])
        if sol.t_events[0].size:
            kind = "left-model"
            reason = (f"coning left the net table (beta_b > "
                      f"{math.degrees(rotor.beta_max):.1f} deg) at t = {t_stop:.2f} s")
        lo, hi = sorted((t0, t_stop))
        grid = tt[(tt > lo) & (tt < hi)]
        pts = np.concatenate([grid, [t_stop]]) if t_stop > t0 else np.concatenate([[t_stop], grid])
        out.extend(row(float(t), float(sol.sol(t)[0])) for t in pts)
        sols.append(sol)
    if _start_only:  # no backward leg: the start is the first point
        return w0
    rows = rows_b + [row(t0, w0)] + rows_f  # both in increasing time
    # the hub-stress event applies here too (every program): the rotor fails where its
    # hub stress first reaches the ultimate strength, located to the history spacing
    broken = [i for i, r_ in enumerate(rows) if r_["hub_stress"] >= r_["ultimate_strength"]]
    if broken:
        i_b = broken[0]
        rows = rows[:i_b + 1]
        kind = "hub-stress-ultimate"
        reason = ("hub stress reached the ultimate strength"
                  + (" at entry (t = 0)" if i_b == 0 else f" at t = {rows[-1]['t']:.2f} s"))
    text = (f"spin-decay along the stored {tr.program} trajectory (held, Fig 19), from "
            f"t = {t0:.2f} s, omega = {w0:.4g} rad/s, " + ("friction eq 26" if friction
                                                            else "no friction"))
    arrays = {name: np.array([r[name] for r in rows], dtype=float) for name, _ in HISTORY_FIELDS}
    # Same flight as the stored run: its temperature and deceleration peaks carry over
    # (the rotor columns at those times come from the spin-decay rows).

    def peak_from(src, key, t_at):
        r = row(t_at, float(np.interp(t_at, arrays["t"], arrays["omega"])))
        return Peak(key, r[key] if src is None else src.value, t_at, r["h"], r["u"], r["theta"],
                    r["deceleration"], r["temperature"], r["beta_b"], r["omega"],
                    True if src is None else src.interior)
    def peak_of(key):
        i = int(np.argmax(arrays[key]))
        p = rows[i]
        return Peak(key, p[key], p["t"], p["h"], p["u"], p["theta"], p["deceleration"],
                    p["temperature"], p["beta_b"], p["omega"], 0 < i < len(rows) - 1)
    max_coning = peak_of("beta_b")
    if broken:  # the run ended before the stored trajectory's peaks: peaks of what was flown
        return EntryResult(case.name, text, reason, kind, **arrays,
                           max_temperature=peak_of("temperature"),
                           max_deceleration=peak_of("deceleration"), max_coning=max_coning)
    return EntryResult(case.name, text, reason, kind, **arrays,
                       max_temperature=peak_from(tr.max_temperature, "temperature",
                                                 tr.max_temperature.t),
                       max_deceleration=peak_from(tr.max_deceleration, "deceleration",
                                                  tr.max_deceleration.t),
                       max_coning=max_coning)


#: Termination kinds that mean the rotor failed or left what the model covers: a run
#: that ends on one of them "computed, but the result violates a limit" (CLI exit 3
#: with ``--fail-on-event``).  ``end-speed``, ``ground``, ``skip-out`` and ``end-time``
#: are the ends the case asked for.
FAILURE_KINDS = ("shock-detachment", "hub-stress-ultimate", "temperature-limit", "left-model")


def limit_violation(case, result):
    """Return why ``result`` violates a limit of ``case`` (one line), or None.

    A run that ended on a failure event (:data:`FAILURE_KINDS`), or a held spin-decay
    run (Fig 19, which continues along the stored trajectory as the report does) whose
    coning passed the case's shock-detachment limit.

    Parameters
    ----------
    case : EntryCase
        The case flown (its ``max_coning`` limit, rad).
    result : EntryResult
        The run.
    """
    if result.termination_kind in FAILURE_KINDS:
        return result.termination
    pc = result.max_coning
    if pc.value > case.max_coning:
        return (f"hub coning {math.degrees(pc.value):.1f} deg at t = {pc.t:.1f} s passed the "
                f"shock-detachment limit ({math.degrees(case.max_coning):.1f} deg)")
    return None
