#!/usr/bin/python3
"""Small-amplitude relaxation of a 2D viscous drop in vacuum (Stokes, viscosity eta,
surface tension sigma, radius R): the rate of the mode r = R + eps cos(n theta).

Inside, the stream function psi = r^n (A + B r^2) sin(n theta) and the harmonic
pressure P r^n cos(n theta) solve Stokes; at r = R the shear stress vanishes and the
normal stress balances the tension, sigma_rr = -sigma kappa_1 with the curvature's
perturbation kappa_1 = eps (n^2 - 1) cos(n theta) / R^2; the kinematic condition
d eps/dt = u_r(R) gives the rate. An energy check (dissipation = -dE_surface/dt with
the area held fixed) confirms it. Result: d eps/dt = -n sigma / (2 eta R) eps, n >= 2
(check_moving_mesh.py mode-rate uses it).  Run: /usr/bin/python3 drop_modes.py
"""
import sympy as sp

r, th, R, eta, sig, eps = sp.symbols("r theta R eta sigma epsilon", positive=True)
n = sp.symbols("n", positive=True, integer=True)
A, B, P = sp.symbols("A B P")
psi = r**n * (A + B * r**2) * sp.sin(n * th)
ur, ut = sp.diff(psi, th) / r, -sp.diff(psi, r)
p = P * r**n * sp.cos(n * th)


def laplacian(f):
    return sp.diff(f, r, 2) + sp.diff(f, r) / r + sp.diff(f, th, 2) / r**2


Lr = laplacian(ur) - ur / r**2 - 2 / r**2 * sp.diff(ut, th)
Lt = laplacian(ut) - ut / r**2 + 2 / r**2 * sp.diff(ur, th)
P_of_B = sp.solve(sp.simplify((eta * Lr - sp.diff(p, r)) / sp.cos(n * th)), P)[0]
assert sp.simplify((eta * Lt - sp.diff(p, th) / r).subs(P, P_of_B)) == 0
srr = (-p + 2 * eta * sp.diff(ur, r)).subs(P, P_of_B)
srt = eta * (r * sp.diff(ut / r, r) + sp.diff(ur, th) / r)
kappa1 = eps * (n**2 - 1) / R**2 * sp.cos(n * th)
solution = sp.solve([sp.simplify(srt.subs(r, R) / sp.sin(n * th)),
                     sp.simplify((srr.subs(r, R) + sig * kappa1) / sp.cos(n * th))], [A, B], dict=True)[0]
rate = sp.simplify((ur.subs(r, R) / sp.cos(n * th)).subs(solution) / eps)
print("d eps/dt =", sp.factor(rate), "* eps")

for k in [2, 3, 5]:
    s = {key: value.subs(n, k) for key, value in solution.items()}
    u_r, u_t = ur.subs(n, k).subs(s), ut.subs(n, k).subs(s)
    Err, Ett = sp.diff(u_r, r), (sp.diff(u_t, th) + u_r) / r
    Ert = (r * sp.diff(u_t / r, r) + sp.diff(u_r, th) / r) / 2
    dissipation = sp.integrate(sp.integrate(2 * eta * (Err**2 + Ett**2 + 2 * Ert**2) * r, (th, 0, 2 * sp.pi)), (r, 0, R))
    surface_power = sig * sp.pi * (k**2 - 1) * eps * (-rate.subs(n, k) * eps) / R
    assert sp.simplify(dissipation / surface_power) == 1
print("energy check (n = 2, 3, 5): dissipation = surface energy released")
