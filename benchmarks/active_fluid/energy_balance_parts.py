#!/usr/bin/env python3
"""Splits the energy-balance residual of an active-fluid run into its spatial part
(-(h, d_t p_h) against the physical powers), the renormalisation and the time
discretisation. Usage: energy_balance_parts.py RUN/statistics"""
import sys, numpy as np
sys.path.insert(0, __import__('os').path.join(__import__('os').path.dirname(__file__), '..', '..', 'scripts'))
from topofem_statistics import read_statistics
s=read_statistics(sys.argv[1])
F=s['Frank energy']; dt=s['dt']; E=s['Elastic dissipation']; V=s['Viscous dissipation']; A=s['Active power']
R=-E-V+A; P=s['Polarity power']; ren=s['Renormalisation energy change']
m=np.diff(F)/dt[1:]
phys=0.5*(R[1:]+R[:-1]); exact=0.5*(P[1:]+P[:-1])
scale=np.maximum.reduce([np.abs(phys),E[1:],V[1:],np.abs(A[1:])])
res=s['Energy balance residual'][1:]
tot=(m-phys)/scale; spatial=(exact-phys)/scale; renr=(ren[1:]/dt[1:])/scale; timeerr=(m-exact-ren[1:]/dt[1:])/scale
i=np.argmax(np.abs(tot)); print('steps',len(m),'max residual',res.max(), 'at t',s['Time'][1:][np.argmax(res)])
for name,a in [('total',tot),('spatial (polarity power - physical terms)',spatial),('renormalisation',renr),('time discretisation',timeerr)]:
    print(f'{name:45s} max|.| {np.abs(a).max():.3e}  at worst step {a[i]:+.3e}  rms {np.sqrt((a**2).mean()):.3e}')
