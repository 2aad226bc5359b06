"""Spin-rate controller flown in the nonlinear entry simulator (CR-247 Section VI, issue 10).

What the controller does (our choice, and why)
----------------------------------------------
``mode = "constraint"`` (default): keep the hub coning angle at or below its limit
and the hub-stress margin at or above its minimum with the least spin impulse.
Without torque the spin decays (eq 20 with friction eq 26) and the coning grows
past the limit (Fig 19); any torque spent before the coning limit is approached
is wasted, because a higher spin rate raises both the friction torque (eq 26,
proportional to omega) and the hub stress.  So the controller is a one-sided
"boundary rider": a drive loop acts only when omega falls below the spin rate
omega_lo(rho, u) that puts the coning at beta_ref = limit - backoff, and a brake
loop only when omega rises above omega_hi(rho, u) that puts the margin at its
minimum.  Between them no torque is applied.  (For a spin equation that is first
order in omega with friction growing with omega, riding the state constraint is
the least-impulse policy; exact program tracking spends torque all along.)

``mode = "program"``: track the constant-margin omega program (Section V) exactly,
two-sided: what Section VI says "would probably require complication and weight".

Each loop is a PI on the spin-rate error with conditional-integration anti-windup
(the integrator stops when the actuator or the one-sided clamp saturates in the
error's direction).  Gains are scheduled on the flight condition by the
loop-shaping rule of :func:`pi_gains` applied to the local linearised plant
omega' = a omega + b T (b = 1/I_eff, I_eff = I (J - 2k) + m_rim R^2 from eq 20;
a from the friction and coning terms) with the actuator's lag: crossover
``crossover`` (rad/s), PI zero a quarter of it.  :func:`design_points` linearises
the simulator's right-hand side with ``control.linearize`` at points along the
entry and states the gain and phase margins there.

The controller's states (omega, the actuator's, the two integrators, the spin
impulse and the time saturated) ride in the same ODE as the vehicle; the
trajectory is coupled (the coning sets C_D).  The runner steps that ODE with
per-state tolerances (:meth:`SpinController.tolerances`), by LSODA while the
actuator's lag is driven (:meth:`SpinController.stiff_phase`; its -1/lag eigenvalue
holds DOP853 to ~0.1-s steps) and by DOP853 elsewhere; the drive loop's switch-on is
located as a discrete event (:class:`_DriveModes`), so no step straddles its kink.
"""

import dataclasses
import functools
import math

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl.entry import programs as pg
from rotornet_ctrl.entry.rotor import LeftModelRange, RotorModel
from rotornet_ctrl.errors import ComputationError

__all__ = ["SpinController", "ClosedLoopResult", "check_actuator_allowed", "run_closed_loop",
           "least_authority", "initial_spin_rate", "held_system", "design_points",
           "DesignPoint", "scheduled_crossover", "constant_margin_torque", "ProgramTorque",
           "spin_plant_nlsys", "linearize_spin_plant", "PLANT_SCALE", "pi_gains", "MODES",
           "FAILED_KINDS", "closed_loop_system"]

MODES = ("constraint", "program")
#: The brake loop idles while s_b < _IDLE_STRESS x its allowance s_ult/(1 + min_margin):
#: 0.95^2, i.e. omega about 5 % below the spin rate that reaches the allowance.
_IDLE_STRESS = 0.95**2
#: Termination kinds that mean the rotor's limits were not kept.
FAILED_KINDS = ("shock-detachment", "hub-stress-ultimate", "left-model", "temperature-limit")


def scheduled_crossover(base, rho_rate, lag):
    """Loop crossover (rad/s) scheduled on the flight condition.

    The reference spin rates move with the density the vehicle dives through:
    rho_rate = d ln(rho)/dt = -(u sin theta) d ln(rho)/dh (1/s) is the flight's own
    time scale (the coning follows rho u^2, eq 5; u changes more slowly until the
    deceleration peak, and d ln(rho u^2)/dt passes through zero there, which makes it
    a bad schedule variable).  The loop is kept a decade faster than |rho_rate|, never
    below ``base`` and never above half the actuator's bandwidth 1/lag (phase margin
    >= 45 deg with the PI zero at a quarter).  A shallow Earth entry (Fig 19:
    |rho_rate| < 0.1 1/s near the coning peak) stays at ``base``; the vertical Mars
    entry (|rho_rate| ~ 0.5 1/s) runs five times faster.
    """
    return min(max(base, 10.0 * abs(rho_rate)), 0.5 / lag)


def pi_gains(b, a, lag, crossover):
    """PI gains (Kp in N m/(rad/s), Ki in N m/rad) by loop shaping for omega' = a omega + b T.

    The loop L(s) = C(s) P(s), P = b / ((s - a)(lag s + 1)), C = Kp (1 + w_i/s) with
    w_i = crossover/4, is given |L(j crossover)| = 1.

    Parameters
    ----------
    b : float
        d(omega')/dT (1/(kg m^2)), > 0.
    a : float
        d(omega')/d(omega) (1/s).
    lag : float
        Actuator lag (s).
    crossover : float
        Gain-crossover frequency (rad/s).
    """
    wc = crossover
    wi = 0.25 * wc
    mag_p = b / (math.hypot(wc, a) * math.hypot(lag * wc, 1.0))
    mag_c = math.hypot(1.0, wi / wc)
    kp = 1.0 / (mag_p * mag_c)
    return kp, kp * wi


@dataclasses.dataclass(slots=True)
class SpinCommand(pg.Command):
    """A :class:`~rotornet_ctrl.entry.programs.Command` with the propellant burned (kg).

    The closed-loop system takes it off the vehicle's mass (:class:`ClosedLoopSystem`).
    """

    propellant_used: float = 0.0


@functools.cache
def _closed_loop_system_class():
    from rotornet_ctrl.entry import runner

    class ClosedLoopSystem(runner.EntrySystem):
        """The entry system of a spin-control run: mass leaves with the rim propellant.

        The vehicle's mass is the case's (taken to include the loaded propellant) less
        the propellant burned, m(t) = m - m_used: the drag acceleration is D/m(t).  The
        recorded hub stress carries the rotor's mass ratio (m_R + m_rim)/m_R
        (:meth:`SpinController.rotor_mass_ratio`), and with it the margin and the
        ultimate-stress event.  With no propellant the system is the plain one.
        """

        def vehicle_rates(self, t, fp, a_drag, cmd):
            """Vehicle rates with D/m(t) (m(t) = case mass - propellant burned)."""
            used = getattr(cmd, "propellant_used", 0.0)
            if used:
                a_drag = a_drag * self.vehicle.mass / (self.vehicle.mass - used)
            return super().vehicle_rates(t, fp, a_drag, cmd)

        def record(self, t, x):
            """History row with the deceleration D/m(t) and the rim-loaded hub stress."""
            row = super().record(t, x)
            ctl = self.program
            if not isinstance(ctl, SpinController):
                return row
            xa = np.asarray(x[4:])[ctl._ia]
            used = ctl.actuator.propellant_used(xa)
            if used:
                row["deceleration"] *= self.vehicle.mass / (self.vehicle.mass - used)
            ratio = ctl.rotor_mass_ratio(xa)
            if ratio != 1.0 and row["hub_stress"] > 0:
                row["hub_stress"] *= ratio
                row["margin"] = row["ultimate_strength"] / row["hub_stress"] - 1.0
            return row

    return ClosedLoopSystem


class SpinController(pg.SpinDecay):
    """Spin-rate control program: eq (20) with an actuator and PI loops.

    Parameters
    ----------
    rotor : RotorModel
        The rotor.
    initial_spin_rate : float
        omega at the first flight point (rad/s).
    actuator : Actuator
        The actuator (``rotornet_ctrl.actuators``).
    max_coning : float
        Coning limit beta_max (rad) (the case's shock-detachment limit).
    mode : str
        ``"constraint"`` or ``"program"`` (module docstring).
    coning_backoff : float
        beta_ref = max_coning - backoff (rad), >= 0; default 0.5 deg.
    min_margin : float
        Minimum hub-stress margin of safety (-), >= 0; default half the rotor's design
        M.S. (the constant-margin program meets the design M.S. exactly at the coning
        limit, so a coning back-off cannot also hold the full design margin there).
    crossover : float
        Base loop crossover (rad/s), > 0; default 1 rad/s (constraint), 3 rad/s
        (program); raised with the flight condition by :func:`scheduled_crossover`.
    friction : bool
        Include the friction torque of eq (26).
    """

    name = "spin-control"

    def __init__(self, rotor, initial_spin_rate, actuator, max_coning, mode="constraint",
                 coning_backoff=math.radians(0.5), min_margin=None, crossover=None,
                 friction=True):
        super().__init__(rotor, initial_spin_rate, friction=friction)
        if mode not in MODES:
            raise ValueError(f"mode = {mode!r} is not one of {', '.join(MODES)}")
        self.mode = mode
        self.actuator = actuator
        self.max_coning = v.check_positive("max_coning", max_coning, "rad")
        if not 0.0 <= coning_backoff < self.max_coning:
            raise ValueError(f"coning_backoff = {coning_backoff!r} rad must be in "
                             f"[0, max_coning = {self.max_coning:.4g} rad)")
        self.coning_backoff = float(coning_backoff)
        self.min_margin = 0.5 * rotor.margin_of_safety if min_margin is None else float(min_margin)
        if not (math.isfinite(self.min_margin) and self.min_margin >= 0.0):
            raise ValueError(f"min_margin = {min_margin!r} must be a finite number >= 0")
        self.crossover = v.check_positive(
            "crossover", crossover if crossover is not None else
            (1.0 if mode == "constraint" else 3.0), "rad/s")
        na = len(actuator.state_names)
        self._ia = slice(1, 1 + na)
        self._iz = 1 + na
        self.state_names = (("omega",) + tuple(actuator.state_names)
                            + ("z_drive", "z_brake", "spin_impulse", "time_saturated"))
        self._beta_ref = self.max_coning - self.coning_backoff
        # eq (5) at the reference coning: omega_lo^2 = rho u^2 pi R^2 / (B_ref R m_R)
        b_ref = rotor.loading.value(self._beta_ref)
        if not b_ref > 0.0:
            raise ValueError(f"coning reference {math.degrees(self._beta_ref):.4g} deg has no "
                             "finite spin rate under load (B = 0)")
        self._omega_lo_coeff = rotor.area / (b_ref * rotor.radius * rotor.mass)
        #: "idle": the drive loop held idle until its located switch-on, or None: the
        #: mode chosen at each evaluation (:class:`_DriveModes`)
        self._held = None
        self._last_v_d = None

    def initial_state(self, flight):
        """Initial states: omega, the actuator's, zero integrators and integrals."""
        return [self.initial_spin_rate] + self.actuator.initial_state() + [0.0] * 4

    #: the runner integrates with :meth:`tolerances` (an explicit flag, read by
    #: ``entry.runner._integrate``)
    per_state_tolerances = True
    #: the stiff method the runner steps a :meth:`stiff_phase` with (``entry.runner``'s
    #: ``_SolverChoice``; DOP853 elsewhere)
    stiff_solver = "LSODA"

    @property
    def hold_drive_modes(self):
        """Whether :func:`run_closed_loop` holds the drive loop idle until its located
        switch-on (:class:`_DriveModes`): for an actuator that rests while idle (its
        idle loop stepped by DOP853), not for the vanes (feathered into the stream,
        never at rest: LSODA steps them all along, where the guard costs more than
        the cascade it saves)."""
        return self.actuator.rests_when_idle

    def stiff_phase(self, flight, z, rates):
        """Whether the actuator's lag is driven now (the runner's stiff phase).

        ``rates`` are the program states' rates at (flight, z).  The lag's eigenvalue
        -1/lag (-10 to -20 1/s) holds an explicit method to steps of about 1/|lambda|
        while the actuator's output moves; at rest (:data:`~rotornet_ctrl.actuators.
        base.REST_FRACTION`) its rate is exactly 0 and the system is not stiff.
        """
        return rates[1 + self.actuator.lagged_state] != 0.0

    def tolerances(self, rtol, atol):
        """Per-state integration tolerances (the runner's hook): (rtol, atol array).

        The relative tolerance is the case's for every state.  The entry's default
        absolute tolerance on a program state (1e-10, in whatever unit) is kept for
        omega (rad/s), but the controller's states are torques (N m), impulses (N m s)
        and times (s) of very different sizes, and 1e-10 N m on a 1000-N m motor asks
        the integrator for a hundred times its relative accuracy wherever a state
        passes zero (a loop switching on, a brake integrator leaving rest).  Each gets
        rtol times its size instead:

        * actuator states: :meth:`Actuator.state_scales` (T_max, F_max, the payload's
          counter-spin limit, the propellant load, the deflection limit);
        * the integrators z (N m) and the spin impulse (N m s over 1 s): the torque
          scale I omega0 / (1 s), the torque that changes omega by omega0 in a second:
          a torque error that small moves omega by rtol omega0 per second, the spin
          rate's own tolerance;
        * the time saturated (s): left out of the error control (absolute tolerance
          1e3 s, longer than any entry).  It is the quadrature of a 0/1 indicator that
          feeds nothing back; with any tight tolerance every switch of the indicator (a
          jump in its rate) forces steps down to about that tolerance, and a demand
          riding the actuator's limit switches it without end (a Fig 19 motor of
          962.5 N m stalled LSODA at 1e-7 s steps with 1e-6 s, and DOP853 pays a
          rejection cascade at every switch).  Its error is that of
          the quadrature along the steps the other states choose (7e-5 s of 27.8 s
          for the vanes, against the tight reference).

        Accuracy check: tests/test_spin_speed.py compares the run with one by DOP853 at
        rtol 1e-11 (peak coning, margin, impulse, torques, time saturated, propellant).
        """
        atol = np.array(atol, dtype=float)
        i0 = atol.size - len(self.state_names)  # the vehicle's states come first
        t_scale = self.rotor.inertia_flat * self.initial_spin_rate
        sizes = [0.0] + list(self.actuator.state_scales()) + [t_scale, t_scale, t_scale]
        for j, size in enumerate(sizes):
            if size > 0.0:
                atol[i0 + j] = max(atol[i0 + j], rtol * size)
        atol[i0 + len(sizes)] = 1e3
        return rtol, atol

    # -- plant quantities ----------------------------------------------------------
    def _beta(self, flight, omega, mass_ratio=1.0):
        if not omega > 0.0:
            raise LeftModelRange(f"spin rate {omega:.4g} rad/s fell to zero")
        r = self.rotor
        return r.beta_from_loading(r.loading_parameter(flight.rho, flight.u, omega)
                                   / mass_ratio)

    def rotor_mass_ratio(self, xa):
        """(m_R + m_rim)/m_R (-): the rim propellant counted in the rotor's mass.

        Model (our choice; the net table is for the bare net): propellant in rim tanks
        pulls on the net like net mass does, so eq (5) becomes
        B = rho u^2 pi R^2 / (omega^2 R (m_R + m_rim)) and eq (6)'s hub stress carries
        the same factor (s_b stays the hub-force balance at that coning, eq 18).  A
        ring at the rim resists coning more than distributed mass, so this errs toward
        more coning (conservative); it is a few per cent of m_R at most here.
        """
        m_rim = self.actuator.rim_mass(xa)
        return 1.0 + m_rim / self.rotor.mass if m_rim else 1.0

    def effective_inertia(self, beta, rim_mass=0.0):
        """I_eff = I (J - 2k) + m_rim R^2 (kg m^2): omega' = (T - I k omega L)/I_eff (eq 20)."""
        r = self.rotor
        j, dj = r.inertia_ratio.value_and_deriv(beta)
        b, db = r.loading.value_and_deriv(beta)
        k = dj * b / db if db > 0 else 0.0
        return r.inertia_flat * (j - 2.0 * k) + rim_mass * r.radius**2, k

    def omega_rate_rim(self, beta, omega, torque, dlogrho_dt, dlogu_dt, rim_mass,
                       mass_rate=0.0):
        """d(omega)/dt (rad/s^2), eq (20) with a rim mass m_rim (kg) in the inertia.

        ``mass_rate`` = m_dot/(m_R + m_rim) (1/s) of the rim propellant leaving.
        Derivation: H = (I J(beta) + m_rim R^2) omega, and the exhaust leaves at the
        rim's speed with its own angular momentum, dH/dt = T - m_dot R^2 omega; with
        beta(B), B ~ rho u^2/(omega^2 (m_R + m_rim)), the m_dot R^2 omega terms cancel
        and omega' (I (J - 2k) + m_rim R^2) = T - I k omega (rho'/rho + 2u'/u + mass_rate).
        """
        i_eff, k = self.effective_inertia(beta, rim_mass)
        return (torque - self.rotor.inertia_flat * k * omega
                * (dlogrho_dt + 2.0 * dlogu_dt + mass_rate)) / i_eff

    def command(self, flight, z):
        """Coning, spin, C_D, torque (friction plus actuator) and propellant burned so far."""
        r = self.rotor
        if type(z) is np.ndarray:  # Python floats: numpy scalar arithmetic costs more
            z = z.tolist()
        omega = z[0]
        xa = z[self._ia]
        beta = self._beta(flight, omega, self.rotor_mass_ratio(xa))
        torque = self.torque(flight, omega) + self.actuator.torque(flight, omega, xa)
        return SpinCommand(beta, omega, r.cd.value(beta), 0.0, torque,
                           self.actuator.propellant_used(xa))

    # -- references ----------------------------------------------------------------
    def omega_low(self, flight, mass_ratio=1.0):
        """Spin rate (rad/s) that puts the coning at beta_ref = limit - backoff.

        ``mass_ratio``: :meth:`rotor_mass_ratio` (omega ~ 1/sqrt(m) at fixed B, eq 5).
        """
        # rotor.omega_from_loading at beta_ref, its B(beta_ref) looked up once
        return flight.u * math.sqrt(flight.rho * self._omega_lo_coeff / mass_ratio)

    def omega_high(self, flight, mass_ratio=1.0):
        """Spin rate (rad/s) that puts the hub-stress margin at its minimum (inf if none)."""
        r = self.rotor
        s = flight.ultimate_strength / (1.0 + self.min_margin)
        try:
            beta = r.balance_beta(flight.rho, flight.u, s)
        except LeftModelRange:
            return math.inf
        w = r.omega_for_stress(beta, s)
        return w if mass_ratio == 1.0 else w / math.sqrt(mass_ratio)

    def omega_program(self, flight, mass_ratio=1.0):
        """Constant-margin spin rate (rad/s), Section V."""
        r = self.rotor
        s = flight.ultimate_strength / (1.0 + r.margin_of_safety)
        w = r.omega_for_stress(r.balance_beta(flight.rho, flight.u, s), s)
        return w if mass_ratio == 1.0 else w / math.sqrt(mass_ratio)

    def _balance_stress(self, flight, beta):
        """Hub stress (Pa) at coning ``beta`` (rad) from the hub-force balance (eq 18).

        s_b = rho u^2 pi R^2 / (2 a_f sin(beta) cos(gamma_b) / C_D): eq (6) at the
        coning the flight gives (whatever the rotor's mass), one curve look-up.
        """
        r = self.rotor
        g = r.balance.value(beta)
        if not g > 0.0:
            return math.inf
        return flight.rho * flight.u**2 * r.area / (2.0 * r.fibre_area * g)

    def gains(self, flight, i_eff, friction_torque, omega, rho_rate=0.0):
        """Scheduled (Kp, Ki) at this flight condition (:func:`pi_gains` on the local plant).

        ``i_eff`` (kg m^2) from :meth:`effective_inertia`, ``friction_torque`` (N m) at
        ``omega`` (rad/s), ``rho_rate`` = rho'/rho (1/s) for :func:`scheduled_crossover`.
        """
        # a: d(omega')/d(omega) of the friction term, T_F proportional to omega (eq 26);
        # the coning term's dependence on omega is second order and left out of the rule
        a = friction_torque / (omega * i_eff) if omega > 0 else 0.0
        lag = self.actuator.lag
        return pi_gains(1.0 / i_eff, a, lag, scheduled_crossover(self.crossover, rho_rate, lag))

    def _pi(self, e, z, kp, ki, lo, hi):
        """PI with conditional integration: (output, integrator rate, clamped: -1/0/+1)."""
        vv = kp * e + z
        if vv > hi:
            return hi, (0.0 if e > 0 else ki * e), 1
        if vv < lo:
            return lo, (0.0 if e < 0 else ki * e), -1
        return vv, ki * e, 0

    def _advanced(self, flight, vehicle_rates, dt):
        """The flight point ``dt`` (s) ahead along the vehicle rates (first order)."""
        du, dth, dh, ds = vehicle_rates
        r = self.rotor
        rho = flight.rho * math.exp(flight.dlogrho_dh * dh * dt)
        u = flight.u + du * dt
        temp = r.rim_temperature(rho, u)
        return dataclasses.replace(flight, t=flight.t + dt, u=u, theta=flight.theta + dth * dt,
                                   h=flight.h + dh * dt, s=flight.s + ds * dt, rho=rho,
                                   temperature=temp, ultimate_strength=r.ultimate_strength(temp))

    def _reference(self, fn, flight, vehicle_rates, mass_ratio=1.0, mass_rate=0.0):
        """A reference spin rate (rad/s) and its rate along the flight (rad/s^2).

        ``mass_rate`` = m_dot/(m_R + m_rim) (1/s): the rotor's mass leaving raises the
        reference as 1/sqrt(m) (eq 5 at fixed B): + 0.5 omega mass_rate.
        """
        w = fn(flight, mass_ratio)
        if not math.isfinite(w):
            return w, 0.0
        # central difference over +-5 ms of flight: the references vary on the
        # trajectory's time scale (seconds), so the truncation error is ~1e-5 relative
        eps = 5e-3
        try:
            dw = (fn(self._advanced(flight, vehicle_rates, eps), mass_ratio)
                  - fn(self._advanced(flight, vehicle_rates, -eps), mass_ratio)) / (2 * eps)
        except LeftModelRange:
            dw = 0.0
        return w, (dw if math.isfinite(dw) else 0.0) + 0.5 * w * mass_rate

    def demand(self, flight, z, i_eff, k, friction_torque, vehicle_rates, beta=None,
               mass_ratio=1.0, mass_rate=0.0):
        """(demanded torque N m, d z_drive/dt, d z_brake/dt, saturated) of the PI loops.

        Each loop's output v is its PI term plus the feedforward torque that makes
        omega' equal to its reference's rate (eq 20 solved for T, less friction).  The
        drive loop asks T >= v_d (stay above omega_lo, the coning limit), the brake
        loop T <= v_b (stay below omega_hi, the margin); the command is the torque in
        [v_d, v_b] nearest zero (least impulse), and the coning wins a conflict
        (v_d > v_b): the shock-detachment limit is the hard one, the margin minimum
        sits above the ultimate-stress event.  Each integrator runs only while its
        loop binds and is not pushed further into a clamp (conditional-integration
        anti-windup).  ``saturated`` is True when the command exceeds what the
        actuator can give now.  ``i_eff``, ``k`` from :meth:`effective_inertia`;
        ``friction_torque`` (N m); ``beta`` the hub coning now (rad), for the brake
        loop's idle test (without it the loop's reference is always computed);
        ``mass_ratio`` (:meth:`rotor_mass_ratio`) and ``mass_rate`` = m_dot/(m_R + m_rim)
        (1/s) for the rim propellant leaving (it acts in eq 20 like a density rise).
        """
        omega = z[0]
        xa = z[self._ia]
        act = self.actuator
        du, _, dh, _ = vehicle_rates
        rho_rate = flight.dlogrho_dh * dh
        ell = rho_rate + 2.0 * du / flight.u + mass_rate
        kp, ki = self.gains(flight, i_eff, friction_torque, omega, rho_rate)
        lo, hi = act.torque_limits(flight, omega, xa)
        zd, zb = z[self._iz], z[self._iz + 1]
        base = self.rotor.inertia_flat * k * omega * ell - friction_torque
        self._last_v_d = None

        if self.mode == "program":
            w_ref, dw_ref = self._reference(self.omega_program, flight, vehicle_rates,
                                            mass_ratio, mass_rate)
            e = w_ref - omega
            t, dzd, c = self._pi(e, zd + i_eff * dw_ref + base, kp, ki, lo, hi)
            return t, dzd, 0.0, c != 0

        # drive loop (coning): omega_lo ~ sqrt(rho) u (eq 5 at fixed B), exact rate
        w_lo = self.omega_low(flight, mass_ratio)
        e_d = w_lo - omega
        v_d = kp * e_d + zd + i_eff * 0.5 * w_lo * ell + base
        self._last_v_d = v_d  # the drive modes' switching guard (drive_output)
        # brake loop (margin): idle with its integrator at rest while the hub stress is
        # more than 10 % below the minimum margin's allowance (then omega is about 5 %
        # or more below omega_hi, s_b ~ omega^2); omega_hi and its rate (a root solve of
        # the hub-force balance each) are computed only where the loop may act
        if zb == 0.0 and beta is not None and self._balance_stress(flight, beta) < (
                _IDLE_STRESS * flight.ultimate_strength / (1.0 + self.min_margin)):
            w_hi = math.inf
        else:
            w_hi = self.omega_high(flight, mass_ratio)
        if not math.isfinite(w_hi):
            e_b, v_b = 0.0, math.inf
        else:
            w_hi, dw_hi = self._reference(self.omega_high, flight, vehicle_rates,
                                          mass_ratio, mass_rate)
            e_b = w_hi - omega
            v_b = kp * e_b + zb + i_eff * dw_hi + base
        conflict = v_d > v_b
        if self._held == "idle" and not conflict and v_b >= 0.0:
            # the drive loop held idle until the runner locates its switch-on
            # (_DriveModes): the idle law continued smoothly past v_d = 0
            raw, binding = 0.0, None
        elif conflict or v_d > 0.0:  # the coning limit wins a conflict
            raw, binding = v_d, "drive"
        elif v_b < 0.0:
            raw, binding = v_b, "brake"
        else:
            raw, binding = 0.0, None
        t = min(max(raw, lo), hi)
        sat = raw > hi or raw < lo
        # integrators: a binding loop integrates unless pushed past the actuator in its
        # error's direction; a loop at rest (at its zero clamp) integrates only toward
        # becoming active (drive: e > 0, brake: e < 0); an overridden brake is frozen
        if binding == "drive":
            dzd = 0.0 if (raw > hi and e_d > 0) else ki * e_d
        else:
            dzd = ki * e_d if e_d > 0 else 0.0
        if binding == "brake":
            dzb = 0.0 if (raw < lo and e_b < 0) else ki * e_b
        elif conflict or not math.isfinite(v_b):
            dzb = 0.0
        else:
            dzb = ki * e_b if e_b < 0 else 0.0
        return t, dzd, dzb, sat

    def state_rates(self, flight, z, command, vehicle_rates):
        """Rates of omega, the actuator states, the integrators, impulse and saturation time."""
        du, _, dh, _ = vehicle_rates
        if type(z) is np.ndarray:  # Python floats (as in command)
            z = z.tolist()
        xa = z[self._ia]
        act = self.actuator
        omega = z[0]
        m_rim = act.rim_mass(xa)
        i_eff, k = self.effective_inertia(command.beta, m_rim)
        # rim propellant leaving: B ~ 1/(m_R + m_rim) (rotor_mass_ratio), so its burn rate
        # enters d ln B/dt like a density rise: + m_dot/(m_R + m_rim)
        mass_rate = act.mass_flow(xa) / (self.rotor.mass + m_rim) if m_rim else 0.0
        # eq (20) with the rim mass (omega_rate_rim, inlined to share i_eff and k)
        w_dot = (command.torque - self.rotor.inertia_flat * k * omega
                 * (flight.dlogrho_dh * dh + 2.0 * du / flight.u + mass_rate)) / i_eff
        t_act = act.torque(flight, omega, xa)
        dem, dzd, dzb, sat_pi = self.demand(flight, z, i_eff, k, command.torque - t_act,
                                            vehicle_rates, command.beta,
                                            1.0 + m_rim / self.rotor.mass, mass_rate)
        ra, sat_act = act.rates(flight, omega, xa, dem)
        # time at a limit: a loop asking beyond the actuator's saturation, or the
        # actuator's own rate limit (or the vanes' stream limit) binding a demand
        sat = sat_pi or (sat_act and dem != 0.0)
        return [w_dot] + list(ra) + [dzd, dzb, abs(t_act), 1.0 if sat else 0.0]

    def drive_output(self, system, t, x):
        """The drive loop's output v_d (N m) at (t, x) of ``system`` (None in program mode).

        The torque the coning loop asks for (PI term, feedforward and friction): the
        loop binds where v_d > 0, so v_d = 0 is its switching surface.
        """
        system.evaluate(t, x)
        return self._last_v_d if self.mode == "constraint" else None

    def angular_momentum(self, beta, omega, xa):
        """Rotor angular momentum H = (I J(beta) + m_rim R^2) omega (kg m^2/s)."""
        r = self.rotor
        return (r.coned_inertia(beta) + self.actuator.rim_mass(xa) * r.radius**2) * omega

    def describe(self):
        """One line naming the controller, its mode and its actuator."""
        what = ("coning <= %.1f deg (ref %.1f), margin >= %.2f" % (
            math.degrees(self.max_coning), math.degrees(self._beta_ref), self.min_margin)
                if self.mode == "constraint" else "constant-margin program tracking")
        return (f"spin control ({what}; {self.actuator.describe()}; crossover "
                f"{self.crossover:g} rad/s, " + ("friction eq 26)" if self.friction
                                                  else "no friction)"))


@dataclasses.dataclass(frozen=True)
class ClosedLoopResult:
    """A closed-loop entry run and its spin-control costs (SI).

    Attributes
    ----------
    entry : EntryResult
        The run (histories, peaks, termination).
    controller : SpinController
        The program flown.
    drive_torque : numpy.ndarray
        Actuator torque on the rotor at ``entry.t`` (N m).
    angular_momentum : numpy.ndarray
        Rotor angular momentum at ``entry.t`` (kg m^2/s).
    states : numpy.ndarray
        The controller's states at ``entry.t`` (rows; columns ``controller.state_names``).
    max_coning_deg : float
        Peak hub coning (deg).
    min_margin : float
        Least hub-stress margin of safety s_ult/s_b - 1 over the run (-).
    peak_drive_torque_N_m, peak_braking_torque_N_m : float
        Largest spin-up and spin-down actuator torques (N m, both >= 0).
    spin_impulse_N_m_s : float
        Integral of |T| dt of the actuator torque (N m s).
    propellant_kg : float
        Propellant burned (kg); 0 for motor and vanes.
    time_saturated_s : float
        Time the actuator was at a saturation or rate limit while demanded (s).
    holds : bool
        The run kept the limits (no limit event, coning at or below the limit).
    pulses : numpy.ndarray or None
        On/off rockets (``modulator.fly_pulsed``): one row per firing, on and off
        times (s) and direction (+1 spins up); None for throttled actuators.
    relay_hysteresis : float or None
        On/off rockets: the relay's threshold on the spin-rate error (rad/s).
    """

    entry: object
    controller: SpinController
    drive_torque: np.ndarray
    angular_momentum: np.ndarray
    states: np.ndarray
    max_coning_deg: float
    min_margin: float
    peak_drive_torque_N_m: float
    peak_braking_torque_N_m: float
    spin_impulse_N_m_s: float
    propellant_kg: float
    time_saturated_s: float
    holds: bool
    pulses: object = None
    relay_hysteresis: object = None

    def summary(self):
        """The issue's JSON keys (SI floats) and the actuator's mass by its rule."""
        act = self.controller.actuator
        return {"spin_control": act.name, "spin_control_mode": self.controller.mode,
                "actuator": act.describe(), act.authority_name: act.authority,
                "max_coning_deg": self.max_coning_deg, "min_margin": self.min_margin,
                "peak_drive_torque_N_m": self.peak_drive_torque_N_m,
                "peak_braking_torque_N_m": self.peak_braking_torque_N_m,
                "spin_impulse_N_m_s": self.spin_impulse_N_m_s,
                "propellant_kg": self.propellant_kg,
                "time_saturated_s": self.time_saturated_s,
                "actuator_mass_kg": act.system_mass(self.propellant_kg),
                "actuator_mass_rule": act.mass_rule(), "limits_kept": bool(self.holds),
                **self._pulse_summary()}

    def _pulse_summary(self):
        if self.pulses is None:
            return {}
        on = self.pulses[:, 1] - self.pulses[:, 0]
        act = self.controller.actuator
        return {"pulses": int(len(on)), "min_impulse_bit_N_s": act.min_impulse_bit,
                "min_on_time_s": act.min_on_time, "relay_hysteresis_rad_s": self.relay_hysteresis,
                "shortest_on_time_s": float(on.min()) if on.size else 0.0,
                "smallest_pulse_impulse_N_s": float(act.max_thrust * on.min()) if on.size
                else 0.0}


def check_actuator_allowed(case, kind):
    """Refuse a hub motor where the payload spins with the rotor (ValueError).

    A hub motor reacts on the payload; with ``[spin_control] payload_spins_with_rotor
    = true`` (the Mars probe, CR-247 Section XI) there is nothing to react on.
    """
    from rotornet_ctrl.actuators import ACTUATOR_KINDS

    if kind not in ACTUATOR_KINDS + ("none",):
        raise ValueError(f"spin_control = {kind!r} is not one of none, "
                         + ", ".join(ACTUATOR_KINDS))
    if kind == "hub-motor" and dict(case.spin_control).get("payload_spins_with_rotor"):
        raise ValueError(f"spin_control = 'hub-motor' is not available for case {case.name!r}: "
                         "its payload spins with the rotor (CR-247 Section XI), so a hub motor "
                         "has nothing to react on; use rim-rockets or vanes")


class _CaseReferences:
    """The open-loop runs of one case that closed-loop runs start from, each done once.

    Everything here is a pure function of the (frozen, hashable) case: the rotor
    model, the constant-margin run, the spin-decay starting spin rate (eq 20 held
    along the constant-margin run back to the entry, Section VI) and the program's
    spin rate at the entry.  :func:`_references` keeps one per case value.
    """

    def __init__(self, case):
        self.case = case
        self.rotor = RotorModel(case.rotor)

    @functools.cached_property
    def constant_margin(self):
        """The constant-margin run (EntryResult; internal: not handed out to callers)."""
        from rotornet_ctrl.entry import runner

        return runner.simulate(self.case, "constant-margin")

    @functools.cached_property
    def decay_start(self):
        """Spin-decay starting spin rate (rad/s), as ``entry.simulate`` finds it."""
        from rotornet_ctrl.entry import runner

        case = self.case
        if case.program.initial_spin_rate is not None:
            return float(case.program.initial_spin_rate)
        return runner.spin_decay_start(case, self.constant_margin, rotor=self.rotor,
                                       friction=case.program.friction)

    @functools.cached_property
    def program_start(self):
        """The constant-margin program's spin rate at the entry point (rad/s)."""
        from rotornet_ctrl.entry import runner

        system = runner.build_system(self.case, "constant-margin", self.rotor)
        e = self.case.entry
        fp = system.flight_point(0.0, [e.velocity, e.angle, e.altitude, 0.0])
        return system.program.command(fp, []).omega


@functools.lru_cache(maxsize=32)
def _references(case):
    """The :class:`_CaseReferences` of ``case``, keyed on the case's value.

    EntryCase is a frozen dataclass: equal fields, equal key; any field that differs
    (rotor, entry, rtol, ...) is another key, so a result is never reused for another
    case.  (Its atmosphere compares by identity: two loads of one file are two keys.)
    """
    return _CaseReferences(case)


def _uses_case_rotor(case, rotor):
    """Whether ``rotor`` is the rotor the case's references are computed with."""
    return rotor is None or rotor is _references(case).rotor


def initial_spin_rate(case, rotor=None):
    """The spin-decay run's starting spin rate (rad/s) (as ``entry.simulate`` finds it).

    The constant-margin spin rate at the maximum-temperature point, eq (20)
    integrated back along the constant-margin trajectory to the entry point
    (Section VI); the case's ``initial_spin_rate`` if it gives one.  Computed once
    per case (the two open-loop runs it needs are a pure function of the case);
    a ``rotor`` other than the case's own is integrated afresh.
    """
    from rotornet_ctrl.entry import runner

    if case.program.initial_spin_rate is not None:
        return case.program.initial_spin_rate
    if _uses_case_rotor(case, rotor):
        return _references(case).decay_start
    cm = runner.simulate(case, "constant-margin")
    return runner.spin_decay_start(case, cm, rotor=rotor, friction=case.program.friction)


def _program_start(case, rotor):
    from rotornet_ctrl.entry import runner

    if _uses_case_rotor(case, rotor):
        return _references(case).program_start
    system = runner.build_system(case, "constant-margin", rotor)
    e = case.entry
    fp = system.flight_point(0.0, [e.velocity, e.angle, e.altitude, 0.0])
    return system.program.command(fp, []).omega


def held_system(case, trajectory, program, rotor):
    """An ``EntrySystem`` whose flight follows a stored trajectory (held, as in Fig 19).

    The vehicle states are still integrated, but their rates are the stored
    trajectory's (a cubic spline of its u, theta, h and range): the coning changes
    C_D without changing the flight, as in the report's Section VI.  The recorded
    deceleration is the drag the closed-loop rotor would give on that flight.
    """
    from scipy.interpolate import CubicSpline

    from rotornet_ctrl.entry import runner

    base = runner.build_system(case, program, rotor)
    tr = trajectory
    keep = np.concatenate([[True], np.diff(tr.t) > 1e-9])
    spline = CubicSpline(tr.t[keep], np.vstack([tr.u[keep], tr.theta[keep], tr.h[keep],
                                                tr.range[keep]]), axis=1)
    dspline = spline.derivative()
    t_last = float(tr.t[-1])

    class _Held(_closed_loop_system_class()):
        def vehicle_rates(self, t, fp, a_drag, cmd):
            # the held trajectory's own rates (the report's Fig 19 comparison mode)
            return tuple(float(a) for a in dspline(min(t, t_last)))

    return _Held(base.vehicle, base.rotor, base.program, base.max_coning)


def _initial_x(case):
    e = case.entry
    return (e.velocity, e.angle, e.altitude, 0.0)


def _refuse_pulsed(actuator):
    """On/off rockets open their valves only under the relay: the throttled loop would fly
    them at zero thrust, so it refuses them (``ValueError``)."""
    from rotornet_ctrl.actuators.rim_rockets import PulsedRimRockets

    if isinstance(actuator, PulsedRimRockets):
        raise ValueError(f"actuator = {actuator.name!r}: on/off rockets are flown by "
                         "guidance.modulator.fly_pulsed (or run_case with min_impulse_bit), "
                         "not by the throttled loop")


def run_closed_loop(case, actuator, *, mode="constraint", omega0=None, rotor=None,
                    friction=None, progress=None, hold_trajectory=False,
                    controller_class=None, fly=None, **controller_options):
    """Fly ``case`` with spin control by ``actuator`` (coupled trajectory).

    Parameters
    ----------
    case : EntryCase
        The case.
    actuator : Actuator
        The actuator.
    mode : str
        ``"constraint"`` or ``"program"``.
    omega0 : float, optional
        Initial spin rate (rad/s); default that of the case's spin-decay run.
    rotor : RotorModel, optional
        Reuse a rotor model.
    friction : bool, optional
        Friction torque on (default the case's).
    progress : callable, optional
        As for ``entry.simulate``.
    hold_trajectory : bool
        Fly along the stored constant-margin trajectory (the report's held mode,
        :func:`held_system`) instead of the coupled one (default).
    controller_class : type, optional
        A :class:`SpinController` subclass to fly (the Monte Carlo runner's noisy
        spin-rate sensor); default SpinController.
    fly : callable, optional
        ``fly(case, controller, rotor, progress) -> (system, result, sol, kind, first)``:
        another vehicle model flies the controller (the 3-DOF lifting entry,
        ``guidance.glide.fly_case_with_spin_control``); ``first`` is the index of the
        controller's first state in ``sol(t)``.  Default: the planar runner (4).
    **controller_options
        ``coning_backoff`` (rad), ``min_margin`` (-), ``crossover`` (rad/s).

    Returns
    -------
    ClosedLoopResult
    """
    from rotornet_ctrl.entry import runner

    _refuse_pulsed(actuator)
    if fly is not None:
        if hold_trajectory:
            raise ValueError("hold_trajectory = True: not available with another vehicle "
                             "model flying the controller (fly=...)")
        ctl, rotor = _controller(case, actuator, mode, omega0, rotor, friction,
                                 controller_class, controller_options)
        system, res, sol, kind, first = fly(case, ctl, rotor, progress)
        return _closed_loop_result(case, system, None, sol, kind, None, res=res, first=first,
                                   ctl=ctl)
    system = closed_loop_system(case, actuator, mode=mode, omega0=omega0, rotor=rotor,
                                friction=friction, hold_trajectory=hold_trajectory,
                                controller_class=controller_class, **controller_options)
    modes = _DriveModes(system) if system.program.hold_drive_modes else None
    try:
        rows, sol, kind, reason = runner._integrate(case, system, progress, switching=modes)
    finally:
        if modes is not None:
            modes.close()
    return _closed_loop_result(case, system, rows, sol, kind, reason)


class _DriveModes:
    """The drive loop's switch-on as a located discrete event (``runner._integrate``'s hook).

    In constraint mode the drive loop binds where its output v_d > 0: at the switch-on
    the actuator's target (and the integrator's rate) has a kink, which DOP853 stepping
    across pays for with a cascade of rejected steps (~200 right-hand sides at the Fig 19
    motor's switch-on, steps down to 2e-4 s).  Here the idle mode is held until then:
    its law (no drive torque) is continued smoothly past v_d = 0, the runner locates the
    crossing on the dense output (brentq to round-off), and restarts the integration
    there with the law choosing at each evaluation again, as before (and the runner's
    stiff method stepping the driven lag).  The law is unchanged: up to the crossing
    the held mode is the one :meth:`SpinController.demand` chooses.  (The brake loop
    binding or in conflict overrides the held mode, as it overrides idling.)  As for
    the limit events, the guard is sampled at each step's end and every 0.5 s inside
    it: a touch of v_d above 0 and back within one such interval would not be seen.

    Measured and not kept: holding both modes through the loop's whole action (its
    switch-off located too).  The guard costs two evaluations of the rates per
    accepted step, and the stiff phase's LSODA takes some 200 short steps: about 800
    evaluations for a cascade of about 300 (motor), and for the vanes, whose lag is
    stepped by LSODA all along (1500 steps), 3300 for 80; so the modes are held only
    while DOP853 steps the idle loop (``hold_drive_modes``: actuators that rest).
    """

    def __init__(self, system):
        self.system = system
        self.ctl = system.program
        self.switched_on = None  # the located switch-on time (s)

    def start(self, t, x):
        """Hold the idle mode if the loop idles at (t, x); the guard of its switch-on."""
        ctl = self.ctl
        ctl._held = None
        v_d = ctl.drive_output(self.system, t, x)
        if v_d is None or v_d > 0.0:
            return None
        ctl._held = "idle"
        return self._guard, +1

    def _guard(self, t, x):
        # v_d on the dense output; a point outside the models' range (where the runner
        # ends the run with its own reason) counts as idle, so it cannot fake a switch-on
        try:
            return self.ctl.drive_output(self.system, t, x)
        except LeftModelRange:
            return -1.0

    def switch(self, t, x):
        """The drive loop switches on at (t, x): the law chooses again from here."""
        self.ctl._held = None
        self.switched_on = t
        return None

    def close(self):
        """After the run: the law chooses at each evaluation again."""
        self.ctl._held = None


def closed_loop_system(case, actuator, *, mode="constraint", omega0=None, rotor=None,
                       friction=None, hold_trajectory=False, controller_class=None,
                       **controller_options):
    """The ``EntrySystem`` that :func:`run_closed_loop` integrates (arguments as there).

    ``controller_class`` is the controller class (default :class:`SpinController`).
    """
    from rotornet_ctrl.entry import runner

    ctl, rotor = _controller(case, actuator, mode, omega0, rotor, friction, controller_class,
                             controller_options)
    if hold_trajectory:
        return held_system(case, _references(case).constant_margin, ctl, rotor)
    base = runner.build_system(case, ctl, rotor)
    return _closed_loop_system_class()(base.vehicle, base.rotor, base.program, base.max_coning)


def _controller(case, actuator, mode, omega0, rotor, friction, controller_class, options):
    """(controller, rotor) of a closed loop (arguments as :func:`run_closed_loop`'s)."""
    rotor = rotor or _references(case).rotor
    if omega0 is not None:
        w0 = float(omega0)
    elif mode == "program":  # start on the program: no initial transient to pay for
        w0 = _program_start(case, rotor)
    else:
        w0 = initial_spin_rate(case, rotor)
    fr = case.program.friction if friction is None else bool(friction)
    ctl = (controller_class or SpinController)(rotor, w0, actuator, case.max_coning, mode=mode,
                                               friction=fr, **options)
    return ctl, rotor


def _closed_loop_result(case, system, rows, sol, kind, reason, *, res=None, first=4,
                        ctl=None):
    """The :class:`ClosedLoopResult` of an integrated closed-loop system.

    ``rows``/``reason`` build the entry result of the planar runner; another vehicle
    model (``run_closed_loop(fly=...)``) gives its own ``res`` and the index ``first`` of
    the controller's first state in ``sol(t)`` and the controller ``ctl`` it flew.
    """
    from rotornet_ctrl.entry import runner

    ctl = system.program if ctl is None else ctl
    if res is None:
        res = runner._result(case, system, rows, sol, kind, reason)
    n = len(res.t)
    if sol is not None:
        xs = np.asarray(sol(res.t)).T.reshape(n, -1)  # one vectorised dense-output call
    else:
        xs = None
    actuator = ctl.actuator
    nz = len(ctl.state_names)
    if xs is None:
        zs = np.array([ctl.initial_state(None)], dtype=float).reshape(1, nz)
        xs = np.array([list(_initial_x(case)) + list(zs[0])]) if first == 4 else None
    else:
        zs = xs[:, first:first + nz]
    xa_idx = ctl._ia
    tq = np.empty(n)
    hh = np.empty(n)
    for i in range(n):
        fp = system.flight_point(res.t[i], xs[i] if xs is not None else None)
        tq[i] = actuator.torque(fp, zs[i, 0], zs[i, xa_idx])
        hh[i] = ctl.angular_momentum(res.beta_b[i], zs[i, 0], zs[i, xa_idx])
    z_end = zs[-1]
    max_c = math.degrees(res.max_coning.value)
    min_margin = float(np.min(res.margin))
    if sol is not None:  # the planar system's and another vehicle model's alike
        min_margin = _refined_min_margin(system, res, sol, min_margin)
    holds = bool(kind not in FAILED_KINDS)
    holds = holds and res.max_coning.value <= case.max_coning * (1 + 1e-9)
    return ClosedLoopResult(
        res, ctl, tq, hh, zs, max_c, min_margin,
        float(max(tq.max(), 0.0)) + 0.0, float(max(-tq.min(), 0.0)) + 0.0,
        float(z_end[ctl._iz + 2]),
        float(actuator.propellant_used(z_end[xa_idx])), float(z_end[ctl._iz + 3]), holds)


def _refined_min_margin(system, res, sol, least):
    """The least hub-stress margin (-), refined on the dense output between the rows.

    The rows fall where the steps do; the margin's minimum can be a narrow dip between
    two of them (a kink at an atmosphere layer boundary, where the feedforward jumps
    and the rockets' thrust follows within its lag).  As the runner refines its peaks
    (``runner._peak``), the minimum is searched on the dense output between the
    neighbouring rows (bounded Brent, 1e-6 s), so it does not depend on where the
    steps fell.
    """
    from scipy.optimize import minimize_scalar

    i = int(np.argmin(res.margin))
    if not 0 < i < len(res.t) - 1:
        return least
    try:
        opt = minimize_scalar(lambda tt: system.record(tt, sol(tt))["margin"],
                              bounds=(float(res.t[i - 1]), float(res.t[i + 1])),
                              method="bounded", options={"xatol": 1e-6})
    except LeftModelRange:
        return least
    return min(least, float(opt.fun))


def least_authority(case, actuator, *, rel_tol=0.02, mode="constraint", omega0=None,
                    max_doublings=12, hold_trajectory=False, **controller_options):
    """Least actuator authority (bisection with the simulator) that keeps the limits.

    Parameters
    ----------
    case : EntryCase
        The case.
    actuator : Actuator
        Template actuator; its ``authority`` is the first guess (> 0) and the other
        parameters are kept.
    rel_tol : float
        Relative width of the final bracket (-), in (0, 0.5).
    mode, omega0, hold_trajectory, **controller_options
        As for :func:`run_closed_loop`.

    Returns
    -------
    tuple of (float, ClosedLoopResult)
        The least authority found (the bracket's upper end: it holds; SI units of
        ``actuator.authority_name``) and its run.  0 if the rotor holds without torque.

    Raises
    ------
    ComputationError
        If no authority up to 2**max_doublings times the guess holds.
    """
    if not 0.0 < rel_tol < 0.5:
        raise ValueError(f"rel_tol = {rel_tol!r} must be in (0, 0.5)")
    _refuse_pulsed(actuator)
    rotor = _references(case).rotor
    w0 = omega0
    if w0 is None:
        w0 = _program_start(case, rotor) if mode == "program" else initial_spin_rate(case, rotor)

    def run(a):
        return run_closed_loop(case, actuator.with_authority(a), mode=mode, omega0=w0,
                               rotor=rotor, hold_trajectory=hold_trajectory,
                               **controller_options)
    r0 = run(0.0)
    if r0.holds:
        return 0.0, r0
    hi = actuator.authority if actuator.authority > 0 else 1.0
    lo = 0.0
    r_hi = run(hi)
    k = 0
    while not r_hi.holds:
        lo, hi = hi, 2.0 * hi
        k += 1
        if k > max_doublings:
            raise ComputationError(f"{actuator.name}: no {actuator.authority_name} up to "
                                   f"{hi:.4g} {actuator.authority_unit} keeps the limits")
        r_hi = run(hi)
    while hi - lo > rel_tol * hi:
        mid = 0.5 * (lo + hi)
        r = run(mid)
        if r.holds:
            hi, r_hi = mid, r
        else:
            lo = mid
    return hi, r_hi


# -- linearisation -----------------------------------------------------------------
class _TorqueInput(pg.SpinDecay):
    """Spin decay with the drive torque an external input (for the plant's nlsys form)."""

    name = "spin-torque-input"

    def __init__(self, rotor, friction=True):
        super().__init__(rotor, 1.0, friction=friction)
        self.drive = 0.0

    def drive_torque(self, flight, z):
        """The external drive torque (N m)."""
        return self.drive


#: State scales of the plant's nlsys form (m/s, rad, m, m, rad/s): python-control's
#: linearize steps every state by one absolute eps (1e-6); on h ~ 1e5 m that is a
#: relative step of 1e-11 and the difference is lost in round-off, so the nlsys works
#: in x / scale and :func:`linearize_spin_plant` scales back.
PLANT_SCALE = (1e3, 0.1, 1e4, 1e5, 10.0)


def spin_plant_nlsys(case, rotor=None, friction=None):
    """The simulator's right-hand side as a python-control ``nlsys``: drive torque -> omega.

    States u, theta, h, s, omega of the entry simulator (spin decay), each divided by
    :data:`PLANT_SCALE`; input the drive torque (N m); outputs omega (rad/s) and
    beta_b (rad).  The update function is ``EntrySystem.rhs`` itself, so
    ``control.linearize`` linearises the simulator.

    Returns
    -------
    tuple of (control.NonlinearIOSystem, EntrySystem)
    """
    import control

    from rotornet_ctrl.entry import runner

    rotor = rotor or RotorModel(case.rotor)
    prog = _TorqueInput(rotor, case.program.friction if friction is None else friction)
    system = runner.build_system(case, prog, rotor)
    scale = np.array(PLANT_SCALE)

    def upd(t, xs, u, params):
        prog.drive = float(u[0])
        return system.rhs(t, np.asarray(xs, dtype=float) * scale) / scale

    def out(t, xs, u, params):
        prog.drive = float(u[0])
        x = np.asarray(xs, dtype=float) * scale
        fp = system.flight_point(t, x)
        return np.array([x[4], prog.command(fp, x[4:]).beta])

    sys_ = control.nlsys(upd, out, states=["u", "theta", "h", "s", "omega"],
                         inputs=["drive_torque"], outputs=["omega", "beta_b"], name="spin-plant")
    return sys_, system


def linearize_spin_plant(case, x0, plant=None):
    """``control.linearize`` of the spin plant at state ``x0`` (SI), returned in SI.

    Parameters
    ----------
    case : EntryCase
        The case.
    x0 : array_like
        [u (m/s), theta (rad), h (m), s (m), omega (rad/s)].
    plant : tuple, optional
        A :func:`spin_plant_nlsys` result to reuse.

    Returns
    -------
    control.StateSpace
        A (1/s), B (per N m), C, D with the SI states, input drive torque, outputs
        omega and beta_b.
    """
    import control

    nl, _ = plant or spin_plant_nlsys(case)
    scale = np.array(PLANT_SCALE)
    lin = control.linearize(nl, np.asarray(x0, dtype=float) / scale, [0.0])
    s_, si = np.diag(scale), np.diag(1.0 / scale)
    return control.ss(s_ @ lin.A @ si, s_ @ lin.B, lin.C @ si, lin.D,
                      states=["u", "theta", "h", "s", "omega"], inputs=["drive_torque"],
                      outputs=["omega", "beta_b"], name="spin-plant-lin")


@dataclasses.dataclass(frozen=True)
class DesignPoint:
    """Loop design at one point of the entry (SI).

    Attributes
    ----------
    t, u, h : float
        Time (s), speed (m/s), altitude (m) of the point.
    a, b : float
        Linearised d(omega')/d(omega) (1/s) and d(omega')/dT (1/(kg m^2)) (control.linearize).
    kp, ki : float
        PI gains (N m s/rad, N m/rad).
    gain_margin_db, phase_margin_deg, crossover : float
        Margins of the loop with the actuator lag and the crossover found (rad/s).
    design_crossover : float
        The scheduled crossover the gains were designed for (rad/s).
    """

    t: float
    u: float
    h: float
    a: float
    b: float
    kp: float
    ki: float
    gain_margin_db: float
    phase_margin_deg: float
    crossover: float
    design_crossover: float


def design_points(case, trajectory, lag, crossover=1.0, n=8, rotor=None):
    """Linearise the spin plant along ``trajectory`` and design the PI loop there.

    Parameters
    ----------
    case : EntryCase
        The case.
    trajectory : EntryResult
        A run giving the operating points (its u, theta, h, range, omega).
    lag : float
        Actuator lag (s).
    crossover : float
        Base crossover (rad/s), scheduled as in the controller (:func:`scheduled_crossover`).
    n : int
        Number of points (evenly spaced in time over the run).

    Returns
    -------
    list of DesignPoint
    """
    import control

    plant = spin_plant_nlsys(case, rotor)
    out = []
    tr = trajectory
    # d ln(rho)/dt along the run, for the crossover schedule
    keep = np.concatenate([[True], np.diff(tr.t) > 1e-9])
    ell_hist = np.interp(tr.t, tr.t[keep], np.gradient(np.log(tr.rho[keep]), tr.t[keep]))
    for t in np.linspace(tr.t[0], tr.t[-1], n + 2)[1:-1]:
        x0 = [float(np.interp(t, tr.t, a)) for a in (tr.u, tr.theta, tr.h, tr.range, tr.omega)]
        lin = linearize_spin_plant(case, x0, plant)
        a, b = float(lin.A[4, 4]), float(lin.B[4, 0])
        if not b > 0:
            raise ComputationError(f"spin plant at t = {t:.2f} s has d(omega')/dT = {b:.4g}")
        ell = float(np.interp(t, tr.t, ell_hist))
        wc = scheduled_crossover(crossover, ell, lag)
        kp, ki = pi_gains(b, a, lag, wc)
        p = control.tf([b], [1.0, -a]) * control.tf([1.0], [lag, 1.0])
        c = control.tf([kp, ki], [1.0, 0.0])
        gm, pm, _, wcp = control.margin(c * p)[:4]
        out.append(DesignPoint(float(t), x0[0], x0[2], a, b, kp, ki,
                               20 * math.log10(gm) if np.isfinite(gm) else math.inf,
                               float(pm), float(wcp), wc))
    return out


@dataclasses.dataclass(frozen=True)
class ProgramTorque:
    """The torque that flies the exact constant-margin omega program (SI).

    Attributes
    ----------
    t : numpy.ndarray
        Time (s), the constant-margin run's.
    torque : numpy.ndarray
        Drive torque T = dH/dt - T_F (N m): what an actuator must add to friction.
    angular_momentum : numpy.ndarray
        H = I_c(beta_b) omega along the program (kg m^2/s).
    friction_torque : numpy.ndarray
        T_F of eq (26) along the program (N m).
    peak_drive_torque_N_m, peak_braking_torque_N_m, spin_impulse_N_m_s : float
        Largest spin-up and spin-down torques (>= 0) and the integral of |T| dt.
    """

    t: np.ndarray
    torque: np.ndarray
    angular_momentum: np.ndarray
    friction_torque: np.ndarray
    peak_drive_torque_N_m: float
    peak_braking_torque_N_m: float
    spin_impulse_N_m_s: float

    def propellant(self, radius, isp):
        """Propellant (kg) for rim rockets at ``radius`` (m), ``isp`` (s): impulse/(R Isp g0)."""
        from rotornet_ctrl.actuators import RimRockets

        return RimRockets.impulse_to_propellant(self.spin_impulse_N_m_s, radius, isp)


def constant_margin_torque(case, trajectory=None, rotor=None, friction=None):
    """The exact constant-margin program's torque history and cost (Section VI).

    Along the constant-margin run, H = I J(beta_b) omega (eqs 20-22) is a known
    function of time; the torque that flies it is dH/dt minus the friction torque
    of eq (26).  dH/dt is the derivative of a cubic spline through H at the run's
    recorded points (<= 0.5 s apart) - a second path to what the closed loop in
    ``mode = "program"`` spends.

    Parameters
    ----------
    case : EntryCase
        The case.
    trajectory : EntryResult, optional
        The constant-margin run (default: flown here).
    rotor : RotorModel, optional
    friction : bool, optional
        Default the case's.

    Returns
    -------
    ProgramTorque
    """
    from scipy.interpolate import CubicSpline

    from rotornet_ctrl.entry import runner

    rotor = rotor or RotorModel(case.rotor)
    tr = trajectory if trajectory is not None else runner.simulate(case, "constant-margin")
    fr = case.program.friction if friction is None else bool(friction)
    keep = np.concatenate([[True], np.diff(tr.t) > 1e-9])
    t = tr.t[keep]
    j = np.array([rotor.inertia_ratio.value(float(b)) for b in tr.beta_b[keep]])
    h = rotor.inertia_flat * j * tr.omega[keep]
    dh = CubicSpline(t, h).derivative()(t)
    prog = pg.SpinDecay(rotor, 1.0, friction=fr)
    tf = np.array([prog.torque(pg.FlightPoint(t[i], tr.u[keep][i], 0.0, tr.h[keep][i], 0.0,
                                              tr.rho[keep][i], 0.0, tr.temperature[keep][i],
                                              0.0, 0.0), tr.omega[keep][i])
                   for i in range(t.size)])
    tq = dh - tf
    imp = float(np.sum(0.5 * (np.abs(tq[1:]) + np.abs(tq[:-1])) * np.diff(t)))
    return ProgramTorque(t, tq, h, tf, float(max(tq.max(), 0.0)), float(max(-tq.min(), 0.0)),
                         imp)
