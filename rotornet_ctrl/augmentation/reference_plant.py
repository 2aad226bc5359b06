"""A small gyroscopic two-body plant with known closed-loop answers.

Used to prove the loop machinery independently of the 8-DOF Rotornet model: a
payload (transverse inertia I_p) carries a spinning rotor (transverse inertia I_r,
spin angular momentum H = J Omega) on a hub tilt joint restrained by a spring k_h and
damper c_h.  The payload feels a restoring moment k_a theta_p and a (slightly
negative) damping moment c_a theta_p' standing for the aerodynamics.  Coordinates
(complex tilts, module :mod:`~rotornet_ctrl.augmentation.loop` convention): payload
attitude theta_p and hub tilt relative to the payload theta_h; rotor tilt
phi = theta_p + theta_h.  The rotor's angular momentum H along the spin axis turns
its transverse equation into I_r phi'' - i H phi' = moment (a tilt vector rotated in
the spin direction by the gyroscopic coupling).

Equations (complex form)::

    (I_p + I_r) p'' + I_r h'' - i H (p' + h') + c_a p' + k_a p = 0
    I_r p'' + I_r h'' - i H (p' + h') + c_h h' + k_h h = M_a

With c_a < 0 the slow precession (a regressive whirl, s ~ -i k_a / H) diverges
slowly, Re s ~ -c_a k_a / H^2: a stand-in for the Rotornet's spiral mode.

Closed forms
------------
Stiff actuator, h = A p: the first equation carries no actuator moment, so

    (I_p + I_r (1 + A)) s^2 + (c_a - i H (1 + A)) s + k_a = 0;

neglecting the inertia term, Re s has the sign of -(c_a + H |A| sin phi): the
precession is stabilised once H |A| sin phi > -c_a, most cheaply at phi = +90 deg.
With a gyro lag tau, h = A p / (1 + tau s) gives the cubic

    (I_p s^2 + c_a s + k_a)(1 + tau s) + (I_r s^2 - i H s)(1 + tau s + A) = 0.

The real two-plane state space is written out per plane (not from the complex
form), so that comparing it with the complex form is a genuine check.
"""

import dataclasses

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl.augmentation.loop import LoopPlant, RealLoopSpec

__all__ = ["GyroTwoBodyPlant", "REAL_STATES"]

#: Real state names of :meth:`GyroTwoBodyPlant.state_space` (planes 1 and 2).
REAL_STATES = ("theta_p_1", "theta_p_2", "theta_h_1", "theta_h_2",
               "dtheta_p_1", "dtheta_p_2", "dtheta_h_1", "dtheta_h_2")


@dataclasses.dataclass(frozen=True)
class GyroTwoBodyPlant:
    """Payload + spinning rotor on a restrained hub tilt joint.

    Attributes
    ----------
    I_p : float
        Payload transverse inertia (kg m^2).
    I_r : float
        Rotor transverse inertia (kg m^2).
    H : float
        Rotor spin angular momentum J Omega (kg m^2/s), positive along the spin.
    k_a : float
        Restoring moment on the payload per unit attitude (N m/rad).
    c_a : float
        Damping moment on the payload per unit attitude rate (N m s/rad); negative
        for the slowly diverging whirl.
    k_h : float
        Hub spring (N m/rad).
    c_h : float
        Hub damper (N m s/rad).
    """

    I_p: float = 100.0
    I_r: float = 20.0
    H: float = 400.0
    k_a: float = 2000.0
    c_a: float = -5.0
    k_h: float = 5.0e4
    c_h: float = 100.0

    def __post_init__(self):
        v.check_positive("I_p", self.I_p, "kg m^2")
        v.check_positive("I_r", self.I_r, "kg m^2")
        v.check_finite("H", self.H, "kg m^2/s")
        v.check_finite("k_a", self.k_a, "N m/rad")
        v.check_finite("c_a", self.c_a, "N m s/rad")
        v.check_nonnegative("k_h", self.k_h, "N m/rad")
        v.check_nonnegative("c_h", self.c_h, "N m s/rad")

    def replace(self, **changes):
        """Return a copy with fields changed."""
        return dataclasses.replace(self, **changes)

    def _second_order(self):
        M = np.array([[self.I_p + self.I_r, self.I_r], [self.I_r, self.I_r]])
        return M

    def loop_plant(self):
        """Complex first-order form (states p, h, p', h') as a :class:`LoopPlant`."""
        M = self._second_order()
        Minv = np.linalg.inv(M)
        gyro = -1j * self.H * np.array([[1.0, 1.0], [1.0, 1.0]])
        D0 = gyro + np.array([[self.c_a, 0.0], [0.0, 0.0]])
        K0 = np.array([[self.k_a, 0.0], [0.0, 0.0]])
        F0 = np.zeros((4, 4), dtype=complex)
        F0[0, 2] = F0[1, 3] = 1.0
        F0[2:, :2] = -Minv @ K0
        F0[2:, 2:] = -Minv @ D0
        b = np.zeros(4, dtype=complex)
        b[2:] = Minv @ np.array([0.0, 1.0])
        return LoopPlant(F0=F0, b=b, k_hub=self.k_h, c_hub=self.c_h, i_att=0, i_rate=2,
                         i_hub=1, i_hub_rate=3, state_names=("p", "h", "dp", "dh"))

    def state_space(self):
        """Real 8-state two-plane plant as a python-control ``StateSpace``.

        Inputs ``M_hub_1``, ``M_hub_2``: hub moments (N m) on the relative hub tilt;
        outputs ``gyro_1``, ``gyro_2`` (payload attitude, rad) then every state.
        """
        import control

        Ip, Ir, H = self.I_p, self.I_r, self.H
        # q = (p1, p2, h1, h2).  Plane 1 of "-i H z'" is +H z2', plane 2 is -H z1'.
        M = np.zeros((4, 4))
        for j in range(2):
            M[j, j] = Ip + Ir
            M[j, 2 + j] = M[2 + j, j] = M[2 + j, 2 + j] = Ir
        D = np.zeros((4, 4))
        for row in (0, 2):  # plane-1 rows of the p and h equations
            D[row, 1] += H   # phi_2' = p2' + h2'
            D[row, 3] += H
        for row in (1, 3):  # plane-2 rows
            D[row, 0] -= H
            D[row, 2] -= H
        D[0, 0] += self.c_a
        D[1, 1] += self.c_a
        D[2, 2] += self.c_h
        D[3, 3] += self.c_h
        K = np.diag([self.k_a, self.k_a, self.k_h, self.k_h])
        Minv = np.linalg.inv(M)
        A = np.block([[np.zeros((4, 4)), np.eye(4)], [-Minv @ K, -Minv @ D]])
        Bq = np.zeros((4, 2))
        Bq[2, 0] = Bq[3, 1] = 1.0
        B = np.vstack([np.zeros((4, 2)), Minv @ Bq])
        C = np.vstack([np.eye(8)[:2], np.eye(8)])
        return control.StateSpace(
            A, B, C, np.zeros((10, 2)), states=list(REAL_STATES),
            inputs=["M_hub_1", "M_hub_2"], outputs=["gyro_1", "gyro_2", *REAL_STATES],
            name="gyro_two_body",
        )

    @staticmethod
    def real_spec():
        """Return the :class:`RealLoopSpec` for :meth:`state_space` (moment input)."""
        return RealLoopSpec(
            actuator_inputs=("M_hub_1", "M_hub_2"), moment_per_input=1.0,
            attitude_states=("theta_p_1", "theta_p_2"), rate_states=("dtheta_p_1", "dtheta_p_2"),
            hub_states=("theta_h_1", "theta_h_2"), hub_rate_states=("dtheta_h_1", "dtheta_h_2"),
        )

    def stiff_characteristic_roots(self, A, gyro_lag=0.0):
        """Closed-form roots with the stiff actuator (module docstring), 1/s.

        Parameters
        ----------
        A : complex
            Complex gain |A| e^{i phi} (rad/rad).
        gyro_lag : float
            Gyro lag (s).

        Returns
        -------
        numpy.ndarray
            The 2 roots (no lag) or 3 roots (lag).
        """
        Ip, Ir, H, ca, ka = self.I_p, self.I_r, self.H, self.c_a, self.k_a
        if gyro_lag == 0:
            return np.roots([Ip + Ir * (1 + A), ca - 1j * H * (1 + A), ka])
        t = gyro_lag
        p1 = np.polymul([Ip, ca, ka], [t, 1.0])
        p2 = np.polymul([Ir, -1j * H, 0.0], [t, 1.0 + A])
        return np.roots(np.polyadd(p1, p2))
