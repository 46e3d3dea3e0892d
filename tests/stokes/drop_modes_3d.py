#!/usr/bin/python3
"""Small-amplitude relaxation of shape modes of a 3D viscous drop in vacuum.

What is solved: Stokes flow (eta lap u = grad p, div u = 0, no inertia) inside a
sphere of radius R whose surface is r = R + eps(t) P_n(cos theta), n >= 2, with no
outer fluid and surface tension sigma.  The base state is rest with constant
pressure p0 = 2 sigma/R; because p0 is constant, the O(eps) problem can be posed on
r = R (tilting of the normal cancels between -p0 n and -sigma*kappa0*n).

Flow: Lamb's regular solution with solid harmonics of degree n,
    p = C r^n P_n,  u = [(n+3) r^2 grad p - 2n x p] / (2 eta (n+1)(2n+3)) + grad(D r^n P_n),
checked against the Stokes equations (a) for general n in spherical coordinates
(u_r = f(r) P_n, u_theta = g(r) dP_n/dtheta, Legendre's equation used to eliminate
P_n'', P_n''') and (b) explicitly in Cartesian coordinates for n = 2..6.

Conditions on r = R (linearised):
    sigma_rtheta = 0                                   (no tangential stress)
    sigma_rr(perturbation) = -sigma*kappa_1,  kappa_1 = eps (n-1)(n+2) P_n / R^2
    d eps/dt P_n = u_r(R)                              (kinematic)
kappa_1 is itself re-derived from div(n) of the perturbed sphere.

Result:  d eps/dt = -lambda_n eps with
    lambda_n = (sigma/(eta R)) n(n+2)(2n+1) / (2(2n^2 + 4n + 3))
n=2: 20/19, n=3: 35/22, n=4: 36/17 (times sigma/(eta R)).  This CORRECTS the quoted
(n-1)(2n+1)/(2n^2+4n+3), which is too small by the factor n(n+2)/(2(n-1)).
n=2 agrees with the relaxation time 19 eta R/(20 sigma) of a drop of very large
viscosity ratio (Taylor/Rallison small-deformation theory).

Energy check (independent of the normal-stress condition): with the flow fixed by
the tangential and kinematic conditions only, 2 eta int_ball E:E dV = -sigma dA/dt,
where at fixed volume A = 4 pi R^2 + eps^2 2 pi (n-1)(n+2)/(2n+1) + O(eps^3)
(also verified), gives the same lambda_n.  Checked for n = 2..6.

Run with /usr/bin/python3 (needs sympy).
"""
import sympy as sp

# ---------------------------------------------------------------------------
# symbols
# ---------------------------------------------------------------------------
R, eta, sig = sp.symbols('R eta sigma', positive=True)
eps, epsdot = sp.symbols('epsilon epsilon_dot')          # amplitude and its rate
C, D = sp.symbols('C D')                                 # pressure / potential amplitudes
n = sp.symbols('n', positive=True, integer=True)
r, th = sp.symbols('r theta', positive=True)


def lambda_formula(nn):
    """Result derived below (and checked by the energy balance)."""
    return sig / (eta * R) * nn * (nn + 2) * (2 * nn + 1) / (2 * (2 * nn**2 + 4 * nn + 3))


def lambda_believed(nn):
    """Formula quoted in the brief; it turns out NOT to be the capillary result."""
    return sig / (eta * R) * (nn - 1) * (2 * nn + 1) / (2 * nn**2 + 4 * nn + 3)


# ===========================================================================
# Part A: general n, spherical coordinates (axisymmetric)
# ===========================================================================
P = sp.Function('P')(th)
P1 = sp.diff(P, th)
# Legendre: (1/sin) d/dth (sin dP/dth) = -n(n+1) P   =>  P'' = -cot P' - n(n+1) P
P2_rule = -sp.cot(th) * P1 - n * (n + 1) * P
P3_rule = sp.diff(P2_rule, th).subs(sp.diff(P, th, 2), P2_rule)


def reduce_legendre(expr):
    expr = expr.subs(sp.diff(P, th, 3), P3_rule).subs(sp.diff(P, th, 2), P2_rule)
    return sp.expand(sp.simplify(sp.expand(expr)))


# Lamb's solution written in spherical components.  For a solid harmonic
# h = r^n P_n: grad h = (n r^{n-1} P, r^{n-1} P'), x h = (r^{n+1} P, 0).
alpha = (n + 3) / (2 * eta * (n + 1) * (2 * n + 3))
beta = n / (eta * (n + 1) * (2 * n + 3))
p_sph = C * r**n * P
ur = alpha * r**2 * C * n * r**(n - 1) * P - beta * r * C * r**n * P + D * n * r**(n - 1) * P
ut = alpha * r**2 * C * r**(n - 1) * P1 + D * r**(n - 1) * P1


def scal_lap(f):
    return (sp.diff(r**2 * sp.diff(f, r), r) / r**2
            + sp.diff(sp.sin(th) * sp.diff(f, th), th) / (r**2 * sp.sin(th)))


div_sph = sp.diff(r**2 * ur, r) / r**2 + sp.diff(sp.sin(th) * ut, th) / (r * sp.sin(th))
lap_r = scal_lap(ur) - 2 * ur / r**2 - 2 * sp.diff(ut * sp.sin(th), th) / (r**2 * sp.sin(th))
lap_t = scal_lap(ut) + 2 * sp.diff(ur, th) / r**2 - ut / (r**2 * sp.sin(th)**2)
mom_r = eta * lap_r - sp.diff(p_sph, r)
mom_t = eta * lap_t - sp.diff(p_sph, th) / r

for name, e in [('div u', div_sph), ('momentum_r', mom_r), ('momentum_theta', mom_t)]:
    red = reduce_legendre(e)
    assert sp.simplify(red) == 0, (name, red)
print('[general n] Lamb solution satisfies Stokes equations (spherical, Legendre ODE used): OK')

# stresses
s_rr = -p_sph + 2 * eta * sp.diff(ur, r)
s_rt = eta * (r * sp.diff(ut / r, r) + sp.diff(ur, th) / r)

# radial dependence factors (coefficients of P and P')
f_ur = sp.simplify((ur / P).subs(r, R))
f_srr = sp.simplify((s_rr / P).subs(r, R))
f_srt = sp.simplify((s_rt / P1).subs(r, R))
assert sp.simplify(ur - (ur / P) * P) == 0 and sp.simplify(s_rt - (s_rt / P1) * P1) == 0

kappa1_coef = (n - 1) * (n + 2) / R**2                   # kappa_1 = eps * coef * P_n
solg = sp.solve([f_srt,                                  # tangential stress free
                 f_srr + sig * kappa1_coef * eps,        # normal stress
                 f_ur - epsdot],                         # kinematic
                [C, D, epsdot], dict=True)[0]
lam_general = sp.factor(sp.simplify(-solg[epsdot] / eps))
print('[general n] C =', sp.factor(solg[C]), ' D =', sp.factor(solg[D]))
print('[general n] lambda_n =', lam_general)
assert sp.simplify(lam_general - lambda_formula(n)) == 0
print('[general n] = sigma/(eta R) n(n+2)(2n+1)/(2(2n^2+4n+3))')
ratio = sp.factor(sp.simplify(lam_general / lambda_believed(n)))
assert ratio != 1
print('[general n] ratio to the quoted (n-1)(2n+1)/(2n^2+4n+3) formula:', ratio,
      '-> the quoted formula is NOT correct')

# curvature of r = R + eps Y(theta) to O(eps), general n
# normal n = grad F/|grad F|, F = r - R - eps Y ; |grad F| = 1 + O(eps^2)
Y = P
nr, nt = sp.Integer(1), -eps * sp.diff(Y, th) / r
div_n = sp.diff(r**2 * nr, r) / r**2 + sp.diff(sp.sin(th) * nt, th) / (r * sp.sin(th))
kappa_surf = sp.series(div_n.subs(r, R + eps * Y), eps, 0, 2).removeO()
kappa1 = reduce_legendre(sp.expand(kappa_surf - 2 / R))
assert sp.simplify(kappa1 - eps * (n - 1) * (n + 2) * P / R**2) == 0
print('[general n] kappa_1 = eps (n-1)(n+2) P_n / R^2: OK')

# ===========================================================================
# Part B: explicit n, Cartesian coordinates, plus energy and area checks
# ===========================================================================
x, y, z = sp.symbols('x y z', real=True)
X = sp.Matrix([x, y, z])
s2 = x**2 + y**2 + z**2
t = sp.symbols('t')
mu = sp.symbols('mu')


def solid_harmonic(nn):
    """r^n P_n(z/r) as a polynomial in x, y, z."""
    poly = sp.Poly(sp.legendre(nn, t), t)
    return sp.expand(sum(c * z**k * s2**sp.Rational(nn - k, 2)
                         for (k,), c in poly.terms()))


def grad(f):
    return sp.Matrix([sp.diff(f, v) for v in (x, y, z)])


def lap(f):
    return sum(sp.diff(f, v, 2) for v in (x, y, z))


def ball_integral(poly, Rad):
    """Exact integral of a polynomial over the ball |x| < Rad."""
    poly = sp.Poly(sp.expand(poly), x, y, z)
    total = 0
    for (a, b, c), coef in poly.terms():
        if a % 2 or b % 2 or c % 2:
            continue
        ba, bb, bc = [sp.Rational(k + 1, 2) for k in (a, b, c)]
        sph = 2 * sp.gamma(ba) * sp.gamma(bb) * sp.gamma(bc) / sp.gamma(ba + bb + bc)
        d = a + b + c
        total += coef * sph * Rad**(d + 3) / (d + 3)
    return sp.simplify(total)


def area_fixed_volume(nn):
    """Area of r = R + eps P_n + eps^2 a with a chosen to keep the volume fixed."""
    a = sp.symbols('a')
    Pn = sp.legendre(nn, mu)
    rs = R + eps * Pn + eps**2 * a
    # volume = 2 pi int_{-1}^{1} r^3/3 dmu
    V = 2 * sp.pi * sp.integrate(sp.expand(sp.series(rs**3 / 3, eps, 0, 3).removeO()), (mu, -1, 1))
    asol = sp.solve(sp.expand(V - sp.Rational(4, 3) * sp.pi * R**3).coeff(eps, 2), a)[0]
    # area element r sqrt(r^2 + r_theta^2) dOmega, r_theta^2 = (1-mu^2) (dr/dmu)^2
    rs = rs.subs(a, asol)
    integrand = rs * sp.sqrt(rs**2 + (1 - mu**2) * sp.diff(rs, mu)**2)
    integrand = sp.expand(sp.series(integrand, eps, 0, 3).removeO())
    A = sp.expand(2 * sp.pi * sp.integrate(integrand, (mu, -1, 1)))
    return asol, A


results = {}
for nn in range(2, 7):
    h = solid_harmonic(nn)
    assert sp.expand(lap(h)) == 0
    Pn_c = sp.legendre(nn, t)
    p = C * h
    Phi = D * h
    u = ((nn + 3) * s2 * grad(p) - 2 * nn * X * p) / (2 * eta * (nn + 1) * (2 * nn + 3)) + grad(Phi)
    u = u.applyfunc(sp.expand)

    # Stokes equations
    divu = sp.expand(sum(sp.diff(u[i], X[i]) for i in range(3)))
    mom = [sp.expand(eta * lap(u[i]) - sp.diff(p, X[i])) for i in range(3)]
    assert divu == 0 and all(m == 0 for m in mom)

    # stress and traction on r = R (meridian phi = 0): x = R sin th, z = R cos th
    G = u.jacobian(X)
    E = (G + G.T) / 2
    S = -p * sp.eye(3) + 2 * eta * E
    trac = S * X / sp.sqrt(s2)
    c = t                                              # c = cos theta
    sn = sp.sqrt(1 - c**2)
    on_sphere = {x: R * sn, y: 0, z: R * c}
    tx, ty, tz = [sp.expand(trac[i].subs(on_sphere)) for i in range(3)]
    ux, uy, uz = [sp.expand(u[i].subs(on_sphere)) for i in range(3)]
    assert sp.simplify(ty) == 0 and sp.simplify(uy) == 0
    t_theta = sp.expand(sp.simplify((tx * c - tz * sn) / sn))      # e_theta = (cos, 0, -sin)
    t_r = sp.expand(sp.simplify(tx * sn + tz * c))
    u_r = sp.expand(sp.simplify(ux * sn + uz * c))

    # each field must be (coef) * angular function of mode n
    dPn = sp.diff(Pn_c, t)       # t_theta = -sin th * dP/dmu * coef ; divided by sin -> dP/dmu
    k_tt = sp.cancel(t_theta / dPn)
    k_tr = sp.cancel(t_r / Pn_c)     # p is the perturbation pressure (p0 = 2 sigma/R balances kappa0)
    k_ur = sp.cancel(u_r / Pn_c)
    for k in (k_tt, k_tr, k_ur):
        assert not k.has(t), k

    kappa1_n = (nn - 1) * (nn + 2) / R**2
    sol = sp.solve([k_tt, k_tr + sig * kappa1_n * eps, k_ur - epsdot], [C, D, epsdot], dict=True)[0]
    lam = sp.simplify(-sol[epsdot] / eps)
    assert sp.simplify(lam - lambda_formula(nn)) == 0
    assert sp.simplify(lam - lam_general.subs(n, nn)) == 0
    # boundary conditions hold identically in theta with this solution
    assert sp.simplify(t_theta.subs(sol)) == 0
    assert sp.simplify((t_r + sig * kappa1_n * eps * Pn_c).subs(sol)) == 0
    assert sp.simplify((u_r - sol[epsdot] * Pn_c).subs(sol)) == 0

    # ---- area at fixed volume
    asol, A = area_fixed_volume(nn)
    assert sp.simplify(asol + 1 / ((2 * nn + 1) * R)) == 0
    assert sp.simplify(A - (4 * sp.pi * R**2 + eps**2 * 2 * sp.pi * (nn - 1) * (nn + 2) / (2 * nn + 1))) == 0

    # ---- energy check, using only tangential + kinematic conditions
    solCD = sp.solve([k_tt, k_ur - epsdot], [C, D], dict=True)[0]     # flow in terms of epsdot
    EE = sp.expand(sum(E[i, j]**2 for i in range(3) for j in range(3)).subs(solCD))
    dissip = sp.simplify(2 * eta * ball_integral(EE, R))              # = K * epsdot^2
    dAdt = sp.diff(A, eps) * epsdot                                    # dA/dt = dA/deps * epsdot
    lam_energy = sp.solve(sp.Eq(dissip.subs(epsdot, -sp.Symbol('L') * eps),
                                -sig * dAdt.subs(epsdot, -sp.Symbol('L') * eps)),
                          sp.Symbol('L'))
    lam_energy = [l for l in lam_energy if l != 0]
    assert len(lam_energy) == 1 and sp.simplify(lam_energy[0] - lam) == 0
    # and directly: with the full solution, dissipation = -sigma dA/dt
    assert sp.simplify(dissip.subs(epsdot, sol[epsdot]) + sig * dAdt.subs(epsdot, sol[epsdot])) == 0

    results[nn] = lam
    one = {sig: 1, eta: 1, R: 1}
    print(f'[n={nn}] Stokes eqs OK, BCs OK, A(fixed V) OK, energy OK: lambda = {sp.factor(lam)}'
          f' = {float(lam.subs(one)):.10f} at sigma=eta=R=1'
          f'  (quoted formula would give {float(lambda_believed(nn).subs(one)):.10f})')

print()
# n = 2 cross-check with the classical small-deformation relaxation time of a drop
# (Taylor / Rallison): tau = (eta_out R/sigma)(2m+3)(19m+16)/(40(m+1)), m = eta_in/eta_out;
# m -> infinity gives tau = 19 eta_in R/(20 sigma), i.e. lambda_2 = 20/19 sigma/(eta R).
m = sp.symbols('m', positive=True)
tau_limit = sp.limit((2 * m + 3) * (19 * m + 16) / (40 * (m + 1)) / m, m, sp.oo)
assert sp.simplify(results[2] - sig / (eta * R) / tau_limit) == 0
print('[n=2] agrees with tau = 19 eta R/(20 sigma) (Taylor/Rallison, viscosity ratio -> oo): OK')
print()
print('lambda_n = sigma/(eta R) * n(n+2)(2n+1) / (2(2n^2+4n+3))')
print('  (the quoted sigma/(eta R)(n-1)(2n+1)/(2n^2+4n+3) is off by the factor n(n+2)/(2(n-1)))')
print('All assertions passed (Stokes equations, boundary conditions, curvature, area, energy).')
