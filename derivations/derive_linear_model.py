"""Derive the 8-DOF linearised payload/hub/net equations of the Rotornet (CR-247 Section IX).

Run from the repository root (or through ``rotornet derive``)::

    python derivations/derive_linear_model.py          # write the outputs
    python derivations/derive_linear_model.py --check  # exit 1 if the committed ones differ

What it does (``derivations/README.md`` has the full statement of coordinates,
frames, signs and assumptions):

1. Kinematics with :mod:`sympy.physics.mechanics`: the decelerating frame N, the
   non-spinning payload frame P (tilt vector alpha), the non-spinning hub frame H
   (tilt vector gamma relative to P).  The hub and the net spin at the constant
   rate Omega about the hub axis; the spin enters as an angular velocity (hub) and
   as the azimuth rate dpsi/dt = Omega of every net generator, never as an angle,
   so the result is time invariant.
2. The net is a continuum of rigid generators hinged on the hub ring (radius b) at
   the coning angle beta; the generator at non-rotating azimuth psi flaps by
   ``eta_x cos(psi) + eta_y sin(psi)`` (multiblade coordinates, Coleman & Feingold,
   NACA Rep. 1351); with the lead-lag participation ``kappa`` it also turns about the
   cone normal by ``kappa sin(beta) (eta_x sin(psi) - eta_y cos(psi))``, so that
   ``kappa = 1`` is the (nearly) rigid tilt of the cone that CR-247 Section IX states
   and ``kappa = 0`` a flap-only mode; both are generated.  Every quantity is
   expanded to second order in a bookkeeping parameter epsilon (the
   linearisation), averaged over psi exactly, and integrated along the generator
   by replacing s**k with the mass moments ``Mn_k`` (kinetic energy, deceleration
   field) or the area moments ``A_k`` (Newtonian pressure).
3. Lagrange's equations of the quadratic Lagrangian (read off its coefficients) plus the
   generalised forces of the hub damper, the actuator and the linearised Newtonian
   pressure give M q'' + (D + G) q' + K_tot q = B u.  The steady coned state is
   checked to be an equilibrium of the eight coordinates; the collective hinge
   moment balance (a ninth, frozen coordinate) gives the equilibrium dynamic
   pressure, and the axial drag gives the deceleration.
4. Outputs: ``derivations/out/matrices.tex`` and ``matrices.md`` (LaTeX: the parts
   by origin, then the assembled D, K, K_c, B, C exactly as
   ``rotornet_ctrl.dynamics.model`` sums them), and the generated module ``rotornet_ctrl/dynamics/_generated.py`` (cse'd, numpy,
   broadcasting over parameter arrays).

Only this script imports SymPy; the package imports the generated module.
"""

import argparse
import hashlib
import sys
from pathlib import Path

import sympy as sp
import sympy.physics.mechanics as me

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = Path(__file__).resolve()
OUT_TEX = "derivations/out/matrices.tex"
OUT_MD = "derivations/out/matrices.md"
OUT_PY = "rotornet_ctrl/dynamics/_generated.py"

# ---------------------------------------------------------------------------
# Symbols (all SI).  The order of PARAMS is the argument order of the generated
# functions; it is recorded in the generated module's header.
# ---------------------------------------------------------------------------
m_P, I_P, h = sp.symbols("m_P I_P h", real=True)
m_h, I_h, J_h = sp.symbols("m_h I_h J_h", real=True)
k_h, c_h = sp.symbols("k_h c_h", real=True)
b, beta, Omega = sp.symbols("b beta Omega", real=True)
qbar, u, a_d = sp.symbols("qbar u a_d", real=True)
Mn0, Mn1, Mn2 = sp.symbols("Mn0 Mn1 Mn2", real=True)
A0, A1, A2, A3 = sp.symbols("A0 A1 A2 A3", real=True)

PARAMS = [
    (m_P, "payload mass (kg)"),
    (I_P, "payload transverse (pitch) inertia about its cg (kg m^2)"),
    (h, "payload cg distance aft of the hub plane, along the payload axis (m)"),
    (m_h, "hub mass, at the hub centre, with the net inside the hub ring (kg)"),
    (I_h, "hub transverse inertia about the hub centre, with the net inside the ring (kg m^2)"),
    (J_h, "hub polar inertia (spinning), with the net inside the ring (kg m^2)"),
    (k_h, "hub tilt spring (N m/rad)"),
    (c_h, "hub tilt damper (N m s/rad)"),
    (b, "hub ring radius (m)"),
    (beta, "coning angle of the net (rad)"),
    (Omega, "spin rate of hub and net about +Z (rad/s)"),
    (qbar, "dynamic pressure rho u^2/2 (Pa)"),
    (u, "flight speed (m/s)"),
    (a_d, "axial deceleration N g (m/s^2)"),
    (Mn0, "net mass outboard of the hub ring, integral dm (kg)"),
    (Mn1, "net first moment along the generator, integral s dm (kg m)"),
    (Mn2, "net second moment along the generator, integral s^2 dm (kg m^2)"),
    (A0, "generator area moment integral_0^L ds (m)"),
    (A1, "generator area moment integral_0^L s ds (m^2)"),
    (A2, "generator area moment integral_0^L s^2 ds (m^3)"),
    (A3, "generator area moment integral_0^L s^3 ds (m^4)"),
    (None, None),  # replaced by KAPPA below (defined with its comment)
]

COORDS = ["x_p", "alpha_x", "gamma_x", "eta_x", "y_p", "alpha_y", "gamma_y", "eta_y"]
COORD_TEX = [r"x_p", r"\alpha_x", r"\gamma_x", r"\eta_x",
             r"y_p", r"\alpha_y", r"\gamma_y", r"\eta_y"]

eps = sp.Symbol("epsilon")
# Lead-lag participation of the net tilt mode.  kappa = 0: every generator only flaps
# about the hinge tangent (tangentially rigid generators).  kappa = 1: the generator
# also turns about the local cone normal by sin(beta) (eta_x sin psi - eta_y cos psi),
# which makes the mode the rigid tilt of the cone for b = 0 and a (nearly) rigid tilt
# for b > 0 -- the mode CR-247 Section IX states ("each generator ... rotates as a rigid
# body about its intersection point with the hub ... the Rotornet was permitted to tilt
# as a (nearly) rigid body with respect to the hub").  Both are generated.
KAPPA = sp.Symbol("kappa", real=True)
NET_TILT = {"flap": 0, "rigid": 1}
PARAMS[-1] = (KAPPA, "lead-lag participation of the net tilt mode (dimensionless): 0 generators flap "
                     "only (net_tilt='flap'), 1 (nearly) rigid tilt of the cone "
                     "(net_tilt='rigid', CR-247 Section IX); NET_TILT maps the names")
s, psi = sp.symbols("s psi", real=True)
t = me.dynamicsymbols._t
Cpsi, Spsi = sp.symbols("C_psi S_psi", real=True)


def _series(expr, order):
    """Coefficients [c_0, ..., c_order] of ``expr`` as a polynomial in eps (truncated).

    Walks the expression tree and multiplies truncated coefficient lists, so no term
    beyond eps**order is ever formed: expanding the full products first (and dropping
    the high orders afterwards) was most of the derivation's run time.  ``expr`` must
    be polynomial in eps (the trigonometric functions of eps Q already replaced by
    their series); the coefficients come back unexpanded.
    """
    memo = {}

    def mul(a, c):
        return [sp.Add(*[a[i] * c[k - i] for i in range(k + 1)
                         if a[i] != 0 and c[k - i] != 0]) for k in range(order + 1)]

    def walk(e):
        if not e.has(eps):
            return [e] + [sp.S.Zero] * order
        if e in memo:
            return memo[e]
        if e == eps:
            out = [sp.S.Zero, sp.S.One] + [sp.S.Zero] * (order - 1)
            out = out[:order + 1]
        elif e.is_Add:
            parts = [walk(a) for a in e.args]
            out = [sp.Add(*[p[k] for p in parts]) for k in range(order + 1)]
        elif e.is_Mul:
            out = None
            for a in e.args:
                out = walk(a) if out is None else mul(out, walk(a))
        elif e.is_Pow and e.exp.is_Integer and e.exp > 0:
            base = walk(e.base)
            out = base
            for _ in range(int(e.exp) - 1):
                out = mul(out, base)
        else:
            raise ValueError(f"not polynomial in epsilon: {e}")
        memo[e] = out
        return out

    return walk(sp.sympify(expr))


def _trunc(expr, order):
    """Keep the terms of ``expr`` up to eps**order (coefficients expanded)."""
    return sp.Add(*[sp.expand(c) * eps**k for k, c in enumerate(_series(expr, order))])


def _coeff(expr, k):
    """The coefficient of eps**k of ``expr`` (polynomial in eps), expanded."""
    return sp.expand(_series(expr, k)[k])


def _terms(expr):
    """(coefficient, {base: exponent}) of each term of the expanded ``expr``."""
    for term in sp.Add.make_args(sp.expand(expr)):
        yield term, term.as_powers_dict()


def _psi_average(expr):
    """Average a polynomial in cos(psi), sin(psi) over one revolution, exactly."""
    expr = sp.expand(expr.xreplace({sp.cos(psi): Cpsi, sp.sin(psi): Spsi}))
    out = []
    for term, pw in _terms(expr):
        m, n = int(pw.get(Cpsi, 0)), int(pw.get(Spsi, 0))
        if m % 2 or n % 2:
            continue
        c = term / (Cpsi**m * Spsi**n)
        # <cos^m sin^n> = (m-1)!! (n-1)!! / (m+n)!!  (m, n even)
        out.append(c * sp.factorial2(m - 1) * sp.factorial2(n - 1) / sp.factorial2(m + n))
    assert not sp.Add(*out).has(psi), "psi left after the azimuth average"
    return sp.expand(sp.Add(*out))


def _harmonics(expr):
    """{(m, n, k): coefficient} of ``expr`` as a polynomial in cos(psi), sin(psi), eps."""
    expr = sp.expand(expr.xreplace({sp.cos(psi): Cpsi, sp.sin(psi): Spsi}))
    out = {}
    for term, pw in _terms(expr):
        key = (int(pw.get(Cpsi, 0)), int(pw.get(Spsi, 0)), int(pw.get(eps, 0)))
        c = term / (Cpsi**key[0] * Spsi**key[1] * eps**key[2])
        out.setdefault(key, []).append(c)
    return {k: sp.Add(*v) for k, v in out.items()}


def _avg_dot(a, b, order):
    """Azimuth average of the dot product a . b, truncated at eps**order (expanded).

    The same as ``_psi_average(_trunc(a . b, order))`` but multiplies only the pairs of
    terms that survive: total eps power <= order and even powers of cos and sin (the
    others average to zero), instead of expanding the whole product first.
    """
    ha = [_harmonics(x) for x in a]
    hb = ha if b is a else [_harmonics(x) for x in b]
    acc = {k: [] for k in range(order + 1)}
    for da, db in zip(ha, hb, strict=True):
        for (m1, n1, k1), c1 in da.items():
            for (m2, n2, k2), c2 in db.items():
                m, n, k = m1 + m2, n1 + n2, k1 + k2
                if k > order or m % 2 or n % 2:
                    continue
                w = sp.factorial2(m - 1) * sp.factorial2(n - 1) / sp.factorial2(m + n)
                acc[k].append(w * c1 * c2)
    return sp.Add(*[sp.expand(sp.Add(*acc[k])) * eps**k for k in range(order + 1)])


def _s_integral(expr, moments):
    """Replace s**k by the moment symbol moments[k] (the integral along the generator)."""
    out = []
    for term, pw in _terms(expr):
        k = int(pw.get(s, 0))
        out.append(term / s**k * moments[k])
    return sp.expand(sp.Add(*out))


def _quadratic_matrix(expr, x, y=None):
    """Matrix H with expr = x^T H y (y None: expr = x^T H x / 2, H symmetric).

    ``expr`` must be a polynomial that is bilinear in (x, y) (quadratic in x).
    """
    xs = list(x)
    ys = xs if y is None else list(y)
    H = sp.zeros(len(xs), len(ys))
    ix = {v: i for i, v in enumerate(xs)}
    iy = {v: i for i, v in enumerate(ys)}
    for term, pw in _terms(expr):
        fx = [(v, e) for v, e in pw.items() if v in ix]
        fy = [(v, e) for v, e in pw.items() if v in iy]
        if y is None:
            if sum(e for _, e in fx) != 2:
                raise ValueError(f"not quadratic: {term}")
            if len(fx) == 1:
                v = fx[0][0]
                H[ix[v], ix[v]] += 2 * term / v**2
            else:
                (v1, _), (v2, _) = fx
                c = term / (v1 * v2)
                H[ix[v1], ix[v2]] += c
                H[ix[v2], ix[v1]] += c
        else:
            if len(fx) != 1 or len(fy) != 1 or fx[0][1] != 1 or fy[0][1] != 1:
                raise ValueError(f"not bilinear: {term}")
            v1, v2 = fx[0][0], fy[0][0]
            H[ix[v1], iy[v2]] += term / (v1 * v2)
    return H.applyfunc(sp.expand)


def derive(step=lambda name: None):
    """Derive the linear model; return a dict of sympy results (see the module docstring).

    ``step(name)`` is called as each stage starts (progress display).
    """
    step("kinematics (frames, positions, velocities)")
    qf = me.dynamicsymbols(" ".join(COORDS))
    qd = [me.dynamicsymbols(n, 1) for n in COORDS]
    xp, ax, gx, ex, yp, ay, gy, ey = qf
    zeta = me.dynamicsymbols("zeta")  # collective flap, frozen: only for the equilibrium
    Q = sp.symbols(" ".join(c + "_" for c in COORDS), real=True)
    Qd = sp.symbols(" ".join(c + "_d" for c in COORDS), real=True)
    Z_ = sp.Symbol("zeta_", real=True)

    # Tilt vectors: alpha_x tips the payload axis toward +X (a rotation about +Y),
    # alpha_y tips it toward +Y (a rotation about -X).  Same for gamma (hub relative
    # to payload).
    N = me.ReferenceFrame("N")
    P = N.orientnew("P", "Body", (-ay, ax, 0), "XYZ")
    H = P.orientnew("H", "Body", (-gy, gx, 0), "XYZ")

    O_N = me.Point("O_N")
    cgP = O_N.locatenew("cg_P", xp * N.x + yp * N.y)  # payload cg: axially fixed in N
    hub = cgP.locatenew("hub", h * P.z)               # hub centre, h ahead of the cg
    O_N.set_vel(N, 0)

    # Net generator at non-rotating azimuth psi (in H), flap angle theta below the
    # hub plane (aft, toward -Z).
    delta = ex * sp.cos(psi) + ey * sp.sin(psi) + zeta
    er = sp.cos(psi) * H.x + sp.sin(psi) * H.y
    cth = sp.cos(beta) - delta * sp.sin(beta) - delta**2 / 2 * sp.cos(beta)  # 2nd order
    sth = sp.sin(beta) + delta * sp.cos(beta) - delta**2 / 2 * sp.sin(beta)
    # tangential (lead-lag) turn of the generator about the cone normal, first order in
    # eta; its second-order form does not matter (each generator is in equilibrium)
    e_psi = -sp.sin(psi) * H.x + sp.cos(psi) * H.y
    lag = KAPPA * sp.sin(beta) * (ex * sp.sin(psi) - ey * sp.cos(psi))
    r_el = (hub.pos_from(O_N) + b * er
            + s * ((1 - lag**2 / 2) * (cth * er - sth * H.z) + lag * e_psi))

    sub_d = {qdi: eps * Qdi for qdi, Qdi in zip(qd, Qd, strict=True)}
    sub_q = {qi: eps * Qi for qi, Qi in zip(qf, Q, strict=True)}
    sub_q[zeta] = eps * Z_
    sub_d[zeta.diff(t)] = 0

    def trig_series(expr):
        rep = {}
        for Qi in list(Q):
            rep[sp.sin(eps * Qi)] = eps * Qi - (eps * Qi) ** 3 / 6
            rep[sp.cos(eps * Qi)] = 1 - (eps * Qi) ** 2 / 2
            rep[sp.sin(-eps * Qi)] = -(eps * Qi) + (eps * Qi) ** 3 / 6
            rep[sp.cos(-eps * Qi)] = 1 - (eps * Qi) ** 2 / 2
        return expr.xreplace(rep)

    def to_eps(vec, order):
        comps = vec.to_matrix(N)
        out = []
        for c in comps:
            c = c.subs(sub_d).subs(sub_q)
            c = trig_series(c)
            out.append(_trunc(c, order))
        return sp.Matrix(out)

    # -- positions (second order) and velocities -----------------------------
    # Spin as an angular velocity: a material generator's azimuth advances at
    # dpsi/dt = Omega, so its velocity is (d/dt at fixed psi) + Omega d/dpsi.  The
    # positions are truncated at second order first; the chain rule on them gives
    # the velocities to the same order (q = eps Q, q' = eps Qd).
    R_el = to_eps(r_el, 2)
    R_hub = to_eps(hub.pos_from(O_N), 2)
    R_cg = to_eps(cgP.pos_from(O_N), 2)

    def rate(R, spin):
        out = sp.zeros(3, 1)
        for Qi, Qdi in zip(Q, Qd, strict=True):
            out += R.diff(Qi) * Qdi
        if spin:
            out += Omega * R.diff(psi)
        return out.applyfunc(lambda e: _trunc(e, 2))

    V_el = rate(R_el, True)
    V_hub = rate(R_hub, False)
    V_cg = rate(R_cg, False)
    w_P = P.ang_vel_in(N)
    w_hub = H.ang_vel_in(N) + Omega * H.z  # hub spins with the net

    def comp(vec, frame_vec):
        return trig_series(vec.dot(frame_vec).subs(sub_d).subs(sub_q))

    wP = [_trunc(comp(w_P, e), 2) for e in (P.x, P.y)]
    wH = [_trunc(comp(w_hub, e), 2) for e in (H.x, H.y, H.z)]

    step("kinetic energy (azimuth average, generator integral)")
    # -- kinetic energy ---------------------------------------------------
    T_net = _s_integral(sp.expand(_avg_dot(V_el, V_el, 2) / 2),
                        {0: Mn0, 1: Mn1, 2: Mn2})
    T_hub = _trunc(sp.Rational(1, 2) * m_h * (V_hub.T * V_hub)[0]
                   + sp.Rational(1, 2) * I_h * (wH[0] ** 2 + wH[1] ** 2)
                   + sp.Rational(1, 2) * J_h * wH[2] ** 2, 2)
    T_pay = _trunc(sp.Rational(1, 2) * m_P * (V_cg.T * V_cg)[0]
                   + sp.Rational(1, 2) * I_P * (wP[0] ** 2 + wP[1] ** 2), 2)
    T = sp.expand(T_net + T_hub + T_pay)

    # -- potential: hub spring and the deceleration field -------------------
    # In the frame decelerating at a_d along -Z every mass carries the inertial
    # force m a_d (+Z): potential -m a_d Z.  The payload cg is axially fixed.
    Z_net = _s_integral(_psi_average(R_el[2]), {0: Mn0, 1: Mn1})
    V_dec = -a_d * (m_h * R_hub[2] + Z_net)
    V_spr = sp.Rational(1, 2) * k_h * eps**2 * (Q[2] ** 2 + Q[6] ** 2)
    V = sp.expand(V_dec + V_spr)

    step("Newtonian pressure (generalised forces)")
    # -- Newtonian pressure on the net ---------------------------------------
    # p = rho (V_rel . n)^2 on the windward face, force -p n dA, with
    # n dA = (r_s x r_psi) ds dpsi.  The spin velocity Omega r_psi is tangent to
    # the surface, so it drops out of V_rel . (r_s x r_psi) exactly.
    rho = 2 * qbar / u**2
    r_s = R_el.diff(s)
    r_psi = R_el.diff(psi)
    Nvec = _cross(r_s, r_psi)
    N0 = Nvec.applyfunc(lambda e: _coeff(e, 0))
    N1 = Nvec.applyfunc(lambda e: _coeff(e, 1))
    rc = b + s * sp.cos(beta)
    n0 = sp.Matrix([sp.sin(beta) * sp.cos(psi), sp.sin(beta) * sp.sin(psi), sp.cos(beta)])
    assert all(sp.simplify(e) == 0 for e in (N0 - rc * n0)), "N0 = r_c n0 (windward normal)"
    V0 = sp.Matrix([0, 0, -u])
    # element velocity at fixed psi (first order), without the tangential spin part
    vfix = sp.zeros(3, 1)
    for Qi, Qdi in zip(list(Q) + [Z_], list(Qd) + [0], strict=True):
        vfix += R_el.diff(Qi) * Qdi
    V1 = -vfix.applyfunc(lambda e: _coeff(e, 1))
    Vn0 = (V0.T * n0)[0]
    Vn0 = sp.simplify(Vn0)
    f0 = -rho * rc * Vn0**2 * n0
    f1 = -rho * (rc * 2 * Vn0 * (V1.T * n0)[0] * n0
                 + 2 * Vn0 * (V0.T * N1)[0] * n0
                 + Vn0**2 * N1
                 - 2 * Vn0**2 * (n0.T * N1)[0] * n0)
    fvec = f0 + eps * f1.applyfunc(sp.expand)

    area = {0: A0, 1: A1, 2: A2, 3: A3}
    Qaero = []
    for Qi in list(Q) + [Z_]:
        # dR/dQ_i / eps to first order: R_el.diff(Qi) starts at eps**1
        J_i = R_el.diff(Qi).applyfunc(
            lambda e: (lambda c: sp.expand(c[1]) + eps * sp.expand(c[2]))(_series(e, 2)))
        Qaero.append(2 * sp.pi * _s_integral(_avg_dot(list(fvec), list(J_i), 1), area))
    drag = -2 * sp.pi * _s_integral(_psi_average(f0[2]), area)

    step("equilibrium checks, hinge balance")
    # -- equilibrium checks and the collective hinge balance -----------------
    zero = {Qi: 0 for Qi in Q} | {Qdi: 0 for Qdi in Qd} | {Z_: 0}
    L = T - V
    for i, Qi in enumerate(Q):
        first = sp.simplify((_coeff(L, 1).diff(Qi) + _coeff(Qaero[i], 0)).subs(zero))
        assert first == 0, f"steady state is not an equilibrium of {COORDS[i]}: {first}"
    hinge = (_coeff(L, 1).diff(Z_) + _coeff(Qaero[8], 0)).subs(zero)
    hinge = sp.expand(hinge)
    hinge_cf = sp.expand(hinge.subs({qbar: 0, a_d: 0}))           # centrifugal
    hinge_aero = sp.expand(hinge.subs({a_d: 0}) - hinge_cf)       # pressure
    hinge_dec = sp.expand(hinge.subs({qbar: 0}) - hinge_cf)       # deceleration
    assert sp.expand(hinge - hinge_cf - hinge_aero - hinge_dec) == 0

    step("Lagrange's equations (M, G, K)")
    # -- Lagrange's equations of the quadratic Lagrangian -------------------------
    # L2 = T2 - V2 = qd^T M qd / 2 + qd^T F q - q^T K_T q / 2 (T2, V2 the eps**2 parts;
    # no linear terms: the steady state is an equilibrium, checked above) gives
    # d/dt dL/dqd - dL/dq = M q'' + (F - F^T) q' + K_T q exactly, so M, G = F - F^T
    # and K_T are read off the coefficients of the quadratic form (the same as
    # LagrangesMethod on L2, without differentiating the full expressions).
    T2 = _coeff(T, 2).xreplace({Z_: 0})
    V2 = _coeff(V, 2).xreplace({Z_: 0})
    assert not V2.has(*Qd), "the potential does not depend on the rates"
    T_dd = sp.Add(*[t_ for t_, pw in _terms(T2) if sum(pw.get(v_, 0) for v_ in Qd) == 2])
    T_dq = sp.Add(*[t_ for t_, pw in _terms(T2) if sum(pw.get(v_, 0) for v_ in Qd) == 1])
    T_qq = sp.expand(T2 - T_dd - T_dq)
    Mmat = _quadratic_matrix(T_dd, Qd)
    Fmat = _quadratic_matrix(T_dq, Qd, Q)
    Gmat = (Fmat - Fmat.T).applyfunc(sp.expand)
    K_T = (_quadratic_matrix(V2, Q) - _quadratic_matrix(T_qq, Q)).applyfunc(sp.expand)
    # split the displacement terms by origin
    K_T_inertia = K_T.subs({a_d: 0, k_h: 0}).applyfunc(sp.expand)
    K_dec = (K_T.subs({k_h: 0}) - K_T_inertia).applyfunc(sp.expand)
    K_spr = (K_T - K_T_inertia - K_dec).applyfunc(sp.expand)

    # damper, actuator and aerodynamics: generalised forces Q = -D q' - K_a q + B u;
    # the linear aerodynamic forces are the eps^1 terms (eps^0 vanish: checked above)
    Qa_lin = sp.Matrix([_coeff(Qaero[i], 1) for i in range(8)]).xreplace({Z_: 0})
    D_aero = -Qa_lin.jacobian(Qd).applyfunc(sp.expand)
    K_aero = -Qa_lin.jacobian(Q).applyfunc(sp.expand)
    D_hub = sp.zeros(8, 8)
    D_hub[2, 2] = c_h
    D_hub[6, 6] = c_h
    Bmat = sp.zeros(8, 2)
    Bmat[2, 0] = 1
    Bmat[6, 1] = 1
    Cmat = sp.zeros(2, 8)
    Cmat[0, 1] = 1
    Cmat[1, 5] = 1
    # assembled as rotornet_ctrl/dynamics/model.py (_assemble) sums the generated parts:
    # D = D_hub + D_aero; K, K_c = symmetric, skew (circulatory) part of the total
    # displacement matrix K_inertia + K_decel + K_spring + K_aero
    K_tot = (K_T_inertia + K_dec + K_spr + K_aero).applyfunc(sp.expand)
    D_tot = (D_hub + D_aero).applyfunc(sp.expand)
    K_sym = ((K_tot + K_tot.T) / 2).applyfunc(sp.expand)
    K_circ = ((K_tot - K_tot.T) / 2).applyfunc(sp.expand)

    res = dict(
        M=Mmat, G=Gmat, D_hub=D_hub, D_aero=D_aero, K_inertia=K_T_inertia, K_decel=K_dec,
        K_spring=K_spr, K_aero=K_aero, B=Bmat, C=Cmat, D=D_tot, K=K_sym, K_c=K_circ,
        hinge_cf=hinge_cf, hinge_aero=hinge_aero, hinge_dec=hinge_dec, drag=sp.expand(drag),
    )
    # canonical trigonometric form: reduce every entry modulo sin^2 + cos^2 = 1
    # (at most linear in sin(beta)), which shortens the LaTeX and the generated code
    step("trigonometric reduction, structure checks")
    for key, val in res.items():
        res[key] = val.applyfunc(_trig_reduce) if hasattr(val, "applyfunc") else _trig_reduce(val)
    _structure_checks(res)
    return res


_S, _C = sp.symbols("S_beta C_beta")


def _trig_reduce(expr):
    """Rewrite a polynomial in sin(beta), cos(beta) with sin(beta) to at most the first power.

    Term by term sin^p = sin^(p mod 2) (1 - cos^2)^(p // 2): the remainder of the division
    by sin^2 + cos^2 - 1 (lex order sin > cos), unique, as ``sympy.reduced`` gives it.
    """
    e = sp.expand(sp.sympify(expr).xreplace({sp.sin(beta): _S, sp.cos(beta): _C}))
    if e == 0:
        return e
    out = []
    for term, pw in _terms(e):
        p = int(pw.get(_S, 0))
        if p >= 2:
            term = term / _S**p * _S**(p % 2) * (1 - _C**2) ** (p // 2)
        out.append(term)
    return sp.expand(sp.Add(*out)).xreplace({_S: sp.sin(beta), _C: sp.cos(beta)})


def _cross(a, b_):
    return sp.Matrix([a[1] * b_[2] - a[2] * b_[1],
                      a[2] * b_[0] - a[0] * b_[2],
                      a[0] * b_[1] - a[1] * b_[0]]).applyfunc(lambda e: _trunc(e, 1))


def _structure_checks(res):
    """Symmetry of the two planes, symmetric M, skew G proportional to Omega."""
    for kap in NET_TILT.values():
        _structure_checks_at({k: (v.subs(KAPPA, kap) if hasattr(v, "subs") else v)
                              for k, v in res.items()})


def _structure_checks_at(res):
    for name in ("M", "G", "D_hub", "D_aero", "K_inertia", "K_decel", "K_spring", "K_aero",
                 "D", "K", "K_c"):
        A = res[name]
        P_ = A[0:4, 0:4]
        Q_ = A[4:8, 0:4]
        assert (A[4:8, 4:8] - P_).applyfunc(sp.expand) == sp.zeros(4, 4), name
        assert (A[0:4, 4:8] + Q_).applyfunc(sp.expand) == sp.zeros(4, 4), name
    assert (res["M"] - res["M"].T).applyfunc(sp.expand) == sp.zeros(8, 8)
    G = res["G"]
    assert (G + G.T).applyfunc(sp.expand) == sp.zeros(8, 8)
    assert (G - Omega * G.diff(Omega)).applyfunc(sp.expand) == sp.zeros(8, 8)
    # the assembled matrices: D and K + K_c are the sums of the parts, K symmetric,
    # K_c skew (the trigonometric reduction is linear, so the sums hold after it too)
    K_tot = res["K_inertia"] + res["K_decel"] + res["K_spring"] + res["K_aero"]
    assert (res["K"] + res["K_c"] - K_tot).applyfunc(sp.expand) == sp.zeros(8, 8)
    assert (res["K"] - res["K"].T).applyfunc(sp.expand) == sp.zeros(8, 8)
    assert (res["K_c"] + res["K_c"].T).applyfunc(sp.expand) == sp.zeros(8, 8)
    assert (res["D"] - res["D_hub"] - res["D_aero"]).applyfunc(sp.expand) == sp.zeros(8, 8)


# ---------------------------------------------------------------------------
# Outputs
# ---------------------------------------------------------------------------

MATRIX_ORDER = ["M", "G", "D_hub", "D_aero", "K_inertia", "K_decel", "K_spring", "K_aero"]
MATRIX_DOC = {
    "M": "mass matrix (from the kinetic energy)",
    "G": "gyroscopic matrix (velocity terms of the kinetic energy; skew, proportional to Omega)",
    "D_hub": "hub tilt damper",
    "D_aero": "Newtonian aerodynamic rate terms (lateral velocity, pitch rate, hub and net "
              "tilt rates)",
    "K_inertia": "displacement terms of the kinetic energy (centrifugal stiffening in the "
                 "non-rotating frame: the centrifugal tension preload)",
    "K_decel": "work against the deceleration field a_d on hub and net masses (the payload cg "
               "is the axial reference; the column load -a_d m_P h is this plus the drag's "
               "share of K_aero, since F_D = a_d (m_P + m_h + Mn0))",
    "K_spring": "hub tilt spring",
    "K_aero": "Newtonian aerodynamic displacement terms (static aerodynamic load and the "
              "pressure change with attitude and net tilt)",
}
# The assembled matrices of M q'' + (D + G) q' + (K + K_c) q = B u, y = C q, as
# rotornet_ctrl.dynamics.model.matrices returns them (LinearMatrices D, K, Kc, B, C).
ASSEMBLED_ORDER = ["D", "K", "K_c"]
ASSEMBLED_DOC = {
    "D": "damping, assembled: D = D_hub + D_aero (LinearMatrices.D; not symmetric)",
    "K": "stiffness, assembled: the symmetric part (K_tot + K_tot^T)/2 of the total "
         "displacement matrix K_tot = K_inertia + K_decel + K_spring + K_aero "
         "(LinearMatrices.K; kappa = 1 is the default net_tilt='rigid', kappa = 0 net_tilt='flap')",
    "K_c": "circulatory, assembled: the skew-symmetric part (K_tot - K_tot^T)/2 of the total "
           "displacement matrix (LinearMatrices.Kc; kappa = 1 is the default net_tilt='rigid', "
           "kappa = 0 net_tilt='flap')",
}
IO_DOC = {
    "B": "actuator input matrix, real 8x2 (LinearMatrices.B): rows the coordinates ("
         + ", ".join(COORDS) + "), columns the hub moments (hub_moment_x, hub_moment_y) in "
         "N m, generalised forces on gamma_x, gamma_y; complex form b = e_Gamma "
         "(U = hub_moment_x + i hub_moment_y)",
    "C": "gyro output matrix, real 2x8 (LinearMatrices.C): rows (gyro_x, gyro_y) = the "
         "payload tilt (alpha_x, alpha_y) in rad, columns the coordinates; complex form "
         "c = e_A^T (Y = gyro_x + i gyro_y)",
}


def _complex_block(A):
    return (A[0:4, 0:4] + sp.I * A[4:8, 0:4]).applyfunc(lambda e: sp.factor_terms(sp.expand(e)))


def _tex_symbols():
    return {Omega: r"\Omega", qbar: r"\bar q", a_d: r"a_d", m_P: "m_P", I_P: "I_P",
            m_h: "m_h", I_h: "I_h", J_h: "J_h", k_h: "k_h", c_h: "c_h",
            Mn0: r"\mathcal{M}_0", Mn1: r"\mathcal{M}_1", Mn2: r"\mathcal{M}_2",
            A0: r"\mathcal{A}_0", A1: r"\mathcal{A}_1", A2: r"\mathcal{A}_2",
            A3: r"\mathcal{A}_3", KAPPA: r"\kappa"}


def render_tex(res):
    """Return the LaTeX of the complex 4x4 blocks and the equilibrium relations."""
    names = _tex_symbols()
    lines = [
        "% Generated by derivations/derive_linear_model.py -- do not edit.",
        "% The real 8x8 matrices have the block form [[P, -Q], [Q, P]] in the coordinate order",
        "% (" + ", ".join(COORDS) + "); each is given here as the complex 4x4 P + iQ acting on",
        "% (X_p, A, Gamma, H) = (x_p + i y_p, alpha_x + i alpha_y, gamma_x + i gamma_y,",
        "% eta_x + i eta_y).  Equation: M q'' + (D_hub + D_aero + G) q' + (K_inertia + K_decel",
        "% + K_spring + K_aero) q = B u.  kappa: lead-lag participation of the net tilt mode",
        "% (0: generators flap only, net_tilt='flap'; 1: (nearly) rigid tilt of the cone,",
        "% net_tilt='rigid'; both one generated function of kappa).  Assembled (after the",
        "% parts): M q'' + (D + G) q'",
        "% + (K + K_c) q = B u, y = C q, as rotornet_ctrl.dynamics.model.matrices builds them.",
    ]
    for name in MATRIX_ORDER:
        blk = _complex_block(res[name])
        lines.append(f"% {name}: {MATRIX_DOC[name]}")
        tex = sp.latex(blk, symbol_names=names, mat_delim="[", mat_str="matrix")
        lines.append(r"\[ " + _tex_name(name) + " = " + tex + r" \]")
    for name in ASSEMBLED_ORDER:
        blk = _complex_block(res[name])
        lines.append(f"% {name}: {ASSEMBLED_DOC[name]}")
        tex = sp.latex(blk, symbol_names=names, mat_delim="[", mat_str="matrix")
        lines.append(r"\[ " + _tex_name(name) + " = " + tex + r" \]")
    for name in ("B", "C"):
        lines.append(f"% {name}: {IO_DOC[name]}")
        tex = sp.latex(res[name], mat_delim="[", mat_str="matrix")
        lines.append(r"\[ " + name + " = " + tex + r" \]")
    labels = (("hinge_cf", r"\mathcal{H}_{\Omega}"), ("hinge_aero", r"\mathcal{H}_{\bar q}"),
              ("hinge_dec", r"\mathcal{H}_{a}"), ("drag", "F_D"))
    for key, label in labels:
        expr = sp.factor_terms(sp.simplify(res[key]))
        lines.append(f"% {key}")
        lines.append(r"\[ " + label + " = " + sp.latex(expr, symbol_names=names) + r" \]")
    lines.append("% Steady coned state: H_Omega + H_qbar + H_a = 0 (collective hinge moment),")
    lines.append("% a_d (m_P + m_h + Mn0) = F_D (axial force balance; F_D the drag).")
    return "\n".join(lines) + "\n"


def _tex_name(name):
    base, _, sub = name.partition("_")
    if sub:
        return rf"{base}_{{\mathrm{{{sub}}}}}"
    return base


def render_md(tex):
    """Return a Markdown page (GitHub renders $$ math) of the LaTeX output."""
    out = ["# 8-DOF linear model: the matrices", "",
           "Generated by `derivations/derive_linear_model.py` (do not edit; run "
           "`rotornet derive`). Each real 8x8 matrix has the block form "
           "[[P, -Q], [Q, P]] over the coordinates (" + ", ".join(f"`{c}`" for c in COORDS)
           + "); shown here is the complex 4x4 P + iQ acting on "
           "(X_p, A, Gamma, H) = (x_p + i y_p, alpha_x + i alpha_y, gamma_x + i gamma_y, "
           "eta_x + i eta_y). $\\kappa$ is the lead-lag participation of the net tilt mode "
           "(0: generators flap only; 1: (nearly) rigid tilt of the cone, CR-247 Section IX). "
           "First the parts by origin, then the assembled matrices of "
           "$M \\ddot q + (D + G) \\dot q + (K + K_c) q = B u$, $y = C q$ "
           "(D, K, K_c, B, C, as `rotornet_ctrl.dynamics.matrices` returns them). "
           "Symbols: `derivations/README.md`.", ""]
    for line in tex.splitlines():
        if line.startswith("% "):
            if line[2:].split(":")[0] in MATRIX_ORDER + ASSEMBLED_ORDER + ["B", "C"] \
                    or line[2:] in (
                    "hinge_cf", "hinge_aero", "hinge_dec", "drag"):
                out.append("**" + line[2:] + "**")
                out.append("")
        elif line.startswith(r"\["):
            body = line[2:-2].strip()
            out.append("$$")
            out.append(body)
            out.append("$$")
            out.append("")
    out.append("Steady coned state: the collective hinge moment "
               "$\\mathcal{H}_\\Omega + \\mathcal{H}_{\\bar q} + \\mathcal{H}_a = 0$ and the "
               "axial balance $a_d (m_P + m_h + \\mathcal{M}_0) = F_D$ ($F_D$: the drag).")
    return "\n".join(out) + "\n"


def render_py(res):
    """Return the source of ``rotornet_ctrl/dynamics/_generated.py``."""
    from sympy.printing.numpy import NumPyPrinter

    src_hash = hashlib.sha256(SCRIPT.read_bytes()).hexdigest()
    arg_names = [str(p) for p, _ in PARAMS]
    printer = NumPyPrinter({"fully_qualified_modules": True})

    def func(fname, doc, exprs, shapes):
        """Emit one function computing several matrices with a shared cse."""
        flat = []
        for A in exprs:
            flat.extend(list(A) if isinstance(A, sp.MatrixBase) else [A])
        repl, red = sp.cse(flat, symbols=sp.numbered_symbols("x"), order="canonical")
        lines = [f"def {fname}({', '.join(arg_names)}):", f'    """{doc}', "",
                 "    Arguments in the order of ``ARGUMENTS``; numpy arrays broadcast together.",
                 "    Returns arrays with the broadcast shape as leading dimensions.", '    """']
        lines.append("    _shape = numpy.broadcast_shapes(" +
                     ", ".join(f"numpy.shape({a})" for a in arg_names) + ")")
        for sym, e in repl:
            lines.append(f"    {sym} = {printer.doprint(e)}")
        k = 0
        outs = []
        for shp, nm in zip(shapes, doc_names[fname], strict=True):
            if shp == ():
                lines.append(f"    {nm} = numpy.broadcast_to({printer.doprint(red[k])}, _shape) "
                             "* 1.0")
                k += 1
            else:
                # filled with the batch axes last (each entry a contiguous write: an
                # element-by-element fill of (..., 8, 8) strides through memory and
                # was most of the cost of a large batch), returned as a (..., 8, 8) view
                lines.append(f"    {nm} = numpy.zeros({shp} + _shape)")
                for i in range(shp[0]):
                    for j in range(shp[1]):
                        e = red[k]
                        k += 1
                        if e != 0:
                            lines.append(f"    {nm}[{i}, {j}] = {printer.doprint(e)}")
                lines.append(f"    {nm} = numpy.moveaxis({nm}, (0, 1), (-2, -1))")
            outs.append(nm)
        lines.append(f"    return {', '.join(outs)}")
        return "\n".join(lines)

    mats = [res[n] for n in MATRIX_ORDER]
    doc_names = {
        "linear_matrices": MATRIX_ORDER,
        "equilibrium_terms": ["hinge_cf", "hinge_aero_per_qbar", "hinge_dec_per_a_d",
                              "drag_per_qbar"],
    }
    f1 = func("linear_matrices",
              "Return " + ", ".join(MATRIX_ORDER) + " (each (..., 8, 8)).\n\n"
              "    ``kappa`` picks the kinematics of the net tilt mode (``NET_TILT``): 0 the\n"
              "    generators flap only, 1 they also turn about the cone normal, so that the\n"
              "    cone tilts (nearly) rigidly relative to the hub (CR-247 Section IX).  The\n"
              "    arrays are views of storage with the batch axes last (``numpy.moveaxis``).",
              mats, [(8, 8)] * len(mats))
    eq_exprs = [res["hinge_cf"], sp.expand(res["hinge_aero"] / qbar),
                sp.expand(res["hinge_dec"] / a_d), sp.expand(res["drag"] / qbar)]
    for e in eq_exprs[1:]:
        assert not e.has(qbar) and not e.has(a_d)
    f2 = func("equilibrium_terms",
              "Return the collective hinge moment terms and the drag of the steady cone.\n\n"
              "    hinge_cf (N m), hinge_aero_per_qbar (N m/Pa), hinge_dec_per_a_d (N m s^2/m),\n"
              "    drag_per_qbar (m^2): the hinge balance is hinge_cf + qbar hinge_aero_per_qbar\n"
              "    + a_d hinge_dec_per_a_d = 0 and the drag is qbar drag_per_qbar.",
              eq_exprs, [()] * 4)
    header = [
        '"""GENERATED FILE -- do not edit.  The linearised 8-DOF Rotornet equations.',
        "",
        "Generated by ``derivations/derive_linear_model.py``",
        f"(sha256 of the script: {src_hash}) with SymPy {sp.__version__}.",
        "Regenerate with ``rotornet derive`` (or ``python derivations/derive_linear_model.py``",
        "from the repository root); ``rotornet derive --check`` verifies this file is current.",
        "",
        "Equation: M q'' + (D_hub + D_aero + G) q' + (K_inertia + K_decel + K_spring + K_aero) q",
        "= B u with q = COORDINATES, u = the generalised moments on (gamma_x, gamma_y).",
        "``linear_matrices``: with ``kappa = 0`` the net tilt mode flaps every generator about",
        "its hinge tangent only; with ``kappa = 1`` it adds the lead-lag turn that makes it the",
        "(nearly) rigid tilt of the cone of CR-247 Section IX (``NET_TILT`` maps the names).",
        "",
        "Argument order of every function (SI):",
        "",
    ]
    for p_, d in PARAMS:
        header.append(f"- ``{p_}``: {d}")
    header += ['"""', "", "import numpy", "",
               "__all__ = [\"ARGUMENTS\", \"COORDINATES\", \"MATRICES\", \"NET_TILT\", "
               "\"linear_matrices\", \"equilibrium_terms\"]", "",
               f"ARGUMENTS = {tuple(arg_names)!r}",
               f"COORDINATES = {tuple(COORDS)!r}",
               f"MATRICES = {tuple(MATRIX_ORDER)!r}",
               "#: kappa of each net_tilt name (the argument ``kappa``)",
               f"NET_TILT = {dict((k, float(v_)) for k, v_ in NET_TILT.items())!r}", "", ""]
    body = "\n".join(header) + f1 + "\n\n\n" + f2 + "\n"
    return body


class _Progress:
    """Progress on stderr: tqdm on a terminal, else one line per step with the time."""

    def __init__(self, total):
        import time

        self._time = time.perf_counter
        self._t0 = self._time()
        self._n = 0
        self._total = total
        self._bar = None
        if sys.stderr.isatty():
            from tqdm import tqdm

            self._bar = tqdm(total=total, desc="derive", file=sys.stderr, leave=False)

    def __call__(self, name):
        self._n += 1
        if self._bar is not None:
            self._bar.set_postfix_str(name)
            self._bar.update(1)
        else:
            print(f"derive [{self._n}/{self._total}] {name} (t = {self._time() - self._t0:.1f} s)",
                  file=sys.stderr, flush=True)

    def close(self):
        if self._bar is not None:
            self._bar.close()
        print(f"derive: done in {self._time() - self._t0:.1f} s", file=sys.stderr, flush=True)


#: stages reported by outputs(): those of derive() and the three renderings
_N_STEPS = 8


def outputs(progress=True):
    """Derive and render; return {relative path: text} of every committed text output.

    ``progress``: report each stage on stderr (a tqdm bar on a terminal).
    """
    bar = _Progress(_N_STEPS) if progress else None
    step = bar if bar is not None else (lambda name: None)
    res = derive(step)
    step("LaTeX and Markdown")
    tex = render_tex(res)
    md = render_md(tex)
    step("generated code (cse, numpy)")
    py = render_py(res)
    if bar is not None:
        bar.close()
    return {OUT_TEX: tex, OUT_MD: md, OUT_PY: py}


def compare(outs, root=ROOT):
    """Return the list of relative paths whose committed text differs from ``outs``."""
    bad = []
    for rel, text in outs.items():
        p = Path(root) / rel
        if not p.exists() or p.read_text() != text:
            bad.append(rel)
    return bad


def write(outs, root=ROOT):
    """Write every output below ``root``."""
    for rel, text in outs.items():
        p = Path(root) / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)


def main(argv=None):
    """Command-line entry: write the outputs, or with --check compare them."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true",
                    help="exit 1 if the committed outputs differ from a fresh derivation")
    args = ap.parse_args(argv)
    outs = outputs()
    if args.check:
        bad = compare(outs)
        for rel in bad:
            print(f"out of date: {rel}", file=sys.stderr)
        return 1 if bad else 0
    write(outs)
    for rel in outs:
        print(f"wrote {rel}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
