"""Root loci against a feedback gain, parameter loci, and Campbell-type sweeps.

The gain locus works on a ``control.StateSpace`` (python-control's object, so the
same plant goes to ``control.feedback`` or ``control.root_locus_map``): the loop is
closed as ``u = -k K0 y`` for a fixed direction matrix ``K0`` (for a two-plane
actuator with complex gain ``A e^{i phi}``, ``K0`` is the rotation by ``phi``
between the planes, :func:`plane_rotation`) and the closed-loop poles are the
eigenvalues of the closed-loop state matrix, vectorised over the gains.  For a
SISO channel, :func:`siso_root_locus` calls ``control.root_locus_map`` itself;
the two agree (a test shows it), and the eigenvalue route is the one that stays
accurate for a 16-state plant (``root_locus_map`` roots a 16th-order polynomial).

Parameter loci and Campbell sweeps evaluate a user-supplied builder of state
matrices over a vector of parameter values (one batched eigen-solve) and follow
each root continuously with :func:`rotornet_ctrl.stability.tracking.track_roots`.

python-control is imported inside the functions: it imports matplotlib.pyplot at
import time, which the analysis layer must not do at module import.
"""

import dataclasses

import numpy as np

from rotornet_ctrl._validate import check_finite
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.stability.modes import eigen
from rotornet_ctrl.stability.tracking import track_roots

__all__ = [
    "RootLocus",
    "ParameterLocus",
    "plane_rotation",
    "closed_loop_matrix",
    "gain_root_locus",
    "siso_root_locus",
    "parameter_locus",
    "campbell",
]


@dataclasses.dataclass(frozen=True)
class RootLocus:
    """Closed-loop poles against a scalar feedback gain.

    Attributes
    ----------
    gains : numpy.ndarray, shape (n_k,)
        Gains ``k`` (units of the loop: input units per output unit).
    poles : numpy.ndarray, shape (n_k, n), complex
        Closed-loop poles (1/s), each column one continuous branch.
    open_loop_poles : numpy.ndarray, shape (n,), complex
        Poles of the plant (1/s), ``sys.poles()``.
    feedback_matrix : numpy.ndarray, shape (m, p)
        Direction ``K0`` of the loop ``u = -k K0 y``.
    inputs, outputs : tuple of str
        Names of the plant inputs and outputs in the loop.
    method : str
        ``"eigenvalues"`` (closed-loop state matrix) or ``"python-control"``
        (``control.root_locus_map``).
    """

    gains: np.ndarray
    poles: np.ndarray
    open_loop_poles: np.ndarray
    feedback_matrix: np.ndarray
    inputs: tuple
    outputs: tuple
    method: str

    @property
    def max_real_part(self):
        """Largest real part of the closed-loop poles at each gain (1/s)."""
        return self.poles.real.max(axis=1)

    def plot(self, ax=None, **kwargs):
        """The closed-loop poles against gain in the root plane, branches labelled.

        A thin call into :func:`rotornet_ctrl.plots.stability.plot_root_locus`
        (matplotlib is imported only now); ``ax`` and ``kwargs`` go to it.
        Returns the figure.
        """
        from rotornet_ctrl.plots import stability as _plots

        return _plots.plot_root_locus(self, ax=ax, **kwargs)


@dataclasses.dataclass(frozen=True)
class ParameterLocus:
    """Roots against a parameter, each column one continuous branch.

    Attributes
    ----------
    parameter : str
        Parameter name.
    unit : str
        Unit of ``values``.
    values : numpy.ndarray, shape (n_v,)
        Parameter values.
    roots : numpy.ndarray, shape (n_v, n), complex
        Tracked roots (1/s).
    names : tuple of str
        Name of each branch (given by the namer at ``reference_index``).
    reference_index : int
        Step at which the branches were named.
    spin_rate : numpy.ndarray, shape (n_v,) or None
        Spin rate (rad/s) at each step, for cycles/rev; None if not spinning.
    complex_form : bool
        The roots are of a complex (one-plane) form: the sign of ``Im`` is the
        whirl direction (forward with the spin when it has the spin's sign).
    """

    parameter: str
    unit: str
    values: np.ndarray
    roots: np.ndarray
    names: tuple
    reference_index: int
    spin_rate: np.ndarray | None
    complex_form: bool = False

    @property
    def frequency_per_rev(self):
        """``|Im(root)| / omega`` (cycles per revolution), shape (n_v, n)."""
        if self.spin_rate is None:
            raise ValueError("spin_rate is None; cycles/rev needs a spin rate")
        return np.abs(self.roots.imag) / np.abs(self.spin_rate)[:, None]

    @property
    def damping_ratio(self):
        """``-Re / |root|`` at each step, shape (n_v, n); 0 at the origin."""
        mod = np.abs(self.roots)
        return np.where(mod > 0, -self.roots.real / np.where(mod > 0, mod, 1.0), 0.0)

    def branch(self, name):
        """Roots of the named branch (1/s), shape (n_v,)."""
        if name not in self.names:
            raise ValueError(f"branch = {name!r} is not one of {', '.join(map(repr, self.names))}")
        return self.roots[:, self.names.index(name)]

    def plot(self, ax=None, **kwargs):
        """The branches in the root plane, one colour per mode name.

        A thin call into :func:`rotornet_ctrl.plots.stability.plot_parameter_locus`
        (matplotlib is imported only now); ``ax`` and ``kwargs`` go to it.
        Returns the figure.
        """
        from rotornet_ctrl.plots import stability as _plots

        return _plots.plot_parameter_locus(self, ax=ax, **kwargs)


def plane_rotation(phase):
    """Two-plane rotation matrix of a complex gain ``e^{i phase}``.

    With ``U = u_y + i u_z`` and ``Y = y_y + i y_z``, ``U = e^{i phi} Y`` is
    ``[u_y; u_z] = [[cos, -sin], [sin, cos]] [y_y; y_z]``.

    Parameters
    ----------
    phase : float
        Phase angle ``phi`` (rad).

    Returns
    -------
    numpy.ndarray, shape (2, 2)

    Examples
    --------
    >>> plane_rotation(0.0).tolist()
    [[1.0, -0.0], [0.0, 1.0]]
    """
    phi = check_finite("phase", phase, "rad")
    c, s = np.cos(phi), np.sin(phi)
    return np.array([[c, -s], [s, c]])


def _labels(sys, kind):
    return tuple(getattr(sys, f"{kind}_labels"))


def _select(sys, inputs, outputs):
    in_labels = _labels(sys, "input")
    out_labels = _labels(sys, "output")

    def idx(req, labels, kind):
        if req is None:
            return list(range(len(labels)))
        out = []
        for r in req:
            if isinstance(r, (int, np.integer)):
                if not 0 <= r < len(labels):
                    raise ValueError(f"{kind} index = {r} is outside 0..{len(labels) - 1}")
                out.append(int(r))
            elif r in labels:
                out.append(labels.index(r))
            else:
                raise ValueError(f"{kind} = {r!r} is not one of {', '.join(labels)}")
        return out

    ii = idx(inputs, in_labels, "input")
    oo = idx(outputs, out_labels, "output")
    A = np.asarray(sys.A, float)
    B = np.asarray(sys.B, float)[:, ii]
    C = np.asarray(sys.C, float)[oo, :]
    D = np.asarray(sys.D, float)[np.ix_(oo, ii)]
    return A, B, C, D, tuple(in_labels[i] for i in ii), tuple(out_labels[o] for o in oo)


def closed_loop_matrix(A, B, C, D, K):
    """State matrix of the loop ``u = -K y``, ``y = C x + D u`` (vectorised over K).

    Parameters
    ----------
    A, B, C, D : array_like
        Plant matrices (shapes (n, n), (n, m), (p, n), (p, m)).
    K : array_like, shape (..., m, p)
        Feedback gain matrices.

    Returns
    -------
    numpy.ndarray, shape (..., n, n)
        ``A - B (I + K D)^-1 K C``.
    """
    A = np.asarray(A)
    B = np.asarray(B)
    C = np.asarray(C)
    D = np.asarray(D)
    K = np.asarray(K)
    m = B.shape[1]
    lhs = np.eye(m) + K @ D
    try:
        F = np.linalg.solve(lhs, K @ C)
    except np.linalg.LinAlgError:
        raise ComputationError("the loop is algebraically singular "
                               "(I + K D not invertible)") from None
    return A - B @ F


def gain_root_locus(sys, gains, feedback_matrix=None, inputs=None, outputs=None):
    """Closed-loop poles of ``u = -k K0 y`` for each gain ``k`` (eigenvalue route).

    Parameters
    ----------
    sys : control.StateSpace
        The plant (continuous time), with labelled inputs and outputs.
    gains : array_like, shape (n_k,)
        Gains ``k`` (finite); ``k = 0`` gives the open-loop poles.
    feedback_matrix : array_like, shape (m, p), optional
        Loop direction ``K0`` (default: identity; requires ``m == p``).
    inputs, outputs : sequence of str or int, optional
        The plant inputs and outputs in the loop (default: all).

    Returns
    -------
    RootLocus

    Raises
    ------
    ValueError
        For a non-finite gain, a wrong-shaped ``feedback_matrix`` or an unknown
        input/output name.
    """
    A, B, C, D, ins, outs = _select(sys, inputs, outputs)
    k = np.atleast_1d(check_finite("gains", gains))
    if k.ndim != 1:
        raise ValueError(f"gains has shape {k.shape}; a 1-D array is required")
    m, p = B.shape[1], C.shape[0]
    if feedback_matrix is None:
        if m != p:
            raise ValueError(f"feedback_matrix is required: the loop has {m} inputs and "
                             f"{p} outputs")
        K0 = np.eye(m)
    else:
        K0 = np.asarray(check_finite("feedback_matrix", feedback_matrix), float).reshape(
            np.shape(feedback_matrix))
        if K0.shape != (m, p):
            raise ValueError(f"feedback_matrix has shape {K0.shape}; ({m}, {p}) is required")
    Acl = closed_loop_matrix(A, B, C, D, k[:, None, None] * K0)
    w, v = eigen(Acl)
    tracked, _ = track_roots(w, v)
    return RootLocus(k, tracked, np.asarray(sys.poles(), complex), K0, ins, outs, "eigenvalues")


def siso_root_locus(sys, gains, input, output):
    """Root locus of one input-output channel with ``control.root_locus_map``.

    Parameters
    ----------
    sys : control.StateSpace
        The plant.
    gains : array_like, shape (n_k,)
        Gains (negative feedback ``u = -k y``, python-control's convention).
    input, output : str or int
        The channel.

    Returns
    -------
    RootLocus
        ``method = "python-control"``; poles tracked by distance (the polynomial
        route has no eigenvectors).  A branch that python-control reports at
        infinity (more poles than zeros) keeps its ``inf`` entries.
    """
    import control

    A, B, C, D, ins, outs = _select(sys, [input], [output])
    k = np.atleast_1d(check_finite("gains", gains))
    sub = control.ss(A, B, C, D)
    rl = control.root_locus_map(sub, gains=k)
    loci = np.asarray(rl.loci, complex)
    finite = np.all(np.isfinite(loci), axis=0)
    tracked = loci.copy()
    tracked[:, finite], _ = track_roots(loci[:, finite])
    return RootLocus(k, tracked, np.asarray(sys.poles(), complex), np.eye(1), ins, outs,
                     "python-control")


def parameter_locus(build, values, parameter, unit, spin_rate=None, namer=None,
                    reference_index=0, complex_form=False):
    """Roots of ``build(values)`` against a parameter, tracked branch by branch.

    Parameters
    ----------
    build : callable
        ``build(values) -> A`` with ``A`` of shape (n_v, n, n): the state matrices
        at each value (vectorised).
    values : array_like, shape (n_v,)
        Parameter values (in ``unit``).
    parameter : str
        Parameter name (for plots and messages).
    unit : str
        Unit of ``values``.
    spin_rate : array_like, optional
        Spin rate (rad/s) at each value (scalar broadcast), for cycles/rev.
    namer : callable, optional
        ``namer(w, v) -> list of str`` naming the roots ``w`` (eigenvectors ``v``)
        of one system; applied at ``reference_index`` and carried along the
        branches.  Default ``"branch k"``.
    reference_index : int, optional
        Step at which to name the branches.
    complex_form : bool, optional
        ``build`` returns complex (one-plane) state matrices.

    Returns
    -------
    ParameterLocus
    """
    vals = np.atleast_1d(check_finite(parameter, values))
    if vals.ndim != 1 or vals.size < 2:
        raise ValueError(f"{parameter} values must be a 1-D array of at least 2 values")
    A = np.asarray(build(vals))
    if A.ndim != 3 or A.shape[0] != vals.size:
        raise ComputationError(f"build returned shape {A.shape}; ({vals.size}, n, n) was expected")
    w, v = eigen(A)
    tracked, perm = track_roots(w, v)
    if not -vals.size <= reference_index < vals.size:
        raise ValueError(f"reference_index = {reference_index} is outside 0..{vals.size - 1}")
    if namer is None:
        names = tuple(f"branch {j + 1}" for j in range(tracked.shape[1]))
    else:
        ri = reference_index % vals.size
        p = perm[ri]
        names = tuple(namer(w[ri][p], v[ri][:, p]))
    omega = None
    if spin_rate is not None:
        omega = np.broadcast_to(np.asarray(check_finite("spin_rate", spin_rate), float),
                                vals.shape).copy()
    return ParameterLocus(parameter, unit, vals, tracked, names, reference_index, omega,
                          bool(complex_form))


def campbell(build, spin_rates, namer=None, reference_index=0, complex_form=False):
    """Campbell sweep: roots against spin rate, for frequency and damping plots.

    Parameters
    ----------
    build : callable
        ``build(spin_rates) -> A`` of shape (n_v, n, n).
    spin_rates : array_like, shape (n_v,)
        Spin rates (rad/s), nonzero.
    namer : callable, optional
        As in :func:`parameter_locus`.
    reference_index : int, optional
        Step at which branches are named.
    complex_form : bool, optional
        ``build`` returns complex (one-plane) state matrices.

    Returns
    -------
    ParameterLocus
        ``parameter = "spin rate"``, ``unit = "rad/s"``, ``spin_rate = values``.
    """
    om = np.atleast_1d(check_finite("spin_rates", spin_rates))
    if np.any(om == 0):
        raise ValueError("spin_rates contains 0 rad/s; a Campbell sweep needs nonzero spin rates")
    return parameter_locus(build, om, "spin rate", "rad/s", spin_rate=om, namer=namer,
                           reference_index=reference_index, complex_form=complex_form)

