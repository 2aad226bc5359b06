"""Base class of the spin-torque actuators: saturation, rate limit and lag in one place."""

import abc
import math

from rotornet_ctrl import _validate as v

__all__ = ["Actuator", "lagged_rate", "REST_FRACTION"]


#: An actuator asked for nothing (target exactly 0) whose output has decayed below this
#: part of its authority is at rest: its drive is off and the output stays where it is
#: (:func:`lagged_rate`).  1e-9 of the authority: a hub motor of 1100 N m rests below
#: 1.1e-6 N m, whose spin-rate effect over a whole entry (~1e-6 rad/s) is below the
#: integration tolerance.  Why: the lag's own eigenvalue -1/lag keeps an explicit
#: integrator's steps below ~3/|lambda| (0.3-0.6 s) for as long as a decaying output is
#: integrated, though the output no longer matters; at rest the state is constant.
REST_FRACTION = 1e-9


def lagged_rate(target, value, lag, rate_limit, rest=0.0):
    """Rate of a first-order lag toward ``target`` with a rate limit.

    d(value)/dt = clip((target - value)/lag, -rate_limit, rate_limit); ``lag`` in s,
    ``rate_limit`` in the value's unit per s (``inf`` for none).  With ``target == 0``
    and ``|value| <= rest`` (the value's unit, >= 0) the actuator is at rest: rate 0
    (:data:`REST_FRACTION`).

    Returns
    -------
    tuple of (float, bool)
        The rate and whether the rate limit is active.
    """
    if target == 0.0 and -rest <= value <= rest:
        return 0.0, False
    r = (target - value) / lag
    if r > rate_limit:
        return rate_limit, True
    if r < -rate_limit:
        return -rate_limit, True
    return r, False


class Actuator(abc.ABC):
    """A spin-torque actuator whose states ride in the entry ODE (an abstract base).

    Subclasses set ``name``, ``state_names``, ``authority_name`` (what the least-
    authority search varies) and implement :meth:`torque` and :meth:`rates`.

    Parameters
    ----------
    rotor_radius : float
        Rotor radius R (m).
    lag : float
        First-order lag time constant (s), > 0.
    """

    name = "actuator"
    state_names = ()
    #: index (in ``state_names``) of the output that follows the lag (torque, thrust,
    #: deflection): its rate is exactly 0 at rest (:func:`lagged_rate`)
    lagged_state = 0
    #: whether the output rests (rate exactly 0, :func:`lagged_rate`'s rest band) when
    #: nothing is asked: the motor and the rockets (their idle target is 0); not the
    #: vanes (their idle target is the stream angle, which moves with the flight)
    rests_when_idle = True
    authority_name = ""
    authority_unit = ""

    def __init__(self, rotor_radius, lag):
        self.rotor_radius = v.check_positive("rotor_radius", rotor_radius, "m")
        self.lag = v.check_positive("lag", lag, "s")

    # -- what subclasses provide ------------------------------------------------
    @property
    @abc.abstractmethod
    def authority(self):
        """The actuator's authority (its ``authority_name``, SI)."""

    @abc.abstractmethod
    def with_authority(self, value):
        """A copy with authority ``value`` (SI); the other parameters kept."""

    def initial_state(self):
        """Initial actuator states (list of float)."""
        return [0.0] * len(self.state_names)

    @abc.abstractmethod
    def torque(self, flight, omega, xa):
        """Torque on the rotor about its spin axis (N m) for actuator states ``xa``."""

    @abc.abstractmethod
    def rates(self, flight, omega, xa, demand):
        """Actuator state rates for a demanded torque (N m); returns (rates, saturated)."""

    @abc.abstractmethod
    def torque_limits(self, flight, omega, xa):
        """(lowest, highest) torque (N m) the actuator can deliver now (for anti-windup)."""

    def state_scales(self):
        """Size of each actuator state (its unit), for per-state integration tolerances.

        The integrator's absolute tolerance on a state is the relative tolerance times
        this size (:meth:`SpinController.tolerances`); 0 means "no natural size" (the
        entry's default absolute tolerance is kept).
        """
        return [0.0] * len(self.state_names)

    def rim_mass(self, xa):
        """Mass carried at the rim radius by the actuator (kg), part of the spin inertia."""
        return 0.0

    def mass_flow(self, xa):
        """Mass leaving the rotor at the rim (kg/s), >= 0."""
        return 0.0

    def propellant_used(self, xa):
        """Propellant consumed so far (kg)."""
        return 0.0

    @abc.abstractmethod
    def system_mass(self, propellant=0.0):
        """Actuator mass (kg) by the class's stated rule, given propellant consumed (kg)."""

    @abc.abstractmethod
    def mass_rule(self):
        """One line stating the mass rule of :meth:`system_mass`."""

    def describe(self):
        """One line naming the actuator and its limits (SI)."""
        return self.name

    @staticmethod
    def _clip(x, lo, hi):
        return (lo, True) if x < lo else (hi, True) if x > hi else (x, False)

    @staticmethod
    def _finite_nonneg(name, x, unit):
        if not (isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
                and x >= 0):
            raise ValueError(f"{name} = {x!r} {unit}: must be a finite number >= 0")
        return float(x)
