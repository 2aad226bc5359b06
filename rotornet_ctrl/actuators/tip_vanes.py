"""Tip vanes at the rim driven by the windstream (CR-247 Section VI's "energy source").

Model (our choice; CR-247 gives none): flat-plate vanes of total area S at the
rim radius R, hinged about the radial line and deflected by delta from the
axial direction.  In the rotor frame the stream meets the rim at speed
V = sqrt(u^2 + (omega R)^2) and angle phi = atan(omega R / u) from the axis, so
the vane sees the incidence alpha = delta - phi.  Its normal force follows
modified Newtonian theory (Lees 1955; Anderson, *Hypersonic and High-Temperature
Gas Dynamics*, 2nd ed., AIAA 2006, Sec. 3.3): C_p = C_p,max sin^2(alpha) on the
windward face, nothing on the lee face, so

    N = 1/2 rho V^2 S C_p,max sin(alpha) |sin(alpha)|,   T = N cos(delta) R,

with C_p,max = 1.84 (stagnation pressure behind a normal shock, gamma = 1.4,
M -> infinity).  The phi term is the damping in omega: at fixed delta the torque
relaxes the spin toward omega_eq = u tan(delta) / R.  The vane is taken in the
free stream at the rim (the net's bow shock stands ahead of the hub region; the
rim is at its edge): an optimistic assumption, stated in the report section.
"""

import math

from rotornet_ctrl import _validate as v
from rotornet_ctrl.actuators.base import Actuator, lagged_rate

__all__ = ["TipVanes", "CP_MAX"]

#: Modified-Newtonian stagnation pressure coefficient, gamma = 1.4, M -> infinity.
CP_MAX = 1.84


class TipVanes(Actuator):
    """Windstream-driven rim vanes with deflection and rate limits and servo lag.

    Parameters
    ----------
    rotor_radius : float
        Rotor radius R (m): the vanes' radius.
    vane_area : float
        Total vane area S (m^2), >= 0.
    max_deflection : float
        Deflection limit |delta| <= delta_max (rad), in (0, pi/2); default 0.5 rad (28.6 deg).
    deflection_rate : float
        Deflection-rate limit (rad/s), > 0; default 1.0 rad/s.
    lag : float
        Servo lag (s); default 0.1 s.
    """

    name = "vanes"
    state_names = ("vane_deflection",)
    authority_name = "vane_area"
    rests_when_idle = False  # idle, the vanes feather into the moving stream angle
    authority_unit = "m^2"

    def __init__(self, rotor_radius, vane_area, max_deflection=0.5, deflection_rate=1.0,
                 lag=0.1):
        super().__init__(rotor_radius, lag)
        self.vane_area = self._finite_nonneg("vane_area", vane_area, "m^2")
        self.max_deflection = v.check_positive("max_deflection", max_deflection, "rad")
        if not self.max_deflection < 0.5 * math.pi:
            raise ValueError(f"max_deflection = {max_deflection!r} rad must be < pi/2")
        self.deflection_rate = v.check_positive("deflection_rate", deflection_rate, "rad/s")

    @property
    def authority(self):
        """Vane area S (m^2)."""
        return self.vane_area

    def with_authority(self, value):
        """A copy with ``vane_area = value`` (m^2)."""
        return TipVanes(self.rotor_radius, value, self.max_deflection, self.deflection_rate,
                        self.lag)

    def _stream(self, flight, omega):
        wr = omega * self.rotor_radius
        q = 0.5 * flight.rho * (flight.u * flight.u + wr * wr)
        return q * self.vane_area * CP_MAX * self.rotor_radius, math.atan2(wr, flight.u)

    def torque_at(self, flight, omega, delta):
        """Vane torque (N m) at deflection ``delta`` (rad), spin rate ``omega`` (rad/s)."""
        k, phi = self._stream(flight, omega)
        s = math.sin(delta - phi)
        return k * s * abs(s) * math.cos(delta)

    def torque(self, flight, omega, xa):
        """Vane torque (N m) at the deflection state."""
        return self.torque_at(flight, omega, xa[0])

    def torque_limits(self, flight, omega, xa):
        """(lowest, highest) torque (N m) within the deflection limits."""
        return (self.torque_at(flight, omega, -self.max_deflection),
                self.torque_at(flight, omega, self.max_deflection))

    def rates(self, flight, omega, xa, demand):
        """Rate of the deflection toward the one that gives ``demand`` (N m)."""
        k, phi = self._stream(flight, omega)
        sat = False
        if k > 0.0:
            ratio = abs(demand) / k
            if ratio > 1.0:
                ratio, sat = 1.0, True
            target = phi + math.copysign(math.asin(math.sqrt(ratio)), demand)
        else:
            target, sat = phi, demand != 0.0
        target, clipped = self._clip(target, -self.max_deflection, self.max_deflection)
        dd, rate_sat = lagged_rate(target, xa[0], self.lag, self.deflection_rate)
        return [dd], sat or clipped or rate_sat

    def state_scales(self):
        """Size of the deflection: its limit (rad)."""
        return [self.max_deflection]

    def system_mass(self, propellant=0.0):
        """Vane-system mass (kg): 13 kg per m^2 of vane (see :meth:`mass_rule`)."""
        return 13.0 * self.vane_area

    def mass_rule(self):
        """State the mass rule."""
        return ("vanes: 10 kg/m^2 of refractory plate (e.g. 1.2 mm of niobium alloy or a "
                "stiffened C-C panel) plus 30 % for hinges and servos")

    def describe(self):
        """One line with the limits."""
        return (f"tip vanes (S = {self.vane_area:.4g} m^2 at R = {self.rotor_radius:.3g} m, "
                f"|delta| <= {math.degrees(self.max_deflection):.1f} deg, "
                f"{math.degrees(self.deflection_rate):.0f} deg/s, lag {self.lag:g} s)")
