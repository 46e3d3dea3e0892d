# Active nematic against theory (doc/active_nematic.md); every number is
# recomputed by check_active_nematic.py from the run's parameters.json.
set(S ${CMAKE_CURRENT_SOURCE_DIR})
set(CHECK ${TOPOFEM_PYTHON} ${S}/check_active_nematic.py)
topofem_shell_words(CHECK_SH ${CHECK})
set(B ${CMAKE_CURRENT_BINARY_DIR})

# Bulk equilibrium: S_eq of the Landau coefficients and f(S_eq), 2D and 3D.
foreach(case equilibrium_2d equilibrium_3d)
  topofem_add_scene_test(active_nematic_${case} ${S}/${case}.prm CHECK ${CHECK} equilibrium --tolerance 1e-8)
endforeach()

# Spontaneous flow in the free-slip channel: the threshold bracketed at 0.99 and
# 1.01 x theory and interpolated within 1%, the growth rate above it (0.5%), and
# the sign flips (flow aligning: extensile unstable; tumbling: contractile).
topofem_add_scene_test(active_nematic_channel_aligning_below ${S}/channel_aligning_below.prm CHECK ${CHECK} decays)
topofem_add_scene_test(active_nematic_channel_aligning_above ${S}/channel_aligning_above.prm
  CHECK sh -c "${CHECK_SH} grows && ${CHECK_SH} threshold ${B}/active_nematic_channel_aligning_below")
set_tests_properties(active_nematic_channel_aligning_above PROPERTIES DEPENDS active_nematic_channel_aligning_below)
foreach(case channel_aligning_growth channel_tumbling_contractile channel_3d_growth)
  topofem_add_scene_test(active_nematic_${case} ${S}/${case}.prm CHECK ${CHECK} growth-rate --tolerance 0.005)
endforeach()
foreach(case channel_aligning_contractile channel_tumbling_extensile)
  topofem_add_scene_test(active_nematic_${case} ${S}/${case}.prm CHECK ${CHECK} decays)
endforeach()
# The same with Navier-slip walls: the wall friction's dissipation (a third of the viscous one)
# in the power identity and the energy balance; the extra friction keeps the mode decaying.
topofem_add_scene_test(active_nematic_channel_navier_slip ${S}/channel_navier_slip.prm
  CHECK sh -c "${CHECK_SH} decays && ${CHECK_SH} power-identity --max 1e-7 && ${CHECK_SH} energy-balance --max 1e-3 --skip 0.1")

# Passive +-1/2 annihilation without flow: t_a/d^2 rises with d (the logarithmic
# drag: t_a = d^2 [ln(d/a) - 1/2] / (8 L1 Gamma)), local exponents in [2, 3],
# equal travel of both defects (5%).
topofem_add_scene_test(active_nematic_pair_dry_d4 ${S}/pair_dry_d4.prm)
topofem_add_scene_test(active_nematic_pair_dry_d6 ${S}/pair_dry_d6.prm)
topofem_add_scene_test(active_nematic_pair_dry_d8 ${S}/pair_dry_d8.prm
  CHECK ${CHECK} annihilation ${B}/active_nematic_pair_dry_d4 ${B}/active_nematic_pair_dry_d6
        --min-exponent 2 --max-exponent 3 --symmetry 0.05)
set_tests_properties(active_nematic_pair_dry_d8 PROPERTIES DEPENDS "active_nematic_pair_dry_d4;active_nematic_pair_dry_d6")
# Backflow: faster annihilation, the +1/2 travels further. Activity: extensile
# drives the +1/2 towards its head (here the -1/2): earlier; contractile: later.
# Every state: the power identity (to the Stokes tolerance); passive: F never rises.
topofem_add_scene_test(active_nematic_pair_flow_d4 ${S}/pair_flow_d4.prm
  CHECK sh -c "${CHECK_SH} backflow ${B}/active_nematic_pair_dry_d4 && ${CHECK_SH} power-identity --max 1e-7 && ${CHECK_SH} monotone-energy")
set_tests_properties(active_nematic_pair_flow_d4 PROPERTIES DEPENDS active_nematic_pair_dry_d4)
topofem_add_scene_test(active_nematic_pair_extensile_d4 ${S}/pair_extensile_d4.prm
  CHECK sh -c "${CHECK_SH} activity ${B}/active_nematic_pair_flow_d4 --sign -1 && ${CHECK_SH} power-identity --max 1e-7")
topofem_add_scene_test(active_nematic_pair_contractile_d4 ${S}/pair_contractile_d4.prm
  CHECK sh -c "${CHECK_SH} activity ${B}/active_nematic_pair_flow_d4 --sign 1 && ${CHECK_SH} power-identity --max 1e-7")
set_tests_properties(active_nematic_pair_extensile_d4 active_nematic_pair_contractile_d4 PROPERTIES DEPENDS active_nematic_pair_flow_d4)
# Energy balance dF/dt = -Gamma |H|^2 - 2 eta |D|^2 + zeta int Q : grad v over each
# step: second order in dt after the initial relaxation of the cores (t >= 0.3;
# the first step is SBDF1), below 1e-3 at dt = 0.0125.
topofem_add_scene_test(active_nematic_pair_extensile_d4_dt0.0125 ${S}/pair_extensile_d4_dt0.0125.prm
  CHECK sh -c "${CHECK_SH} second-order ${B}/active_nematic_pair_extensile_d4 --min 3.5 --skip 0.3 && ${CHECK_SH} energy-balance --max 1e-3 --skip 0.3")
set_tests_properties(active_nematic_pair_extensile_d4_dt0.0125 PROPERTIES DEPENDS active_nematic_pair_extensile_d4)
# One and two processes agree.
topofem_add_scene_test(active_nematic_pair_flow_d4_mpi2 ${S}/pair_flow_d4.prm NPROC 2
  CHECK ${CHECK} same-as ${B}/active_nematic_pair_flow_d4 --max 1e-8)
set_tests_properties(active_nematic_pair_flow_d4_mpi2 PROPERTIES DEPENDS active_nematic_pair_flow_d4)

# Viscoelastic gel (upper-convected Maxwell stress): stress relaxation at rest
# (second order in dt), oscillatory shear against the Maxwell moduli (0.5%) at
# w tau = 0.5, 1, 2, and tau -> 0 approaching the viscous modulus at first order.
# The energy balance includes the stored elastic energy F_p = int G/2 (tr C - d - ln det C),
# C = I + Sigma/G, which relaxes at G/(2 tau) int tr(C + C^-1 - 2I) (closed forms at rest; to
# twice the stress's tolerance, as both are quadratic in Sigma).
topofem_add_scene_test(active_nematic_maxwell_relaxation ${S}/maxwell_relaxation.prm
  CHECK sh -c "${CHECK_SH} relaxation --tolerance 2e-3 && ${CHECK_SH} elastic-energy --tolerance 4e-3 && ${CHECK_SH} energy-balance --max 1e-3 --skip 0.3")
topofem_add_scene_test(active_nematic_maxwell_relaxation_fine ${S}/maxwell_relaxation_fine.prm
  CHECK sh -c "${CHECK_SH} relaxation-order ${B}/active_nematic_maxwell_relaxation --min 3.5 && ${CHECK_SH} second-order ${B}/active_nematic_maxwell_relaxation --min 3.5 --skip 0.3")
set_tests_properties(active_nematic_maxwell_relaxation_fine PROPERTIES DEPENDS active_nematic_maxwell_relaxation)
# The adaptive step: the gel's conformation joins the error estimate (at rest it alone
# controls the step), and the error falls as tol^(2/3) (by 4 for 8 times the tolerance;
# asserted 3).
topofem_add_scene_test(active_nematic_maxwell_relaxation_adaptive ${S}/maxwell_relaxation_adaptive.prm
  CHECK ${CHECK} relaxation --tolerance 2e-3)
topofem_add_scene_test(active_nematic_maxwell_relaxation_adaptive_fine ${S}/maxwell_relaxation_adaptive_fine.prm
  CHECK sh -c "${CHECK_SH} relaxation --tolerance 5e-4 && ${CHECK_SH} relaxation-order ${B}/active_nematic_maxwell_relaxation_adaptive --min 3")
set_tests_properties(active_nematic_maxwell_relaxation_adaptive_fine PROPERTIES DEPENDS active_nematic_maxwell_relaxation_adaptive)
foreach(case w0.5 w1 w2)
  topofem_add_scene_test(active_nematic_maxwell_shear_${case} ${S}/maxwell_shear_${case}.prm
    CHECK ${CHECK} moduli --tolerance 0.005)
endforeach()
topofem_add_scene_test(active_nematic_maxwell_shear_tau0.1 ${S}/maxwell_shear_tau0.1.prm)
topofem_add_scene_test(active_nematic_maxwell_shear_tau0.05 ${S}/maxwell_shear_tau0.05.prm
  CHECK ${CHECK} viscous-limit ${B}/active_nematic_maxwell_shear_tau0.1 --min 0.9 --max 1.1)
set_tests_properties(active_nematic_maxwell_shear_tau0.05 PROPERTIES DEPENDS active_nematic_maxwell_shear_tau0.1)
# The viscoelastic active channel: the threshold of the total viscosity (bracket
# 0.99/1.01, interpolated within 1%), and the growth rate of the Maxwell linear
# theory, sigma = a zeta/(2 eta(sigma)) - ..., eta(sigma) = eta + eta_p/(1 + sigma tau)
# (0.5%), fitted where the Maxwell transients exp(-t/tau) have died out.
topofem_add_scene_test(active_nematic_viscoelastic_channel_below ${S}/viscoelastic_channel_below.prm CHECK ${CHECK} decays --skip 0.5)
topofem_add_scene_test(active_nematic_viscoelastic_channel_above ${S}/viscoelastic_channel_above.prm
  CHECK sh -c "${CHECK_SH} grows --skip 0.5 && ${CHECK_SH} threshold ${B}/active_nematic_viscoelastic_channel_below --skip 0.5")
set_tests_properties(active_nematic_viscoelastic_channel_above PROPERTIES DEPENDS active_nematic_viscoelastic_channel_below)
topofem_add_scene_test(active_nematic_viscoelastic_channel_growth ${S}/viscoelastic_channel_growth.prm
  CHECK sh -c "${CHECK_SH} growth-rate --tolerance 0.005 --skip 0.5 && ${CHECK_SH} power-identity --max 1e-7 && ${CHECK_SH} energy-balance --max 2e-4 --skip 0.5")
# With the Maxwell energy the active gel's energy balance is second order in dt.
topofem_add_scene_test(active_nematic_viscoelastic_channel_growth_dt0.01 ${S}/viscoelastic_channel_growth_dt0.01.prm
  CHECK ${CHECK} second-order ${B}/active_nematic_viscoelastic_channel_growth --min 3.5 --skip 0.5)
set_tests_properties(active_nematic_viscoelastic_channel_growth_dt0.01 PROPERTIES DEPENDS active_nematic_viscoelastic_channel_growth)
# The same with the adaptive step (Q and the conformation in the error estimate): the rate holds (0.5%).
topofem_add_scene_test(active_nematic_viscoelastic_channel_growth_adaptive ${S}/viscoelastic_channel_growth_adaptive.prm
  CHECK ${CHECK} growth-rate --tolerance 0.005 --skip 0.5)
# Adaptive mesh: the cores reach the finest level (that of pair_dry_d4) and the
# pair annihilates within 5% of the uniform mesh's time.
topofem_add_scene_test(active_nematic_pair_dry_d4_adaptive ${S}/pair_dry_d4_adaptive.prm
  CHECK ${CHECK} adaptive-annihilation ${B}/active_nematic_pair_dry_d4 --tolerance 0.05 --level 5)
set_tests_properties(active_nematic_pair_dry_d4_adaptive PROPERTIES DEPENDS active_nematic_pair_dry_d4)
topofem_add_scene_test(active_nematic_pair_flow_d4_adaptive ${S}/pair_flow_d4_adaptive.prm
  CHECK sh -c "${CHECK_SH} adaptive-annihilation ${B}/active_nematic_pair_flow_d4 --tolerance 0.05 --level 5 && ${CHECK_SH} power-identity --max 1e-7")
set_tests_properties(active_nematic_pair_flow_d4_adaptive PROPERTIES DEPENDS active_nematic_pair_flow_d4)
topofem_add_scene_test(active_nematic_pair_flow_d4_adaptive_mpi2 ${S}/pair_flow_d4_adaptive.prm NPROC 2
  CHECK ${CHECK} same-as ${B}/active_nematic_pair_flow_d4_adaptive --max 1e-8)
set_tests_properties(active_nematic_pair_flow_d4_adaptive_mpi2 PROPERTIES DEPENDS active_nematic_pair_flow_d4_adaptive)
# The same in a viscoelastic gel (passive: F + F_p never increases): its stresses and flows
# move with Q to each new mesh; the pair annihilates within 5% of the uniform gel's time, the
# power identity holds, and 2 processes give the same run.
topofem_add_scene_test(active_nematic_pair_gel_d4 ${S}/pair_gel_d4.prm
  CHECK sh -c "${CHECK_SH} power-identity --max 1e-7 && ${CHECK_SH} monotone-energy")
topofem_add_scene_test(active_nematic_pair_gel_d4_adaptive ${S}/pair_gel_d4_adaptive.prm
  CHECK sh -c "${CHECK_SH} adaptive-annihilation ${B}/active_nematic_pair_gel_d4 --tolerance 0.05 --level 5 && ${CHECK_SH} power-identity --max 1e-7")
set_tests_properties(active_nematic_pair_gel_d4_adaptive PROPERTIES DEPENDS active_nematic_pair_gel_d4)
topofem_add_scene_test(active_nematic_pair_gel_d4_adaptive_mpi2 ${S}/pair_gel_d4_adaptive.prm NPROC 2
  CHECK ${CHECK} same-as ${B}/active_nematic_pair_gel_d4_adaptive --max 1e-8)
set_tests_properties(active_nematic_pair_gel_d4_adaptive_mpi2 PROPERTIES PROCESSORS 2 DEPENDS active_nematic_pair_gel_d4_adaptive)
# The second elastic constant: the channel threshold with L = L1 + L2/2.
topofem_add_scene_test(active_nematic_channel_l2_below ${S}/channel_l2_below.prm CHECK ${CHECK} decays)
topofem_add_scene_test(active_nematic_channel_l2_above ${S}/channel_l2_above.prm
  CHECK sh -c "${CHECK_SH} grows && ${CHECK_SH} threshold ${B}/active_nematic_channel_l2_below")
set_tests_properties(active_nematic_channel_l2_above PROPERTIES DEPENDS active_nematic_channel_l2_below)
# Checkpoint/restart (an extensile pair with flow, adaptive mesh and steps):
# 16 steps at once and 8 + 8 with a restart give identical statistics,
# defects.csv and frames, also on 2 processes; changed physics, a missing
# checkpoint are refused. Killed by SIGKILL repeatedly and resumed
# (Resume = auto): the same statistics to the Stokes tolerance.
add_test(NAME active_nematic_restart COMMAND ${S}/restart.sh $<TARGET_FILE:topofem> ${B}/restart ${S})
add_test(NAME active_nematic_sigkill_resume COMMAND ${S}/sigkill_resume.sh $<TARGET_FILE:topofem> ${B}/sigkill_resume ${S})
add_test(NAME active_nematic_restart_mpi2
         COMMAND ${S}/restart.sh $<TARGET_FILE:topofem> ${B}/restart_mpi2 ${S} mpirun --allow-run-as-root --oversubscribe -np 2)
set_tests_properties(active_nematic_restart_mpi2 PROPERTIES PROCESSORS 2)
# Checkpoint/restart of a viscoelastic gel (a pair with a Maxwell stress): 16
# steps at once and 8 + 8 bit for bit (statistics, defects.csv, frames with
# Sigma), also on 2 processes; changed tau, eta_p or degree refused; a run
# stopped by 'Stop at defect count' and resumed takes no step; with the adaptive
# step (which reads Sigma^(n-2)) and on an adaptive mesh (the checkpoint owes an
# adaptation) also bit for bit. Killed by SIGKILL
# repeatedly and resumed (Resume = auto): the same statistics as text.
add_test(NAME active_nematic_gel_restart COMMAND ${S}/gel_restart.sh $<TARGET_FILE:topofem> ${B}/gel_restart ${S})
add_test(NAME active_nematic_gel_restart_mpi2
         COMMAND ${S}/gel_restart.sh $<TARGET_FILE:topofem> ${B}/gel_restart_mpi2 ${S} mpirun --allow-run-as-root --oversubscribe -np 2)
set_tests_properties(active_nematic_gel_restart_mpi2 PROPERTIES PROCESSORS 2)
add_test(NAME active_nematic_gel_restart_adaptive
         COMMAND env GEL_RESTART_SCENE=gel_restart_adaptive.prm ${S}/gel_restart.sh $<TARGET_FILE:topofem> ${B}/gel_restart_adaptive ${S})
add_test(NAME active_nematic_gel_restart_adaptive_mesh
         COMMAND env GEL_RESTART_SCENE=gel_restart_adaptive_mesh.prm ${S}/gel_restart.sh $<TARGET_FILE:topofem> ${B}/gel_restart_adaptive_mesh ${S})
add_test(NAME active_nematic_gel_sigkill_resume COMMAND ${S}/gel_sigkill_resume.sh $<TARGET_FILE:topofem> ${B}/gel_sigkill_resume ${S})

# 3D disclination lines (Z2 holonomy of the director around each cell face): two straight
# lines of opposite charge, a tilted line (9 z levels and the 3 planes x = 3/8, 1/2, 5/8 it
# crosses between x = 0.3 and 0.65: 12 piercings), and a twisted field without lines.
set(DISCLINATIONS ${TOPOFEM_PYTHON} ${S}/check_disclinations.py . --within 0.15)
topofem_add_scene_test(active_nematic_disclinations_3d ${S}/disclinations_3d.prm
  CHECK ${DISCLINATIONS} --cells 8 --line 0.3 0.53 0 --line 0.7 0.53 0 --exact-count 18 --lines 2)
topofem_add_scene_test(active_nematic_disclinations_3d_tilted ${S}/disclinations_3d_tilted.prm
  CHECK ${DISCLINATIONS} --cells 8 --line 0.3 0.53 0.35 --exact-count 12 --lines 1)
topofem_add_scene_test(active_nematic_disclinations_3d_twist ${S}/disclinations_3d_twist.prm
  CHECK ${DISCLINATIONS} --cells 8 --exact-count 0 --lines 0)
topofem_add_scene_test(active_nematic_disclinations_3d_periodic ${S}/disclinations_3d_periodic.prm
  CHECK ${DISCLINATIONS} --cells 8 --line 0.3 0.53 0 --line 0.7 0.53 0 --exact-count 16 --lines 2 --periodic-z)
topofem_add_scene_test(active_nematic_disclinations_3d_periodic_mpi2 ${S}/disclinations_3d_periodic.prm NPROC 2
  CHECK ${DISCLINATIONS} --cells 8 --line 0.3 0.53 0 --line 0.7 0.53 0 --exact-count 16 --lines 2 --periodic-z)
set_tests_properties(active_nematic_disclinations_3d_periodic_mpi2 PROPERTIES PROCESSORS 2)
# A disclination loop shrinking under its line tension (R^2 linear in t at 2 L1 Gamma c, c in
# [1, 2]; 44 piercings at first from the geometry), its local normal velocities radial, uniform
# around the loop and integrating to the change of R, also on 2 processes (the same lines and
# segments).
set(RING ${TOPOFEM_PYTHON} ${S}/check_disclination_ring.py . --piercings 44 --r0 3 --c-min 1 --c-max 2)
topofem_add_scene_test(active_nematic_disclination_ring ${S}/disclination_ring.prm CHECK ${RING})
topofem_add_scene_test(active_nematic_disclination_ring_mpi2 ${S}/disclination_ring.prm NPROC 2
  CHECK ${RING} --same-as ${B}/active_nematic_disclination_ring)
set_tests_properties(active_nematic_disclination_ring_mpi2 PROPERTIES PROCESSORS 2 DEPENDS active_nematic_disclination_ring)
# On an adaptive mesh (cells of side 1, the line's cells and their neighbours refined to 1/2):
# 20 piercings on the first mesh, the line's cells at the finest level after the first
# adaptation, the same line-tension law, and the collapse within 10% of the uniform mesh's time
# (the coarse far field stores less elastic energy).
topofem_add_scene_test(active_nematic_disclination_ring_adaptive ${S}/disclination_ring_adaptive.prm
  CHECK ${TOPOFEM_PYTHON} ${S}/check_disclination_ring.py . --piercings 20 --r0 3 --c-min 1 --c-max 2 --finest-level 1
        --collapse-like ${B}/active_nematic_disclination_ring --tolerance 0.1 --z-tolerance 0.1)
set_tests_properties(active_nematic_disclination_ring_adaptive PROPERTIES DEPENDS active_nematic_disclination_ring)
add_test(NAME active_nematic_disclination_ring_restart
         COMMAND ${S}/ring_restart.sh $<TARGET_FILE:topofem> ${B}/ring_restart ${S})
