"""The symbolic linearisation against an independent numeric nonlinear model.

The numeric model below shares no code with the derivation: positions from
numpy rotation matrices in a different rotation order (R_y then R_x instead of
SymPy's body X then Y), the net as Gauss-Legendre x uniform-azimuth quadrature
nodes, the payload and the spinning hub as clouds of point masses with the same
mass, cg and inertias, accelerations and Jacobians by finite differences of the
positions, the equations of motion by d'Alembert's principle (sum of J^T (m a - F)
over all points = 0), and Newtonian pressure from the exact perturbed normal
r_s x r_psi.  The net tilt mode is built from exact rotations of each generator:
the flap about the hinge tangent, then (``net_tilt="rigid"``, the default model,
CR-247 Section IX) a turn by sin(beta) (eta_x sin psi - eta_y cos psi) about the
*steady* cone normal by Rodrigues' formula -- another rotation order and axis than
the derivation's (which turns about the flapped generator's normal, to second
order), so the derivation's claim that the turn's second-order form does not
matter is checked too.  It is a ``f(t, x, u, params)`` right-hand side (the ``control.nlsys``
convention).  Its Jacobian at the steady state is taken by the complex step
(exact to rounding for an analytic f), and compared with the first-order form of
the generated matrices.
"""

import numpy as np
import pytest

from rotornet_ctrl.dynamics import _generated as gen
from rotornet_ctrl.dynamics.model import _assemble

# -- the test vehicle (all effects on; numbers of Rotornet magnitude) ----------
NS, NPSI = 6, 24
PAR = dict(m_P=900.0, I_P=850.0, h=0.7, m_h=20.0, I_h=5.0, J_h=6.0, k_h=2.0e5, c_h=300.0,
           b=0.6, beta=0.4, Omega=40.0, u=6000.0, L=7.0)
# hub as point masses: a spinning ring (J_h = m_r rho^2, I = J_h/2) plus an axial pair
M_RING = 10.0
RHO_RING = np.sqrt(PAR["J_h"] / M_RING)
M_AX = PAR["m_h"] - M_RING
D_AX = np.sqrt((PAR["I_h"] - PAR["J_h"] / 2) / M_AX)
D_PAY = np.sqrt(PAR["I_P"] / PAR["m_P"])


def _net_nodes():
    xg, wg = np.polynomial.legendre.leggauss(NS)
    L = PAR["L"]
    s = 0.5 * L * (xg + 1)
    ws = 0.5 * L * wg
    # a smooth net mass per unit generator length (kg/m), heavier outboard like the tabs
    mu = 2.0 * (1 + 1.5 * (s / L) ** 2)
    psi = 2 * np.pi * np.arange(NPSI) / NPSI
    return s, ws, mu, psi


S, WS, MU, PSI = _net_nodes()
MASS_MOMENTS = [float(np.sum(WS * MU * S**k)) for k in range(3)]
AREA_MOMENTS = [PAR["L"] ** (k + 1) / (k + 1) for k in range(4)]


def _args(qbar, a_d, kappa=1.0, **over):
    p = dict(PAR)
    p.update(over)
    vals = dict(p, qbar=qbar, a_d=a_d, kappa=kappa, Mn0=MASS_MOMENTS[0], Mn1=MASS_MOMENTS[1],
                Mn2=MASS_MOMENTS[2], A0=AREA_MOMENTS[0], A1=AREA_MOMENTS[1],
                A2=AREA_MOMENTS[2], A3=AREA_MOMENTS[3])
    return [np.asarray(vals[n], dtype=float) for n in gen.ARGUMENTS]


def _equilibrium():
    a0 = _args(0.0, 0.0)
    cf, ha, hd, dq = (float(x) for x in gen.equilibrium_terms(*a0))
    mtot = PAR["m_P"] + PAR["m_h"] + MASS_MOMENTS[0]
    q = -cf / (ha + hd * dq / mtot)
    return q, q * dq / mtot


# -- numeric kinematics ----------------------------------------------------
def _Rx(a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(c), np.zeros_like(c)
    return np.array([[o, z, z], [z, c, -s], [z, s, c]])


def _Ry(a):
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(c), np.zeros_like(c)
    return np.array([[c, z, s], [z, o, z], [-s, z, c]])


def _frames(q):
    RP = _Ry(q[1]) @ _Rx(-q[5])
    RH = RP @ _Ry(q[2]) @ _Rx(-q[6])
    cg = np.array([q[0], q[4], 0.0 * q[0]])
    hub = cg + PAR["h"] * RP[:, 2]
    return RP, RH, cg, hub


def _net_pos(q, s, psi, kappa):
    """Net element positions, arrays broadcast over (s, psi).

    kappa = 0: the generator only flaps (``net_tilt="flap"``); kappa = 1: it is then
    turned about the steady cone normal n0 = sin(beta) e_r + cos(beta) e_z (in the
    hub frame) by lag = sin(beta) (eta_x sin psi - eta_y cos psi), exactly
    (Rodrigues), the (nearly) rigid tilt (``net_tilt="rigid"``).
    """
    _, RH, _, hub = _frames(q)
    beta = PAR["beta"]
    th = beta + q[3] * np.cos(psi) + q[7] * np.sin(psi)
    cp, sp_ = np.cos(psi), np.sin(psi)
    zero = 0.0 * (th + psi)
    g = np.array([np.cos(th) * cp, np.cos(th) * sp_, -np.sin(th)])   # flapped generator
    n0 = np.array([np.sin(beta) * cp, np.sin(beta) * sp_, np.cos(beta) + zero])
    lag = kappa * np.sin(beta) * (q[3] * sp_ - q[7] * cp)
    ng = np.einsum("i...,i...->...", n0, g)
    g = (g * np.cos(lag) + np.cross(n0, g, axis=0) * np.sin(lag)
         + n0 * ng * (1 - np.cos(lag)))
    er = np.array([cp, sp_, zero])
    loc = PAR["b"] * er + s * g
    return hub[:, None, None] + np.einsum("ij,j...->i...", RH, loc)


def _points(q, phi):
    """Point masses of payload and hub; phi is the spin azimuth (hub ring only)."""
    RP, RH, cg, hub = _frames(q)
    pts = [cg + D_PAY * RP[:, 2], cg - D_PAY * RP[:, 2],
           hub + D_AX * RH[:, 2], hub - D_AX * RH[:, 2]]
    for k in range(6):
        a = phi + 2 * np.pi * k / 6
        pts.append(hub + RHO_RING * (np.cos(a) * RH[:, 0] + np.sin(a) * RH[:, 1]))
    return np.stack(pts, axis=-1)


PT_MASS = np.array([PAR["m_P"] / 2] * 2 + [M_AX / 2] * 2 + [M_RING / 6] * 6)


def _fd1(fun, x, dx, h):
    """4th-order central first derivative of fun along dx."""
    return (-fun(x + 2 * h * dx) + 8 * fun(x + h * dx) - 8 * fun(x - h * dx)
            + fun(x - 2 * h * dx)) / (12 * h)


def _fd2(fun, h):
    """4th-order central second derivative of fun(tau) at tau = 0."""
    return (-fun(2 * h) + 16 * fun(h) - 30 * fun(0.0) + 16 * fun(-h) - fun(-2 * h)) / (12 * h * h)


# FD steps: truncation ~h^4 (the acceleration stencil moves the azimuth by Omega h2
# = 0.008 rad: ~5e-11 relative), rounding ~eps r/h (J) and ~eps r/h2^2 (3e-8 m/s^2
# against accelerations ~1e4 m/s^2).
H1, H2 = 1e-4, 2e-4


def rhs(t, x, u, params):
    """Nonlinear right-hand side dx/dt = f(t, x, u, params) (control.nlsys convention).

    x = (q, q'), u = hub moments (N m), params = dict(qbar, a_d, kappa); kappa is
    the lead-lag participation of the net tilt mode (1: rigid tilt, 0: flap only).
    """
    qbar, a_d, kap = params["qbar"], params["a_d"], params["kappa"]
    rho = 2 * qbar / PAR["u"] ** 2
    Om = PAR["Omega"]
    q, qd = x[:8], x[8:]
    E = np.eye(8)
    M = np.zeros((8, 8), dtype=x.dtype)
    F = np.zeros(8, dtype=x.dtype)
    ez = np.array([0.0, 0.0, 1.0])

    # point masses (spin azimuth 0 at this instant; the ring advances at Omega)
    J = np.stack([_fd1(lambda qq: _points(qq, 0.0), q, E[i], H1) for i in range(8)], -1)
    acc = _fd2(lambda tau: _points(q + tau * qd, tau * Om), H2)
    M += np.einsum("k,ika,ikb->ab", PT_MASS, J, J)
    F += np.einsum("k,ika,ik->a", PT_MASS, J, a_d * ez[:, None] - acc)

    # net continuum: s x psi quadrature; mass weight mu ds dpsi / (2 pi)
    ss, pp = S[:, None], PSI[None, :]
    wm = (WS * MU)[:, None] * np.ones(NPSI)[None, :] / NPSI
    wa = WS[:, None] * np.ones(NPSI)[None, :] * (2 * np.pi / NPSI)
    Jn = np.stack([_fd1(lambda qq: _net_pos(qq, ss, pp, kap), q, E[i], H1)
                   for i in range(8)], -1)
    accn = _fd2(lambda tau: _net_pos(q + tau * qd, ss, pp + tau * Om, kap), H2)
    M += np.einsum("sp,ispa,ispb->ab", wm, Jn, Jn)
    F += np.einsum("sp,ispa,isp->a", wm, Jn, a_d * ez[:, None, None] - accn)
    r_s = _fd1(lambda sv: _net_pos(q, sv, pp, kap), ss, 1.0, H1)
    r_p = _fd1(lambda pv: _net_pos(q, ss, pv, kap), pp, 1.0, H1)
    Nv = np.cross(r_s, r_p, axis=0)
    vel = np.einsum("ispa,a->isp", Jn, qd) + Om * r_p
    V = -PAR["u"] * ez[:, None, None] - vel
    Vn = np.einsum("isp,isp->sp", V, Nv)
    NN = np.einsum("isp,isp->sp", Nv, Nv)
    f_aero = -rho * Vn**2 / NN * Nv  # windward everywhere near the steady cone
    F += np.einsum("sp,ispa,isp->a", wa, Jn, f_aero)

    # hub spring, damper and actuator (generalised forces on gamma)
    F[2] += -PAR["k_h"] * q[2] - PAR["c_h"] * qd[2] + u[0]
    F[6] += -PAR["k_h"] * q[6] - PAR["c_h"] * qd[6] + u[1]
    qdd = np.linalg.solve(M, F)
    return np.concatenate([qd, qdd])


def _complex_step_jacobian(fun, x0, n):
    tau = 1e-30
    cols = []
    for j in range(n):
        dx = np.zeros(n, dtype=complex)
        dx[j] = 1j * tau
        cols.append(np.imag(fun(x0.astype(complex) + dx)) / tau)
    return np.stack(cols, -1)


KAPPA = {"flap": 0.0, "rigid": 1.0}


@pytest.fixture(scope="module", params=["rigid", "flap"])
def linearisations(request):
    """Numeric and generated linearisations, for the default (rigid) and the flap net."""
    tilt = request.param
    q, a = _equilibrium()
    params = dict(qbar=q, a_d=a, kappa=KAPPA[tilt])
    x0 = np.zeros(16)
    f0 = rhs(0.0, x0.astype(complex), np.zeros(2), params)
    A_num = _complex_step_jacobian(lambda x: rhs(0.0, x, np.zeros(2, dtype=complex), params),
                                   x0, 16)
    B_num = _complex_step_jacobian(lambda uu: rhs(0.0, x0.astype(complex), uu, params),
                                   np.zeros(2), 2)
    lm = _assemble(_args(q, a, KAPPA[tilt]))
    A_sym, B_sym = lm.first_order()
    return dict(f0=np.real(f0), A_num=A_num, B_num=B_num, A_sym=A_sym, B_sym=B_sym, q=q, a=a,
                tilt=tilt)


def test_steady_state_is_equilibrium_of_numeric_model(linearisations):
    # |q''| at the steady state vs the accelerations of a 1-rad tilt (A's scale):
    # the FD rounding (eps/h^2 ~ 1e-10 relative) sets the 1e-8 bound.
    scale = np.abs(linearisations["A_num"]).max()
    assert np.abs(linearisations["f0"]).max() < 1e-8 * scale


def test_linearisation_matches_numeric_jacobian(linearisations):
    A_num, A_sym = linearisations["A_num"], linearisations["A_sym"]
    # Row-wise relative comparison: 1e-5 of each row's largest entry (the FD
    # truncation of the inner derivatives is ~h^4 = 1e-12..1e-16 and their rounding
    # ~1e-10, far below; the tolerance is the issue's).
    scale = np.abs(A_sym).max(axis=1, keepdims=True)
    assert np.all(np.abs(A_num - A_sym) <= 1e-5 * scale)
    B_num, B_sym = linearisations["B_num"], linearisations["B_sym"]
    assert np.allclose(B_num, B_sym, rtol=1e-5, atol=1e-5 * np.abs(B_sym).max())


def test_recovered_second_order_matrices_match(linearisations):
    """Each origin separately: velocity and displacement matrices from the numeric Jacobian."""
    q, a, tilt = linearisations["q"], linearisations["a"], linearisations["tilt"]
    lm = _assemble(_args(q, a, KAPPA[tilt]))
    A_num = linearisations["A_num"]
    K_num = -lm.M @ A_num[8:, :8]
    C_num = -lm.M @ A_num[8:, 8:]
    # the damping (hub damper + aerodynamic rate terms) is small beside G: compare it
    # on its own scale, so a 1 % error in D_aero would show (1e-2 >> 1e-5)
    D_num = C_num - lm.G
    assert np.abs(D_num - lm.D).max() < 1e-5 * np.abs(lm.D).max()
    assert np.abs(C_num - lm.velocity).max() < 1e-5 * np.abs(lm.G).max()
    assert np.abs(K_num - lm.stiffness).max() < 1e-5 * np.abs(lm.stiffness).max()
    # the column load on its own: the decelaration part of the numeric stiffness
    lm0 = _assemble(_args(q, 0.0, KAPPA[tilt]))
    rhs0 = _complex_step_jacobian(
        lambda x: rhs(0.0, x, np.zeros(2, dtype=complex),
                      dict(qbar=q, a_d=0.0, kappa=KAPPA[tilt])),
        np.zeros(16), 16)
    Kdec_num = K_num - (-lm0.M @ rhs0[8:, :8])
    assert np.abs(Kdec_num - lm.parts["K_decel"]).max() < 1e-5 * np.abs(
        lm.parts["K_decel"]).max()


def test_linearisation_eigenvalues_match(linearisations):
    ev_n = np.sort_complex(np.linalg.eigvals(linearisations["A_num"]))
    ev_s = np.sort_complex(np.linalg.eigvals(linearisations["A_sym"]))
    scale = np.abs(ev_s).max()
    assert np.abs(ev_n - ev_s).max() < 1e-5 * scale


def test_numeric_hinge_balance_and_drag():
    """The equilibrium (q, a_d) also balances the numeric model's collective hinge moment."""
    q, a = _equilibrium()
    rho = 2 * q / PAR["u"] ** 2
    Om, beta, b = PAR["Omega"], PAR["beta"], PAR["b"]
    # hinge moment per generator from the element forces (rotating frame, steady):
    # centrifugal + deceleration field + Newtonian pressure, about the hinge axis.
    s = S
    w = WS * MU / (2 * np.pi)  # mass per unit azimuth
    r = b + s * np.cos(beta)
    lever_cf = s * np.sin(beta)              # centrifugal (radial) force arm
    m_cf = -np.sum(w * Om**2 * r * lever_cf)
    m_dec = -np.sum(w * a * s * np.cos(beta))
    p = rho * (PAR["u"] * np.cos(beta)) ** 2
    m_aero = np.sum(WS * p * r * s)
    assert abs(m_cf + m_dec + m_aero) < 1e-10 * abs(m_cf)
    drag = 2 * np.pi * np.sum(WS * p * r) * np.cos(beta)
    mtot = PAR["m_P"] + PAR["m_h"] + MASS_MOMENTS[0]
    assert drag == pytest.approx(a * mtot, rel=1e-12)


def test_numeric_model_tells_the_two_net_kinematics_apart(linearisations):
    """The check above discriminates: the numeric model of one net mode is far from the
    generated matrices of the other (the lead-lag turn changes A by O(1) of a row's
    largest entry, observed 2-6; the bound 1e-2 is 1000x the agreement tolerance)."""
    other = {"rigid": "flap", "flap": "rigid"}[linearisations["tilt"]]
    A_other, _ = _assemble(_args(linearisations["q"], linearisations["a"],
                                 KAPPA[other])).first_order()
    scale = np.abs(A_other).max(axis=1, keepdims=True)
    assert np.max(np.abs(linearisations["A_num"] - A_other) / scale) > 1e-2
