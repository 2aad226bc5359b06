"""The flight-stability model with a flexible membrane net (issue 13, beyond CR-247).

CR-247 Section IX ends: "Coupling effects between in-plane and out-of-plane
motions of the rotor disk must be included in order to obtain reliable results".
This model replaces the 8-DOF model's rigid-generator cone by the coned membrane
net of ``rotornet_ctrl.net.coned`` and a few of its own n = 1 vibration modes.

Model
-----
*Steady state*: the coned membrane equilibrium (``net.solve_coned_at_beta``) at
the hub coning angle, so the loading parameter ``B`` of eq (5), the drag
coefficient (net, tabs and the flat hub cap) and therefore the dynamic pressure
``qbar = B Omega^2 m_R / (2 pi R)`` (eq 5 with the Newtonian ``p = 2 qbar
cos^2(beta)`` of eq 4) and the deceleration ``a_d = qbar C_D pi R^2 / m`` are the
trajectory's own (the entry runner flies the same coned solution).

*Coordinates* (real, plane x then plane y, as ``dynamics.COORDINATES``):
``x_p, alpha_x, gamma_x, a_1..a_N, y_p, alpha_y, gamma_y, b_1..b_N``: payload cg
lateral displacement (m), payload tilt and hub tilt relative to the payload
(rad, the 8-DOF model's conventions, ``derivations/README.md``), and the
amplitudes of N retained n = 1 net shapes relative to the hub (dimensionless).
Shape k displaces the net material at non-rotating azimuth psi by
``a_k (U_k cos psi e_r - V_k sin psi e_psi - W_k cos psi e_Z) + b_k (U_k sin psi
e_r + V_k cos psi e_psi - W_k sin psi e_Z)`` (over R): the vibration model's
harmonic field (``vibration.fem``: ``u_r = U cos, u_theta = -V sin, u_z = W cos``)
turned by pi about x into this model's frame (Z upstream; the FE's z points
downstream).  Material moves through the fixed shapes at the spin rate (its
azimuth advances at Omega), so the shapes are multiblade coordinates and the model
is time invariant; ``a + i b`` is the complex coordinate of the two-plane form.

*Retained shapes*: the clamped-hub n = 1 modes of the prestressed spinning coned
net (``vibration.modes``: quadratic elements, rotating frame, Coriolis, fibre
extension and prestress stiffness), the ``n_shapes`` eigenvectors nearest zero,
mass-orthonormalised (a Ritz basis: every retained eigenvector is reproduced
exactly when hub and payload are held).

*Energies and forces* (d'Alembert over the FE's own Gauss points times a uniform
azimuth rule, the net's material positions written out exactly in the payload and
hub rotations, linearised by complex step through their closed-form kinematic
derivatives: Jacobians, the acceleration along the motion and the membrane's
tangents, ``_MembraneKinematics.jets``):

* kinetic energy of the net (mass per unit fibre length, tabs included) with the
  spin as the azimuth rate of the material: mass, gyroscopic (Coriolis) and
  centrifugal terms;
* strain energy of the shapes relative to the hub: the FE's fibre-extension plus
  prestress (geometric) stiffness, with the coned equilibrium's tension
  (proportional to Omega^2);
* the deceleration field ``a_d`` on the net mass;
* Newtonian pressure on the perturbed membrane (``pressure_model="newtonian"``,
  the default): ``p = rho (V_rel . n)^2`` on the exact perturbed normal with the
  perturbed normal velocity, i.e. the pressure stiffness of the tilted normal
  (follower part and the cos^2 magnitude change) and the aerodynamic damping.
  ``"follower"`` keeps the static magnitude per unit current area (the vibration
  model's default, the report's Section IX preload idealisation: no damping, no
  magnitude change), for comparison and for the held-hub check;
* the flat hub cap (r < b, C_p = 2, in C_D) as a Newtonian force along the hub
  axis at the hub centre (so the drag the deceleration balances is the force the
  model carries);
* payload and hub (rigid bodies, hub spring and damper, the deceleration field on
  their masses): the 8-DOF model's own generated terms with the net removed
  (``_generated`` with zero net mass and area moments).  The hub is the 8-DOF
  model's hub body (``FlightCondition.hub_body``): the hub's own plus the net inside
  the hub ring, which is clamped in the hub and moves with it; the FE net (the
  shapes) starts at the ring.

Why Newtonian: the vibration work found the coned net's first flapping mode below
1/rev with a follower pressure and above it with the Newtonian magnitude change
(``tests/test_vibration.py::test_newtonian_pressure_stiffness_raises_flapping``).
In flight the pressure *is* Newtonian (eq 4 is the report's own aerodynamic law,
and Section VII's steady cone is computed with it), so the stability model takes
the magnitude change and the rate terms that follow from it; the follower model
is the report's vibration idealisation (no aerodynamic influence coefficients).

What is left out (as in the 8-DOF model): collective (n = 0) and n >= 2 net motion
(they do not couple to the payload's lateral motion in an axisymmetric vehicle;
see :mod:`rotornet_ctrl.dynamics.flutter` for their own stability), axial and
speed dynamics, skin friction, pressure on the payload, the deceleration field in
the membrane's own equilibrium (``net.coned`` balances centrifugal force and
pressure only: the field is m_R/m ~ 3 % of the pressure load).  A payload that
spins with the rotor (Section XI's Mars probe) is the option ``payload_spin_inertia``.

Matrices depend on the cg height h as a quadratic polynomial (positions are linear
in h): a build computes its coefficients (exactly, in one pass) and the condition
assembles them for any h, spin rate, speed and vehicle, vectorised.  The plane-y columns are filled
from plane x by the two-plane form (``verify_two_plane=True`` linearises them too).
One build per coning angle and hub radius (:func:`membrane_build`, cached).
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl.errors import ComputationError

from . import _generated as gen
from .condition import net_inboard
from .model import LinearMatrices

__all__ = ["MembraneBuild", "membrane_build", "membrane_matrices", "membrane_condition_matrices",
           "complex_matrices", "complex_eigenvalues", "membrane_coordinates", "vehicle_arguments",
           "PRESSURE_MODELS", "DEFAULT_N_SHAPES", "DEFAULT_N_AZIMUTH", "steady_state",
           "complex_coordinates", "condition_model", "DEFAULT_STRUCTURAL_DAMPING", "kelvin_voigt"]

#: Pressure models of the perturbed membrane (see the module docstring).
PRESSURE_MODELS = ("newtonian", "follower")
#: Retained n = 1 shapes by default (eigenvectors nearest zero, orthonormalised): the
#: slow whirl roots change by 1.8 % from 4 to 6 shapes and by 8e-4 from 6 to 8
#: (25 deg, b/R 0.15, h = 0; ``tests/benchmarks/bench_membrane.py --convergence``,
#: ``tests/test_membrane.py::test_convergence_with_retained_shapes_and_mesh``).
DEFAULT_N_SHAPES = 6
#: Azimuth points of the quadrature (exact for the trigonometric degree <= 7 of
#: products of n = 1 fields with the frame rotations' first and second orders).
DEFAULT_N_AZIMUTH = 12
#: Structural damping ratio zeta_s of the net in the flight-condition path
#: (:func:`vehicle_arguments`; :func:`membrane_matrices` itself defaults to 0, the
#: undamped model the vibration checks compare with): Kelvin-Voigt dissipation of the
#: net's strain energy on the material rate, stiffness-proportional, zeta_s at 1/rev
#: (the form of :func:`rotornet_ctrl.dynamics.flutter.held_net_roots`).  Why not 0:
#: without it the retained net shapes have only their Newtonian damping (damping
#: ratios 1e-6 .. 1e-5 at 6-13/rev), the held net flutters along the whole entry at
#: n = 1..5 (:mod:`rotornet_ctrl.dynamics.flutter`), and a vehicle whose net does not
#: flutter needs zeta_s >= 0.0038 along cr247-fig17 (``flutter.critical_damping_along``,
#: the largest at t = 65 s, n = 3).  0.005 is that requirement rounded up: the flight
#: model describes a net that meets it.  CR-247 gives no damping of the fabric, so this
#: is a stated assumption, not a measured property (set ``structural_damping=`` to
#: change it).
DEFAULT_STRUCTURAL_DAMPING = 0.005
#: Elements along the net for the build (the vibration model's default is 48;
#: 24 keeps a build near a second; 12 elements change the slow roots by 5e-5).
DEFAULT_N_ELEMENTS = 24

# finite-difference steps of the rigid generators' kinematic derivatives
# (_FiniteDifferenceJets, as tests/test_dynamics_nonlinear.py): truncation ~h^4,
# rounding ~eps/h (Jacobians) and eps/h2^2 (accelerations: ~6e-9 relative).  The
# membrane's are exact (tests/test_membrane_derivatives.py).
_H1, _H2 = 1e-4, 2e-4


def membrane_coordinates(n_shapes):
    """Return the coordinate names of the membrane model with ``n_shapes`` shapes."""
    px = ("x_p", "alpha_x", "gamma_x") + tuple(f"a_{k + 1}" for k in range(n_shapes))
    py = ("y_p", "alpha_y", "gamma_y") + tuple(f"b_{k + 1}" for k in range(n_shapes))
    return px + py


# ---------------------------------------------------------------------------
# Kinematics (the 8-DOF model's frames: payload R_y(alpha_x) R_x(-alpha_y), hub
# tilt relative to it likewise, hub centre h ahead of the payload cg)
# ---------------------------------------------------------------------------


def _Rx(a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(c), np.zeros_like(c)
    return np.array([[o, z, z], [z, c, -s], [z, s, c]])


def _Ry(a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(c), np.zeros_like(c)
    return np.array([[c, z, s], [z, o, z], [-s, z, c]])


def _frames(q, nb, h):
    """Hub rotation, hub centre and payload cg for coordinates q (nb per plane)."""
    RP = _Ry(q[1]) @ _Rx(-q[nb + 1])
    RH = RP @ _Ry(q[2]) @ _Rx(-q[nb + 2])
    cg = np.array([q[0], q[nb], 0.0 * q[0]])
    hub = cg + h * RP[:, 2]
    return RH, hub


#: The frame angles' coordinates (index into one plane's block): RP = A B and
#: RH = A B C D with A = R_y(alpha_x), B = R_x(-alpha_y), C = R_y(gamma_x),
#: D = R_x(-gamma_y) (:func:`_frames`).
def _angle_indices(nb):
    return (1, nb + 1, 2, nb + 2)


def _factor(axis, t):
    """(R, dR/dt, d^2R/dt^2) of R_y(t) (axis "y") or R_x(-t) (axis "-x"), scalar t."""
    c, s = np.cos(t), np.sin(t)
    dt = np.result_type(t, float)
    if axis == "y":
        return (np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]], dt),
                np.array([[-s, 0, c], [0, 0, 0], [-c, 0, -s]], dt),
                np.array([[-c, 0, -s], [0, 0, 0], [s, 0, -c]], dt))
    # R_x(-t) = [[1, 0, 0], [0, c, s], [0, -s, c]]
    return (np.array([[1, 0, 0], [0, c, s], [0, -s, c]], dt),
            np.array([[0, 0, 0], [0, -s, c], [0, -c, -s]], dt),
            np.array([[0, 0, 0], [0, -c, -s], [0, s, -c]], dt))


def _frame_factors(q, nb):
    """(F, dF/dtheta, d^2F/dtheta^2) of the frames' four elementary rotations A, B, C, D."""
    t = [q[i] for i in _angle_indices(nb)]
    return (_factor("y", t[0]), _factor("-x", t[1]), _factor("y", t[2]), _factor("-x", t[3]))


def _jet(factor, rate):
    """Value, first and second derivative along a path on which the angle moves at ``rate``."""
    return factor[0], factor[1] * rate, factor[2] * (rate * rate)


def _jet_mul(x, y):
    """Product rule to second order for matrix-valued jets (value, d, d^2)."""
    return (x[0] @ y[0], x[1] @ y[0] + x[0] @ y[1],
            x[2] @ y[0] + 2.0 * (x[1] @ y[1]) + x[0] @ y[2])


def _hub_jacobian(q, nb, act):
    """(Jh0, Jh1, RH): the hub centre's Jacobian ``Jh0 + h Jh1`` (3, len(act)) and RH.

    The hub centre is ``cg + h RP e_z``: exact; the cg moves with x_p, y_p, the hub
    centre also with the payload tilt, nothing else moves it.
    """
    A, B, C, D = _frame_factors(q, nb)
    RP = A[0] @ B[0]
    RH = RP @ C[0] @ D[0]
    dtype = np.result_type(q, float)
    J0 = np.zeros((3, len(act)), dtype)
    J1 = np.zeros((3, len(act)), dtype)
    for c, i in enumerate(act):
        if i == 0:
            J0[0, c] = 1.0
        elif i == nb:
            J0[1, c] = 1.0
        elif i == 1:
            J1[:, c] = (A[1] @ B[0])[:, 2]
        elif i == nb + 1:
            J1[:, c] = (A[0] @ B[1])[:, 2]
    return J0, J1, RH


def _is_complex(A):
    # a small complex factor with zero imaginary part is taken as real (the complex
    # step perturbs one coordinate: most factors stay real)
    return np.iscomplexobj(A) and (A.size > 64 or bool(np.any(A.imag)))


def _real_if_real(x):
    """x, or its real part if it is complex with zero imaginary part."""
    x = np.asarray(x)
    return x.real if np.iscomplexobj(x) and not np.any(x.imag) else x


def _cplx(re, im):
    out = np.empty(np.shape(re), complex)
    out.real = re
    out.imag = im
    return out


def _mm(A, B):
    """Return A @ B in real arithmetic (complex operands split into real and imaginary).

    The complex step makes some factors complex while most fields are real: real
    products on contiguous data are several times faster than numpy's complex
    product (which also converts a real operand).
    """
    ac, bc = _is_complex(A), _is_complex(B)
    A = A if ac else np.real(A)
    B = B if bc else np.real(B)
    if bc and B.ndim >= 2:
        # B as interleaved (re, im) columns: one real product per part of A
        Bv = np.ascontiguousarray(B).view(np.float64)
        r = (np.ascontiguousarray(A.real) @ Bv).view(complex)
        if ac:
            r = r + 1j * (np.ascontiguousarray(A.imag) @ Bv).view(complex)
        return r
    if bc:
        if ac:
            return _cplx(A.real @ B.real - A.imag @ B.imag, A.real @ B.imag + A.imag @ B.real)
        return _cplx(A @ B.real, A @ B.imag)
    if ac:
        return _cplx(A.real @ B, A.imag @ B)
    return A @ B


def _rot(R, X):
    """R X over the first axis of X (a 3x3 rotation on a field of vectors)."""
    return _mm(R, X.reshape(3, -1)).reshape(X.shape)


def _combine(c, flat, shape):
    """Return sum_k c_k L[:, k] of a shape field L (3, ns, G, P) as ``shape`` (3, G, P).

    ``flat`` is L's (ns, 3 G P) shape-major copy.
    """
    return _mm(c, flat).reshape(shape)


def _shape_major(L):
    return np.ascontiguousarray(np.moveaxis(L, 1, 0)).reshape(L.shape[1], -1)


class _FiniteDifferenceJets:
    """Kinematic derivatives by 4th-order central differences of the positions.

    The generic route (any kinematics with ``pos_mass``, ``pos_area`` and
    ``pos_area_xi``): truncation ~step^4, rounding ~eps/step for the Jacobians and
    ~eps/step^2 for the acceleration (steps ``_H1``, ``_H2``).  The rigid-generator
    reduction uses it; the membrane has exact derivatives
    (:meth:`_MembraneKinematics.jets`) and its tests compare the two.
    """

    def jets(self, q, qd, psi, act):
        """Return the kinematics at (q, psi) as :meth:`_MembraneKinematics.jets` does.

        The positions are linear in the cg height h (only the hub centre ``h RP e_z``
        depends on it): the h-coefficients are the differences of h = 1 and h = 0.
        """
        E = np.eye(len(q))
        vals = []
        for h in (0.0, 1.0):
            def pm(qq, ps, h=h):
                return self.pos_mass(qq, ps, h)

            def pa(qq, ps, h=h):
                return self.pos_area(qq, ps, h)

            J = np.stack([_fd1(lambda qq, pm=pm: pm(qq, psi), q, E[i], _H1) for i in act], -1)
            acc = _fd2(lambda tau, pm=pm: pm(q + tau * qd, psi + tau), _H2)
            Ja = J if self.area_is_mass else np.stack(
                [_fd1(lambda qq, pa=pa: pa(qq, psi), q, E[i], _H1) for i in act], -1)
            vals.append((J, acc, Ja))
        (J0, a0, Ja0), (Jp, ap, Jap) = vals
        r_x = self.pos_area_xi(q, psi, 0.0)
        r_p = _fd1(lambda pv: self.pos_area(q, pv, 0.0), psi, 1.0, _H1)
        return (J0, Jp - J0), (a0, ap - a0), (Ja0, Jap - Ja0), r_x, r_p


class _MembraneKinematics(_FiniteDifferenceJets):
    """Net material points: the reference membrane plus retained shapes, in the hub frame.

    The local field (hub frame) at azimuth psi is ``L_0(psi) + sum_k a_k L_a,k(psi) +
    b_k L_b,k(psi)``: linear in the shape amplitudes, and each term a trigonometric
    polynomial in psi (the harmonic-n field turned to Cartesian axes):

    * ``L_0 = (r cos psi, r sin psi, -z)``;
    * ``L_a = (A+ cos (n+1)psi + A- cos (n-1)psi, A+ sin (n+1)psi - A- sin (n-1)psi,
      -W cos n psi)``, ``A+- = (U -+ V)/2``;
    * ``L_b = (A+ sin (n+1)psi + A- sin (n-1)psi, -A+ cos (n+1)psi + A- cos (n-1)psi,
      -W sin n psi)``

    (from ``u_r = U cos n psi, u_psi = -V sin n psi, u_z = -W cos n psi`` for a_k and
    the field turned by pi/(2n) for b_k).  Their psi-derivatives are therefore exact
    (``d^j cos m psi = m^j cos(m psi + j pi/2)``), and the frames are products of
    elementary rotations with exact angle derivatives: :meth:`jets` gives the
    Jacobians, the acceleration along the motion and the tangents in closed form.
    """

    area_is_mass = True

    def __init__(self, pts, n_shapes, harmonic=1):
        self.p = pts
        self.ns = n_shapes
        self.nb = 3 + n_shapes
        self.n = harmonic
        self._field_cache = {}
        self._q_cache = None

    def _fields(self, psi, deriv):
        """Return the field terms' psi-derivatives j = 0, 1, 2.

        ``[(L_0, L_a, L_b, L_a flat, L_b flat) for j]``, the flat ones shape-major
        (for :func:`_combine`).
        """
        psi = np.asarray(psi)
        psi = psi.astype(np.result_type(psi, float))   # float64, or wider (accuracy tests)
        key = (bool(deriv), psi.dtype.str, psi.tobytes())
        if key in self._field_cache:
            return self._field_cache[key]
        p, n = self.p, self.n
        d = "d" if deriv else ""
        r, z = p[d + "r"][:, None], p[d + "z"][:, None]                    # (G, 1)
        U, V, W = (p[d + c][:, :, None] for c in "UVW")                      # (ns, G, 1)
        ap, am = 0.5 * (U - V), 0.5 * (U + V)

        def cs(m, j):
            ph = m * psi + 0.5 * j * np.pi
            return float(m) ** j * np.cos(ph), float(m) ** j * np.sin(ph)

        out = []
        for j in range(3):
            c1, s1 = cs(1, j)
            cp_, sp_ = cs(n + 1, j)
            cm_, sm_ = cs(n - 1, j)
            cn_, sn_ = cs(n, j)
            zz = -z if j == 0 else 0.0 * z
            L0 = np.array([r * c1, r * s1, zz + 0.0 * c1])
            La = np.array([ap * cp_ + am * cm_, ap * sp_ - am * sm_, -W * cn_])
            Lb = np.array([ap * sp_ + am * sm_, -ap * cp_ + am * cm_, -W * sn_])
            out.append((L0, La, Lb, _shape_major(La), _shape_major(Lb)))
        self._field_cache[key] = out
        return out

    def _local(self, q, psi, deriv, j=0):
        nb, ns = self.nb, self.ns
        L0, _, _, Laf, Lbf = self._fields(psi, deriv)[j]
        return (L0 + _combine(q[3:3 + ns], Laf, L0.shape)
                + _combine(q[nb + 3:nb + 3 + ns], Lbf, L0.shape))

    def pos(self, q, psi, h):
        RH, hub = _frames(q, self.nb, h)
        return hub[:, None, None] + _rot(RH, self._local(q, psi, False))

    def pos_xi(self, q, psi, h):
        RH, _ = _frames(q, self.nb, h)
        return _rot(RH, self._local(q, psi, True))

    # the finite-difference route's names (the accuracy tests compare the two)
    def pos_mass(self, q, psi, h):
        return self.pos(q, psi, h)

    pos_area = pos_mass

    def pos_area_xi(self, q, psi, h):
        return self.pos_xi(q, psi, h)

    def jets(self, q, qd, psi, act):
        """Exact kinematics at (q, psi): ``(J, acc, J_area, r_xi, r_psi)``.

        ``J = (J0, J1)``: the mass points' Jacobian ``J0 + h J1`` (h the cg height;
        the positions are linear in h, only the hub centre ``h RP e_z`` depends on
        it), ``J[..., c]`` = d pos / d q_act[c], shape (3, G, P, len(act)) (J1
        broadcastable); ``acc = (a0, a1)``: the second derivative of the position
        along q + tau qd, psi + tau (unit spin), ``a0 + h a1``; ``J_area``: the
        pressure points' Jacobian (the mass points'); ``r_xi``, ``r_psi``: the
        tangents along the fibre and the azimuth (independent of h).  Analytic in q
        (complex q allowed: the complex step of :func:`_linearise` differentiates
        through it).
        """
        nb, ns = self.nb, self.ns
        q, qd = _real_if_real(q), _real_if_real(qd)
        f = self._fields(psi, False)

        def shapes(j, x, y):
            return _combine(x, f[j][3], f[j][0].shape) + _combine(y, f[j][4], f[j][0].shape)

        key = (q.dtype.str, q.tobytes(), np.asarray(psi).tobytes(), tuple(act))
        if self._q_cache is not None and self._q_cache[0] == key:
            (A, B, C, D), RP, RH, loc, J0, J1, r_x, r_p = self._q_cache[1]
        else:
            (A, B, C, D), RP, RH, loc, J0, J1, r_x, r_p = self._position_part(q, psi, act, f,
                                                                              shapes)
            # the complex step's rate directions share the position part (q = 0)
            self._q_cache = (key, ((A, B, C, D), RP, RH, loc, J0, J1, r_x, r_p))
        # along the motion q + tau qd, psi + tau: the frames' jets and the field's
        ang = _angle_indices(nb)
        jA, jB, jC, jD = (_jet(F, qd[i]) for F, i in zip((A, B, C, D), ang, strict=True))
        jRP = _jet_mul(jA, jB)
        jRH = _jet_mul(_jet_mul(jRP, jC), jD)
        da, db = qd[3:3 + ns], qd[nb + 3:nb + 3 + ns]
        loc1 = loc[1] + shapes(0, da, db)
        loc2 = loc[2] + 2.0 * shapes(1, da, db)
        acc0 = _rot(jRH[2], loc[0]) + 2.0 * _rot(jRH[1], loc1) + _rot(jRH[0], loc2)
        acc1 = jRP[2][:, 2][:, None, None]
        return (J0, J1), (acc0, acc1), (J0, J1), r_x, r_p

    def _position_part(self, q, psi, act, f, shapes):
        """Return the frames, the local field and its psi-derivatives, Jacobians, tangents."""
        nb, ns = self.nb, self.ns
        A, B, C, D = _frame_factors(q, nb)
        RP = A[0] @ B[0]
        CD = C[0] @ D[0]
        RH = RP @ CD
        a, b = q[3:3 + ns], q[nb + 3:nb + 3 + ns]
        loc = [f[j][0] + shapes(j, a, b) for j in range(3)]
        cols = {}
        dtype = np.result_type(q, float)
        for i, axis in ((0, 0), (nb, 1)):
            e = np.zeros((3,) + loc[0].shape[1:], dtype)
            e[axis] = 1.0
            cols[i] = e
        dRP1 = A[1] @ B[0]
        dRP2 = A[0] @ B[1]
        cols[1] = _rot(dRP1 @ CD, loc[0])
        cols[nb + 1] = _rot(dRP2 @ CD, loc[0])
        cols[2] = _rot(RP @ C[1] @ D[0], loc[0])
        cols[nb + 2] = _rot(RP @ C[0] @ D[1], loc[0])
        Sa = _rot(RH, f[0][1])                                          # (3, ns, G, P)
        Sb = _rot(RH, f[0][2])
        for k in range(ns):
            cols[3 + k] = Sa[:, k]
            cols[nb + 3 + k] = Sb[:, k]
        J0 = np.stack([cols[i] for i in act], -1)
        J1 = np.zeros((3, 1, 1, len(act)), J0.dtype)      # d J / d h: the hub centre's tilt
        for i, dRP in ((1, dRP1), (nb + 1, dRP2)):
            if i in act:
                J1[:, 0, 0, act.index(i)] = dRP[:, 2]
        r_x = _rot(RH, self._local(q, psi, True))
        r_p = _rot(RH, loc[1])
        return (A, B, C, D), RP, RH, loc, J0, J1, r_x, r_p


class _RigidGeneratorKinematics(_FiniteDifferenceJets):
    """The 8-DOF model's net: rigid generators, exact rotations (the reduction check).

    Mass points: two per generator at s = s_bar +- sigma with half the mass each,
    which reproduce the moments Mn0..Mn2 exactly (the only ones the rigid
    generators' kinetic energy and deceleration work contain); the pressure acts
    on the Gauss-Legendre points of [0, L] (exact for the area moments A0..A3).
    ``kappa`` 1: the rigid tilt (lead-lag turn sin(beta)(eta_x sin psi - eta_y cos psi)
    about the steady cone normal); 0: flap only.  Derivatives by finite differences
    (:class:`_FiniteDifferenceJets`).
    """

    area_is_mass = False

    def __init__(self, b, beta, L, Mn, kappa):
        self.b, self.beta, self.kappa = b, beta, kappa
        self.nb = 4
        self.ns = 1
        m0, m1, m2 = Mn
        sbar = m1 / m0
        sig = math.sqrt(max(m2 / m0 - sbar * sbar, 0.0))
        self.s_mass = np.array([sbar - sig, sbar + sig])
        xg, wg = np.polynomial.legendre.leggauss(4)
        self.s_area = 0.5 * L * (xg + 1)
        self.w_area = 0.5 * L * wg
        self.m_mass = np.array([m0 / 2, m0 / 2])

    def _gen(self, q, psi, s):
        beta, nb = self.beta, self.nb
        psi = psi[None, :]
        s = s[:, None]
        th = beta + q[3] * np.cos(psi) + q[nb + 3] * np.sin(psi)
        cp, sp_ = np.cos(psi), np.sin(psi)
        zero = 0.0 * (th + psi + s)
        g = np.array([np.cos(th) * cp + zero, np.cos(th) * sp_ + zero, -np.sin(th) + zero])
        n0 = np.array([np.sin(beta) * cp + zero, np.sin(beta) * sp_ + zero,
                       np.cos(beta) + zero])
        lag = self.kappa * np.sin(beta) * (q[3] * sp_ - q[nb + 3] * cp)
        ng = np.einsum("i...,i...->...", n0, g)
        g = (g * np.cos(lag) + np.cross(n0, g, axis=0) * np.sin(lag)
             + n0 * ng * (1 - np.cos(lag)))
        er = np.array([cp + zero, sp_ + zero, zero])
        return er, g

    def pos_at(self, q, psi, h, s):
        RH, hub = _frames(q, self.nb, h)
        er, g = self._gen(q, psi, s)
        loc = self.b * er + s[:, None] * g
        return hub[:, None, None] + np.einsum("ij,j...->i...", RH, loc)

    def pos_xi_at(self, q, psi, h, s):
        RH, _ = _frames(q, self.nb, h)
        _, g = self._gen(q, psi, s)
        return np.einsum("ij,j...->i...", RH, g)

    def pos_mass(self, q, psi, h):
        return self.pos_at(q, psi, h, self.s_mass)

    def pos_area(self, q, psi, h):
        return self.pos_at(q, psi, h, self.s_area)

    def pos_area_xi(self, q, psi, h):
        return self.pos_xi_at(q, psi, h, self.s_area)


# ---------------------------------------------------------------------------
# Generalised forces by origin and their linearisation
# ---------------------------------------------------------------------------


def _fd1(fun, x, dx, h):
    return (-fun(x + 2 * h * dx) + 8 * fun(x + h * dx) - 8 * fun(x - h * dx)
            + fun(x - 2 * h * dx)) / (12 * h)


def _fd2(fun, h):
    return (-fun(2 * h) + 16 * fun(h) - 30 * fun(0.0) + 16 * fun(-h) - fun(-2 * h)) / (12 * h * h)


def _wdot(w, y, X):
    """Return the sum over (i, g, p) of w[g, p] y[i, g, p] X[i, g, p, a] (broadcast)."""
    wy = np.broadcast_to(w * y, (3,) + w.shape)
    if X.shape[1:3] == (1, 1):
        return _mm(wy.sum(axis=(1, 2)), X[:, 0, 0, :])
    return _mm(wy.reshape(-1), X.reshape(-1, X.shape[-1]))


def _net_forces(kin, x, psi, wm, wa, pressure_model, p_ref, cap, active=None):
    """Generalised forces of the net (and hub cap) by origin at unit parameters.

    Each as its coefficients ``(c0, c1, c2)`` of ``c0 + c1 h + c2 h^2`` in the cg
    height h (array (3, len(active))): the kinematics are linear in h
    (``kin.jets``), the forces' linear parts therefore at most quadratic.
    Omega = 1 (inertial part: Omega^0 terms vanish at q'' = 0, so the q' part is
    the gyroscopic matrix and the q part the centrifugal one), qbar = 1 and u = 1
    (aero: the qbar and qbar/u parts separate, the (velocity)^2 part is second
    order), a_d = 1 (deceleration field).  ``kin.jets`` gives the kinematics at
    (q, psi) (mass point Jacobians and acceleration, pressure point Jacobians and
    tangents); ``wm``/``wa``: the weights (G, P) of the mass and pressure points.
    """
    n = len(x) // 2
    q, qd = x[:n], x[n:]
    act = list(range(n)) if active is None else list(active)
    ez = np.array([0.0, 0.0, 1.0])[:, None, None]
    out = {}
    (J0, J1), (a0, a1), (Ja0, Ja1), r_x, r_p = kin.jets(q, qd, psi, act)
    out["inertia"] = -np.array([_wdot(wm, a0, J0), _wdot(wm, a0, J1) + _wdot(wm, a1, J0),
                                _wdot(wm, a1, J1)])
    zero = np.zeros(len(act))
    out["decel"] = np.array([_wdot(wm, ez, J0), _wdot(wm, ez, J1), zero])
    Nv = np.cross(r_x, r_p, axis=0)
    if pressure_model == "newtonian":
        # held coordinates have zero rates (the complex step moves only active ones)
        qa = qd[act]
        vel0 = _mm(Ja0, qa) + r_p
        vel1 = _mm(Ja1, qa)                        # the h part of the velocity
        NN = np.sum(Nv * Nv, axis=0)
        Vn0 = np.sum((-ez - vel0) * Nv, axis=0)
        Vn1 = -np.sum(vel1 * Nv, axis=0)
        # p = rho (V.n)^2 with rho u^2 = 2 qbar: f = -2 Vn^2 / NN Nv, Vn = Vn0 + h Vn1
        f0 = -2.0 * Vn0**2 / NN * Nv
        f1 = -4.0 * Vn0 * Vn1 / NN * Nv
        f2 = -2.0 * Vn1**2 / NN * Nv
        # (the h^3 term Ja1 f2 is second order in the rates: no linear part)
        out["aero"] = np.array([_wdot(wa, f0, Ja0), _wdot(wa, f1, Ja0) + _wdot(wa, f0, Ja1),
                                _wdot(wa, f2, Ja0) + _wdot(wa, f1, Ja1)])
    else:
        f = -p_ref[:, None] * Nv            # fixed magnitude per unit current area
        out["aero"] = np.array([_wdot(wa, f, Ja0), _wdot(wa, f, Ja1), zero])
    if cap:
        Jh0, Jh1, RH = _hub_jacobian(q, kin.nb, act)
        F = -cap * RH[:, 2]
        out["cap"] = np.array([_mm(F, Jh0), _mm(F, Jh1), zero])
    return out


def _complex_step(fun, n2, cols_wanted=None):
    tau = 1e-30
    x0 = np.zeros(n2, dtype=complex)
    cols = {}
    for j in (range(n2) if cols_wanted is None else cols_wanted):
        dx = x0.copy()
        dx[j] = 1j * tau
        for k, val in fun(dx).items():
            cols.setdefault(k, []).append(np.imag(val) / tau)
    return {k: np.stack(c, -1) for k, c in cols.items()}


def _linearise(kin, psi, wm, wa, pressure_model, p_ref, cap, active=None, two_plane=True):
    """Return the unit matrices {M, G, K_cf, K_decel, K_aero, D_aero, K_cap} in powers of h.

    Each part as an array (3, n, n) of its coefficients ``c0 + c1 h + c2 h^2`` in the
    cg height h (exact: the kinematics are linear in h).  The forces are
    differentiated in (q, q') by complex step (exact to rounding for forces analytic
    in them) through ``kin.jets``: exact kinematic derivatives for the membrane,
    finite differences for the rigid generators.  ``active``: the coordinates
    linearised (the rest held, rows and columns zero); all by default.
    ``two_plane``: linearise along the plane-x coordinates only and fill the plane-y
    columns from the two-plane form ``[[P, -Q], [Q, P]]`` (the axisymmetric vehicle: a
    turn of the whole state by 90 deg about the axis maps x to y and y to -x);
    ``False`` linearises every column (to verify the form).
    """
    n = 2 * kin.nb
    nb = kin.nb
    act = list(range(n)) if active is None else list(active)
    z = np.zeros(n)
    J0, J1 = kin.jets(z, z, psi, act)[0]
    cols = [i for i in act if i < nb] if two_plane else act
    jac = _complex_step(lambda x: _net_forces(kin, x, psi, wm, wa, pressure_model,
                                              p_ref, cap, act), 2 * n,
                        cols + [n + i for i in cols])
    nc = len(cols)

    def gram(X, Y):
        # sum over the mass points of w X^T Y (Y may be constant over them)
        if Y.shape[1:3] == (1, 1):
            return np.einsum("igpa,ib->ab", wm[None, :, :, None] * X, Y[:, 0, 0, :])
        return np.einsum("na,nb->ab", (wm[None, :, :, None] * X).reshape(-1, X.shape[-1]),
                         Y.reshape(-1, Y.shape[-1]))

    def full(A):
        # A: (3, rows over act, columns over cols)
        out = np.zeros((3, n, n))
        out[np.ix_(range(3), act, cols)] = A
        if two_plane:
            P, Q = out[:, :nb, :nb], out[:, nb:, :nb]
            out[:, :nb, nb:] = -Q
            out[:, nb:, nb:] = P
        return out

    M01 = gram(J0, J1)
    J1f = np.broadcast_to(J1, (3,) + wm.shape + J1.shape[-1:])
    Ma = np.array([gram(J0, J0), M01 + M01.T, gram(J1f, J1)])
    Mf = np.zeros((3, n, n))
    Mf[np.ix_(range(3), act, act)] = 0.5 * (Ma + np.swapaxes(Ma, 1, 2))
    out = {"M": Mf}
    out["G"] = full(-jac["inertia"][..., nc:])
    out["K_cf"] = full(-jac["inertia"][..., :nc])
    out["K_decel"] = full(-jac["decel"][..., :nc])
    out["K_aero"] = full(-jac["aero"][..., :nc])
    out["D_aero"] = full(-jac["aero"][..., nc:])
    out["K_cap"] = full(-jac["cap"][..., :nc]) if "cap" in jac else np.zeros((3, n, n))
    return out


# ---------------------------------------------------------------------------
# The membrane build (one per coning angle, hub radius and options)
# ---------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True, eq=False)
class MembraneBuild:
    """Unit matrices of the membrane net at one coning angle (nondimensional).

    Lengths over the effective radius R, masses over the net mass m_R (net plus
    tabs), and unit Omega, qbar, u and a_d in those units: :func:`membrane_matrices`
    scales each part by its own parameter group (m_R R^2 Omega for G, qbar R^3 for
    the pressure stiffness, (qbar/u) R^4 for the damping, a_d m_R R, ...).

    Attributes
    ----------
    design : NetDesign
        The net (hub ring included).
    coning_deg : float
        Hub coning angle (deg).
    loading : float
        Loading parameter B of eq (5) of the coned equilibrium.
    drag_coefficient : float
        C_D of net, tabs and hub cap on q pi R^2 (the coned solution's).
    drag_coefficient_net : float
        The net's and tabs' share.
    n_shapes : int
        Retained shapes N (complex coordinates 3 + N).
    pressure_model : str
        "newtonian" or "follower".
    coordinates : tuple of str
        Coordinate names (:func:`membrane_coordinates`).
    poly : dict
        ``{part: array (3, n, n)}``: coefficients c0, c1, c2 of the part as
        ``c0 + c1 (h/R) + c2 (h/R)^2`` (M, G, K_cf, K_decel, K_aero, D_aero, K_cap);
        ``K_strain`` (n, n), independent of h.
    shape_frequencies_per_rev : numpy.ndarray
        Rotating-frame frequencies (cycles/rev) of the FE eigenvectors retained.
    n_elements : int
        FE elements along the net.
    n_azimuth : int
        Azimuth quadrature points.
    net_axial_force : float
        Axial Newtonian force of net and tabs at qbar = 1, R = 1 (its ratio to pi
        is the net's C_D: a check against the coned solution's).
    harmonic : int
        Circumferential harmonic n of the shapes (1 couples to payload and hub).
    held_only : bool
        Built for the held hub only (h-dependence not evaluated; flutter analysis).
    modulus_over_stress : float
        Fibre modulus over s_ref.
    """

    design: object
    coning_deg: float
    loading: float
    drag_coefficient: float
    drag_coefficient_net: float
    n_shapes: int
    pressure_model: str
    coordinates: tuple
    poly: dict
    shape_frequencies_per_rev: np.ndarray
    n_elements: int
    n_azimuth: int
    net_axial_force: float
    harmonic: int = 1
    held_only: bool = False
    modulus_over_stress: float = 250.0

    def part(self, name, h_over_R):
        """Return a part at cg height h/R (broadcast: (..., n, n))."""
        c = self.poly[name]
        if name == "K_strain":
            return c
        x = np.asarray(h_over_R, dtype=float)[..., None, None]
        return c[0] + c[1] * x + c[2] * x * x


def _gauss_points(regions, mesh, vecs, nn, free, rr, mtot):
    """Per Gauss point: r, z, derivatives, mass per unit xi, shape fields (over R, m_R).

    Points in element order, 5 per element; each region's coefficients evaluated at
    all of its points in one call.
    """
    from rotornet_ctrl.vibration import fem

    gx, gw = np.polynomial.legendre.leggauss(5)
    N, dN = fem._shape(gx)
    full = np.zeros((3 * nn, vecs.shape[1]))
    full[free, :] = vecs
    ks = np.array([e[0] for e in mesh.elements])
    nodes = np.array([e[1] for e in mesh.elements])                  # (E, 3)
    a = np.array([e[2] for e in mesh.elements], float)
    b = np.array([e[3] for e in mesh.elements], float)
    jac = 0.5 * (b - a)
    xg = 0.5 * (a + b)[:, None] + jac[:, None] * gx[None, :]          # (E, 5)
    coef = {name: np.empty(xg.shape) for name in ("r", "z", "g_r", "g_z", "m")}
    for k in np.unique(ks):
        sel = ks == k
        c = regions[k].coeffs(xg[sel].ravel())
        for name in coef:
            coef[name][sel] = np.asarray(c[name], float).reshape(-1, 5)
    out = {"r": coef["r"] / rr, "z": coef["z"] / rr, "dr": coef["g_r"] / rr,
           "dz": coef["g_z"] / rr, "m": coef["m"] / mtot, "w": gw[None, :] * jac[:, None],
           "beta": np.arctan2(coef["g_z"], coef["g_r"])}
    out = {key: val.ravel() for key, val in out.items()}
    ns = vecs.shape[1]
    for f, name in enumerate("UVW"):
        nodal = full[3 * nodes + f, :] / rr                            # (E, 3, ns)
        out[name] = np.einsum("gj,ejs->seg", N, nodal).reshape(ns, -1)
        out["d" + name] = (np.einsum("gj,ejs->seg", dN, nodal)
                           / jac[None, :, None]).reshape(ns, -1)
    return out


def _ritz_basis(M, q, n_shapes):
    """Mass-orthonormal basis of the first eigenvectors (near-dependent ones dropped)."""
    basis = []
    cands = []
    for j in range(q.shape[1]):
        z = q[:, j]
        # real up to a phase at a real eigenvalue; otherwise both parts span the pair
        z = z / (z[np.argmax(np.abs(z))] / abs(z[np.argmax(np.abs(z))]))
        cands += [z.real, z.imag]
    for x in cands:
        x0 = math.sqrt(max(float(x @ M @ x), 0.0))
        if x0 == 0.0:
            continue
        for _ in range(2):                      # Gram-Schmidt, twice for round-off
            for y in basis:
                x = x - (y @ M @ x) * y
        nrm = math.sqrt(max(float(x @ M @ x), 0.0))
        if nrm > 1e-6 * x0:
            basis.append(x / nrm)
        if len(basis) == n_shapes:
            break
    if len(basis) < n_shapes:
        raise ComputationError(f"only {len(basis)} independent n = 1 shapes found "
                               f"(n_shapes = {n_shapes})")
    return np.array(basis).T


@functools.lru_cache(maxsize=256)
def _coned_cached(design, coning_deg):
    """Return the coned membrane equilibrium at a hub coning angle (deg), cached.

    Shared by every build at that angle: the flight build and the held-hub build of
    the same trajectory point, the flutter harmonics, pressure-model variants.
    """
    from rotornet_ctrl.vibration import modes as vm

    return vm._coned_solution(design, beta=math.radians(coning_deg))


@dataclasses.dataclass(frozen=True, eq=False)
class _ShapeStage:
    """What a build takes from the equilibrium and the FE model.

    Independent of the pressure model of the perturbed membrane, the azimuth rule and
    the hub options, so shared by the builds that differ only in those.
    """

    B: float
    cd: float
    cd_net: float
    cap_cd: float
    lam: np.ndarray
    Kmodal: np.ndarray
    pts: dict


@functools.lru_cache(maxsize=1024)
def _shape_stage(design, coning_deg, n_shapes, n_elements, modulus_over_stress, shape_source,
                 harmonic):
    from rotornet_ctrl.vibration import fem
    from rotornet_ctrl.vibration import modes as vm

    rr = design.effective_radius_over_Rref()
    mtot = design.total_mass()
    if coning_deg > 0:
        sol = _coned_cached(design, coning_deg)
        regions = vm._coned_regions(sol, n_elements, modulus_over_stress,
                                    shape_source == "newtonian")
        B, cd, cd_net = sol.loading, sol.drag_coefficient, sol.drag_coefficient_net
        cap_cd = sol.hub_cap_drag_coefficient
    else:
        # flat net, no pressure: the flat-disk limits (coned.py) are only bookkeeping
        regions = vm._flat_regions(design, n_elements, modulus_over_stress)
        cap_cd = 2.0 * design.hub_radius_over_R**2
        B, cd, cd_net = 0.0, 2.0, 2.0 - cap_cd
    mesh = fem.build_mesh(regions)
    if vm._lumped(design, mesh):
        raise ValueError("design: point tip masses (tab_radius_increase = 0 with tip mass) are "
                         "not in the membrane model; allowed: a net with tabs or without tips")
    mats = fem.assemble(regions, mesh, harmonic, 1.0)
    lam, q = fem.solve_quadratic(mats.M, mats.H, mats.K, n_wanted=2 * n_shapes + 4)
    basis = _ritz_basis(mats.M, q, n_shapes)
    # strain energy only: no spin, no pressure (the model writes those itself)
    unloaded = [dataclasses.replace(r, coeffs=_strain_only(r.coeffs)) for r in regions]
    Ks = fem.assemble(unloaded, mesh, harmonic, 0.0).K
    # FE energies are theta averages over the whole ring: (1/2) of a field's amplitude^2
    # (n >= 1).  Units: FE energy
    # rho_e a_f R_ref^3 omega^2 (fields in R_ref); here m_R R^2 Omega^2 with fields over
    # R: a factor 1 / (mtot rr^2).
    Kmodal = 0.5 * basis.T @ Ks @ basis / (mtot * rr * rr)
    pts = _gauss_points(regions, mesh, basis, mats.n_nodes, mats.free, rr, mtot)
    for arr in (lam, Kmodal, *pts.values()):
        arr.setflags(write=False)        # shared by the builds of this stage
    return _ShapeStage(B=B, cd=cd, cd_net=cd_net, cap_cd=cap_cd, lam=lam, Kmodal=Kmodal,
                       pts=pts)


@functools.lru_cache(maxsize=1024)
def _build_cached(design, coning_deg, n_shapes, pressure_model, n_elements, n_azimuth,
                  modulus_over_stress, shape_source, harmonic, held_only, two_plane=True):
    st = _shape_stage(design, coning_deg, n_shapes, n_elements, modulus_over_stress,
                      shape_source, harmonic)
    B, cd, cd_net, cap_cd = st.B, st.cd, st.cd_net, st.cap_cd
    lam, Kmodal, pts = st.lam, st.Kmodal, st.pts
    kin = _MembraneKinematics(pts, n_shapes, harmonic)
    psi = 2 * np.pi * np.arange(n_azimuth) / n_azimuth
    wm = (pts["m"] * pts["w"])[:, None] * np.full(n_azimuth, 1.0 / n_azimuth)[None, :]
    wa = pts["w"][:, None] * np.full(n_azimuth, 2 * np.pi / n_azimuth)[None, :]
    p_ref = 2.0 * np.cos(pts["beta"]) ** 2
    # static axial Newtonian force of net and tabs at qbar = 1, R = 1 (check against C_D)
    q0 = np.zeros(2 * kin.nb)
    _, _, _, r_x, r_p = kin.jets(q0, q0, psi, [0])
    Nv = np.cross(r_x, r_p, axis=0)
    axial = float(np.sum(wa * 2.0 * Nv[2] ** 2 / np.sum(Nv * Nv, axis=0) * Nv[2]))
    active = ([i for i in range(2 * kin.nb) if i % kin.nb >= 3] if held_only else None)
    # held hub: the h coefficients vanish (only the payload tilt moves the hub centre)
    polys = _linearise(kin, psi, wm, wa, pressure_model, p_ref, math.pi * cap_cd, active,
                       two_plane)
    nb = kin.nb
    Kst = np.zeros((2 * nb, 2 * nb))
    Kst[3:nb, 3:nb] = Kmodal
    Kst[nb + 3:, nb + 3:] = Kmodal
    polys["K_strain"] = Kst
    # lambda is over omega: cycles per revolution in the rotating frame
    fr = np.sort(np.abs(lam.real[np.abs(lam.imag) < 1e-6 * np.maximum(np.abs(lam.real), 1.0)]))
    return MembraneBuild(design=design, coning_deg=float(coning_deg), loading=float(B),
                         drag_coefficient=float(cd), drag_coefficient_net=float(cd_net),
                         n_shapes=n_shapes, pressure_model=pressure_model,
                         coordinates=membrane_coordinates(n_shapes), poly=polys,
                         shape_frequencies_per_rev=fr[:2 * n_shapes], n_elements=n_elements,
                         n_azimuth=n_azimuth, net_axial_force=axial, harmonic=harmonic,
                         held_only=held_only, modulus_over_stress=modulus_over_stress)


def _strain_only(coeffs):
    def f(x):
        c = dict(coeffs(x))
        c["pressure"] = np.zeros_like(np.asarray(x, dtype=float))
        c["dpressure"] = np.zeros_like(np.asarray(x, dtype=float))
        return c
    return f


def membrane_build(coning_deg, design=None, *, n_shapes=DEFAULT_N_SHAPES,
                   pressure_model="newtonian", n_elements=DEFAULT_N_ELEMENTS,
                   n_azimuth=DEFAULT_N_AZIMUTH, modulus_over_stress=None,
                   shape_source="follower", harmonic=1, held_only=False,
                   verify_two_plane=False):
    """Build the membrane net's unit matrices at one hub coning angle (cached).

    Parameters
    ----------
    coning_deg : float
        Hub coning angle beta_b (deg), in [0, 45].
    design : NetDesign, optional
        The net; ``net.STANDARD_NET`` (b/R = 0.15) by default.
    n_shapes : int, optional
        Retained n = 1 shapes (>= 1).
    pressure_model : {"newtonian", "follower"}, optional
        Pressure on the perturbed membrane (module docstring).
    n_elements : int, optional
        Quadratic elements along the net (>= 4).
    n_azimuth : int, optional
        Azimuth quadrature points (>= 8).
    modulus_over_stress : float, optional
        Fibre modulus over s_ref (> 1); the vibration model's default.
    shape_source : {"follower", "newtonian"}, optional
        Pressure model of the FE problem whose eigenvectors are the Ritz shapes.
    harmonic : int, optional
        Circumferential harmonic n >= 1 of the shapes; only n = 1 couples to the
        payload and hub (the others are for :mod:`rotornet_ctrl.dynamics.flutter`).
    held_only : bool, optional
        Build the held-hub matrices only (faster; no cg-height dependence).
    verify_two_plane : bool, optional
        Linearise every column instead of filling plane y from plane x by the
        two-plane form (twice the cost; the invariant tests use it).

    Returns
    -------
    MembraneBuild

    Raises
    ------
    ValueError
        For a bad parameter (named).
    ComputationError
        If the coned equilibrium or the eigen solution fails.
    """
    from rotornet_ctrl.net import STANDARD_NET, NetDesign
    from rotornet_ctrl.vibration.modes import DEFAULT_MODULUS_OVER_STRESS

    design = STANDARD_NET if design is None else design
    if not isinstance(design, NetDesign):
        raise ValueError(f"design = {design!r} must be a NetDesign")
    cd = v.check_range("coning_deg", coning_deg, 0.0, 45.0, "deg")
    v.check_choice("pressure_model", pressure_model, PRESSURE_MODELS)
    v.check_choice("shape_source", shape_source, PRESSURE_MODELS)
    ns = v.check_int_at_least("n_shapes", n_shapes, 1)
    ne = v.check_int_at_least("n_elements", n_elements, 4)
    na = v.check_int_at_least("n_azimuth", n_azimuth, 8)
    ratio = DEFAULT_MODULUS_OVER_STRESS if modulus_over_stress is None else \
        v.check_range("modulus_over_stress", modulus_over_stress, 1.0, math.inf, lo_open=True)
    # n = 0 is left out: its radial/axial and tangential fields are not rotations of
    # one another (no two-plane form), and the collective mode couples with the spin and
    # axial motion, which this model holds.
    n = v.check_int_at_least("harmonic", harmonic, 1)
    # quadrature exact for the products of two harmonic-n fields with the frame terms
    na = max(na, 4 * n + 4)
    return _build_cached(design, float(cd), ns, pressure_model, ne, na, float(ratio),
                         shape_source, n, bool(held_only or n != 1), not verify_two_plane)


# ---------------------------------------------------------------------------
# Conditions
# ---------------------------------------------------------------------------


def steady_state(build, spin_rate, net_mass, net_radius, total_mass):
    """Return the membrane equilibrium's (qbar, a_d) at a spin rate (Pa, m/s^2).

    ``qbar = B Omega^2 m_R / (2 pi R)`` (eq 5 with eq 4's ``p = 2 qbar cos^2``) and
    ``a_d = qbar C_D pi R^2 / m`` (C_D of net, tabs and hub cap); arrays broadcast.
    """
    Om = np.asarray(spin_rate, dtype=float)
    R = np.asarray(net_radius, dtype=float)
    q = build.loading * Om**2 * np.asarray(net_mass, float) / (2 * np.pi * R)
    a = q * build.drag_coefficient * np.pi * R**2 / np.asarray(total_mass, float)
    return q, a


def membrane_matrices(build, *, spin_rate, speed, payload_mass, payload_inertia, cg_height,
                      hub_mass, hub_transverse_inertia, hub_polar_inertia, hub_stiffness,
                      hub_damping, net_mass, net_radius, dynamic_pressure=None,
                      deceleration=None, payload_spin_inertia=0.0, structural_damping=0.0):
    """Return the second-order matrices of the membrane model (SI; arrays broadcast).

    Parameters
    ----------
    build : MembraneBuild
        From :func:`membrane_build` (coning angle, hub radius b/R of its design).
    spin_rate : float or array_like
        Spin rate Omega (rad/s).
    speed : float or array_like
        Flight speed u (m/s).
    payload_mass, payload_inertia : float or array_like
        Payload mass (kg) and pitch inertia about its cg (kg m^2).
    cg_height : float or array_like
        Payload cg aft of the hub plane h (m).
    hub_mass, hub_transverse_inertia, hub_polar_inertia : float or array_like
        Mass (kg), transverse and polar inertias (kg m^2) of all that moves with the
        hub: the hub's own plus the net inside the hub ring
        (``FlightCondition.hub_body``, the 8-DOF model's hub).  The FE net starts at
        the ring, so the inboard net is in these and not in the shapes.
    hub_stiffness, hub_damping : float or array_like
        Hub tilt spring (N m/rad) and damper (N m s/rad).
    net_mass, net_radius : float or array_like
        Net mass m_R (net and tabs over the whole disk, the inboard part included,
        kg) and effective radius R (m).
    dynamic_pressure, deceleration : float or array_like, optional
        Steady qbar (Pa) and a_d (m/s^2); the membrane equilibrium's
        (:func:`steady_state`) by default.
    payload_spin_inertia : float or array_like, optional
        Polar inertia J_P (kg m^2) of a payload that spins with the rotor (the Mars
        probe of CR-247 Section XI, no bearing); 0 (default): the payload does not
        spin (the Fig 17 manned vehicle's bearing).  Its gyroscopic moment is the
        generated model's term of a spinning body (the hub's J_h term) on the
        payload's own tilt (``parts["G_payload_spin"]``), and the hub mount, which
        then turns with hub and payload, damps the rotating-frame rate of the hub
        tilt: a circulatory stiffness ``Omega c_h J`` on gamma
        (``parts["Kc_hub_rotating"]``, in ``Kc``).
    structural_damping : float, optional
        zeta_s >= 0 (dimensionless), default 0 (the flight-condition path,
        :func:`vehicle_arguments`, gives :data:`DEFAULT_STRUCTURAL_DAMPING`):
        Kelvin-Voigt dissipation ``(1/2) eta eps'^T K_strain eps'`` of the net's
        strain energy on the *material* rate of the shapes, ``eta = 2 zeta_s /
        Omega``, ``eps' = q' + Omega J q`` (n = 1: material at azimuth psi moves
        through the fixed multiblade field at Omega), so a damping ``eta K_strain``
        and a circulatory stiffness ``eta Omega K_strain J`` (skew: in ``Kc``), with
        ``J (a_k, b_k) = (b_k, -a_k)``; the form of
        :func:`rotornet_ctrl.dynamics.flutter.held_net_roots` (``parts``
        ``D_structural`` and ``Kc_structural``).

    Returns
    -------
    LinearMatrices
        M, D, G, K, Kc, B (hub moments), C (gyros) over ``build.coordinates``;
        ``parts`` by origin.
    """
    if build.held_only:
        raise ValueError(f"build: harmonic {build.harmonic}, held_only = {build.held_only}; "
                         "the flight model needs an n = 1 build with held_only = False")
    Om = np.asarray(spin_rate, float)
    R = np.asarray(net_radius, float)
    mR = np.asarray(net_mass, float)
    mP, IP = np.asarray(payload_mass, float), np.asarray(payload_inertia, float)
    h = np.asarray(cg_height, float)
    mh = np.asarray(hub_mass, float)
    b = build.design.hub_radius_over_R * R
    # the decelerated mass: payload, hub body (inboard net included) and the net
    # outboard of the ring (= FlightCondition.total_mass for the hub_body arguments)
    total = mP + mh + mR - net_inboard(build.design, mR, R, b)[0]
    q0, a0 = steady_state(build, Om, mR, R, total)
    qbar = q0 if dynamic_pressure is None else np.asarray(dynamic_pressure, float)
    a_d = a0 if deceleration is None else np.asarray(deceleration, float)
    u = np.asarray(speed, float)
    shape = np.broadcast_shapes(Om.shape, R.shape, mR.shape, mP.shape, IP.shape, h.shape,
                                mh.shape, qbar.shape, a_d.shape, u.shape,
                                np.shape(hub_stiffness), np.shape(hub_damping),
                                np.shape(hub_transverse_inertia), np.shape(hub_polar_inertia))
    nb = 3 + build.n_shapes
    n = 2 * nb
    S = np.ones(shape + (n,))
    S[..., 0] = 1.0 / np.broadcast_to(R, shape)
    S[..., nb] = S[..., 0]
    SS = S[..., :, None] * S[..., None, :]
    hR = h / R
    e = lambda x: np.broadcast_to(np.asarray(x, float), shape)[..., None, None]  # noqa: E731
    parts = {
        "M_net": e(mR * R**2) * build.part("M", hR) * SS,
        "G_net": e(mR * R**2 * Om) * build.part("G", hR) * SS,
        "K_inertia_net": e(mR * R**2 * Om**2) * build.part("K_cf", hR) * SS,
        "K_strain": e(mR * R**2 * Om**2) * build.part("K_strain", hR) * SS,
        "K_decel_net": e(a_d * mR * R) * build.part("K_decel", hR) * SS,
        "K_aero": e(qbar * R**3) * build.part("K_aero", hR) * SS,
        "D_aero": e(qbar / u * R**4) * build.part("D_aero", hR) * SS,
        "K_cap": e(qbar * R**3) * build.part("K_cap", hR) * SS,
    }
    # payload and hub: the generated 8-DOF terms with no net (zero moments; the net
    # tilt kinematics kappa then enters no term, checked: kappa 0 and 1 agree exactly)
    zero = np.zeros(shape)
    args = dict(m_P=mP, I_P=IP, h=h, m_h=mh, I_h=hub_transverse_inertia, J_h=hub_polar_inertia,
                k_h=hub_stiffness, c_h=hub_damping, b=b, beta=math.radians(build.coning_deg),
                Omega=Om, qbar=qbar, u=u, a_d=a_d, Mn0=zero, Mn1=zero, Mn2=zero, A0=zero,
                A1=zero, A2=zero, A3=zero, kappa=zero + gen.NET_TILT["rigid"])
    g = dict(zip(gen.MATRICES, gen.linear_matrices(
        *[np.broadcast_to(np.asarray(args[k], float), shape) for k in gen.ARGUMENTS]),
        strict=True))
    idx = [0, 1, 2, nb, nb + 1, nb + 2]
    src = [0, 1, 2, 4, 5, 6]

    def embed(A):
        out = np.zeros(shape + (n, n))
        out[..., np.ix_(idx, idx)[0], np.ix_(idx, idx)[1]] = A[..., np.ix_(src, src)[0],
                                                              np.ix_(src, src)[1]]
        return out

    for k in ("M", "G", "D_hub", "K_inertia", "K_decel", "K_spring"):
        parts[k + "_body"] = embed(g[k])
    JP = np.asarray(payload_spin_inertia, float)
    if np.any(JP < 0) or not np.all(np.isfinite(JP)):
        raise ValueError(f"payload_spin_inertia = {payload_spin_inertia!r} must be >= 0 (kg m^2)")
    if np.any(JP > 0):
        # A body of polar inertia J spinning at Omega and tilted by alpha: the generated
        # hub's J_h gyroscopic term restricted to a tilt of alpha alone (the hub tilts by
        # alpha + gamma, so the alpha-alpha block of its G is exactly that body's).
        only = dict(args, m_P=zero, I_P=zero, m_h=zero, I_h=zero, k_h=zero, c_h=zero,
                    J_h=np.broadcast_to(JP, shape))
        gs = dict(zip(gen.MATRICES, gen.linear_matrices(
            *[np.broadcast_to(np.asarray(only[k], float), shape) for k in gen.ARGUMENTS]),
            strict=True))["G"]
        Gp = np.zeros(shape + (n, n))
        a_idx = [1, nb + 1]
        Gp[..., np.ix_(a_idx, a_idx)[0], np.ix_(a_idx, a_idx)[1]] = \
            gs[..., np.ix_([1, 5], [1, 5])[0], np.ix_([1, 5], [1, 5])[1]]
        parts["G_body"] = parts["G_body"] + Gp
        parts["G_payload_spin"] = Gp
        # The hub mount then turns with hub and payload, so its damper acts on their
        # relative tilt rate in the rotating frame, gamma' + Omega J gamma (J as the
        # shapes' below): rotating ("internal") damping, a circulatory stiffness
        # Omega c_h J on gamma, the form of the net's Kelvin-Voigt term (rotating
        # damping destabilises a forward whirl slower than the spin: Kimball, "Internal
        # friction theory of shaft whirling", GE Review 1924).  The despun payload's
        # mount damps the non-rotating rate (the 8-DOF model's).
        Jg = np.zeros((n, n))
        Jg[2, nb + 2], Jg[nb + 2, 2] = 1.0, -1.0
        parts["Kc_hub_rotating"] = (e(np.where(np.broadcast_to(JP, shape) > 0, Om, 0.0))
                                    * (parts["D_hub_body"] @ Jg))
    zs = np.asarray(v.check_nonnegative("structural_damping", structural_damping), float)
    if zs.shape != ():
        raise ValueError("structural_damping must be a scalar (dimensionless zeta_s)")
    M = parts["M_net"] + parts["M_body"]
    G = parts["G_net"] + parts["G_body"]
    D = parts["D_aero"] + parts["D_hub_body"]
    Ktot = sum(parts[k] for k in ("K_inertia_net", "K_strain", "K_decel_net", "K_aero", "K_cap",
                                  "K_inertia_body", "K_decel_body", "K_spring_body"))
    if "Kc_hub_rotating" in parts:
        Ktot = Ktot + parts["Kc_hub_rotating"]
    if zs > 0:
        J = np.zeros((n, n))  # the n = 1 shapes' material rate q' + Omega J q
        for k in range(build.n_shapes):
            J[3 + k, nb + 3 + k] = 1.0
            J[nb + 3 + k, 3 + k] = -1.0
        parts["D_structural"], parts["Kc_structural"] = kelvin_voigt(
            e(mR * R**2) * build.part("K_strain", hR) * SS, J, zs, e(Om))
        D = D + parts["D_structural"]
        Ktot = Ktot + parts["Kc_structural"]
    Kt = np.swapaxes(Ktot, -1, -2)
    Bm = np.zeros(shape + (n, 2))
    Bm[..., 2, 0] = 1.0
    Bm[..., nb + 2, 1] = 1.0
    C = np.zeros(shape + (2, n))
    C[..., 0, 1] = 1.0
    C[..., 1, nb + 1] = 1.0
    return LinearMatrices(M=0.5 * (M + np.swapaxes(M, -1, -2)), D=D, G=G, K=0.5 * (Ktot + Kt),
                          Kc=0.5 * (Ktot - Kt), B=Bm, C=C, parts=parts,
                          coordinates=build.coordinates)


def kelvin_voigt(k_unit, coupling, zeta, omega=1.0):
    """Kelvin-Voigt dissipation of a spinning net: (damping, circulatory stiffness).

    The dissipation ``(1/2) eta eps'^T K_strain eps'`` acts on the material's strain
    rate, whose coordinates' rate is ``q' + Omega C q`` in the frame of ``q`` (``C``
    the ``coupling``: ``n J`` for the held net's harmonic n, the shapes' ``J`` for the
    flight model's n = 1 shapes, 0 at n = 0).  With ``eta = 2 zeta_s / Omega`` and
    ``K_strain = Omega^2 k_unit`` (the tension is centrifugal) the damping is
    ``eta K_strain = 2 zeta_s Omega k_unit`` and the circulatory stiffness
    ``eta Omega K_strain C = 2 zeta_s Omega^2 k_unit C``: written without dividing by
    Omega.  One form for the flight model (:func:`membrane_matrices`) and the flutter
    model (``flutter.held_net_roots``, ``flutter.axisymmetric_roots``).

    Parameters
    ----------
    k_unit : numpy.ndarray
        Strain stiffness per unit Omega^2, shape ``(..., n, n)`` (its units times s^2).
    coupling : numpy.ndarray or None
        ``C`` (n, n); None: no circulatory part (n = 0).
    zeta : float or numpy.ndarray
        zeta_s >= 0 (dimensionless), broadcast over the leading axes.
    omega : float or numpy.ndarray
        Spin rate (rad/s; 1 in the flutter model's units of Omega), broadcast alike
        (a ``(..., 1, 1)`` array is taken as given).

    Returns
    -------
    (numpy.ndarray, numpy.ndarray or None)
    """
    z = np.asarray(zeta, float)
    z = z if z.ndim >= 2 and z.shape[-2:] == (1, 1) else z[..., None, None]
    w = np.asarray(omega, float)
    w = w if w.ndim >= 2 and w.shape[-2:] == (1, 1) else w[..., None, None]
    d = 2.0 * z * w * k_unit
    return d, (None if coupling is None else w * (d @ coupling))


def membrane_condition_matrices(cond, build=None, **build_options):
    """Return the membrane model at a FlightCondition's vehicle, coning, spin and speed.

    The condition's own dynamic pressure and deceleration (its rigid-cone
    equilibrium) are *not* used: the membrane equilibrium's are
    (:func:`steady_state`), the trajectory's own.

    Parameters
    ----------
    cond : FlightCondition
        Scalar or batched condition with one coning angle (rad) and hub radius
        ratio b/R (SI fields).
    build : MembraneBuild, optional
        A build at the condition's coning angle and hub ratio; made if absent.
    **build_options
        Passed to :func:`membrane_build`.

    Returns
    -------
    LinearMatrices
    """
    beta = np.unique(np.round(np.degrees(np.asarray(cond.coning, float)).ravel(), 9))
    bR = np.unique(np.round((np.asarray(cond.hub_radius, float)
                             / np.asarray(cond.net_radius, float)).ravel(), 9))
    if len(beta) != 1 or len(bR) != 1:
        raise ValueError("cond: the membrane model needs one coning angle and one hub ratio b/R "
                         f"per call, got {len(beta)} and {len(bR)}")
    if build is None:
        design = dataclasses.replace(cond.design, hub_radius_over_R=float(bR[0]))
        build = membrane_build(float(beta[0]), design, **build_options)
    elif abs(build.design.hub_radius_over_R - bR[0]) > 1e-9 or \
            abs(build.coning_deg - beta[0]) > 1e-9:
        raise ValueError(f"build is for {build.coning_deg} deg, b/R = "
                         f"{build.design.hub_radius_over_R}; cond is {beta[0]} deg, b/R = {bR[0]}")
    return membrane_matrices(build, **vehicle_arguments(cond))


def _condition_build(cond, **build_options):
    bR = float(cond.hub_radius / cond.net_radius)
    design = dataclasses.replace(cond.design, hub_radius_over_R=bR)
    return membrane_build(math.degrees(float(cond.coning)), design, **build_options)


def condition_steady_state(cond, **build_options):
    """Return the membrane equilibrium's (qbar, a_d) of every condition (Pa, m/s^2).

    The steady state :func:`condition_model` analyses each condition at (the build
    of its own coning angle and hub ratio, cached), without assembling the matrices;
    arrays of shape ``cond.shape`` (scalar or 1-D batch).
    """
    shape = cond.shape
    if shape == ():
        build = _condition_build(cond, **build_options)
        q, a = steady_state(build, float(cond.spin_rate), float(cond.net_mass),
                            float(cond.net_radius), float(cond.total_mass))
        return np.asarray(float(q)), np.asarray(float(a))
    if len(shape) != 1:
        raise ValueError(f"cond has batch shape {shape}; a scalar or 1-D batch is required")
    res = [condition_steady_state(cond.take(i), **build_options) for i in range(shape[0])]
    return np.array([float(r[0]) for r in res]), np.array([float(r[1]) for r in res])


def condition_model(cond, **build_options):
    """Return the membrane model of every condition of a (batched) FlightCondition.

    Each condition gets the build of its own coning angle and hub ratio (cached,
    :func:`membrane_build`), its vehicle, spin and speed (:func:`vehicle_arguments`)
    and the membrane equilibrium's dynamic pressure and deceleration.

    Parameters
    ----------
    cond : FlightCondition
        Scalar or batched condition (SI).
    **build_options
        Passed to :func:`membrane_build`.

    Returns
    -------
    (LinearMatrices, numpy.ndarray, numpy.ndarray)
        The matrices of shape ``cond.shape + (n, n)`` (``parts`` empty for a batch),
        the steady dynamic pressure (Pa) and deceleration (m/s^2), shape ``cond.shape``.
    """
    shape = cond.shape
    if shape == ():
        build = _condition_build(cond, **build_options)
        lm = membrane_matrices(build, **vehicle_arguments(cond))
        q, a = steady_state(build, float(cond.spin_rate), float(cond.net_mass),
                            float(cond.net_radius), float(cond.total_mass))
        return lm, np.asarray(float(q)), np.asarray(float(a))
    if len(shape) != 1:
        raise ValueError(f"cond has batch shape {shape}; a scalar or 1-D batch is required")
    res = [condition_model(cond.take(i), **build_options) for i in range(shape[0])]
    lms = [r[0] for r in res]
    st = {k: np.stack([getattr(m, k) for m in lms]) for k in ("M", "D", "G", "K", "Kc", "B", "C")}
    lm = LinearMatrices(**st, parts={}, coordinates=lms[0].coordinates)
    return (lm, np.array([float(r[1]) for r in res]), np.array([float(r[2]) for r in res]))


def complex_coordinates(coordinates):
    """Return the complex coordinate names of a two-plane model's real coordinates.

    Plane x's names (the first half) become ``X_p``, ``A``, ``Gamma`` and the
    net's ``H`` (8-DOF ``eta_x``) or ``H_k`` (membrane shape ``a_k``): the complex
    coordinate is plane x + i plane y.

    Examples
    --------
    >>> complex_coordinates(membrane_coordinates(2))
    ('X_p', 'A', 'Gamma', 'H_1', 'H_2')
    """
    n = len(coordinates) // 2
    fixed = {"x_p": "X_p", "alpha_x": "A", "gamma_x": "Gamma", "eta_x": "H"}
    out = []
    for c in coordinates[:n]:
        if c in fixed:
            out.append(fixed[c])
        elif c.startswith("a_"):
            out.append("H_" + c[2:])
        else:
            raise ValueError(f"coordinate {c!r} has no complex name (plane x of a two-plane model)")
    return tuple(out)


def vehicle_arguments(cond):
    """Return a FlightCondition's vehicle as :func:`membrane_matrices` keywords.

    Spin rate, speed, payload, cg height, hub spring and damper, net mass and radius,
    the hub as ``cond.hub_body`` (the hub's own plus the net inside the ring, as
    the 8-DOF model takes it), the payload's polar inertia if it spins with the rotor
    (``cond.payload_spin_inertia``, 0 for a despun payload) and the net's structural
    damping :data:`DEFAULT_STRUCTURAL_DAMPING`.  Override any of them by keyword at the
    call.
    """
    m_h, I_h, J_h = cond.hub_body
    return dict(spin_rate=cond.spin_rate, speed=cond.speed, payload_mass=cond.payload_mass,
                payload_inertia=cond.payload_inertia, cg_height=cond.cg_height, hub_mass=m_h,
                hub_transverse_inertia=I_h, hub_polar_inertia=J_h,
                hub_stiffness=cond.hub_stiffness, hub_damping=cond.hub_damping,
                net_mass=cond.net_mass, net_radius=cond.net_radius,
                payload_spin_inertia=cond.payload_spin_inertia,
                structural_damping=DEFAULT_STRUCTURAL_DAMPING)


def complex_matrices(lm):
    """Return the complex second-order form (M, C, K, B, C_out) of a two-plane model.

    Every real matrix is ``[[P, -Q], [Q, P]]`` over (plane x, plane y); the complex
    form is ``P + i Q`` on ``X = x + i y``.
    """
    n = lm.M.shape[-1] // 2

    def cx(A):
        return A[..., :n, :n] + 1j * A[..., n:, :n]

    return (cx(lm.M), cx(lm.velocity), cx(lm.stiffness),
            lm.B[..., :n, 0:1] + 1j * lm.B[..., n:, 0:1],
            lm.C[..., 0:1, :n] + 1j * lm.C[..., 1:2, :n])


def complex_eigenvalues(lm):
    """Return the complex-form eigenvalues (1/s), shape (..., 2 (3 + N)).

    Positive imaginary part: whirl with the spin (progressive).  The real model's
    eigenvalues are these and their conjugates.
    """
    Mc, Cc, Kc, _, _ = complex_matrices(lm)
    n = Mc.shape[-1]
    shape = Mc.shape[:-2]
    try:
        MiK = np.linalg.solve(Mc, Kc)
        MiC = np.linalg.solve(Mc, Cc)
    except np.linalg.LinAlgError as exc:
        raise ComputationError(f"singular mass matrix: {exc}") from None
    A = np.zeros(shape + (2 * n, 2 * n), dtype=complex)
    A[..., :n, n:] = np.eye(n)
    A[..., n:, :n] = -MiK
    A[..., n:, n:] = -MiC
    ev = np.linalg.eigvals(A)
    if not np.all(np.isfinite(ev)):
        raise ComputationError("non-finite eigenvalue of the membrane model")
    return ev


# ---------------------------------------------------------------------------
# The rigid-generator reduction (the 8-DOF model through this machinery)
# ---------------------------------------------------------------------------


def rigid_generator_matrices(cond, n_azimuth=DEFAULT_N_AZIMUTH):
    """Return the 8-DOF model rebuilt with this module's machinery (rigid generators).

    The net's shapes replaced by the 8-DOF model's rigid generators (exact
    rotations, ``cond.net_tilt``), its mass and area moments
    (``cond.generated_arguments``), the payload and hub terms as in
    :func:`membrane_matrices`, no hub cap and no strain energy: the reduction
    check against :func:`rotornet_ctrl.dynamics.matrices` (scalar ``cond``).

    Returns
    -------
    LinearMatrices
        Over ``dynamics.COORDINATES``.
    """
    if cond.shape != ():
        raise ValueError(f"cond must be a single condition, got shape {cond.shape}")
    a = dict(zip(gen.ARGUMENTS, (float(x) for x in cond.generated_arguments()), strict=True))
    kin = _RigidGeneratorKinematics(a["b"], a["beta"], float(cond.net_radius - cond.hub_radius),
                                    (a["Mn0"], a["Mn1"], a["Mn2"]),
                                    a["kappa"])
    psi = 2 * np.pi * np.arange(n_azimuth) / n_azimuth
    h = a["h"]
    wm = kin.m_mass[:, None] * np.full(n_azimuth, 1.0 / n_azimuth)[None, :]
    wa = kin.w_area[:, None] * np.full(n_azimuth, 2 * np.pi / n_azimuth)[None, :]
    un = {k: c[0] + c[1] * h + c[2] * h * h for k, c in
          _linearise(kin, psi, wm, wa, "newtonian", None, 0.0, two_plane=False).items()}
    Om, qbar, u, a_d = a["Omega"], a["qbar"], a["u"], a["a_d"]
    zero = {k: 0.0 for k in ("Mn0", "Mn1", "Mn2", "A0", "A1", "A2", "A3")}
    g = dict(zip(gen.MATRICES, gen.linear_matrices(*[np.asarray({**a, **zero}[k], float)
                                                     for k in gen.ARGUMENTS]), strict=True))
    M = un["M"] + g["M"]
    G = Om * un["G"] + g["G"]
    D = qbar / u * un["D_aero"] + g["D_hub"]
    Ktot = (Om**2 * un["K_cf"] + a_d * un["K_decel"] + qbar * un["K_aero"] + g["K_inertia"]
            + g["K_decel"] + g["K_spring"])
    from .model import COORDINATES, _assemble

    ref = _assemble(cond.generated_arguments())
    parts = {"net_M": un["M"], "net_G": Om * un["G"], "net_D_aero": qbar / u * un["D_aero"],
             "net_K_inertia": Om**2 * un["K_cf"], "net_K_decel": a_d * un["K_decel"],
             "net_K_aero": qbar * un["K_aero"]}
    return LinearMatrices(M=0.5 * (M + M.T), D=D, G=G, K=0.5 * (Ktot + Ktot.T),
                          Kc=0.5 * (Ktot - Ktot.T), B=ref.B, C=ref.C, parts=parts,
                          coordinates=COORDINATES)


def trajectory_point_steady_state(result, index, vehicle, **build_options):
    """Return the membrane model's (qbar, a_d) at one point of an entry trajectory.

    The coning angle ``result.beta_b``, spin rate ``result.omega`` of the point and
    the vehicle's masses and radius: the membrane equilibrium (:func:`steady_state`)
    the trajectory itself flew, so qbar and a_d are the trajectory's (Pa, m/s^2).

    Parameters
    ----------
    result : EntryResult
        With arrays ``beta_b`` (rad), ``omega`` (rad/s).
    index : int
        Sample index.
    vehicle : FlightCondition
        The vehicle (its net design and hub ratio b/R are the trajectory net's).
    **build_options
        Passed to :func:`membrane_build`.

    Returns
    -------
    tuple of float
    """
    n = len(np.asarray(result.beta_b))
    if not isinstance(index, (int, np.integer)) or not -n <= index < n:
        raise ValueError(f"index = {index!r} must be an integer in [{-n}, {n})")
    beta = float(np.degrees(np.asarray(result.beta_b)[index]))
    bR = float(vehicle.hub_radius / vehicle.net_radius)
    build = membrane_build(beta, dataclasses.replace(vehicle.design, hub_radius_over_R=bR),
                           held_only=True, **build_options)
    q, a = steady_state(build, float(np.asarray(result.omega)[index]), vehicle.net_mass,
                        vehicle.net_radius, vehicle.total_mass)
    return float(q), float(a)
