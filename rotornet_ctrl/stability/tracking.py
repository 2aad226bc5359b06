"""Following roots continuously across parameter steps (root and parameter loci).

LAPACK returns eigenvalues in no particular order, so a locus drawn by list
position jumps between branches where two roots pass each other.  Here each step
is matched to the previous one by the modal assurance criterion (MAC) of the
eigenvectors together with the distance between the roots, solved as an
assignment problem (``scipy.optimize.linear_sum_assignment``); with eigenvectors
the match survives near-crossings of frequency where nearest-root matching fails.

References
----------
Allemang, R. J., "The modal assurance criterion - twenty years of use and abuse",
Sound and Vibration 37(8), 2003 (the MAC).
"""

import numpy as np
from scipy.optimize import linear_sum_assignment

__all__ = ["mac", "track_roots"]


def mac(V1, V2):
    """Modal assurance criterion between the columns of two eigenvector sets.

    Parameters
    ----------
    V1, V2 : array_like, shape (m, k1), (m, k2)
        Eigenvectors in columns (any scaling, complex allowed).

    Returns
    -------
    numpy.ndarray, shape (k1, k2)
        ``|v1^H v2|^2 / ((v1^H v1)(v2^H v2))``, 1 for parallel vectors, 0 for
        orthogonal ones.

    Examples
    --------
    >>> mac([[1.0], [0.0]], [[2.0, 0.0], [0.0, 1.0]]).tolist()
    [[1.0, 0.0]]
    """
    a = np.asarray(V1, dtype=complex)
    b = np.asarray(V2, dtype=complex)
    num = np.abs(a.conj().T @ b) ** 2
    den = np.outer(np.sum(np.abs(a) ** 2, axis=0), np.sum(np.abs(b) ** 2, axis=0))
    return num / np.where(den > 0, den, 1.0)


def track_roots(w, v=None, distance_weight=1.0):
    """Reorder the roots at each step so that every column is one continuous branch.

    Parameters
    ----------
    w : array_like, shape (n_steps, n)
        Roots (1/s) at each parameter step, in any order.
    v : array_like, shape (n_steps, m, n), optional
        Matching eigenvectors (columns).  Without them the match is by root
        distance alone.
    distance_weight : float, optional
        Weight of the root distance (scaled by the spread of the roots at the
        step) against ``1 - MAC`` in the matching cost.

    Returns
    -------
    w_tracked : numpy.ndarray, shape (n_steps, n)
        Roots with column ``k`` following one branch from the first step.
    perm : numpy.ndarray of int, shape (n_steps, n)
        ``w_tracked[i] = w[i][perm[i]]``.

    Examples
    --------
    >>> wt, _ = track_roots([[1.0, 2.0], [2.1, 1.1]])
    >>> wt.real.tolist()
    [[1.0, 2.0], [1.1, 2.1]]
    """
    w = np.asarray(w, dtype=complex)
    if w.ndim != 2:
        raise ValueError(f"w has shape {w.shape}; (n_steps, n) is required")
    n_steps, n = w.shape
    if v is not None:
        v = np.asarray(v, dtype=complex)
        if v.shape[0] != n_steps or v.shape[-1] != n:
            raise ValueError(f"v has shape {v.shape}; (n_steps, m, {n}) is required to match w")
    perm = np.zeros((n_steps, n), dtype=int)
    perm[0] = np.arange(n)
    out = np.empty_like(w)
    out[0] = w[0]
    prev_w = w[0]
    prev_v = None if v is None else v[0]
    for i in range(1, n_steps):
        # Predict each branch linearly from the last two steps: keeps a fast-moving
        # branch matched where it passes a slow one.
        pred = prev_w if i < 2 else 2 * out[i - 1] - out[i - 2]
        scale = max(np.ptp(np.abs(w[i])), np.max(np.abs(w[i])) * 1e-3, 1e-12)
        cost = distance_weight * np.abs(pred[:, None] - w[i][None, :]) / scale
        if v is not None:
            cost = cost + (1.0 - mac(prev_v, v[i]))
        rows, cols = linear_sum_assignment(cost)
        p = np.empty(n, dtype=int)
        p[rows] = cols
        perm[i] = p
        out[i] = w[i][p]
        prev_w = out[i]
        if v is not None:
            prev_v = v[i][:, p]
    return out, perm
