"""Symbolic derivation of the TWBR equations of motion (thesis chapter 2, DESIGN §3).

The robot is three rigid bodies (body, left wheel, right wheel) described by six generalized
coordinates ``q = (x_c, y_c, alpha, theta, gamma_L, gamma_R)``: the axle midpoint, the body pitch,
the heading and the absolute wheel angles. The Lagrangian is written in those six coordinates, and
the two rolling constraints and the no-drift constraint are projected out with the null-space
matrix ``S(q)`` of the constraint Jacobian (``q_dot = S(q) nu``, ``nu = (v, alpha_dot, theta_dot)``),
which is the Lagrange-multiplier elimination of the thesis done without solving for the multipliers:

    S^T (d/dt dL/dq_dot - dL/dq - Q) = 0.

Running this module as a script regenerates :mod:`twbr_ros.model._generated`, the only place the
numeric code takes its equations from::

    python -m twbr_ros.model.derive            # rewrite _generated.py
    python -m twbr_ros.model.derive --check    # exit 1 if _generated.py is stale

sympy is needed only here (and in the test that checks the generated file); the simulator itself
imports the generated module.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

GENERATED = Path(__file__).with_name("_generated.py")

#: Parameter symbols, in the order of :data:`twbr_ros.model.params.PARAM_ORDER`.
PARAM_NAMES = ("m", "M", "g", "L", "Ix", "Iy", "Iz", "K", "J", "d", "r", "mu")


@dataclass(frozen=True)
class Derivation:
    """The reduced model: ``mass * nu_dot = rhs`` plus helpers, all sympy expressions."""

    params: tuple[sp.Symbol, ...]
    alpha: sp.Symbol
    theta: sp.Symbol
    nu: tuple[sp.Symbol, sp.Symbol, sp.Symbol]
    nu_dot: tuple[sp.Symbol, sp.Symbol, sp.Symbol]
    inputs: tuple[sp.Symbol, sp.Symbol]
    gen_forces: tuple[sp.Symbol, sp.Symbol, sp.Symbol]
    mass: sp.Matrix
    rhs: sp.Matrix
    energy: sp.Expr
    point_height: sp.Symbol
    point_jacobian: sp.Matrix
    point_accel_world: sp.Matrix
    omega_jacobian: sp.Matrix


def _clean(expr: sp.Expr, theta: sp.Symbol) -> sp.Expr:
    """Expand and eliminate sin(theta)^2 = 1 - cos(theta)^2: the heading drops out of the reduced
    equations exactly. Deterministic and cheap, unlike trigsimp (whose factoring is randomized and
    can run for minutes)."""
    e = sp.expand(expr)
    for _ in range(3):
        e = sp.expand(e.subs(sp.sin(theta) ** 2, 1 - sp.cos(theta) ** 2))
    return e


def derive() -> Derivation:
    """Derive the reduced nonlinear equations from the six-coordinate Lagrangian."""
    t = sp.Symbol("t")
    m, M, g, L, Ix, Iy, Iz, K, J, d, r, mu = sp.symbols(" ".join(PARAM_NAMES), positive=True)
    xc, yc, al, th, gl, gr = (sp.Function(n)(t) for n in ("x_c", "y_c", "alpha", "theta", "gamma_L", "gamma_R"))
    q = sp.Matrix([xc, yc, al, th, gl, gr])
    qd = q.diff(t)

    def pos_body(h: sp.Expr) -> sp.Matrix:
        return sp.Matrix([xc + h * sp.sin(al) * sp.cos(th), yc + h * sp.sin(al) * sp.sin(th), h * sp.cos(al)])

    p_b = pos_body(L)
    p_l = sp.Matrix([xc - d / 2 * sp.sin(th), yc + d / 2 * sp.cos(th), 0])
    p_r = sp.Matrix([xc + d / 2 * sp.sin(th), yc - d / 2 * sp.cos(th), 0])
    v_b, v_l, v_r = (p.diff(t) for p in (p_b, p_l, p_r))
    # Body rates in the body frame (a gyro's reading), wheel rates in the chassis frame.
    w_b = sp.Matrix([-th.diff(t) * sp.sin(al), al.diff(t), th.diff(t) * sp.cos(al)])
    w_l = sp.Matrix([0, gl.diff(t), th.diff(t)])
    w_r = sp.Matrix([0, gr.diff(t), th.diff(t)])
    i_b = sp.diag(Ix, Iy, Iz)
    i_w = sp.diag(K, J, K)
    kinetic = (
        m * (v_b.T * v_b)[0] / 2
        + M * (v_l.T * v_l)[0] / 2
        + M * (v_r.T * v_r)[0] / 2
        + (w_b.T * i_b * w_b)[0] / 2
        + (w_l.T * i_w * w_l)[0] / 2
        + (w_r.T * i_w * w_r)[0] / 2
    )
    potential = m * g * L * sp.cos(al)
    lagr = kinetic - potential

    # Euler-Lagrange residuals in the six coordinates.
    el = sp.Matrix([sp.diff(lagr.diff(qdi), t) - lagr.diff(qi) for qi, qdi in zip(q, qd)])

    # Generalized forces: motor torques act between each wheel and the body; viscous friction mu
    # on the wheel-to-body relative speed.
    tau_l, tau_r = sp.symbols("tau_L tau_R")
    rel_l = gl.diff(t) - al.diff(t)
    rel_r = gr.diff(t) - al.diff(t)
    q_gen = sp.Matrix([0, 0, -(tau_l + tau_r) + mu * (rel_l + rel_r), 0, tau_l - mu * rel_l, tau_r - mu * rel_r])

    # Constraints: pure rolling of each wheel and no lateral drift, solved as q_dot = S(q) nu.
    v, ad, thd = sp.symbols("v alpha_dot theta_dot")
    vd, add, thdd = sp.symbols("v_dot alpha_ddot theta_ddot")
    nu = sp.Matrix([v, ad, thd])
    a_s, th_s = sp.symbols("alpha theta")
    s_mat = sp.Matrix(
        [
            [sp.cos(th), 0, 0],
            [sp.sin(th), 0, 0],
            [0, 1, 0],
            [0, 0, 1],
            [1 / r, 0, -d / (2 * r)],
            [1 / r, 0, d / (2 * r)],
        ]
    )
    qd_nu = s_mat * nu
    qdd_nu = s_mat * sp.Matrix([vd, add, thdd]) + s_mat.diff(t) * nu
    subs_dd = {qi.diff(t, 2): val for qi, val in zip(q, qdd_nu)}
    subs_d = {qi.diff(t): val for qi, val in zip(q, qd_nu)}

    def reduce(expr: sp.Expr) -> sp.Expr:
        expr = expr.subs(subs_dd).subs(subs_d)
        expr = expr.subs({th.diff(t): thd, al.diff(t): ad}).subs({al: a_s, th: th_s})
        return expr

    residual = (s_mat.T * (el - q_gen)).applyfunc(reduce)
    residual = residual.subs({sp.Function("theta")(t): th_s})
    residual = residual.applyfunc(lambda e: _clean(e, th_s))
    nu_dot = (vd, add, thdd)
    mass = residual.jacobian(sp.Matrix(nu_dot)).applyfunc(lambda e: sp.factor_terms(sp.collect(e, [sp.sin(a_s) ** 2])))
    bias = residual.subs({vd: 0, add: 0, thdd: 0})
    # Disturbance generalized forces enter the right-hand side as Q = (Qv, Q_alpha, Q_theta).
    qv, qa, qth = sp.symbols("Q_v Q_alpha Q_theta")
    rhs = (-bias + sp.Matrix([qv, qa, qth])).applyfunc(lambda e: sp.collect(sp.expand(e), [mu, tau_l, tau_r]))

    energy = _clean(reduce(kinetic + potential).subs({sp.Function("theta")(t): th_s}), th_s)

    # Jacobians of a body point at height h on the body axis (force) and of the body's angular
    # velocity in the world frame (moment), both with respect to nu: Q = Jp^T F + Jw^T tau.
    h = sp.Symbol("h")
    p_h = pos_body(h)
    v_h = p_h.diff(t).applyfunc(reduce)
    jp = v_h.jacobian(nu)
    w_world = sp.Matrix([-al.diff(t) * sp.sin(th), al.diff(t) * sp.cos(th), th.diff(t)]).applyfunc(reduce)
    jw = w_world.jacobian(nu)
    acc_h = p_h.diff(t, 2).applyfunc(lambda e: sp.expand(reduce(e)))

    return Derivation(
        params=(m, M, g, L, Ix, Iy, Iz, K, J, d, r, mu),
        alpha=a_s,
        theta=th_s,
        nu=(v, ad, thd),
        nu_dot=(vd, add, thdd),
        inputs=(tau_l, tau_r),
        gen_forces=(qv, qa, qth),
        mass=mass,
        rhs=rhs,
        energy=energy,
        point_height=h,
        point_jacobian=jp.applyfunc(lambda e: _clean(e, th_s)),
        point_accel_world=acc_h,
        omega_jacobian=jw,
    )


def linearize(expr: sp.Expr, alpha: sp.Symbol) -> sp.Expr:
    """The thesis' partial linearization (eqs. 47-51): sin(alpha) -> alpha, cos(alpha) -> 1."""
    return sp.expand(sp.expand_trig(expr)).subs({sp.sin(alpha): alpha, sp.cos(alpha): 1})


_HEADER = '''"""Equations of motion generated by ``python -m twbr_ros.model.derive``. Do not edit.

Every function takes plain floats or numpy arrays (broadcasting), so one source serves the scalar
simulator (compiled with numba when available) and the batched environment. Arguments are SI:
``p`` is the parameter tuple ``(m, M, g, L, Ix, Iy, Iz, K, J, d, r, mu)``.
"""

# fmt: off
# ruff: noqa
from numpy import sin, cos

'''


def _emit(name: str, args: str, exprs: list[sp.Expr], outs: list[str], doc: str) -> str:
    reps, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("x"), optimizations="basic")
    lines = [f"def {name}({args}):", f'    """{doc}"""', "    m, M, g, L, Ix, Iy, Iz, K, J, d, r, mu = p"]
    for sym, val in reps:
        lines.append(f"    {sym} = {sp.pycode(val, fully_qualified_modules=False).replace('math.', '')}")
    for out, val in zip(outs, reduced):
        lines.append(f"    {out} = {sp.pycode(val, fully_qualified_modules=False).replace('math.', '')}")
    lines.append(f"    return {', '.join(outs)}" + ("," if len(outs) == 1 else ""))
    return "\n".join(lines) + "\n"


def generate(der: Derivation | None = None) -> str:
    """Source text of ``_generated.py``."""
    der = der or derive()
    a = der.alpha
    mats = {}
    for variant, tf in (("nonlinear", lambda e: e), ("linearized", lambda e: linearize(e, a))):
        mass = der.mass.applyfunc(tf)
        rhs = der.rhs.applyfunc(tf)
        assert mass[0, 2] == 0 and mass[1, 2] == 0 and mass[2, 0] == 0 and mass[2, 1] == 0
        m11, m12, m22, m33 = mass[0, 0], mass[0, 1], mass[1, 1], mass[2, 2]
        det = sp.Symbol("det")
        mats[variant] = (m11, m12, m22, m33, rhs, det)
    out = [_HEADER]
    args = "alpha, v, alpha_dot, theta_dot, tau_L, tau_R, Q_v, Q_alpha, Q_theta, p"
    for variant, (m11, m12, m22, m33, rhs, _det) in mats.items():
        det = m11 * m22 - m12 * m12
        vdot = (m22 * rhs[0] - m12 * rhs[1]) / det
        addot = (m11 * rhs[1] - m12 * rhs[0]) / det
        thddot = rhs[2] / m33
        out.append(
            _emit(
                f"accel_{variant}",
                args,
                [vdot, addot, thddot],
                ["v_dot", "alpha_ddot", "theta_ddot"],
                f"Accelerations (v_dot [m/s^2], alpha_ddot, theta_ddot [rad/s^2]) of the {variant} model.",
            )
        )
        out.append(
            _emit(
                f"mass_rhs_{variant}",
                args,
                [m11, m12, m22, m33, rhs[0], rhs[1], rhs[2]],
                ["m11", "m12", "m22", "m33", "f1", "f2", "f3"],
                f"Reduced mass matrix entries and right-hand side of the {variant} model (M nu_dot = f).",
            )
        )
    out.append(
        _emit(
            "energy",
            "alpha, v, alpha_dot, theta_dot, p",
            [der.energy],
            ["e"],
            "Total mechanical energy [J] (kinetic + potential, zero potential at the axle height).",
        )
    )
    jp, jw = der.point_jacobian, der.omega_jacobian
    fx, fy, fz, mx, my, mz = sp.symbols("f_x f_y f_z m_x m_y m_z")
    qgen = jp.T * sp.Matrix([fx, fy, fz]) + jw.T * sp.Matrix([mx, my, mz])
    out.append(
        _emit(
            "wrench_to_generalized",
            "alpha, theta, h, f_x, f_y, f_z, m_x, m_y, m_z, p",
            [_clean(e, der.theta) for e in qgen],
            ["Q_v", "Q_alpha", "Q_theta"],
            "Generalized forces of a world-frame force at the body point at height h [m] on the body "
            "axis plus a world-frame moment, through the Jacobians of that point and of the body's "
            "angular velocity.",
        )
    )
    acc = der.point_accel_world
    out.append(
        _emit(
            "point_accel_world",
            "alpha, theta, v, alpha_dot, theta_dot, v_dot, alpha_ddot, theta_ddot, h, p",
            list(acc),
            ["a_x", "a_y", "a_z"],
            "World-frame acceleration [m/s^2] of the body point at height h on the body axis.",
        )
    )
    text = "\n\n".join(out)
    return text.replace("x_c", "xc")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if _generated.py differs")
    parser.add_argument("--print", action="store_true", help="print the reduced equations")
    ns = parser.parse_args(argv)
    der = derive()
    if ns.print:
        sp.pprint(der.mass)
        sp.pprint(der.rhs)
        return 0
    text = generate(der)
    if ns.check:
        if not GENERATED.exists() or GENERATED.read_text() != text:
            print(f"{GENERATED} is stale: run python -m twbr_ros.model.derive", file=sys.stderr)
            return 1
        return 0
    GENERATED.write_text(text)
    print(f"wrote {GENERATED}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
