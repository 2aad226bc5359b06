"""Assemble the linear 8-DOF model from the generated matrices: real and complex forms.

The generated module (``_generated.py``, from ``derivations/derive_linear_model.py``)
gives the second-order matrices by origin; here they are summed into

    M q'' + (D + G) q' + (K + Kc) q = B u,   y = C q,

with K the symmetric and Kc the skew-symmetric (circulatory) part of the
displacement matrix, G the gyroscopic matrix of the kinetic energy and D the hub
damper plus the aerodynamic rate terms.  The real 8x8 matrices have the block form
[[P, -Q], [Q, P]] over (plane x, plane y); the complex form P + iQ acts on
X = x + i y.  The complex form stays in numpy: python-control 0.10 casts complex
arrays to real, dropping the imaginary part with only a ComplexWarning.
"""

import dataclasses

import numpy as np

from rotornet_ctrl.errors import ComputationError

from . import _generated as gen

__all__ = [
    "COORDINATES", "INPUTS", "OUTPUTS", "STATE_NAMES", "COMPLEX_COORDINATES",
    "COMPLEX_STATE_NAMES", "LinearMatrices", "ComplexModel", "matrices", "first_order",
    "state_space", "complex_form", "hub_locked",
]

#: Generalised coordinates, in matrix order (plane x then plane y).  x_p, y_p:
#: payload cg lateral displacement (m); alpha: payload tilt vector (rad, the
#: direction its axis tips); gamma: hub tilt relative to the payload (rad);
#: eta: net tilt relative to the hub (rad; generator flap eta_x cos psi + eta_y sin psi,
#: with the default ``net_tilt="rigid"`` also the turn sin(beta) (eta_x sin psi -
#: eta_y cos psi) about the cone normal: the (nearly) rigid tilt of CR-247 Section IX).
COORDINATES = gen.COORDINATES
#: Actuator inputs: generalised moments on the hub tilt (N m); ``hub_moment_x``
#: tips the hub toward +x (a moment about +Y on the hub, reacted on the payload).
#: A tilt command gamma_c through the hub spring is hub_moment = k_h gamma_c.
INPUTS = ("hub_moment_x", "hub_moment_y")
#: Gyro outputs: the payload attitude (tilt vector, rad).
OUTPUTS = ("gyro_x", "gyro_y")
#: The 16 states: the coordinates, then their rates.
STATE_NAMES = tuple(COORDINATES) + tuple(c + "_dot" for c in COORDINATES)
#: Complex coordinates X = x + i y of the complex form.
COMPLEX_COORDINATES = ("X_p", "A", "Gamma", "H")
#: The 8 complex states.
COMPLEX_STATE_NAMES = COMPLEX_COORDINATES + tuple(c + "_dot" for c in COMPLEX_COORDINATES)


@dataclasses.dataclass(frozen=True, eq=False)
class LinearMatrices:
    """Second-order matrices of the linear model (SI, coordinate order ``COORDINATES``).

    Attributes
    ----------
    M : numpy.ndarray
        Mass matrix (..., 8, 8), symmetric positive definite.
    D : numpy.ndarray
        Damping: hub damper plus Newtonian rate terms (..., 8, 8) (not symmetric).
    G : numpy.ndarray
        Gyroscopic matrix of the kinetic energy (..., 8, 8), skew, proportional to Omega.
    K : numpy.ndarray
        Symmetric part of the displacement matrix (..., 8, 8).
    Kc : numpy.ndarray
        Skew-symmetric (circulatory) part of the displacement matrix (..., 8, 8).
    B : numpy.ndarray
        Actuator input matrix (..., 8, 2) for ``INPUTS``.
    C : numpy.ndarray
        Gyro output matrix (..., 2, 8) for ``OUTPUTS``.
    parts : dict
        The generated contributions by origin (``_generated.MATRICES``): M, G,
        D_hub, D_aero, K_inertia (centrifugal), K_decel (column load), K_spring,
        K_aero, each (..., 8, 8).
    coordinates : tuple of str
        Names of the coordinates (rows/columns).
    """

    M: np.ndarray
    D: np.ndarray
    G: np.ndarray
    K: np.ndarray
    Kc: np.ndarray
    B: np.ndarray
    C: np.ndarray
    parts: dict
    coordinates: tuple = COORDINATES

    @property
    def stiffness(self):
        """Total displacement matrix K + Kc (..., n, n)."""
        return self.K + self.Kc

    @property
    def velocity(self):
        """Total velocity matrix D + G (..., n, n)."""
        return self.D + self.G


@dataclasses.dataclass(frozen=True, eq=False)
class ComplexModel:
    """The complex 8-state form dX/dt = A X + B U, Y = C X (numpy only).

    Attributes
    ----------
    A : numpy.ndarray
        Complex state matrix (..., 8, 8) over ``COMPLEX_STATE_NAMES``.
    B : numpy.ndarray
        Complex input matrix (..., 8, 1); U = hub_moment_x + i hub_moment_y (N m).
    C : numpy.ndarray
        Complex output matrix (..., 1, 8); Y = gyro_x + i gyro_y (rad).

    Notes
    -----
    Never hand these to python-control: 0.10 casts complex matrices to real,
    dropping the imaginary part with only a ComplexWarning.  The real 16-state
    eigenvalues are ``eigenvalues()`` together with their complex conjugates.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray

    def eigenvalues(self):
        """Return the 8 complex eigenvalues (1/s), shape (..., 8)."""
        return np.linalg.eigvals(self.A)

    def real_eigenvalues(self):
        """Return the 16 eigenvalues of the real form: the 8 and their conjugates (1/s)."""
        ev = self.eigenvalues()
        return np.concatenate([ev, np.conj(ev)], axis=-1)


def _assemble(args):
    """Build LinearMatrices from generated-function arguments (no validation).

    ``args`` in ``_generated.ARGUMENTS`` order (the last, ``kappa``, picks the
    kinematics of the net tilt mode, ``_generated.NET_TILT``).
    """
    parts = dict(zip(gen.MATRICES, gen.linear_matrices(*args), strict=True))
    Ktot = parts["K_inertia"] + parts["K_decel"] + parts["K_spring"] + parts["K_aero"]
    Kt = np.swapaxes(Ktot, -1, -2)
    shape = Ktot.shape[:-2]
    B = np.zeros(shape + (8, 2))
    B[..., 2, 0] = 1.0
    B[..., 6, 1] = 1.0
    C = np.zeros(shape + (2, 8))
    C[..., 0, 1] = 1.0
    C[..., 1, 5] = 1.0
    return LinearMatrices(M=parts["M"], D=parts["D_hub"] + parts["D_aero"], G=parts["G"],
                          K=0.5 * (Ktot + Kt), Kc=0.5 * (Ktot - Kt), B=B, C=C, parts=parts)


def matrices(cond):
    """Return the second-order matrices M, D, G, K, Kc, B, C of a flight condition.

    Parameters
    ----------
    cond : FlightCondition
        The flight condition (SI); array fields give a leading batch shape.

    Returns
    -------
    LinearMatrices
        Arrays of shape ``cond.shape + (8, 8)`` (B: (..., 8, 2), C: (..., 2, 8)).

    Examples
    --------
    >>> from rotornet_ctrl.dynamics import FlightCondition
    >>> lm = matrices(FlightCondition.report_default())
    >>> lm.M.shape, bool(np.allclose(lm.G, -lm.G.T))
    ((8, 8), True)
    """
    return _assemble(cond.generated_arguments())


def _first_order_from(lm):
    M = lm.M
    n = M.shape[-1]
    shape = M.shape[:-2]
    try:
        MiK = np.linalg.solve(M, lm.stiffness)
        MiC = np.linalg.solve(M, lm.velocity)
        MiB = np.linalg.solve(M, lm.B)
    except np.linalg.LinAlgError as exc:
        raise ComputationError(f"singular mass matrix: {exc}") from None
    A = np.zeros(shape + (2 * n, 2 * n))
    A[..., :n, n:] = np.eye(n)
    A[..., n:, :n] = -MiK
    A[..., n:, n:] = -MiC
    B = np.zeros(shape + (2 * n, lm.B.shape[-1]))
    B[..., n:, :] = MiB
    ny = lm.C.shape[-2]
    C = np.zeros(shape + (ny + 2 * n, 2 * n))
    C[..., :ny, :n] = lm.C
    C[..., ny:, :] = np.eye(2 * n)
    return A, B, C


def first_order(cond):
    """Return the real 16-state first-order form (A, B, C) of a flight condition.

    State ``STATE_NAMES`` (coordinates then rates), inputs ``INPUTS``, outputs
    ``OUTPUTS`` followed by the 16 states.

    Parameters
    ----------
    cond : FlightCondition
        The flight condition (SI); batched fields give a leading batch shape.

    Returns
    -------
    tuple of numpy.ndarray
        A (..., 16, 16) in 1/s, B (..., 16, 2), C (..., 18, 16).
    """
    return _first_order_from(matrices(cond))


def state_space(cond):
    """Return the real 16-state system as a python-control ``StateSpace``.

    Parameters
    ----------
    cond : FlightCondition
        A single (not batched) flight condition (SI).

    Returns
    -------
    control.StateSpace
        States ``STATE_NAMES``; inputs ``INPUTS`` (N m); outputs ``OUTPUTS`` (rad)
        followed by the 16 states.
    """
    import control

    if cond.shape != ():
        raise ValueError(f"state_space needs a single flight condition, got shape {cond.shape}; "
                         "use first_order or complex_form for batches")
    A, B, C = first_order(cond)
    D = np.zeros((C.shape[0], B.shape[1]))
    return control.ss(A, B, C, D, states=list(STATE_NAMES), inputs=list(INPUTS),
                      outputs=list(OUTPUTS) + list(STATE_NAMES), name="rotornet_8dof")


def _complex_second_order(lm):
    def cx(A):
        return A[..., 0:4, 0:4] + 1j * A[..., 4:8, 0:4]

    return cx(lm.M), cx(lm.velocity), cx(lm.stiffness), \
        lm.B[..., 0:4, 0:1] + 1j * lm.B[..., 4:8, 0:1], \
        lm.C[..., 0:1, 0:4] + 1j * lm.C[..., 1:2, 0:4]


def complex_form(cond):
    """Return the complex 8-state form of a flight condition (numpy arrays only).

    Parameters
    ----------
    cond : FlightCondition
        The flight condition (SI); batched fields give a leading batch shape.

    Returns
    -------
    ComplexModel
        A (..., 8, 8), B (..., 8, 1), C (..., 1, 8), complex, over
        ``COMPLEX_STATE_NAMES``.
    """
    return _complex_from(matrices(cond))


def _complex_from(lm):
    Mc, Cc, Kc, Bc, Cout = _complex_second_order(lm)
    shape = Mc.shape[:-2]
    A = np.zeros(shape + (8, 8), dtype=complex)
    A[..., :4, 4:] = np.eye(4)
    A[..., 4:, :4] = -np.linalg.solve(Mc, Kc)
    A[..., 4:, 4:] = -np.linalg.solve(Mc, Cc)
    B = np.zeros(shape + (8, 1), dtype=complex)
    B[..., 4:, :] = np.linalg.solve(Mc, Bc)
    C = np.zeros(shape + (1, 8), dtype=complex)
    C[..., :, :4] = Cout
    return ComplexModel(A=A, B=B, C=C)


def hub_locked(lm):
    """Return the model with the hub tilt removed (hub rigidly fixed to the payload).

    Deletes the gamma rows and columns; the actuator then acts on nothing, so B
    is zero.  The limit of ``hub_stiffness -> infinity``.

    Parameters
    ----------
    lm : LinearMatrices
        The full 8-coordinate matrices.

    Returns
    -------
    LinearMatrices
        Six coordinates (``coordinates`` lists them).
    """
    keep = [i for i, c in enumerate(lm.coordinates) if not c.startswith("gamma")]

    def sub(A):
        return A[..., keep, :][..., :, keep]

    parts = {k: sub(A) for k, A in lm.parts.items()}
    return LinearMatrices(M=sub(lm.M), D=sub(lm.D), G=sub(lm.G), K=sub(lm.K), Kc=sub(lm.Kc),
                          B=np.zeros(lm.B[..., keep, :].shape), C=lm.C[..., :, keep],
                          parts=parts, coordinates=tuple(lm.coordinates[i] for i in keep))
