"""Three-degree-of-freedom lifting entry over a spherical, non-rotating planet.

States (SI): speed u, flight-path angle theta below the local horizontal
(positive descending, as in :mod:`rotornet_ctrl.entry.dynamics`), altitude h,
downrange s = r_p lambda, heading psi (from the entry plane toward the left,
rad), crossrange angle chi (latitude from the entry great circle, rad), the
specific drag work w (J/kg), the signed angle of attack alpha in the vertical
plane of the lift (rad), then the rotor program's states and the guidance's.
Controls: lift magnitude (through alpha and the aerodynamic table, or a constant
L/D) and its direction, the bank angle sigma (0: lift up).  Equations (Vinh,
Busemann and Culp, *Hypersonic and Planetary Entry Flight Mechanics*, 1980,
eqs 2.24 without rotation; lambda, chi longitude and latitude about the entry
great circle)::

    du/dt     = g sin(theta) - D/m
    dtheta/dt = cos(theta) (g/u - u/r) - (L/m) cos(sigma) / u
    dh/dt     = -u sin(theta)
    ds/dt     = r_p u cos(theta) cos(psi) / (r cos(chi))
    dpsi/dt   = (L/m) sin(sigma) / (u cos(theta)) - (u/r) cos(theta) cos(psi) tan(chi)
    dchi/dt   = u cos(theta) sin(psi) / r
    dw/dt     = (D/m) u

With sigma = 0 and psi = chi = 0 these are the planar equations
(:func:`rotornet_ctrl.entry.dynamics._rates`, used here for them), so the planar
simulator is the zero-lift (and any in-plane lift) special case.  Energy: lift
does no work, so u^2/2 - g_0 r_p^2 / r + w is constant (a test).  Downrange and
crossrange are r_p lambda and r_p chi.

Aerodynamics: with an :class:`~rotornet_ctrl.aero.table.AeroTable` the drag
coefficient and L/D are the coned net's at (beta_b, |alpha|) and the lift's
sign follows alpha's; without one the rotor program's C_D and L/D are used
(alpha then plays no part).  The net's coning and spin come from the rotor
program's axial relations (eq 5, eq 18): at incidence the axial force is
C_A(beta_b, alpha), a few percent below the axial-flow C_D at the incidences
flown (0.93 at 15 deg on the flat disk, cos^2); the hub-stress balance is not
re-solved for it (stated approximation).

Attitude: alpha follows its command through a first-order response with time
constant tau (the precession mode's decay time from the 8-DOF model,
:func:`rotornet_ctrl.aero.trim.attitude_time_constant`) and a rate limit, smooth:
dalpha/dt = rate tanh((alpha_cmd - alpha)/(tau rate)).  tau is
``attitude_time_constant``, or, with ``attitude_mass_flux`` (the rho u at which
that value was computed), scheduled as ``tau = attitude_time_constant *
attitude_mass_flux / (rho u)``: the precession decay is aerodynamic damping, and
along the glide cases it follows 1/(rho u) within 6 % of the 8-DOF model from 1.3 s
to 2052 s, whatever the spin rate (a test; ``guidance.glide.attitude_reference``).  The trim is
quasi-steady: the moment about the cg vanishes at the commanded alpha (the cg
offset it needs is recorded), valid while tau is short against the trajectory's
own time scales (stated by the guidance).

Integration and events are the planar runner's (:mod:`rotornet_ctrl.entry.runner`):
this module builds a system with the same interface and hands it over, with one
tolerance of its own: the incidence's absolute tolerance is rtol x
:data:`ALPHA_TOLERANCE_SCALE` (1 rad) instead of the runner's 1e-10 for a program
state (``_Composite.tolerances``; checked against rtol 1e-11 runs in the tests).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl.entry import programs as pg
from rotornet_ctrl.entry import runner as rn
from rotornet_ctrl.entry.dynamics import VehicleParams, _rates
from rotornet_ctrl.entry.rotor import RotorModel

__all__ = ["LiftingSystem", "LiftingResult", "simulate_lifting", "fly_system", "LIFT_STATES",
           "ROTOR_STATE_INDEX"]

#: Vehicle states beyond the planar four, in order.
LIFT_STATES = ("psi", "chi", "drag_work", "alpha")

#: Size (rad) of the incidence for its absolute integration tolerance (rtol times it):
#: 1 rad, the incidence over which the net's L/D changes by about 1 (d(L/D)/d(alpha) is
#: 0.92-0.99 /rad from 2 to 20 deg at cr247-table1-lift's 23.7 deg coning, 1.0 on the flat
#: disk), so alpha's error moves L/D by at most about rtol.  Against runs at rtol 1e-11
#: the guided and cg-offset peaks stay within 3.2e-7 relative at the cases' rtol 1e-8
#: (tests/test_lifting.py::test_incidence_tolerance_against_a_tight_run).
ALPHA_TOLERANCE_SCALE = 1.0

_NO_STATES = np.empty(0)  # a program's (or guidance's) states when it has none
_NO_STATES.flags.writeable = False


class _Composite(pg.Program):
    """What the runner sees as 'the program': extra vehicle states + rotor + guidance."""

    #: the runner applies :meth:`tolerances` only to a program that says so
    per_state_tolerances = True

    def __init__(self, system):
        super().__init__(system.rotor_program.rotor)
        self.system = system
        self.name = system.rotor_program.name

    def initial_state(self, flight):
        s = self.system
        g = s.guidance
        a0 = s.alpha0 if g is None else g.initial_alpha(flight, s)
        return ([s.heading0, 0.0, 0.0, a0] + list(s.rotor_program.initial_state(flight))
                + ([] if g is None else list(g.initial_state(flight))))

    def tolerances(self, rtol, atol):
        """Per-state integration tolerances (the runner's hook): (rtol, atol array).

        The incidence alpha (index 7) gets rtol times :data:`ALPHA_TOLERANCE_SCALE`
        instead of the runner's 1e-10 rad for a program state: with 1e-10 rad every
        lift reversal (alpha through 0) asks the integrator for a hundred times its
        relative accuracy there.  The other states keep the runner's.
        """
        atol = np.array(atol, dtype=float)
        atol[7] = rtol * ALPHA_TOLERANCE_SCALE
        return rtol, atol

    def describe(self):
        s = self.system
        text = s.rotor_program.describe()
        if s.guidance is not None:
            text += "; " + s.guidance.describe()
        elif s.aero is not None:
            text += f"; constant incidence {math.degrees(s.alpha0):.4g} deg, bank " \
                    f"{math.degrees(s.bank):.4g} deg"
        elif s.bank:
            text += f"; bank {math.degrees(s.bank):.4g} deg"
        return text


class LiftingSystem(rn.EntrySystem):
    """A case's vehicle and rotor with lift: the 3-DOF system (module docstring).

    Parameters
    ----------
    case : EntryCase
        The case.
    rotor_program : Program or str, optional
        Rotor program (default the case's).
    aero : AeroTable, optional
        Aerodynamic table; None: the rotor program's C_D and L/D.
    guidance : object, optional
        A guidance law (``rotornet_ctrl.guidance.glide.EquilibriumGlide``); None:
        constant incidence ``alpha0`` and bank ``bank``.
    alpha0 : float, optional
        Constant (or initial) signed angle of attack (rad).
    bank : float, optional
        Constant bank angle (rad) when there is no guidance.
    heading0 : float, optional
        Initial heading (rad).
    attitude_time_constant : float, optional
        tau of the first-order attitude response (s), > 0.
    alpha_rate_limit : float, optional
        Largest |dalpha/dt| (rad/s), > 0.
    attitude_mass_flux : float, optional
        rho u (kg/(m^2 s)) at which ``attitude_time_constant`` holds; given, tau is
        scheduled as 1/(rho u) (module docstring); None: tau constant.
    rotor : RotorModel, optional
        Reuse a rotor model of the case (default: built from ``case.rotor``; building
        one costs about 30 ms, a third of a ballistic entry).
    track_drag_work : bool, optional
        Integrate the specific drag work w as a state (for the energy budget).  Off
        by default: its error estimate would set the step size (1.6x the steps), and
        w then stays 0.
    """

    def __init__(self, case, rotor_program=None, *, aero=None, guidance=None, alpha0=0.0,
                 bank=0.0, heading0=0.0, attitude_time_constant=5.0,
                 alpha_rate_limit=math.radians(2.0), attitude_mass_flux=None, rotor=None,
                 track_drag_work=False):
        rotor = rotor or RotorModel(case.rotor)
        if not isinstance(rotor_program, pg.Program):
            rotor_program = rn.make_program(case, rotor, rotor_program)
        self.rotor_program = rotor_program
        self.aero = aero
        self.guidance = guidance
        self.alpha0 = v.check_finite("alpha0", alpha0, "rad")
        if aero is not None and abs(self.alpha0) > aero.alpha_max:
            raise ValueError(f"alpha0 = {math.degrees(alpha0):.6g} deg is outside the "
                             f"aerodynamic table's +-{math.degrees(aero.alpha_max):.4g} deg")
        self.bank = v.check_finite("bank", bank, "rad")
        self.heading0 = v.check_finite("heading0", heading0, "rad")
        self.tau = v.check_positive("attitude_time_constant", attitude_time_constant, "s")
        self.alpha_rate = v.check_positive("alpha_rate_limit", alpha_rate_limit, "rad/s")
        self.mass_flux = None if attitude_mass_flux is None else v.check_positive(
            "attitude_mass_flux", attitude_mass_flux, "kg/(m^2 s)")
        self._n_rotor = len(rotor_program.state_names)
        self.track_drag_work = bool(track_drag_work)
        self._propellant = None  # whether the program's commands carry propellant_used
        self._slice = None  # the aerodynamic table's slice at the last coning flown
        self._alpha_max = math.inf if aero is None else aero.alpha_max
        self._mass_ratio = getattr(rotor_program, "rotor_mass_ratio", None)
        vehicle = VehicleParams(case.mass, case.area, case.planet, case.atmosphere,
                                case.gravity, case.curvature)
        super().__init__(vehicle, rotor, _Composite(self), case.max_coning)

    def attitude_tau(self, fp):
        """Attitude time constant (s) at a flight point (constant or scheduled on rho u)."""
        if self.mass_flux is None:
            return self.tau
        flux = fp.rho * fp.u
        return self.tau * self.mass_flux / flux if flux > 0.0 else math.inf

    # -- aerodynamics ----------------------------------------------------------
    def aero_at(self, cmd, alpha):
        """Return (C_D, signed L/D) for the rotor command and signed incidence alpha (rad)."""
        if self.aero is None:
            return cmd.drag_coefficient, cmd.lift_to_drag
        a = abs(alpha)
        if a > self._alpha_max:
            raise rn.LeftModelRange(f"angle of attack {math.degrees(a):.4g} deg left the "
                                    "aerodynamic table")
        b = cmd.beta
        sl = self._slice
        if sl is None or sl.beta_hub != b:  # the slice of this coning (often constant)
            if not 0.0 <= b <= self.aero.beta_max:
                raise rn.LeftModelRange(f"hub coning {math.degrees(b):.4g} deg left the "
                                        "aerodynamic table")
            sl = self._slice = self.aero.at_coning(b)
        cd, ld = sl.drag_and_lift_to_drag(a)
        return cd, math.copysign(ld, alpha) if alpha != 0.0 else 0.0

    # -- the closed system -----------------------------------------------------
    def _point(self, t, x, rates=True):
        """Evaluate the system at (t, x): the one computation behind rhs, record, evaluate.

        Returns ``(fp, cmd, a_drag, rates, cd, ld, bank, alpha_cmd, phase)`` at (t, x):
        flight point, command, D/m (m/s^2), the state rates (list; None with
        ``rates=False``, which a history row does not need), C_D, signed L/D, bank
        (rad), incidence command (rad) and guidance phase.
        """
        nr = self._n_rotor
        ng = len(x) - 8 - nr  # the guidance's states, last
        if type(x) is np.ndarray:
            # the programs' own states as given (array slices for them); the vehicle's
            # as Python floats (scalar math on numpy scalars is slower)
            z_r = x[8:8 + nr] if nr else _NO_STATES
            z_g = x[8 + nr:] if ng else _NO_STATES
            xl = x[:8].tolist() if nr or ng else x.tolist()
        else:
            z_r, z_g, xl = x[8:8 + nr], x[8 + nr:], x
        fp = self.flight_point(t, xl)
        alpha = xl[7]
        cmd = self.rotor_program.command(fp, z_r)
        cd, ld = self.aero_at(cmd, alpha)
        # a spin controller's rim propellant leaves the vehicle: D/m(t) with m(t) the
        # case's mass less the propellant burned (as the planar closed loop flies it)
        if self._propellant is None:  # one program, one command type: asked once
            self._propellant = hasattr(cmd, "propellant_used")
        vehicle = self.vehicle
        m = vehicle.mass - (cmd.propellant_used if self._propellant else 0.0)
        a_drag = 0.5 * fp.rho * fp.u * fp.u * vehicle.area * cd / m
        if self.guidance is None:
            bank, alpha_cmd, g_rates, phase = self.bank, alpha, (), ""
        else:
            bank, alpha_cmd, g_rates, phase = self.guidance.control(fp, z_g, cmd, cd, ld,
                                                                    a_drag, alpha, self)
        if not rates:
            return fp, cmd, a_drag, None, cd, ld, bank, alpha_cmd, phase
        cs = 1.0 if bank == 0.0 else math.cos(bank)
        du, dth, dh, ds_planar = _rates(vehicle, fp.u, fp.theta, fp.h, a_drag, ld * cs)
        psi, chi = xl[4], xl[5]
        if psi == 0.0 and chi == 0.0:
            ds, dchi, dpsi = ds_planar, 0.0, 0.0
        else:
            ct = math.cos(fp.theta)
            r = vehicle.planet.radius + fp.h
            ds = ds_planar * math.cos(psi) / math.cos(chi)
            dchi = fp.u * ct * math.sin(psi) / r
            dpsi = -(fp.u / r) * ct * math.cos(psi) * math.tan(chi)
        if bank != 0.0:
            dpsi += ld * math.sin(bank) * a_drag / (fp.u * math.cos(fp.theta))
        if alpha_cmd == alpha:
            dalpha = 0.0
        else:
            # first-order response with a smooth rate limit: tau for small errors,
            # the rate limit for large ones (tanh: no kink for the step-size control)
            r = self.alpha_rate
            dalpha = r * math.tanh((alpha_cmd - alpha) / (self.attitude_tau(fp) * r))
        dw = a_drag * fp.u if self.track_drag_work else 0.0
        out = [du, dth, dh, ds, dpsi, dchi, dw, dalpha]
        if nr:
            out += self.rotor_program.state_rates(fp, z_r, cmd, (du, dth, dh, ds))
        if ng:
            out += g_rates
        return fp, cmd, a_drag, out, cd, ld, bank, alpha_cmd, phase

    def evaluate(self, t, x):
        """Flight point, command, drag acceleration, state rates and extras at (t, x)."""
        fp, cmd, a_drag, rates, cd, ld, bank, alpha_cmd, phase = self._point(t, x)
        cs = 1.0 if bank == 0.0 else math.cos(bank)
        extra = {"lift_to_drag": ld * cs, "lift_to_drag_total": ld, "bank": bank,
                 "alpha_cmd": alpha_cmd, "phase": phase, "drag_coefficient": cd}
        return fp, cmd, a_drag, rates, extra

    def rhs(self, t, x):
        """dx/dt of the closed system."""
        # (no memo of the evaluations for the history rows: the step's end point is
        # evaluated as its last stage and recorded next, but storing every stage cost
        # more than the 60 rows of a guided entry it saved; measured)
        return np.array(self._point(t, x)[3])

    def record(self, t, x):
        """History row (SI floats) at (t, x): the planar row plus the lifting columns."""
        fp, cmd, a_drag, _, cd, ld, bank, alpha_cmd, phase = self._point(t, x, rates=False)
        s_b = self.rotor.hub_stress(cmd.omega, cmd.beta) if cmd.omega > 0 else 0.0
        ratio_of = self._mass_ratio
        if ratio_of is not None and s_b > 0:
            # rim propellant counted in the rotor's mass (guidance.spin.SpinController)
            z_r = np.asarray(x[8:8 + self._n_rotor])
            s_b *= ratio_of(z_r[self.rotor_program._ia])
        margin = fp.ultimate_strength / s_b - 1.0 if s_b > 0 else math.inf
        rp = self.vehicle.planet.radius
        psi, chi, work, alpha = (x[4:8].tolist() if type(x) is np.ndarray
                                 else [float(e) for e in x[4:8]])
        return {"t": t, "h": fp.h, "u": fp.u, "theta": fp.theta, "range": fp.s,
                "deceleration": a_drag, "q": 0.5 * fp.rho * fp.u**2,
                "temperature": fp.temperature, "omega": cmd.omega, "beta_b": cmd.beta,
                "drag_coefficient": cd, "hub_stress": s_b,
                "margin": margin, "ultimate_strength": fp.ultimate_strength,
                "rho": fp.rho, "torque": cmd.torque,
                "psi": psi, "crossrange": rp * chi, "drag_work": work,
                "alpha": alpha, "alpha_cmd": alpha_cmd,
                "lift_to_drag": ld if bank == 0.0 else ld * math.cos(bank), "bank": bank,
                "phase": phase}


@dataclasses.dataclass(frozen=True)
class LiftingResult:
    """A lifting entry: the planar result plus the lifting histories (SI).

    Attributes
    ----------
    entry : EntryResult
        Histories and peaks of the planar quantities (the runner's result).
    psi : numpy.ndarray
        Heading (rad).
    crossrange : numpy.ndarray
        Crossrange r_p chi (m).
    drag_work : numpy.ndarray or None
        Specific drag work (J/kg), when tracked (``track_drag_work``).
    alpha, alpha_cmd : numpy.ndarray
        Signed angle of attack and its command (rad).
    lift_to_drag : numpy.ndarray
        Vertical L/D (L/D cos sigma) (-).
    bank : numpy.ndarray
        Bank angle (rad).
    phase : tuple of str
        Guidance phase at each sample ("" without guidance).
    """

    entry: object
    psi: np.ndarray
    crossrange: np.ndarray
    drag_work: np.ndarray
    alpha: np.ndarray
    alpha_cmd: np.ndarray
    lift_to_drag: np.ndarray
    bank: np.ndarray
    phase: tuple


def simulate_lifting(case, rotor_program=None, *, progress=None, **system_options):
    """Fly a case in 3-DOF with lift (module docstring).

    Parameters
    ----------
    case : EntryCase
        The case.
    rotor_program : Program or str, optional
        Rotor program (default the case's program).
    progress : callable, optional
        Called with the fraction of speed lost (0-1).
    **system_options
        :class:`LiftingSystem` options (``aero``, ``guidance``, ``alpha0``, ``bank``,
        ``heading0``, ``attitude_time_constant``, ``alpha_rate_limit``,
        ``attitude_mass_flux``, ``rotor``, ``track_drag_work``).

    Returns
    -------
    LiftingResult
    """
    system = LiftingSystem(case, rotor_program, **system_options)
    return fly_system(case, system, progress)[0]


#: Index of the rotor program's first state in the lifting state vector.
ROTOR_STATE_INDEX = 4 + len(LIFT_STATES)


def fly_system(case, system, progress=None):
    """Integrate a :class:`LiftingSystem`; return (LiftingResult, sol, termination kind).

    ``sol`` is the dense solution x(t) (None if the run ended at t = 0); the rotor
    program's states start at :data:`ROTOR_STATE_INDEX` in it (the spin controller's
    costs are read from there, ``guidance.spin.run_closed_loop(fly=...)``).
    """
    rows, sol, kind, reason = rn._integrate(case, system, progress)
    res = rn._result(case, system, rows, sol, kind, reason)

    def col(k):
        return np.array([r[k] for r in rows], dtype=float)

    work = col("drag_work") if system.track_drag_work else None
    return LiftingResult(res, col("psi"), col("crossrange"), work, col("alpha"),
                         col("alpha_cmd"), col("lift_to_drag"), col("bank"),
                         tuple(r["phase"] for r in rows)), sol, kind
