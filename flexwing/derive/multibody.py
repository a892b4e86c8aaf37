r"""The fully coupled articulated wing, derived with ``sympy.physics.mechanics`` (Kane's method).

flexwing's extension beyond the paper: in the paper's articulated models the whole
wing translates and tumbles as one rigid plate and the panes' inertia never acts back on it.
Here the wing is a multibody system and every inertial coupling is kept.

Bodies (back view; the motion is planar by the mirror symmetry about the wing's midspan)::

    flexible tips: reference body B = the rigid middle (mass m_0, J_0 = int xi^2 dm),
                   two tip panes hinged at y = +-y_0 = +-L_r/2
    flexible base: reference body B = the hinge line at midspan (massless, m_0 = J_0 = 0),
                   two half-wing panes hinged at y_0 = 0, each a composite pane: one sheet over
                   0 < s < L_f/2, the thick rigid end over L_f/2 < s < L/2

A pane enters through its mass :math:`m_p = \int dm`, first moment :math:`S = \int s dm`, second
moment :math:`I_x = \int s^2 dm` about its hinge and chordwise moment :math:`J_p = \int \xi^2 dm`;
as a rigid body it is exactly those four numbers (mass, mass centre :math:`s_c = S/m_p`, central
inertia) whatever its layout along s. :func:`pane_moments` integrates them over the real layout
(``panes._pane_layout``).

Frames and coordinates (as :mod:`flexwing.derive.panes` and :mod:`flexwing.models.aero`). Lab N: x
along
``N.x``, z up along ``N.z``. B is N rotated by :math:`-\theta` about ``N.y``, so :math:`\hat x` =
``B.x`` = :math:`(\cos \theta, \sin \theta)` and :math:`\hat z` = ``B.z`` =
:math:`(-\sin \theta, \cos \theta)` in (x, z); :math:`\theta` is counter-clockwise and B's angular
velocity is :math:`-\dot\theta` ``N.y``. The right pane R is B rotated by :math:`+\gamma` about
``B.x`` (its points :math:`O + \xi \hat x + (y_0 + s \cos \gamma) \hat y + s \sin \gamma \hat z`),
the left pane L by :math:`-\gamma` (the mirror image). Generalized coordinates
:math:`q = (x, z, \theta, \gamma)`, x and z of the reference point O (the middle of the wing's root
line); generalized speeds :math:`u = (v_x, v_z, \dot\theta, \dot\gamma)` with v the lab velocity of
O.

Loads. Gravity -m g ``N.z`` on each body at its mass centre. The hinge spring and damper,
:math:`(-K \gamma - k_s \dot\gamma)`, act on each pane about its hinge axis and back on B.
Aerodynamic loads are symbols here, so that Kane's generalized forces come out linear in them with
the partial velocities as coefficients (evaluated at the quadrature nodes by the generated code):

* a blade-element force :math:`f_x \hat x + f_n \hat n` per unit span at distance s on each pane
  (:math:`\hat n` = ``R.z`` on the right, ``L.z`` on the left: mirror images), and a lift-torque
  couple :math:`\tau_e (-\hat y)` per unit span on the pane, counter-clockwise like :math:`\theta`
  (as today's model);
* the middle pane's resultant :math:`F_{mx} \hat x + F_{mz} \hat z` at O and its couple
  :math:`\tau_m (-\hat y)`;
* the rotational lift :math:`(F_{Rx}, F_{Rz})` in the lab at O and the dissipative couple
  :math:`\tau_D (-\hat y)` on B.

Equations: M(q) u' = F(q, u) + sum over loads of (partial velocities . load), the rows of
M u' = F being, in order, x, z, :math:`\theta`, :math:`\gamma`. ``derive()`` returns them;
:func:`generate_source` prints them (common subexpressions eliminated) as plain Python that numba
compiles (:mod:`flexwing.models.coupled`); the printed module is committed and a test regenerates
it.
"""

from __future__ import annotations

import functools
from pathlib import Path

import sympy as sp
from sympy.physics import mechanics as me
from sympy.printing.pycode import pycode

from flexwing.base.notation import latex
from flexwing.derive import panes

# ------------------------------------------------------------------------------- symbols
#: Mass parameters: reference body, one pane (see module docstring).
m_0, J_0, m_p, S, I_x, J_p = sp.symbols("m_0 J_0 m_p S I_x J_p", nonnegative=True)
y_0, g, K, k_s = sp.symbols("y_0 g K k_s", nonnegative=True)
s = sp.Symbol("s", nonnegative=True)
#: Symbolic loads (module docstring).
f_x, f_n, tau_e, F_mx, F_mz, tau_m, F_Rx, F_Rz, tau_D = sp.symbols(
    "f_x f_n tau_e F_mx F_mz tau_m F_Rx F_Rz tau_D", real=True)
LOADS = (f_x, f_n, tau_e, F_mx, F_mz, tau_m, F_Rx, F_Rz, tau_D)
ELEMENT_LOADS = (f_x, f_n, tau_e)
BODY_LOADS = (F_mx, F_mz, tau_m, F_Rx, F_Rz, tau_D)
MASS_PARAMETERS = (m_0, J_0, m_p, S, I_x, J_p)
PARAMETERS = MASS_PARAMETERS + (y_0, g, K, k_s)

#: Plain symbols for the state in printed expressions (the names of the generated code).
x_s, z_s, theta, gamma, v_x, v_z, thetadot, gammadot = sp.symbols(
    "x z theta gamma v_x v_z thetadot gammadot", real=True)
STATE_SYMBOLS = (x_s, z_s, v_x, v_z, theta, thetadot, gamma, gammadot)


@functools.cache
def derive() -> dict:
    r"""Kane's equations of the coupled wing (see the module docstring).

    Returns a dict with the mass matrix ``M`` (4x4), the load-free forcing ``F`` (4x1, gravity,
    hinge spring and damper, Coriolis and centrifugal terms), the generalized-force coefficient
    of every symbolic load (``Q[load]``, 4x1), the relative wind :math:`(u_x, u_n)` of a right-pane
    element, the kinetic and potential energies, the centre of mass (x, z) and the angular
    momentum about it (counter-clockwise), all in the plain state symbols.
    """
    q = me.dynamicsymbols("x z theta gamma")
    u = me.dynamicsymbols("v_x v_z thetadot gammadot")
    xq, zq, th, ga = q
    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", [-th, N.y])
    B.set_ang_vel(N, -u[2] * N.y)
    R = B.orientnew("R", "Axis", [ga, B.x])
    R.set_ang_vel(B, u[3] * B.x)
    Lf = B.orientnew("Lf", "Axis", [-ga, B.x])
    Lf.set_ang_vel(B, -u[3] * B.x)
    O = me.Point("O")
    O.set_vel(N, u[0] * N.x + u[1] * N.z)
    hinge_R, hinge_L = O.locatenew("H_R", y_0 * B.y), O.locatenew("H_L", -y_0 * B.y)
    for h in (hinge_R, hinge_L):
        h.v2pt_theory(O, N, B)
    s_c = S / m_p
    G_R = hinge_R.locatenew("G_R", s_c * R.y)
    G_L = hinge_L.locatenew("G_L", -s_c * Lf.y)
    G_R.v2pt_theory(hinge_R, N, R)
    G_L.v2pt_theory(hinge_L, N, Lf)
    I_xc = I_x - S**2 / m_p  # about the pane's mass centre, along the hinge
    pane_R = me.RigidBody("pane_R", G_R, R, m_p, (me.inertia(R, I_xc, J_p, I_xc + J_p), G_R))
    pane_L = me.RigidBody("pane_L", G_L, Lf, m_p, (me.inertia(Lf, I_xc, J_p, I_xc + J_p), G_L))
    O_body = O.locatenew("O_mid", 0)
    O_body.set_vel(N, O.vel(N))
    middle = me.RigidBody("middle", O_body, B, m_0, (me.inertia(B, 0, J_0, J_0), O_body))
    bodies = [middle, pane_R, pane_L]
    # blade elements at distance s on each pane (chord line, xi = 0)
    E_R = hinge_R.locatenew("E_R", s * R.y)
    E_L = hinge_L.locatenew("E_L", -s * Lf.y)
    E_R.v2pt_theory(hinge_R, N, R)
    E_L.v2pt_theory(hinge_L, N, Lf)
    hinge_torque = -K * ga - k_s * u[3]
    ccw = -N.y  # counter-clockwise couple axis (theta's sense)
    loads = [
        (O_body, -m_0 * g * N.z), (G_R, -m_p * g * N.z), (G_L, -m_p * g * N.z),
        (R, hinge_torque * B.x), (B, -hinge_torque * B.x),
        (Lf, -hinge_torque * B.x), (B, hinge_torque * B.x),
        (E_R, f_x * B.x + f_n * R.z), (E_L, f_x * B.x + f_n * Lf.z),
        (R, tau_e * ccw), (Lf, tau_e * ccw),
        (O_body, F_mx * B.x + F_mz * B.z), (B, tau_m * ccw),
        (O_body, F_Rx * N.x + F_Rz * N.z), (B, tau_D * ccw),
    ]
    kd = [qi.diff(me.dynamicsymbols._t) - ui for qi, ui in zip(q, u, strict=True)]
    kane = me.KanesMethod(N, q_ind=list(q), u_ind=list(u), kd_eqs=kd)
    kane.kanes_equations(bodies, loads)
    plain = dict(zip(list(q) + list(u), [x_s, z_s, theta, gamma, v_x, v_z, thetadot, gammadot],
                     strict=True))

    def to_plain(e):
        return me.msubs(e, plain)

    M = kane.mass_matrix.applyfunc(lambda e: sp.trigsimp(sp.expand(to_plain(e))))
    forcing = kane.forcing.applyfunc(lambda e: sp.expand(to_plain(e)))
    Q = {ld: forcing.applyfunc(lambda e, ld=ld: sp.trigsimp(e.diff(ld))) for ld in LOADS}
    F = forcing.subs({ld: 0 for ld in LOADS}).applyfunc(lambda e: sp.trigsimp(e))
    # relative wind of a right-pane element, along x_hat and the pane normal R.z
    vE = E_R.vel(N)
    u_x = sp.trigsimp(to_plain(vE.dot(B.x)))
    u_n = sp.trigsimp(to_plain(vE.dot(R.z)))
    vEL = E_L.vel(N)
    mirror = (sp.trigsimp(to_plain(vEL.dot(B.x)) - u_x), sp.trigsimp(to_plain(vEL.dot(Lf.z)) - u_n))
    T_kin = sp.trigsimp(sp.expand(to_plain(sum(b.kinetic_energy(N) for b in bodies))))
    height = {b: to_plain(b.masscenter.pos_from(O).dot(N.z)) + z_s for b in bodies}
    V = sp.trigsimp(sp.expand(sum(b.mass * g * height[b] for b in bodies) + K * gamma**2))
    m_tot = m_0 + 2 * m_p
    G = O.locatenew("G", sum((b.mass * b.masscenter.pos_from(O) for b in bodies), 0 * N.x)
                    / m_tot)
    G.set_vel(N, O.vel(N) + G.pos_from(O).dt(N))
    H_G = sum((b.angular_momentum(G, N) for b in bodies), 0 * N.x).dot(ccw)
    com = (x_s + to_plain(G.pos_from(O).dot(N.x)), z_s + to_plain(G.pos_from(O).dot(N.z)))
    return {"M": M, "F": F, "Q": Q, "u_x": u_x, "u_n": u_n, "mirror_wind": mirror,
            "T": T_kin, "V": V, "H_G": sp.trigsimp(sp.expand(to_plain(H_G))),
            "com": tuple(sp.trigsimp(c) for c in com), "m": m_tot, "kane": kane}


# ---------------------------------------------------------------------- pane mass moments
def pane_moments(family: str) -> dict:
    r""":math:`m_p`, S, :math:`I_x`, :math:`J_p` of one moving pane of ``family``, integrated over
    its layout (in the symbols of :mod:`flexwing.derive.panes`: :math:`\sigma` the areal density of
    one sheet, W, L, :math:`L_f`, :math:`\lambda`,
    n), and the reference body's :math:`m_0`, :math:`J_0` and hinge offset :math:`y_0`."""
    lay = panes._pane_layout(family)
    W = panes.W
    mom = [sp.factor(sum(sig * W * sp.integrate(s**k, (s, a, b)) for a, b, sig in lay))
           for k in (0, 1, 2)]
    out = {m_p: mom[0], S: mom[1], I_x: mom[2], J_p: sp.factor(mom[0] * W**2 / 12)}
    if family == "flexible_tips":
        sigma_r = panes.sigma * (1 + panes.n / panes.lam)
        L_r = panes.L - panes.L_f
        out[m_0] = sigma_r * W * L_r
        out[J_0] = sigma_r * L_r * W**3 / 12
        out[y_0] = L_r / 2
    else:
        out[m_0] = out[J_0] = out[y_0] = sp.Integer(0)
    return out


# --------------------------------------------------------------- the hinge row, reduced
def hinge_row_prescribed() -> dict:
    r"""The :math:`\gamma` row of M u' = F + Q, divided by the two panes, with the body's motion
    prescribed: rearranged as :math:`I_x \ddot\gamma` = (everything else), with
    :math:`a = (a_x, a_z)` the lab acceleration of O and :math:`\ddot\theta` given. Returns the
    right-hand side and the derived hinge equation of :mod:`flexwing.derive.panes` in the same
    symbols (their difference is zero)."""
    d = derive()
    a_x, a_z, thdd, gadd, M_aero = sp.symbols("a_x a_z thetaddot gammaddot M_aero", real=True)
    acc = sp.Matrix([a_x, a_z, thdd, gadd])
    row = (d["M"][3, :] * acc)[0] - d["F"][3]
    # the element forces enter the gamma row through s f_n per pane (the aerodynamic moment)
    aero_coef = d["Q"][f_n][3]
    rhs = sp.expand(-(row - d["M"][3, 3] * gadd) / 2 + aero_coef / 2 / s * M_aero)
    pieces = panes.derive_hinge_equation("flexible_tips")  # the structure is family-free
    sub = {panes.th: theta, panes.ga: gamma, panes.thd: thetadot, panes.ax: a_x, panes.az: a_z,
           panes.g: g}
    S_sym = sp.Symbol("S_pane")
    today = (M_aero + (pieces["M_inertia"] / pieces["S"] * S_sym).subs(sub)
             + (pieces["M_centrif"] / pieces["I_x"] * sp.Symbol("I_pane")).subs(sub)
             - K * gamma - k_s * gammadot)
    today = today.subs({S_sym: S, sp.Symbol("I_pane"): I_x})
    return {"coupled": rhs, "today": sp.expand(today), "lhs": d["M"][3, 3] / 2 * gadd,
            "thetaddot_coefficient": d["M"][3, 2]}


# ----------------------------------------------------------------------- code generation
GENERATED_HEADER = '''"""GENERATED by flexwing.derive.multibody.generate_source() from the
sympy.physics.mechanics derivation of the coupled articulated wing. Do not edit: run
``python -m flexwing.derive.multibody`` (tests/test_coupled.py checks that this file equals a fresh
derivation).

Plain Python (math only) so that numba compiles it; see flexwing.models.coupled.
"""

import math
'''


def _emit(name: str, args, exprs, doc: str) -> str:
    reps, reduced = sp.cse(list(exprs), symbols=sp.numbered_symbols("c"), optimizations=None)
    lines = [f"def {name}({', '.join(str(a) for a in args)}):", f'    """{doc}"""']
    for sym, e in reps:
        lines.append(f"    {sym} = {pycode(e, fully_qualified_modules=True)}")
    out = ", ".join(pycode(e, fully_qualified_modules=True) for e in reduced)
    lines.append(f"    return ({out},)")
    return "\n".join(lines) + "\n"


@functools.cache
def generate_source() -> str:
    """The generated module's text (deterministic)."""
    d = derive()
    M, F, Q = d["M"], d["F"], d["Q"]
    upper = [M[i, j] for i in range(4) for j in range(i, 4)]
    parts = [GENERATED_HEADER]
    parts.append(_emit(
        "mass_matrix", (theta, gamma) + MASS_PARAMETERS, upper,
        "Upper triangle of M, row by row (M00, M01, M02, M03, M11, ..., M33)."))
    parts.append(_emit(
        "forcing", (theta, gamma, v_x, v_z, thetadot, gammadot) + PARAMETERS, list(F),
        "Load-free forcing F: gravity, hinge spring and damper, Coriolis and centrifugal."))
    el = [d["u_x"], d["u_n"]] + [Q[ld][i] for ld in ELEMENT_LOADS for i in range(4)]
    parts.append(_emit(
        "element", (s, theta, gamma, v_x, v_z, thetadot, gammadot, y_0), el,
        "Relative wind (u_x, u_n) of a right-pane element at s and the generalized-force "
        "coefficients of f_x, f_n, tau_e (4 each, both panes)."))
    bl = [Q[ld][i] for ld in BODY_LOADS for i in range(4)]
    parts.append(_emit(
        "body_loads", (theta, gamma), bl,
        "Generalized-force coefficients of F_mx, F_mz, tau_m, F_Rx, F_Rz, tau_D (4 each)."))
    return "\n\n".join(parts)


#: The generated module the coupled model imports (flexwing/models/_coupled_generated.py).
GENERATED_PATH = Path(__file__).resolve().parents[1] / "models" / "_coupled_generated.py"


def write_generated() -> str:
    """Write :func:`generate_source` into :data:`GENERATED_PATH`."""
    GENERATED_PATH.write_text(generate_source())
    return str(GENERATED_PATH)


if __name__ == "__main__":
    print(write_generated())


# ------------------------------------------------------------------ equations for the book
def _display(e):
    r"""An expression in the book's symbols: :math:`m = m_0 + 2 m_p`, :math:`I_0 = J_0 + 2 J_p`."""
    m, I_0 = sp.symbols("m I_0", positive=True)
    e = sp.sympify(e).subs({m_0: m - 2 * m_p, J_0: I_0 - 2 * J_p})
    return sp.simplify(sp.expand(e))


def _split_latex(lhs, rhs, per_line: int = 3) -> str:
    """``lhs = rhs`` as an aligned block, the terms of ``rhs`` ``per_line`` to a line."""

    opts = {"fold_func_brackets": True}
    terms = list(sp.Add.make_args(rhs))
    lines = []
    for k in range(0, len(terms), per_line):
        chunk = latex(sp.Add(*terms[k:k + per_line], evaluate=False), **opts)
        if k and not chunk.startswith("-"):
            chunk = "+ " + chunk
        lines.append(chunk)
    body = r" \\ &\quad ".join(lines)
    return (r"\begin{aligned} " + latex(lhs, **opts) + " &= " + body
            + r" \end{aligned}")


def equations_latex() -> dict:
    """The coupled equations as LaTeX, printed from the derivation's sympy objects with the
    book's notation (``flexwing.base.notation``): keys "system", "mass_matrix", "forcing",
    "element_loads", "hinge_row", "theta_row", "angular_momentum"."""

    opts = {"fold_func_brackets": True}
    d = derive()
    a_x, a_z, thdd, gadd = sp.symbols("a_x a_z thetaddot gammaddot", real=True)
    M_aero, T_aero = sp.symbols("M_aero T", real=True)
    acc = sp.Matrix([a_x, a_z, thdd, gadd])
    M = d["M"].applyfunc(_display)
    F = d["F"].applyfunc(_display)
    q = {ld: d["Q"][ld].applyfunc(sp.simplify) for ld in ELEMENT_LOADS}
    out = {
        "system": (r"\mathbf{M}(\theta, \gamma)\," + latex(acc) + r" = \mathbf{F}(\theta, "
                   r"\gamma, \dot\theta, \dot\gamma) + \mathbf{Q}_\text{aero}"),
        "mass_matrix": r"\mathbf{M} = " + latex(M, **opts),
        "forcing": r"\mathbf{F} = " + latex(F, **opts),
        "element_loads": (r"\mathbf{Q}_\text{aero} = \int_0^{\ell} \left[ f_x\, "
                          + latex(q[f_x], **opts) + r" + f_n\, " + latex(q[f_n], **opts)
                          + r" + \tau_e\, " + latex(q[tau_e], **opts)
                          + r"\right] ds + \mathbf{Q}_\text{body}"),
    }
    # the hinge row per pane, body motion left free (prescribe it and it is today's equation)
    out["hinge_row"] = _split_latex(_display(((M[3, :] * acc)[0]) / 2),
                                    _display(F[3] / 2) + M_aero)
    lhs_t = sp.Add(sp.Mul(M[2, 2], thdd, evaluate=False),
                   sp.factor(M[2, 0] * a_x + M[2, 1] * a_z), evaluate=False)
    out["theta_row"] = _split_latex(lhs_t, sp.expand(_display(F[2])) + T_aero, 2)
    H = sp.Symbol("H_G")
    m, I_0 = sp.symbols("m I_0", positive=True)
    inertia_G = sp.collect(sp.expand(_display(d["H_G"]) / thetadot), sp.sin(gamma) ** 2)
    out["angular_momentum"] = (latex(H) + r" = \left[" + latex(inertia_G, **opts)
                               + r"\right]\dot\theta")
    return out
