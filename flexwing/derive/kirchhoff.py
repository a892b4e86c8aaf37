r"""Added mass of a flat plate and the Kirchhoff equations of a plate in air, derived with sympy.

This is the derivation behind :mod:`flexwing.models.added_mass` (flexwing's extension beyond the
paper). Nothing here types a result in: each step starts from a physical statement.

1. **Fluid kinetic energy of a plate** (potential flow, per unit span, strip theory). A plate of
   chord W = 2a on :math:`-a < \xi <` a moving normal to itself at speed w, or turning about its
   mid-chord at rate :math:`\dot\theta`, carries on its two faces the classical thin-plate
   potentials::

       translation:  phi_+- = +- w sqrt(a^2 - xi^2)
       rotation:     phi_+- = +- (thetadot / 2) xi sqrt(a^2 - xi^2)

   (they satisfy the normal-velocity condition w, :math:`\dot\theta \xi` on the plate and decay at
   infinity). The fluid's kinetic energy ``T_f = (rho/2) * integral of (phi_+ - phi_-) v_n``
   over the plate gives, per unit span, the normal added mass ``m_n = rho pi a^2`` and the
   rotary added inertia ``I_a = rho pi a^4 / 8`` (:func:`derive_added_masses`). Edgewise
   motion of a zero-thickness plate moves no fluid; for a plate of thickness h flexwing uses the
   ellipse of semi-axes (a, h/2): ``m_t = rho pi (h/2)^2`` and
   ``I_a = rho pi (a^2 - b^2)^2 / 8`` (negligible corrections here: b/a < 0.01).
2. **Lagrangian in the lab frame.** With :math:`q = (x, z, \theta)` and the body-frame velocity
   components :math:`u = v \cdot \hat x` (along the chord) and :math:`w = v \cdot \hat z` (normal)::

       T = (m + m_t) u^2 / 2 + (m + m_n) w^2 / 2 + (I + I_a) thetadot^2 / 2,   V = m g z

   The Euler-Lagrange equations with the generalised aerodynamic forces :math:`(F_x, F_z, M)` are
   solved for the accelerations (:func:`derive_equations`); rewritten in the body frame they are
   Kirchhoff's equations::

       (m + m_t) du/dt - (m + m_n) thetadot w = F_u - m g sin(theta)
       (m + m_n) dw/dt + (m + m_t) thetadot u = F_w - m g cos(theta)
       (I + I_a) thetaddot = (m_t - m_n) u w + M

   The last term is the Munk moment: it turns the plate broadside to its motion. With
   :math:`m_t = m_n = I_a = 0` the equations are the paper's balance laws.

Sign conventions are those of :mod:`flexwing.models.aero`: z up, :math:`\theta` the pitch of the
chord from :math:`e_x` (counter-clockwise), :math:`\hat x = (\cos \theta, \sin \theta)`,
:math:`\hat z = (-\sin \theta, \cos \theta)`.
"""

from __future__ import annotations

import functools

import sympy as sp

from flexwing.base.cache import persistent

# --- symbols ------------------------------------------------------------------------------
t = sp.Symbol("t", real=True)
rho, a, b, xi = sp.symbols("rho a b xi", positive=True)
m, I, g = sp.symbols("m I g", positive=True)
m_t, m_n, I_a = sp.symbols("m_t m_n I_a", nonnegative=True)
u, w, omega, theta = sp.symbols("u w thetadot theta", real=True)
F_u, F_w, M = sp.symbols("F_u F_w M", real=True)
x_f, z_f, th_f = (sp.Function(n)(t) for n in ("x", "z", "theta"))


@functools.cache
def derive_added_masses() -> dict:
    r""":math:`m_n` and :math:`I_a` per unit span from the fluid kinetic energy of the thin-plate
    potentials."""
    w_n = sp.Symbol("w", positive=True)
    om = sp.Symbol("thetadot", positive=True)
    phi = sp.Symbol("varphi", real=True)
    root = sp.sqrt(a**2 - xi**2)
    jump_translation = 2 * w_n * root  # phi_+ - phi_-
    jump_rotation = 2 * (om / 2) * xi * root
    # T_f = (rho/2) integral (phi_+ - phi_-) v_n dxi, v_n = w (translation), thetadot xi
    # (rotation); integrated with xi = a sin(varphi), where sqrt(a^2 - xi^2) = a cos(varphi)
    to_phi = {xi: a * sp.sin(phi)}

    def over_plate(f):
        f = f.subs(root, a * sp.cos(phi)).subs(to_phi) * a * sp.cos(phi)
        return sp.integrate(sp.expand(f), (phi, -sp.pi / 2, sp.pi / 2))

    T_translation = sp.simplify(rho / 2 * over_plate(jump_translation * w_n))
    T_rotation = sp.simplify(rho / 2 * over_plate(jump_rotation * om * xi))
    m_normal = sp.simplify(2 * T_translation / w_n**2)
    I_rotary = sp.simplify(2 * T_rotation / om**2)
    return {
        "T_translation": sp.Eq(sp.Symbol("T_f"), T_translation),
        "T_rotation": sp.Eq(sp.Symbol("T_f"), T_rotation),
        "m_n": m_normal,  # rho pi a^2
        "I_a": I_rotary,  # rho pi a^4 / 8
        # ellipse of semi-axes (a, b): the tangential mass and the rotary inertia with thickness
        "m_t_ellipse": rho * sp.pi * b**2,
        "I_a_ellipse": rho * sp.pi * (a**2 - b**2) ** 2 / 8,
    }


def body_velocity():
    """(u, w) in terms of the lab-frame coordinates' time derivatives."""
    xd, zd = sp.diff(x_f, t), sp.diff(z_f, t)
    c, s = sp.cos(th_f), sp.sin(th_f)
    return xd * c + zd * s, -xd * s + zd * c


@functools.cache
@persistent  # about a second of sympy, read by the chapter, the registry and the tests
def derive_equations() -> dict:
    r"""Euler-Lagrange equations of plate + fluid, solved for the accelerations.

    Returns the Lagrangian, the body-frame components (``a_u``, ``a_w``) of the acceleration of
    the centre of mass, the lab-frame accelerations (``xdd``, ``zdd``), ``thdd``, all functions
    of :math:`(u, w, \dot\theta, \theta, F_u, F_w, M)`, and Kirchhoff's body-frame form."""
    uu, ww = body_velocity()
    thd = sp.diff(th_f, t)
    T = ((m + m_t) * uu**2 + (m + m_n) * ww**2 + (I + I_a) * thd**2) / 2
    V = m * g * z_f
    Lag = T - V
    c, s = sp.cos(theta), sp.sin(theta)
    A_u, A_w, TH = sp.symbols("a_u a_w thetaddot", real=True)
    # derivatives -> symbols: first derivatives through (u, w), second through (a_u, a_w)
    second = {sp.diff(x_f, t, 2): A_u * c - A_w * s, sp.diff(z_f, t, 2): A_u * s + A_w * c,
              sp.diff(th_f, t, 2): TH}
    first = {sp.diff(x_f, t): u * c - w * s, sp.diff(z_f, t): u * s + w * c, thd: omega}
    Q = {x_f: F_u * c - F_w * s, z_f: F_u * s + F_w * c, th_f: M}  # lab components of F
    el = {}
    for q in (x_f, z_f, th_f):
        qd = sp.diff(q, t)
        e = sp.diff(sp.diff(Lag, qd), t) - sp.diff(Lag, q) - Q[q]
        el[q] = e.subs(second).subs(first).subs(th_f, theta)
    # project the translational equations on x_hat and z_hat (body frame)

    def pythagoras(e):  # sin^2 + cos^2 = 1, applied to a polynomial in sin and cos
        return sp.expand(sp.expand(e).subs(s**2, 1 - c**2))

    eq_u = pythagoras(el[x_f] * c + el[z_f] * s)
    eq_w = pythagoras(-el[x_f] * s + el[z_f] * c)
    eq_th = pythagoras(el[th_f])
    sol = sp.solve([eq_u, eq_w, eq_th], [A_u, A_w, TH], dict=True)[0]
    a_u, a_w, thdd = (sp.factor_terms(pythagoras(sol[k])) for k in (A_u, A_w, TH))
    du, dw = sp.expand(a_u + omega * w), sp.expand(a_w - omega * u)  # rotating-frame kinematics

    def tidy(e):
        return sp.collect(sp.expand(sp.cancel(e)), [omega * w, omega * u, u * w, g])

    kirchhoff = [
        sp.Eq((m + m_t) * sp.Symbol(r"\dot{u}"), tidy((m + m_t) * du)),
        sp.Eq((m + m_n) * sp.Symbol(r"\dot{w}"), tidy((m + m_n) * dw)),
        sp.Eq((I + I_a) * sp.Symbol(r"\ddot{\theta}"), tidy((I + I_a) * thdd)),
    ]
    return {"lagrangian": sp.Eq(sp.Symbol("L"), Lag), "kinetic_energy": T,
            "a_u": a_u, "a_w": a_w, "thdd": thdd,
            "xdd": a_u * c - a_w * s, "zdd": a_u * s + a_w * c, "kirchhoff": kirchhoff}


@functools.cache
def lab_accelerations():
    r"""A numerical function :math:`(u, w, \dot\theta, \theta, F_u, F_w, M, m, I, m_t, m_n, I_a, g)`
    -> (xdd, zdd, thdd) lambdified from :func:`derive_equations` (for the tests); :math:`F_u`,
    :math:`F_w` are the aerodynamic force's body-frame components."""
    d = derive_equations()
    args = (u, w, omega, theta, F_u, F_w, M, m, I, m_t, m_n, I_a, g)
    return sp.lambdify(args, (d["xdd"], d["zdd"], d["thdd"]), "math")


def latex_kirchhoff() -> str:
    """The three Kirchhoff equations as one aligned LaTeX block (for the book): each side
    from the sympy equations, the right-hand side grouped by the velocity products."""
    rows = []
    for eq in derive_equations()["kirchhoff"]:
        coef, rate = eq.lhs.as_independent(*[a for a in eq.lhs.free_symbols
                                             if a.name.startswith("\\")])
        grouped = sp.collect(sp.expand(eq.rhs), [omega * w, omega * u, u * w])
        rhs = sp.Add(*[sp.factor(t) for t in sp.Add.make_args(grouped)], evaluate=False)
        rows.append(r"\left(" + sp.latex(coef) + r"\right)" + sp.latex(rate) + " &= "
                    + sp.latex(rhs, order="none"))
    return r"\begin{aligned}" + r"\\ ".join(rows) + r"\end{aligned}"


def latex_added_masses() -> str:
    d = derive_added_masses()
    return (r"m_n = " + sp.latex(d["m_n"]) + r",\qquad I_a = " + sp.latex(d["I_a"])
            + r",\qquad m_t = " + sp.latex(d["m_t_ellipse"]) + r"\ (b = h/2)")
