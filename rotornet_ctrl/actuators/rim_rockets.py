"""Rim rockets: tangential thrusters at the rim, throttled, with propellant consumption.

Thrust F (N, positive spinning the rotor up) acts at the rim radius R: T = F R.
Propellant is consumed at |F| / (Isp g0) (the rocket equation's mass flow) from
tanks at the rim, so the loaded propellant is part of the spin inertia (m_p R^2)
and leaves the rotor as it burns.  The exhaust leaves with the rim's tangential
speed, so the mass leaving carries its own angular momentum m_dot R^2 omega and,
by itself, does not change omega.

The thrust here is continuously throttleable between the saturation levels (thrust
levels), the average of a pulse modulator fast compared with the spin.  On/off
thrusters with a relay-with-hysteresis modulator are analysed in
``rotornet_ctrl.guidance.modulator`` (describing-function limit cycle, checked by an
exact switching simulation of the linearised loop); their pulses are not flown in
the entry ODE (switching states would need event-driven restarts of the integrator).
"""


from rotornet_ctrl import _validate as v
from rotornet_ctrl import constants as c
from rotornet_ctrl.actuators.base import Actuator, lagged_rate

__all__ = ["RimRockets"]


class RimRockets(Actuator):
    """Rim rockets with thrust saturation, thrust-rate limit, lag and propellant.

    Parameters
    ----------
    rotor_radius : float
        Rotor radius R (m): the thrusters' lever arm.
    max_thrust : float
        Total thrust saturation |F| <= F_max (N), >= 0 (opposed pairs: both signs).
    isp : float
        Specific impulse (s), > 0; default 220 s (monopropellant hydrazine).
    propellant_load : float
        Propellant loaded at the rim (kg), >= 0; default 1 kg (the least-thrust Fig 19
        run burns 0.56 kg; rounded up).  When it is spent the
        thrust falls to zero.
    thrust_rate : float
        Thrust-rate limit (N/s), > 0; default ``max_thrust`` per 0.05 s.
    lag : float
        Thrust lag (s); default 0.05 s (valve and chamber build-up).
    """

    name = "rim-rockets"
    state_names = ("thrust", "propellant_used")
    authority_name = "max_thrust"
    authority_unit = "N"

    def __init__(self, rotor_radius, max_thrust, isp=220.0, propellant_load=1.0,
                 thrust_rate=None, lag=0.05):
        super().__init__(rotor_radius, lag)
        self.max_thrust = self._finite_nonneg("max_thrust", max_thrust, "N")
        self.isp = v.check_positive("isp", isp, "s")
        self.propellant_load = self._finite_nonneg("propellant_load", propellant_load, "kg")
        self.thrust_rate = (v.check_positive("thrust_rate", thrust_rate, "N/s")
                            if thrust_rate is not None else max(self.max_thrust, 1e-9) / 0.05)
        self._explicit_rate = thrust_rate is not None

    @property
    def authority(self):
        """Thrust saturation F_max (N)."""
        return self.max_thrust

    def with_authority(self, value):
        """A copy with ``max_thrust = value`` (N)."""
        return RimRockets(self.rotor_radius, value, self.isp, self.propellant_load,
                          self.thrust_rate if self._explicit_rate else None, self.lag)

    def _empty(self, xa):
        return xa[1] >= self.propellant_load

    def torque_limits(self, flight, omega, xa):
        """(lowest, highest) torque (N m) now; zero once the propellant is spent."""
        if self._empty(xa):
            return 0.0, 0.0
        t = self.max_thrust * self.rotor_radius
        return -t, t

    def torque(self, flight, omega, xa):
        """Thrust torque F R (N m)."""
        return 0.0 if self._empty(xa) else xa[0] * self.rotor_radius

    def rates(self, flight, omega, xa, demand):
        """Rates of (thrust, propellant used) and whether a limit is active."""
        f_max = 0.0 if self._empty(xa) else self.max_thrust
        target, sat = self._clip(demand / self.rotor_radius, -f_max, f_max)
        df, rate_sat = lagged_rate(target, xa[0], self.lag, self.thrust_rate)
        return [df, self.mass_flow(xa)], sat or rate_sat

    def mass_flow(self, xa):
        """Propellant mass flow |F| / (Isp g0) (kg/s)."""
        return 0.0 if self._empty(xa) else abs(xa[0]) / (self.isp * c.G0)

    def rim_mass(self, xa):
        """Propellant still in the rim tanks (kg)."""
        return max(self.propellant_load - xa[1], 0.0)

    def propellant_used(self, xa):
        """Propellant burned (kg)."""
        return min(xa[1], self.propellant_load)

    def system_mass(self, propellant=0.0):
        """Rocket-system mass (kg) by :meth:`mass_rule` for ``propellant`` (kg) burned."""
        return 4.0 * self.max_thrust / 50.0 + 1.15 * propellant

    def mass_rule(self):
        """State the mass rule."""
        return ("rim rockets: four thrusters (two each way, two per side for balance) at "
                "50 N per kg of thruster and valve, plus the propellant burned with 15 % for "
                "tanks and feed")

    def describe(self):
        """One line with the limits."""
        return (f"rim rockets (|F| <= {self.max_thrust:.4g} N at R = {self.rotor_radius:.3g} m, "
                f"Isp {self.isp:g} s, {self.propellant_load:g} kg loaded, lag {self.lag:g} s)")

    @staticmethod
    def impulse_to_propellant(spin_impulse, radius, isp):
        """Propellant (kg) for a spin impulse (N m s) at lever arm ``radius`` (m), Isp (s)."""
        return spin_impulse / (radius * isp * c.G0)


