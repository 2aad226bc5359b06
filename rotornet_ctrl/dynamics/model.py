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
import functools
import math

import numpy as np

from rotornet_ctrl.errors import ComputationError

from . import _generated as gen

__all__ = [
    "COORDINATES", "INPUTS", "OUTPUTS", "STATE_NAMES", "COMPLEX_COORDINATES",
    "COMPLEX_STATE_NAMES", "OUTPUT_CHOICES", "LinearMatrices", "ComplexModel", "matrices",
    "first_order", "state_space", "complex_form", "hub_locked", "stiff_hub_reduction",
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

    @functools.cached_property
    def stiffness(self):
        """Total displacement matrix K + Kc (..., n, n)."""
        return self.K + self.Kc

    @functools.cached_property
    def velocity(self):
        """Total velocity matrix D + G (..., n, n)."""
        return self.D + self.G

    def first_order(self, out=None):
        """Return (A, B) of the real first-order form, state (coordinates, their rates).

        Parameters
        ----------
        out : tuple of numpy.ndarray, optional
            (A, B) arrays of the result's shapes to write into.

        Returns
        -------
        tuple of numpy.ndarray
            A (..., 2n, 2n) in 1/s and 1/s^2 blocks; B (..., 2n, inputs).
        """
        return _first_order_form(self.M, self.velocity, self.stiffness, self.B, out)


@dataclasses.dataclass(frozen=True, eq=False)
class ComplexModel:
    """The complex form: second-order M, D, K and first-order dX/dt = A X + B U, Y = C X.

    Attributes
    ----------
    A : numpy.ndarray
        Complex state matrix (..., 8, 8) over ``COMPLEX_STATE_NAMES``.
    B : numpy.ndarray
        Complex input matrix (..., 8, 1); U = hub_moment_x + i hub_moment_y (N m).
    C : numpy.ndarray
        Complex output matrix (..., 1, 8); Y = gyro_x + i gyro_y (rad).
    M : numpy.ndarray
        Complex second-order mass matrix (..., 4, 4) over ``COMPLEX_COORDINATES``
        (kg, kg m, kg m^2); real and symmetric (the planes do not couple by inertia).
    D : numpy.ndarray
        Complex velocity matrix (..., 4, 4): damping plus gyroscopic, D + G of the real
        form (N s/m, N m s/rad ...); the gyroscopic part is imaginary.
    K : numpy.ndarray
        Complex displacement matrix (..., 4, 4): K + Kc of the real form (N/m, N m/rad).
    b : numpy.ndarray
        Complex generalised-force column (..., 4, 1) of U (the hub tilt row).

    Notes
    -----
    M X'' + D X' + K X = b U is the second-order form of the same system.  Never hand
    these to python-control: 0.10 casts complex matrices to real, dropping the
    imaginary part with only a ComplexWarning.  The real 16-state eigenvalues are
    ``eigenvalues()`` together with their complex conjugates.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    M: np.ndarray
    D: np.ndarray
    K: np.ndarray
    b: np.ndarray

    @property
    def mass_diagonal(self):
        """Diagonal of the complex mass matrix (..., 4), real (kg; kg m^2)."""
        return np.real(np.diagonal(self.M, axis1=-2, axis2=-1))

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
    kinematics of the net tilt mode, ``_generated.NET_TILT``).  The sums are taken in
    the generated arrays' storage order (batch axes last, contiguous), so a large
    batch costs a few vector operations; B and C are the same for every condition and
    come back as read-only broadcast views.
    """
    parts = dict(zip(gen.MATRICES, gen.linear_matrices(*args), strict=True))
    # sums into one new buffer each (a large batch is memory-bound: few allocations)
    Ktot = parts["K_inertia"] + parts["K_decel"]
    Ktot += parts["K_spring"]
    Ktot += parts["K_aero"]
    Kt = np.swapaxes(Ktot, -1, -2)
    K = Ktot + Kt
    K *= 0.5
    D = parts["D_hub"] + parts["D_aero"]
    V = D + parts["G"]
    shape = Ktot.shape[:-2]
    lm = LinearMatrices(M=parts["M"], D=D, G=parts["G"], K=K, Kc=Ktot - K,
                        B=np.broadcast_to(_B, shape + _B.shape),
                        C=np.broadcast_to(_C, shape + _C.shape), parts=parts)
    # K + Kc and D + G are the generated sums themselves (cached properties)
    lm.__dict__["stiffness"] = Ktot
    lm.__dict__["velocity"] = V
    return lm


# actuator input and gyro output matrices of the real form (the same for every condition)
_B = np.zeros((8, 2))
_B[COORDINATES.index("gamma_x"), 0] = 1.0
_B[COORDINATES.index("gamma_y"), 1] = 1.0
_C = np.zeros((2, 8))
_C[0, COORDINATES.index("alpha_x")] = 1.0
_C[1, COORDINATES.index("alpha_y")] = 1.0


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
    return _assemble(_despun_arguments(cond))


def _despun_arguments(cond):
    """``cond.generated_arguments()``, refused for a payload that spins with the rotor.

    The 8-DOF model's payload is despun by construction (a bearing to the hub, CR-247
    Section II; its kinetic energy has no spin term), so a condition with
    ``payload_spin_inertia`` > 0 is never analysed as if it were despun.
    """
    cp = np.asarray(getattr(cond, "payload_spin_inertia", 0.0), dtype=float)
    if np.any(cp > 0):
        raise ValueError(
            f"payload_spin_inertia = {float(np.max(cp)):.4g} kg m^2: the 8-DOF (rigid net) "
            "model's payload is despun; a payload that spins with the rotor ([spin_control] "
            "payload_spins_with_rotor) is analysed with the membrane model (--net-model "
            "membrane, net_model='membrane')")
    return cond.generated_arguments()


def _first_order_form(M, V, K, Bq, out=None):
    """The one first-order builder: x = (q, q'), x' = A x + B u from M q'' + V q' + K q = Bq u.

    Real or complex, batched over leading axes; one inverse of M for all right-hand sides.
    ``out``: optional (A, B) arrays of the result's shape to write into.

    Returns
    -------
    A : numpy.ndarray
        (..., 2n, 2n).
    B : numpy.ndarray
        (..., 2n, m).
    """
    n = M.shape[-1]
    shape = np.broadcast_shapes(M.shape[:-2], V.shape[:-2], K.shape[:-2], Bq.shape[:-2])
    m = Bq.shape[-1]
    rhs = np.concatenate([np.broadcast_to(K, shape + (n, n)), np.broadcast_to(V, shape + (n, n)),
                          np.broadcast_to(Bq, shape + (n, m))], axis=-1)
    np.negative(rhs[..., :2 * n], out=rhs[..., :2 * n])
    # M is symmetric positive definite (a kinetic energy) and small: its inverse times
    # the right-hand sides costs a quarter of numpy's batched solve with 2n + m columns
    try:
        X = np.linalg.inv(M) @ rhs
    except np.linalg.LinAlgError as exc:
        raise ComputationError(f"singular mass matrix: {exc}") from None
    if out is None:
        out = (np.empty(shape + (2 * n, 2 * n), dtype=X.dtype),
               np.empty(shape + (2 * n, m), dtype=X.dtype))
    A, B = out
    A[..., :n, :n] = 0.0
    A[..., :n, n:] = np.eye(n)
    A[..., n:, :] = X[..., :2 * n]
    B[..., :n, :] = 0.0
    B[..., n:, :] = X[..., 2 * n:]
    return A, B


#: Output names ``first_order``/``state_space`` can return: the gyro, then every state.
OUTPUT_CHOICES = tuple(OUTPUTS) + tuple(STATE_NAMES)


def _output_matrix(outputs):
    """Rows (len(outputs), 16) of the chosen outputs over ``STATE_NAMES``."""
    if isinstance(outputs, str) or not len(outputs):
        raise ValueError(f"outputs = {outputs!r} must be a non-empty sequence of names from "
                         f"{', '.join(OUTPUT_CHOICES)}")
    C = np.zeros((len(outputs), 2 * len(COORDINATES)))
    for i, name in enumerate(outputs):
        if name in OUTPUTS:
            C[i, :len(COORDINATES)] = _C[OUTPUTS.index(name)]
        elif name in STATE_NAMES:
            C[i, STATE_NAMES.index(name)] = 1.0
        else:
            raise ValueError(f"outputs: {name!r} is not an output; allowed: "
                             f"{', '.join(OUTPUT_CHOICES)}")
    return C


def first_order(cond, outputs=OUTPUT_CHOICES):
    """Return the real 16-state first-order form (A, B, C) of a flight condition.

    State ``STATE_NAMES`` (coordinates then rates), inputs ``INPUTS``.

    Parameters
    ----------
    cond : FlightCondition
        The flight condition (SI); batched fields give a leading batch shape.
    outputs : sequence of str, optional
        Output names from ``OUTPUT_CHOICES``: ``OUTPUTS`` (gyro, rad) and the states.
        Default: the gyro outputs followed by the 16 states.

    Returns
    -------
    tuple of numpy.ndarray
        A (..., 16, 16) in 1/s, B (..., 16, 2), C (..., len(outputs), 16); C is the
        same for every condition of a batch (a read-only broadcast view).
    """
    Cout = _output_matrix(outputs)
    A, B = _in_chunks(cond, lambda args, out: _assemble(args).first_order(out))
    return A, B, np.broadcast_to(Cout, A.shape[:-2] + Cout.shape)


def state_space(cond, outputs=OUTPUT_CHOICES):
    """Return the real 16-state system as a python-control ``StateSpace``.

    Parameters
    ----------
    cond : FlightCondition
        A single (not batched) flight condition (SI).
    outputs : sequence of str, optional
        Output names from ``OUTPUT_CHOICES``, e.g. ``("gyro_x", "gyro_y")`` for the gyro
        only (rad); default the gyro outputs followed by the 16 states.

    Returns
    -------
    control.StateSpace
        States ``STATE_NAMES``; inputs ``INPUTS`` (N m); the chosen outputs.

    Examples
    --------
    >>> from rotornet_ctrl.dynamics import FlightCondition
    >>> sys = state_space(FlightCondition.report_default(), outputs=("gyro_x", "gyro_y"))
    >>> sys.noutputs, sys.nstates
    (2, 16)
    """
    import control

    if cond.shape != ():
        raise ValueError(f"state_space needs a single flight condition, got shape {cond.shape}; "
                         "use first_order or complex_form for batches")
    A, B, C = first_order(cond, outputs)
    D = np.zeros((C.shape[0], B.shape[1]))
    return control.ss(A, B, np.array(C), D, states=list(STATE_NAMES), inputs=list(INPUTS),
                      outputs=list(outputs), name="rotornet_8dof")


def _complex_block(X):
    """``P + iQ`` of a real two-plane matrix ``[[P, -Q], [Q, P]]`` (..., 8, 8) -> (..., 4, 4)."""
    return X[..., 0:4, 0:4] + 1j * X[..., 4:8, 0:4]


def complex_form(cond):
    """Return the complex form of a flight condition (numpy arrays only).

    Parameters
    ----------
    cond : FlightCondition
        The flight condition (SI); batched fields give a leading batch shape.

    Returns
    -------
    ComplexModel
        First order A (..., 8, 8), B (..., 8, 1), C (..., 1, 8) over
        ``COMPLEX_STATE_NAMES`` and second order M, D, K (..., 4, 4), b (..., 4, 1)
        over ``COMPLEX_COORDINATES``, complex.
    """
    def build(args, out):
        lm = _assemble(args)
        M, D, K = (_complex_block(X) for X in (lm.M, lm.velocity, lm.stiffness))
        b = lm.B[..., 0:4, 0:1] + 1j * lm.B[..., 4:8, 0:1]
        A, B = _first_order_form(M, D, K, b, None if out is None else out[:2])
        return A, B, M, D, K, b

    A, B, M, D, K, b = _in_chunks(cond, build)
    c = _C[0:1, 0:4] + 1j * _C[1:2, 0:4]
    C = np.zeros(A.shape[:-2] + (1, 8), dtype=complex)
    C[..., :, :4] = c
    return ComplexModel(A=A, B=B, C=C, M=M, D=D, K=K, b=b)


#: Conditions per chunk of a large batch (see _in_chunks).
_CHUNK = 1024


def _in_chunks(cond, build):
    """Apply ``build(generated arguments, out)`` to a large batch a chunk at a time.

    The same computation, done on slices of the flattened batch and written into the
    full-size results: the temporaries of a chunk (a few MB) are reused from the heap
    instead of mapping and touching fresh memory for every full-size intermediate,
    which dominated the build of a 200 x 200 map.  Scalars stay scalars.
    """
    args = _despun_arguments(cond)
    shape = np.broadcast_shapes(*(np.shape(a) for a in args))
    size = math.prod(shape)
    if size <= _CHUNK:
        return build(args, None)
    flat = [np.broadcast_to(a, shape).reshape(-1) if np.ndim(a) else a for a in args]
    outs = None
    for start in range(0, size, _CHUNK):
        sl = slice(start, start + _CHUNK)
        chunk = [a[sl] if np.ndim(a) else a for a in flat]
        if outs is None:
            part = build(chunk, None)
            outs = [np.empty((size,) + p.shape[1:], dtype=p.dtype) for p in part]
            targets = [o[sl] for o in outs]
        else:
            targets = [o[sl] for o in outs]
            part = build(chunk, targets)  # writes what it can into the targets
        for t, p in zip(targets, part, strict=True):
            if p is not t:
                t[...] = p
    return tuple(o.reshape(shape + o.shape[1:]) for o in outs)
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


def stiff_hub_reduction(F, B, e_rows, edot_rows, gain, hub, hub_rate):
    """Exact reduction of a first-order plant under a stiff hub-tilt actuator.

    A stiff (position) actuator holds the hub tilt relative to the payload at the
    commanded tilt, ``x[hub] = gain e`` and ``x[hub_rate] = gain de/dt``, where
    ``e = e_rows x`` is the signal it follows (the gyro's attitude, possibly through
    a lag state) and ``de/dt = edot_rows x``; the actuator supplies whatever moment
    ``lambda`` along ``B`` the constraint needs.  Differentiating the rate constraint,
    c2 (F x + B lambda) = 0 with c2 = (rows of hub_rate) - gain edot_rows, gives
    lambda = -(c2 B)^-1 c2 F x; then x = T x_r expresses the hub states through the
    kept ones, so the reduced matrix is F_r = S (F - B (c2 B)^-1 c2 F) T exactly.
    The limit ``gain = 0`` is the hub locked to the payload (:func:`hub_locked`).
    Real (two planes, ``gain`` the 2x2 rotation block) or complex (one column,
    ``gain`` the complex A), batched over leading axes.

    Parameters
    ----------
    F : numpy.ndarray
        State matrix (..., m, m) (1/s); its hub restraint is irrelevant (overridden).
    B : numpy.ndarray
        State derivative per unit actuator moment (..., m, p).
    e_rows, edot_rows : numpy.ndarray
        (..., p, m): the followed signal and its time derivative as rows over the state.
    gain : numpy.ndarray
        (..., p, p): hub tilt per unit signal (rad/rad).
    hub, hub_rate : sequence of int
        The p state indices of the hub tilt and of its rate.

    Returns
    -------
    F_r : numpy.ndarray
        Reduced state matrix (..., m - 2p, m - 2p).
    keep : list of int
        The indices of the kept states, in order.

    Raises
    ------
    ComputationError
        If the actuator cannot move the hub tilt (c2 B singular).
    """
    F = np.asarray(F)
    B = np.asarray(B)
    m = F.shape[-1]
    hub, hub_rate = list(hub), list(hub_rate)
    H = np.zeros((len(hub_rate), m))
    H[np.arange(len(hub_rate)), hub_rate] = 1.0
    gE = gain @ e_rows
    gEd = gain @ edot_rows
    c2 = H - gEd
    c2B = c2 @ B
    if np.any(np.abs(np.linalg.det(c2B)) < 1e-300):
        raise ComputationError("the actuator cannot move the hub tilt (c2 B singular)")
    Fcl = F - B @ np.linalg.solve(c2B, c2 @ F)
    keep = [i for i in range(m) if i not in hub + hub_rate]
    shape = np.broadcast_shapes(Fcl.shape[:-2], gE.shape[:-2])
    T = np.zeros(shape + (m, len(keep)), dtype=np.result_type(Fcl, gE))
    T[..., keep, np.arange(len(keep))] = 1.0
    T[..., hub, :] = gE[..., :, keep]
    T[..., hub_rate, :] = gEd[..., :, keep]
    return Fcl[..., keep, :] @ T, keep
