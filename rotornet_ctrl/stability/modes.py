"""Eigen-analysis of linear second-order systems and the records of their modes.

The generic layer of the stability analysis: vectorised eigenvalues over stacks of
state matrices, the first-order form of ``M q'' + (D + G) q' + (K + Kc) q = 0``, the
complex (one-plane) form of a two-plane gyroscopic system, and a :class:`Mode` record
for every root (frequency in rad/s and cycles/rev, damping ratio, time to double or
halve, shape with phase, whirl direction).  Nothing here knows the Rotornet; the
model-specific naming of the modes lives in :mod:`rotornet_ctrl.stability.rotornet`.

Conventions
-----------
State ordering of a first-order form is ``x = [q, q']`` (coordinates, then rates).
A complex form uses ``Q_j = x_j + i y_j`` for each pair of plane coordinates; a root
``lambda`` of the complex form whose imaginary part has the sign of the spin rate is
a *forward* whirl (the tilt vector turns with the spin), the opposite sign a
*backward* whirl, and ``|Im| ~ 0`` a non-oscillating (real) root.  The roots of
the real two-plane form are the complex-form roots together with their conjugates.
"""

import dataclasses
import math

import numpy as np

from rotornet_ctrl._validate import check_finite
from rotornet_ctrl.errors import ComputationError

__all__ = [
    "eigenvalues",
    "eigen",
    "first_order_form",
    "complex_to_real",
    "max_real_part",
    "ShapeEntry",
    "Mode",
    "mode_record",
    "modes_from_eigen",
    "dominant_coordinates",
]

# A root whose |Im| is below this fraction of its modulus (or of the reference
# frequency given) counts as real: roundoff in a 16 x 16 eigen-solve of matrices
# whose entries span ~1e6 leaves imaginary parts of ~1e-10 relative on real roots.
_REAL_ROOT_RTOL = 1e-7


def _as_stack(A, name="A"):
    a = np.asarray(A)
    if a.ndim < 2 or a.shape[-1] != a.shape[-2]:
        raise ValueError(f"{name} has shape {a.shape}; a square matrix or a stack (..., n, n) "
                         "is required")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} contains a non-finite entry; finite matrices are required")
    return a


def eigenvalues(A):
    """Eigenvalues of a matrix or of a stack of matrices (vectorised).

    Parameters
    ----------
    A : array_like, shape (..., n, n)
        State matrix or stack of state matrices (1/s entries for a state-space
        system).  Real or complex.

    Returns
    -------
    numpy.ndarray, shape (..., n), complex
        Eigenvalues (1/s), sorted within each matrix by real part, then imaginary
        part, so that the result does not depend on LAPACK's ordering.

    Raises
    ------
    ValueError
        If ``A`` is not square or contains a non-finite entry.
    ComputationError
        If LAPACK fails to converge.

    Examples
    --------
    >>> eigenvalues([[0.0, 1.0], [-4.0, 0.0]]).round(12)
    array([0.-2.j, 0.+2.j])
    """
    a = _as_stack(A)
    try:
        w = np.linalg.eigvals(a)
    except np.linalg.LinAlgError as exc:
        raise ComputationError(f"eigenvalue solve did not converge: {exc}") from None
    # numpy orders complex numbers by real part, then imaginary part
    return np.sort(np.asarray(w, dtype=complex), axis=-1)


def eigen(A):
    """Eigenvalues and right eigenvectors of a matrix or stack (vectorised).

    Parameters
    ----------
    A : array_like, shape (..., n, n)
        State matrix or stack of them.

    Returns
    -------
    w : numpy.ndarray, shape (..., n), complex
        Eigenvalues (1/s), in LAPACK order.
    v : numpy.ndarray, shape (..., n, n), complex
        Unit eigenvectors in the columns, ``A @ v[..., :, k] = w[..., k] v[..., :, k]``.

    Raises
    ------
    ComputationError
        If LAPACK fails to converge.
    """
    a = _as_stack(A)
    try:
        w, v = np.linalg.eig(a)
    except np.linalg.LinAlgError as exc:
        raise ComputationError(f"eigenvector solve did not converge: {exc}") from None
    return np.asarray(w, dtype=complex), np.asarray(v, dtype=complex)


def first_order_form(M, D=None, K=None, G=None, Kc=None):
    """First-order state matrix of ``M q'' + (D + G) q' + (K + Kc) q = 0``.

    Parameters
    ----------
    M : array_like, shape (..., n, n)
        Mass matrix (kg, kg m^2 ...; symmetric positive definite).
    D : array_like, shape (..., n, n), optional
        Damping matrix (N s/m ...); zero if omitted.
    K : array_like, shape (..., n, n), optional
        Stiffness matrix (N/m ...); zero if omitted.
    G : array_like, shape (..., n, n), optional
        Gyroscopic (skew) matrix, added to ``D``.
    Kc : array_like, shape (..., n, n), optional
        Circulatory (skew) stiffness, added to ``K``.

    Returns
    -------
    numpy.ndarray, shape (..., 2n, 2n)
        ``A = [[0, I], [-M^-1 (K + Kc), -M^-1 (D + G)]]`` (1/s and 1/s^2 blocks) for
        the state ``[q, q']``.  Complex inputs give a complex ``A``.

    Examples
    --------
    >>> first_order_form([[2.0]], [[0.0]], [[8.0]])
    array([[ 0.,  1.],
           [-4., -0.]])
    """
    m = _as_stack(M, "M")
    n = m.shape[-1]
    zero = np.zeros_like(m)

    def _opt(x, name):
        if x is None:
            return zero
        x = _as_stack(x, name)
        if x.shape[-1] != n:
            raise ValueError(f"{name} has shape {x.shape}; it must match M {m.shape}")
        return x

    damp = _opt(D, "D") + _opt(G, "G")
    stiff = _opt(K, "K") + _opt(Kc, "Kc")
    try:
        mk = np.linalg.solve(m, stiff)
        md = np.linalg.solve(m, damp)
    except np.linalg.LinAlgError:
        raise ComputationError("the mass matrix is singular; M must be positive definite") from None
    batch = np.broadcast_shapes(m.shape[:-2], mk.shape[:-2], md.shape[:-2])
    dtype = np.result_type(mk, md)
    A = np.zeros(batch + (2 * n, 2 * n), dtype=dtype)
    A[..., :n, n:] = np.eye(n)
    A[..., n:, :n] = -mk
    A[..., n:, n:] = -md
    return A


def complex_to_real(Ac):
    """Real two-plane matrix ``[[P, -Q], [Q, P]]`` of a complex matrix ``P + iQ``.

    With ``X = x + i y`` a complex system ``X' = (P + iQ) X`` is the real system
    ``[x; y]' = [[P, -Q], [Q, P]] [x; y]``; its eigenvalues are those of
    ``P + iQ`` together with their conjugates.

    Parameters
    ----------
    Ac : array_like, shape (..., n, n), complex
        Complex matrix.

    Returns
    -------
    numpy.ndarray, shape (..., 2n, 2n), real

    Examples
    --------
    >>> complex_to_real([[1j]])
    array([[ 0., -1.],
           [ 1.,  0.]])
    """
    a = _as_stack(Ac, "Ac").astype(complex)
    P, Q = a.real, a.imag
    top = np.concatenate([P, -Q], axis=-1)
    bot = np.concatenate([Q, P], axis=-1)
    return np.concatenate([top, bot], axis=-2)


def max_real_part(A, exclude_zero_tol=None):
    """Largest real part of the eigenvalues of a matrix or a stack (vectorised).

    Parameters
    ----------
    A : array_like, shape (..., n, n)
        State matrices.
    exclude_zero_tol : float, optional
        Ignore roots with ``|lambda|`` below this (1/s): structurally neutral
        roots (a free position coordinate) that would otherwise pin the maximum
        at zero.

    Returns
    -------
    numpy.ndarray, shape (...)
        Largest real part (1/s); > 0 means unstable.

    Examples
    --------
    >>> float(max_real_part([[-1.0, 0.0], [0.0, 0.5]]))
    0.5
    """
    a = _as_stack(A)
    try:
        w = np.linalg.eigvals(a)
    except np.linalg.LinAlgError as exc:
        raise ComputationError(f"eigenvalue solve did not converge: {exc}") from None
    re = np.real(w).copy()
    if exclude_zero_tol is not None:
        re[np.abs(w) < exclude_zero_tol] = -np.inf
    out = re.max(axis=-1)
    if np.any(np.isneginf(out)):
        raise ComputationError("every root was excluded as neutral; lower exclude_zero_tol")
    return out


@dataclasses.dataclass(frozen=True)
class ShapeEntry:
    """One coordinate's part in a mode shape.

    Attributes
    ----------
    coordinate : str
        Coordinate name.
    amplitude : float
        Magnitude, normalised so that the largest entry (after weighting by the
        mass matrix diagonal, when given) is 1.  Units of the coordinate relative
        to the reference coordinate's (m/rad, rad/rad ...).
    phase_deg : float
        Phase (deg) relative to the reference coordinate.
    energy_fraction : float
        Share of the mode's kinetic energy (``|q_j|^2 M_jj`` normalised to sum to 1;
        plain ``|q_j|^2`` when no mass matrix is given).
    """

    coordinate: str
    amplitude: float
    phase_deg: float
    energy_fraction: float


@dataclasses.dataclass(frozen=True)
class Mode:
    """A root of a linear system with its physical description.

    Attributes
    ----------
    name : str
        What the mode is (by its shape; see the naming module), or ``"mode k"``.
    eigenvalue : complex
        The root (1/s).  For a complex-form root the sign of the imaginary part
        gives the whirl direction.
    growth_rate_per_s : float
        ``Re(lambda)`` (1/s); > 0 is unstable.
    frequency_rad_s : float
        ``|Im(lambda)|`` (rad/s), damped frequency.
    frequency_per_rev : float or None
        ``|Im(lambda)| / |omega|`` (cycles per revolution); None when no spin rate
        is given or it is zero.
    damping_ratio : float
        ``-Re(lambda) / |lambda|``; 0 for a root at the origin (neutral).
    time_to_double_s : float or None
        ``ln 2 / Re(lambda)`` (s) for a growing root, else None.
    time_to_half_s : float or None
        ``ln 2 / -Re(lambda)`` (s) for a decaying root, else None.
    whirl : str
        ``"forward"``, ``"backward"`` (complex-form roots, relative to the spin),
        ``"real"`` (non-oscillating) or ``"oscillatory"`` (real-form root with
        ``Im > 0``, direction not defined).
    shape : tuple of ShapeEntry
        Displacement part of the eigenvector.
    """

    name: str
    eigenvalue: complex
    growth_rate_per_s: float
    frequency_rad_s: float
    frequency_per_rev: float | None
    damping_ratio: float
    time_to_double_s: float | None
    time_to_half_s: float | None
    whirl: str
    shape: tuple

    @property
    def stable(self):
        """True when the root is in the open left half-plane."""
        return self.growth_rate_per_s < 0.0

    def energy(self, coordinates):
        """Return the summed energy fraction of the named coordinates (0 to 1)."""
        want = set(coordinates)
        return float(sum(e.energy_fraction for e in self.shape if e.coordinate in want))

    def as_dict(self):
        """JSON-ready dict (units in the key names)."""
        return {
            "name": self.name,
            "eigenvalue_per_s": [float(self.eigenvalue.real), float(self.eigenvalue.imag)],
            "growth_rate_per_s": self.growth_rate_per_s,
            "frequency_rad_s": self.frequency_rad_s,
            "frequency_per_rev": self.frequency_per_rev,
            "damping_ratio": self.damping_ratio,
            "time_to_double_s": self.time_to_double_s,
            "time_to_half_s": self.time_to_half_s,
            "whirl": self.whirl,
            "shape": [
                {
                    "coordinate": e.coordinate,
                    "amplitude": e.amplitude,
                    "phase_deg": e.phase_deg,
                    "energy_fraction": e.energy_fraction,
                }
                for e in self.shape
            ],
        }


def _shape(vec, coordinates, mass_diag):
    q = np.asarray(vec, dtype=complex)[: len(coordinates)]
    w = np.ones(len(coordinates)) if mass_diag is None else np.abs(np.asarray(mass_diag, float))
    energy = np.abs(q) ** 2 * w
    total = energy.sum()
    if not total > 0:
        raise ComputationError("an eigenvector has no displacement part; cannot describe its shape")
    ref = int(np.argmax(energy))
    qn = q / q[ref]
    frac = energy / total
    return tuple(
        ShapeEntry(str(c), float(abs(qn[j])), float(np.degrees(np.angle(qn[j]))), float(frac[j]))
        for j, c in enumerate(coordinates)
    )


def mode_record(lam, vec, coordinates, omega=None, mass_diag=None, complex_form=False, name=None,
                real_tol=None):
    """Describe one root: frequency, damping, doubling time, whirl and shape.

    Parameters
    ----------
    lam : complex
        Eigenvalue (1/s).
    vec : array_like, shape (2n,) or (n,)
        Eigenvector of the first-order form (``[q, q']``; only ``q`` is used).
    coordinates : sequence of str
        Names of the ``n`` coordinates.
    omega : float, optional
        Spin rate (rad/s) for cycles/rev and the whirl direction.
    mass_diag : array_like, optional
        Diagonal of the mass matrix (kg, kg m^2), to weight the shape's energy.
    complex_form : bool, optional
        The root is of a complex (one-plane) form: classify whirl by ``Im`` sign.
    name : str, optional
        Name to give (default ``"mode"``).
    real_tol : float, optional
        ``|Im|`` (rad/s) below which the root counts as real; default
        ``1e-7 |lambda|``.

    Returns
    -------
    Mode
    """
    lam = complex(lam)
    re, im = lam.real, lam.imag
    mod = abs(lam)
    tol = real_tol if real_tol is not None else _REAL_ROOT_RTOL * max(mod, 1e-300)
    if abs(im) <= tol:
        whirl = "real"
    elif complex_form:
        sgn = 1.0 if (omega is None or omega >= 0) else -1.0
        whirl = "forward" if im * sgn > 0 else "backward"
    else:
        whirl = "oscillatory"
    per_rev = abs(im) / abs(omega) if omega else None
    zeta = -re / mod if mod > 0 else 0.0
    ln2 = math.log(2.0)
    return Mode(
        name=name or "mode",
        eigenvalue=lam,
        growth_rate_per_s=float(re),
        frequency_rad_s=float(abs(im)),
        frequency_per_rev=None if per_rev is None else float(per_rev),
        damping_ratio=float(zeta),
        time_to_double_s=float(ln2 / re) if re > 0 else None,
        time_to_half_s=float(ln2 / -re) if re < 0 else None,
        whirl=whirl,
        shape=_shape(vec, coordinates, mass_diag),
    )


def modes_from_eigen(w, v, coordinates, omega=None, mass_diag=None, complex_form=False):
    """Mode records of one system from its eigenvalues and eigenvectors.

    For a real form, one root of each conjugate pair is kept (``Im >= 0``), so
    the records are the distinct modes; for a complex form every root is kept
    (each is a distinct whirl).

    Parameters
    ----------
    w : array_like, shape (2n,)
        Eigenvalues (1/s).
    v : array_like, shape (2n, 2n)
        Eigenvectors in columns.
    coordinates : sequence of str
        The ``n`` coordinate names.
    omega : float, optional
        Spin rate (rad/s).
    mass_diag : array_like, optional
        Mass-matrix diagonal for energy weighting.
    complex_form : bool, optional
        Whether ``w, v`` are of a complex form.

    Returns
    -------
    list of Mode
        Sorted by frequency, then growth rate; named ``"mode k"`` in that order
        (a naming step renames them by shape).
    """
    w = np.asarray(w, dtype=complex)
    v = np.asarray(v, dtype=complex)
    check_finite("eigenvalues", np.concatenate([w.real, w.imag]))
    keep = range(len(w))
    if not complex_form:
        tol = _REAL_ROOT_RTOL * np.maximum(np.abs(w), 1e-300)
        keep = [k for k in range(len(w)) if w[k].imag > tol[k] or abs(w[k].imag) <= tol[k]]
    recs = [
        mode_record(w[k], v[:, k], coordinates, omega, mass_diag, complex_form)
        for k in keep
    ]
    recs.sort(key=lambda m: (m.frequency_rad_s, m.growth_rate_per_s))
    return [dataclasses.replace(m, name=f"mode {i + 1}") for i, m in enumerate(recs)]


def dominant_coordinates(mode, threshold=0.1):
    """Coordinates holding at least ``threshold`` of a mode's energy, largest first.

    Parameters
    ----------
    mode : Mode
        The mode.
    threshold : float, optional
        Energy fraction (0-1).

    Returns
    -------
    list of str
    """
    ents = sorted(mode.shape, key=lambda e: -e.energy_fraction)
    return [e.coordinate for e in ents if e.energy_fraction >= threshold]
