"""Finite elements for the small vibrations of a spinning prestressed fibre net.

One circumferential harmonic ``n`` at a time, in the frame rotating with the net
(NASA CR-247 Section IX: "kinetic energy, elastic strain energy, and work done
against static preloads").

The model
---------
The net is a continuum of two families of fibres pinned at their intersections
(Section III).  Material coordinate: a meridional coordinate ``xi`` (the fibre arc
length ``l`` on the net; the radius on the flat tip tabs) and the azimuth
``theta``.  Along a fibre, with ``sin(gamma) = r/R_ref`` and pinned intersections,
``d(theta)/dl = +-1/R_ref`` (sources.md, "Isotensoid net"), so the derivative
along the two families is ``D_+- = alpha d/dxi +- c d/dtheta`` with
``alpha = 1``, ``c = 1/R_ref`` on the net; a tab is a fan of radial strings
(``c = 0``).  The displacement ``u`` is a vector with cylindrical components
``(u_r, u_theta, u_z)``.  Each fibre is a string with tension ``T`` and extension
stiffness ``E A``; second-order energy of a string with the Green strain
``t.u' + |u'|^2/2`` (the geometric, or "preload", stiffness of Section IX):

    V = sum over families of  (1/2) integral [ T |D u|^2 + E A (t . D u)^2 ] dl

plus the rotating-frame terms (mass ``m`` per unit ``xi``, spin ``omega``
along ``z``): kinetic ``(1/2) m |u_t|^2``, gyroscopic (Coriolis)
``m u_t . (omega x u)``, centrifugal ``-(1/2) m omega^2 (u_r^2 + u_theta^2)``, and,
for a coned net, the work of the static pressure as a follower load of fixed
magnitude per unit current area (``p`` along the current normal; Section IX
lists the static aerodynamic force among the preloads, and the vibration analysis
uses no aerodynamic influence coefficients, which enter only the stability analysis).
Optionally the quasi-steady Newtonian change of the pressure magnitude with the
tilt of the normal (``p ~ cos^2 beta``, eq 4) is added as a (nonsymmetric) stiffness.

The net has no shear stiffness of its own: the in-plane stiffness is the fibre
extension (``E A``), which resists only two of the three membrane strains, plus
the prestress geometric stiffness.  Where the fibres are nearly radial (near the
centre, ``gamma -> 0``) the shear ``eps_r_theta`` costs fibre strain only in
proportion to ``sin^2(gamma)``: the trellis freedom that gives the large shear
near the hub of the first in-plane mode (Fig 34).

Harmonic reduction: ``u_r = U(xi) e^{i n theta}``, ``u_theta = i V(xi) e^{i n theta}``,
``u_z = W(xi) e^{i n theta}`` with ``U, V, W`` real.  The energies (averaged over
theta) are then real quadratic forms; the Coriolis term couples ``U`` and ``V``
through a real symmetric matrix ``H`` and the equations of motion for
``q e^{i lambda t}`` are the real quadratic eigenproblem

    ( -lambda^2 M + lambda H + K ) q = 0,

``lambda > 0`` a wave travelling backward (against the spin) in the rotating frame,
``lambda < 0`` forward.  A rigid in-plane translation (``U = V = const``, ``n = 1``)
gives ``(lambda - omega)^2 = 0``: the inertially fixed offset seen at 1/rev.

Discretisation: quadratic Lagrange elements in ``xi`` with 5-point Gauss
quadrature.  In the coordinate ``l`` the untruncated isotensoid is regular at
its rim (mass per unit ``l`` is the constant ``rho_e a_f``, the areal density's
``1/cos(gamma)`` singularity is absorbed by ``dr = cos(gamma) dl``), so no special
treatment of the rim is needed.  All quantities are nondimensional in the
module's callers (``R_ref = omega = rho_e a_f = 1``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np
import scipy.linalg

from rotornet_ctrl.errors import ComputationError

__all__ = ["Region", "Mesh", "build_mesh", "assemble", "Matrices", "solve_quadratic"]

_GX, _GW = np.polynomial.legendre.leggauss(5)


@dataclasses.dataclass(frozen=True)
class Region:
    """A meridional stretch of the reference state with one kind of fibre arrangement.

    Attributes
    ----------
    xi0, xi1 : float
        Ends of the stretch in the meridional material coordinate (nondimensional).
    coeffs : callable
        ``coeffs(xi) -> dict`` of arrays at the points ``xi``: ``r`` (radius),
        ``z`` (axial position), ``m`` (mass per unit xi, whole ring), ``tension``
        (fibre tension, both families and the whole ring), ``stiffness``
        (``E A`` of the same fibres), ``alpha``, ``c`` (the family derivative
        ``alpha d/dxi +- c d/dtheta``), ``t_r, t_theta, t_z`` (fibre unit tangent,
        family +), ``g_r, g_z`` (d(position)/d(xi)) and ``pressure`` (static
        pressure times 2 pi, positive pushing along ``+z`` on a flat net);
        optionally ``dpressure`` (``2 tan(beta)`` times that: the Newtonian
        magnitude change with the normal's tilt, absent for a follower load of
        fixed magnitude).
    n_elements : int
        Number of quadratic elements on the stretch.
    grading : float
        Mesh grading exponent (1 uniform; > 1 clusters nodes at ``xi0``).
    name : str
        "net" or "tab".
    """

    xi0: float
    xi1: float
    coeffs: Callable
    n_elements: int
    grading: float = 1.0
    name: str = "net"


@dataclasses.dataclass(frozen=True)
class Mesh:
    """Nodes and elements (quadratic, 3 nodes each) over all regions.

    Attributes
    ----------
    xi : numpy.ndarray
        Node coordinates (nondimensional), increasing.
    r, z : numpy.ndarray
        Radius and axial position of the nodes (over R_ref).
    elements : list of tuple
        ``(region index, node indices (3,), xi0, xi1)`` per element.
    region_of_node : numpy.ndarray
        Index of the region each node belongs to (a shared node: the inner region).
    """

    xi: np.ndarray
    r: np.ndarray
    z: np.ndarray
    elements: list
    region_of_node: np.ndarray


def build_mesh(regions):
    """Return the :class:`Mesh` of quadratic elements over consecutive regions."""
    xi_nodes = []
    elements = []
    reg_of = []
    for k, reg in enumerate(regions):
        s = np.linspace(0.0, 1.0, reg.n_elements + 1) ** reg.grading
        ends = reg.xi0 + (reg.xi1 - reg.xi0) * s
        start = len(xi_nodes) - 1 if xi_nodes else 0
        if not xi_nodes:
            xi_nodes.append(ends[0])
            reg_of.append(k)
        for e in range(reg.n_elements):
            a, b = ends[e], ends[e + 1]
            i0 = start + 2 * e
            xi_nodes.extend([0.5 * (a + b), b])
            reg_of.extend([k, k])
            elements.append((k, np.array([i0, i0 + 1, i0 + 2]), a, b))
    xi = np.asarray(xi_nodes)
    reg_of = np.asarray(reg_of)
    r = np.empty_like(xi)
    z = np.empty_like(xi)
    for k, reg in enumerate(regions):
        sel = reg_of == k
        c = reg.coeffs(xi[sel])
        r[sel] = c["r"]
        z[sel] = c["z"]
    return Mesh(xi, r, z, elements, reg_of)


@dataclasses.dataclass(frozen=True)
class Matrices:
    """Global matrices for harmonic ``n`` (fields U, V, W at every node, free DOFs only).

    Attributes
    ----------
    M, H, K : numpy.ndarray
        Mass, gyroscopic (real symmetric, coefficient of ``lambda``) and stiffness
        (elastic + geometric + centrifugal - pressure load; nonsymmetric when a
        pressure acts) matrices.
    free : numpy.ndarray
        Global indices (``3 * node + field``) of the free degrees of freedom.
    n_nodes : int
        Number of nodes.
    """

    M: np.ndarray
    H: np.ndarray
    K: np.ndarray
    free: np.ndarray
    n_nodes: int


def _op(fu, fv, fw):
    """Row operators (g, 9) on the element vector [U0 V0 W0 U1 V1 W1 U2 V2 W2]."""
    out = np.zeros((fu.shape[0], 9))
    out[:, 0::3] = fu
    out[:, 1::3] = fv
    out[:, 2::3] = fw
    return out


def _shape(xi):
    # quadratic Lagrange on [-1, 1], nodes -1, 0, 1
    n = np.stack([0.5 * xi * (xi - 1.0), 1.0 - xi * xi, 0.5 * xi * (xi + 1.0)], axis=-1)
    dn = np.stack([xi - 0.5, -2.0 * xi, xi + 0.5], axis=-1)
    return n, dn


_N, _DN = _shape(_GX)


def assemble(regions, mesh, harmonic, omega=1.0, lumped=(), clamp=True):
    """Assemble the matrices of harmonic ``harmonic`` on ``mesh``.

    Parameters
    ----------
    regions : sequence of Region
        The reference state.
    mesh : Mesh
        From :func:`build_mesh`.
    harmonic : int
        Circumferential harmonic n (>= 0).
    omega : float, optional
        Spin rate (nondimensional, 1).
    lumped : sequence of (node, mass)
        Point ring masses (whole ring, nondimensional) attached at nodes.
    clamp : bool, optional
        Clamp the first node (the hub ring): its three DOFs are removed.  False
        leaves the net free (for rigid-body checks).

    Returns
    -------
    Matrices
    """
    n = float(harmonic)
    nn = len(mesh.xi)
    ndof = 3 * nn
    M = np.zeros((ndof, ndof))
    H = np.zeros((ndof, ndof))
    K = np.zeros((ndof, ndof))
    for k, nodes, a, b in mesh.elements:
        reg = regions[k]
        jac = 0.5 * (b - a)
        xg = 0.5 * (a + b) + jac * _GX
        c = reg.coeffs(xg)
        w = _GW * jac
        N = _N                      # (g, 3)
        dN = _DN / jac              # d/dxi
        Z = np.zeros_like(N)
        U, V, W = _op(N, Z, Z), _op(Z, N, Z), _op(Z, Z, N)
        Ux, Vx, Wx = _op(dN, Z, Z), _op(Z, dN, Z), _op(Z, Z, dN)
        al = c["alpha"][:, None]
        cc = c["c"][:, None]
        tr, tt, tz = c["t_r"][:, None], c["t_theta"][:, None], c["t_z"][:, None]
        A1 = n * U - V              # from the r component of d(u)/d(theta)
        B1 = U - n * V              # theta component
        C1 = n * W                  # z component
        # Geometric: (tension/4) sum_+- |D u|^2 = (tension/2)[alpha^2 |u'|^2 + c^2(...)]
        geo_terms = [(al * Ux), (al * Vx), (al * Wx), (cc * A1), (cc * B1), (cc * C1)]
        P = al * (tr * Ux + tz * Wx) + cc * tt * B1
        Q = cc * (tr * A1 + tz * C1) + al * tt * Vx
        ke = np.zeros((9, 9))
        for g_op in geo_terms:
            ke += g_op.T @ (g_op * (w * c["tension"])[:, None])
        for e_op in (P, Q):
            ke += e_op.T @ (e_op * (w * c["stiffness"])[:, None])
        mw = (w * c["m"])[:, None]
        me = U.T @ (U * mw) + V.T @ (V * mw) + W.T @ (W * mw)
        ke -= omega**2 * (U.T @ (U * mw) + V.T @ (V * mw))
        he = 2.0 * omega * (U.T @ (V * mw) + V.T @ (U * mw))
        # Follower pressure: load f = p (u_xi x x_theta + x_xi x u_theta); K -= dF/dq
        pw = (w * c["pressure"])[:, None]
        if np.any(pw):
            r = c["r"][:, None]
            gr, gz = c["g_r"][:, None], c["g_z"][:, None]
            fr = -r * Wx - gz * B1
            ft = gz * A1 - gr * C1
            fz = r * Ux + gr * B1
            ke -= U.T @ (fr * pw) + V.T @ (ft * pw) + W.T @ (fz * pw)
            dpw = (w * c.get("dpressure", np.zeros_like(xg)))[:, None]
            if np.any(dpw):
                # Newtonian magnitude p ~ (n . e_z)^2: dp/p = 2 d(n_z)/n_z, and
                # d(n_z) = sin(beta) e_s . d(x_xi x x_theta) / |x_xi x x_theta|, so the
                # extra load is dpressure (e_s . f) n with dpressure = 2 p tan(beta).
                gn = np.sqrt(gr * gr + gz * gz)
                es_r, es_z = gr / gn, gz / gn
                X = es_r * fr + es_z * fz
                ke -= U.T @ (-es_z * X * dpw) + W.T @ (es_r * X * dpw)
        idx = (3 * nodes[:, None] + np.arange(3)[None, :]).ravel()
        M[np.ix_(idx, idx)] += me
        H[np.ix_(idx, idx)] += he
        K[np.ix_(idx, idx)] += ke
    for node, mass in lumped:
        for f in range(3):
            M[3 * node + f, 3 * node + f] += mass
        K[3 * node, 3 * node] -= omega**2 * mass
        K[3 * node + 1, 3 * node + 1] -= omega**2 * mass
        H[3 * node, 3 * node + 1] += 2.0 * omega * mass
        H[3 * node + 1, 3 * node] += 2.0 * omega * mass
    free = np.arange(3 if clamp else 0, ndof)
    sub = np.ix_(free, free)
    return Matrices(M[sub], H[sub], K[sub], free, nn)


def solve_quadratic(M, H, K, n_wanted=None):
    """Solve ``(-lambda^2 M + lambda H + K) q = 0``; return eigenvalues and vectors.

    Parameters
    ----------
    M, H, K : numpy.ndarray
        Square real matrices (M symmetric positive definite).
    n_wanted : int, optional
        Only the ``n_wanted`` eigenvalues nearest zero are needed: for a large
        gyroscopic problem they are found by shift-invert Arnoldi
        (``scipy.sparse.linalg.eigs``, sparse LU of the banded pencil) instead of
        the dense QZ algorithm; the dense solve is the fallback.  ``None``: all.

    Returns
    -------
    lam : numpy.ndarray
        Complex eigenvalues ``lambda`` (frequency over the unit of ``omega``),
        sorted by ``|Re lambda|``.
    q : numpy.ndarray
        Eigenvectors (columns), the ``q`` part of the state.

    Raises
    ------
    ComputationError
        If the eigen solver fails or returns non-finite values.
    """
    nd = M.shape[0]
    if not np.any(H) and np.allclose(K, K.T, rtol=0, atol=1e-12 * np.abs(K).max()):
        # No gyroscopic coupling, symmetric stiffness: a standing-wave problem.
        try:
            lam2, q = scipy.linalg.eigh(0.5 * (K + K.T), M)
        except (np.linalg.LinAlgError, ValueError) as exc:
            raise ComputationError(f"symmetric eigen solve failed: {exc}") from None
        lam = np.sqrt(lam2.astype(complex))
        order = np.argsort(np.abs(lam.real))
        return lam[order], q[:, order]
    eye = np.eye(nd)
    A = np.block([[np.zeros((nd, nd)), eye], [K, H]])
    B = np.block([[eye, np.zeros((nd, nd))], [np.zeros((nd, nd)), M]])
    lam = z = None
    if n_wanted is not None and 2 * nd > 4 * n_wanted + 40:
        lam, z = _eigs_near_zero(A, B, n_wanted)
    if lam is None:
        try:
            lam, z = scipy.linalg.eig(A, B)
        except (np.linalg.LinAlgError, ValueError) as exc:
            raise ComputationError(f"quadratic eigen solve failed: {exc}") from None
    if not np.all(np.isfinite(lam)):
        raise ComputationError("quadratic eigen solve returned non-finite eigenvalues")
    q = z[:nd, :]
    order = np.argsort(np.abs(lam.real) + 1e-9 * lam.imag)
    return lam[order], q[:, order]


def _eigs_near_zero(A, B, n_wanted):
    """Eigenpairs of A z = lambda B z nearest 0 by shift-invert Arnoldi; (None, None) on failure."""
    import scipy.sparse as sp
    import scipy.sparse.linalg as spla

    # A small real shift keeps (A - sigma B) regular when lambda = 0 is itself an
    # eigenvalue (rotation about the axis, n = 0, no hub).
    sigma = 1e-3
    As, Bs = sp.csc_matrix(A), sp.csc_matrix(B)
    try:
        lu = spla.splu((As - sigma * Bs).tocsc())
        op = spla.LinearOperator(A.shape, matvec=lambda x: lu.solve(Bs @ x), dtype=float)
        k = min(n_wanted + 8, A.shape[0] - 2)
        # A fixed start vector (ARPACK's default is random): the same modes to the last
        # digit on every run, so regenerated report files do not change by rounding noise.
        v0 = np.random.default_rng(20250101).standard_normal(A.shape[0])
        mu, z = spla.eigs(op, k=k, which="LM", tol=1e-12, maxiter=5000, v0=v0)
    except (RuntimeError, spla.ArpackError, spla.ArpackNoConvergence, ValueError):
        return None, None
    lam = sigma + 1.0 / mu
    return lam, z
