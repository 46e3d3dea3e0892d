#!/usr/bin/env python3
"""Sources of the A10 manufactured solution (verification.md A10) for the full
coupled 2D active polar fluid, derived with sympy directly from physics.md §1
(not from the model's code), and written as muparser expressions into
a10_space_solution.prm (the file the a10_space_level*.prm scenes include).

Exact fields on the periodic unit square (steady):
    p = (cos theta, sin theta),  theta = THETA below
    v = curl psi = (d_y psi, -d_x psi),  psi = PSI below
    Pi = PRESSURE below,  dmu = DMU below
Equations (physics.md §1, all terms, d = 2):
    f = Ks/2 |grad p|^2 + (Kb - Ks)/2 (d_x p_y - d_y p_x)^2,  h_F = -df/dp + d_b (df/d(d_b p_a))
    h = h_par p + (I - pp) h_F,  h_par = gamma (nu p.u.p - lambda dmu)
    sigma = 2 eta u - zeta dmu q + nu/2 (p h + h p - (p.h) I) + (p h - h p)/2 - (df/d(d_b p_g)) d_a p_g
    f_ext_a = -d_b sigma_ab + d_a Pi                               (force balance)
    s = d_t p + (v.grad) p + w.p - h/gamma + nu u.p - lambda dmu p  (polarity source, tangent to p)
The model constants stay symbolic (eta, gamma, nu, zeta, lambda, Ks, Kb are
muparser constants of the scene), so the scene's physics may change without
regenerating. Run: /usr/bin/python3 a10_manufactured_sources.py (needs sympy;
the tests only read the generated .prm). It checks the printed expressions
against sympy's direct evaluation and that s is tangent to p.
"""
import os
import re

import sympy as sp
from sympy.simplify.fu import TR8

x, y = sp.symbols("x y", real=True)
eta, gamma, nu, zeta, lam, Ks, Kb = sp.symbols("eta gamma nu zeta lambda Ks Kb", real=True)
X = (x, y)
tau = 2 * sp.pi

# (sums and products of single modes keep the printed derivatives short)
THETA = sp.Rational(3, 10) + sp.Rational(1, 2) * sp.sin(tau * x) + sp.Rational(2, 5) * sp.cos(tau * y)
PSI = sp.Rational(3, 10) * sp.sin(tau * x) * sp.sin(tau * y) / tau
PRESSURE = sp.Rational(1, 5) * sp.sin(tau * x) * sp.cos(tau * y)
DMU = 1 + sp.Rational(1, 2) * sp.sin(tau * x)

# Generic functions, so that the formulas stay short; replaced by the explicit
# derivatives of THETA, PSI, PRESSURE, DMU when printed.
th, ps, pr, dm = (sp.Function(n)(x, y) for n in ("theta", "psi", "Pi", "dmu"))
p = sp.Matrix([sp.cos(th), sp.sin(th)])
v = sp.Matrix([sp.diff(ps, y), -sp.diff(ps, x)])
grad_v = sp.Matrix(2, 2, lambda a, b: sp.diff(v[b], X[a]))  # grad_v[a, b] = d_a v_b
u = (grad_v + grad_v.T) / 2
w = (grad_v - grad_v.T) / 2  # w_ab = (d_a v_b - d_b v_a)/2
I2 = sp.eye(2)
q = p * p.T - I2 / 2

# Frank energy as a function of p_a and g_ab = d_b p_a.
P = sp.symbols("P0 P1")
G = sp.Matrix(2, 2, lambda a, b: sp.Symbol(f"G{a}{b}"))
curl = G[1, 0] - G[0, 1]
f = Ks / 2 * sum(G[a, b] ** 2 for a in range(2) for b in range(2)) + (Kb - Ks) / 2 * curl ** 2
at_p = {P[a]: p[a] for a in range(2)}
at_p.update({G[a, b]: sp.diff(p[a], X[b]) for a in range(2) for b in range(2)})
df_dG = sp.Matrix(2, 2, lambda a, b: sp.diff(f, G[a, b]).subs(at_p))
h_F = sp.Matrix([-sp.diff(f, P[a]).subs(at_p) + sum(sp.diff(df_dG[a, b], X[b]) for b in range(2)) for a in range(2)])
h_par = gamma * (nu * (p.T * u * p)[0] - lam * dm)
h = h_par * p + (I2 - p * p.T) * h_F

sigma = (2 * eta * u - zeta * dm * q + nu / 2 * (p * h.T + h * p.T - (p.T * h)[0] * I2)
         + (p * h.T - h * p.T) / 2
         - sp.Matrix(2, 2, lambda a, b: sum(df_dG[g, b] * sp.diff(p[g], X[a]) for g in range(2))))
force = sp.Matrix([-sum(sp.diff(sigma[a, b], X[b]) for b in range(2)) + sp.diff(pr, X[a]) for a in range(2)])
advection = sp.Matrix([sum(v[b] * sp.diff(p[a], X[b]) for b in range(2)) for a in range(2)])
source = advection + w * p - h / gamma + nu * u * p - lam * dm * p


class _Printer(sp.printing.str.StrPrinter):
    """muparser syntax; integer powers as products (no reliance on the precedence of ^)."""

    def _print_Pow(self, expr):
        base, exponent = expr.as_base_exp()
        if exponent.is_Integer and exponent != 0:
            product = "*".join(["(" + self._print(base) + ")"] * abs(int(exponent)))
            return "(" + product + ")" if exponent > 0 else "(1/(" + product + "))"
        if exponent == sp.Rational(1, 2):
            return "sqrt(" + self._print(base) + ")"
        raise ValueError(f"cannot print {expr}")


def text(expr):
    return _Printer().doprint(expr)


EXPLICIT = {th: THETA, ps: PSI, pr: PRESSURE, dm: DMU}


def muparser(expr):
    """expr with the generic functions replaced by the explicit fields, in muparser syntax."""
    names = {}
    for d in expr.atoms(sp.Derivative):
        names[d] = sp.diff(EXPLICIT[d.expr], *d.variables)
    for fn, value in EXPLICIT.items():
        names[fn] = value
    zero = {k: 0 for k, value in names.items() if value == 0}
    expr = expr.subs(zero)
    names = {k: value for k, value in names.items() if k not in zero}
    symbols = {k: sp.Symbol(f"S{i}x") for i, k in enumerate(names)}
    T = symbols[th]
    # Products of cos(theta), sin(theta) as multiple angles; the coefficient of
    # each, with the fields' derivatives in x, y, expanded (equal terms merge)
    # and grouped by material constant.
    compact = sp.expand(expr.subs(symbols))
    while True:
        reduced = sp.expand(TR8(compact))
        if reduced == compact:
            break
        compact = reduced
    trig = [f(k * T) for k in range(1, 9) for f in (sp.cos, sp.sin)]
    parts = sp.collect(compact, trig, evaluate=False)
    explicit = {s: names[k] for k, s in symbols.items() if k != th}
    constants = [Ks, Kb, eta, gamma, nu, zeta, lam]
    terms = []
    for t, c in parts.items():
        c = sp.collect(sp.expand(c.subs(explicit)), constants)
        if c != 0:
            terms.append(f"({text(c)})" + ("" if t == 1 else f"*{text(t.subs(T, names[th]))}"))
    result = " + ".join(terms)
    return result


def check(texts, values):
    """The printed expressions against sympy's own evaluation of the explicit fields at
    random points, and the tangency p.s = 0 (h_par consistent with |p| = 1)."""
    import math
    import random
    env = {"pi": math.pi, "cos": math.cos, "sin": math.sin, "sqrt": math.sqrt}
    env.update({str(k).replace("lambda", "lambda_"): float(v) for k, v in values.items()})
    random.seed(1)
    worst_print, worst_tangent = 0, 0
    for _ in range(4):
        point = {x: random.random(), y: random.random()}
        env.update({"x": point[x], "y": point[y]})
        theta = float(THETA.subs(point))
        for name, vector in (("force", force), ("source", source)):
            printed = [eval(re.sub(r"\blambda\b", "lambda_", t), env) for t in texts[name]]
            direct = [float(vector[a].subs(EXPLICIT).doit().subs(values).subs(point).evalf()) for a in range(2)]
            scale = max(abs(d) for d in direct)
            worst_print = max(worst_print, max(abs(a - b) for a, b in zip(printed, direct)) / scale)
            if name == "source":
                worst_tangent = max(worst_tangent, abs(math.cos(theta) * printed[0] + math.sin(theta) * printed[1]) / scale)
    print(f"printed against direct evaluation: {worst_print:.2e}; |p.s|/|s|: {worst_tangent:.2e}")
    assert worst_print < 1e-10 and worst_tangent < 1e-10


if __name__ == "__main__":
    texts = {"force": [muparser(force[a]) for a in range(2)], "source": [muparser(source[a]) for a in range(2)]}
    values = {eta: 1, gamma: 1, nu: -0.7, zeta: 1, lam: 0.4, Ks: 0.1, Kb: 0.15}
    check(texts, values)
    here = os.path.dirname(os.path.abspath(__file__))
    cont = " \\\n" + " " * 6
    with open(os.path.join(here, "a10_space_solution.prm"), "w") as out:
        out.write(f"""# Generated by a10_manufactured_sources.py (do not edit): the A10 manufactured
# solution of the full coupled system on the periodic unit square, steady:
#   theta = {text(THETA)}
#   psi   = {text(PSI)},  v = (d_y psi, -d_x psi)
#   Pi    = {text(PRESSURE)},  dmu = {text(DMU)}
# with the sources of both equations. The physics constants below may change
# (the sources use them by name); the scenes a10_space_level*.prm set the mesh.
set Model = active fluid
set Dimension = 2
subsection Mesh
  set Source = box
  set Periodic boundary pairs = 0 1 x; 2 3 y
end
subsection Active fluid
  subsection Physics
""")
        for k, val in values.items():
            out.write(f"    set {k} = {val}\n")
        out.write(f"    set dmu = {text(DMU)}\n")
        out.write("    set External force = " + (";" + cont).join(texts["force"]) + "\n")
        out.write("    set Polarity source = " + (";" + cont).join(texts["source"]) + "\n")
        out.write(f"""  end
  subsection Initial polarity
    set Angle = {text(THETA)}
  end
  subsection Postprocessors
    set Exact polarity = cos({text(THETA)}); sin({text(THETA)})
    set Exact velocity = {text(sp.diff(PSI, y))}; {text(-sp.diff(PSI, x))}
  end
  subsection Output
    set Format = none
  end
end
""")
    print("expression lengths:", [len(t) for t in texts["force"] + texts["source"]])
