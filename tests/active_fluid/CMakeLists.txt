# Active polar fluid against theory (verification.md §A); every number is
# recomputed by check_active_fluid.py from the run's parameters.json.
set(S ${CMAKE_CURRENT_SOURCE_DIR})
set(CHECK ${TOPOFEM_PYTHON} ${S}/check_active_fluid.py)
topofem_shell_words(CHECK_SH ${CHECK})
set(B ${CMAKE_CURRENT_BINARY_DIR})

# Scenes <base>_level<n>.prm for the given levels, coarse to fine; the finest
# runs CHECK with the output directories of the coarser ones appended.
function(active_fluid_levels base)
  cmake_parse_arguments(L "" "" "CHECK" ${ARGN})
  set(levels ${L_UNPARSED_ARGUMENTS})
  list(POP_BACK levels finest)
  set(coarser)
  foreach(level ${levels})
    topofem_add_scene_test(active_fluid_${base}_level${level} ${S}/${base}_level${level}.prm)
    list(APPEND coarser active_fluid_${base}_level${level})
  endforeach()
  list(TRANSFORM coarser PREPEND ${B}/ OUTPUT_VARIABLE runs)
  topofem_add_scene_test(active_fluid_${base}_level${finest} ${S}/${base}_level${finest}.prm CHECK ${L_CHECK} ${runs})
  set_tests_properties(active_fluid_${base}_level${finest} PROPERTIES DEPENDS "${coarser}")
endfunction()

# A1 (and A2 at dmu = 0): growth rates of single modes in a periodic box, 0.5%.
foreach(case a1_bend a1_splay a1_oblique a1_lambda a1_unequal_constants a1_flow_aligning a2_passive)
  topofem_add_scene_test(active_fluid_${case} ${S}/${case}.prm CHECK ${CHECK} growth-rate --tolerance 0.005)
endforeach()

# A3: spontaneous-flow thresholds bracketed at 0.99 and 1.01 x theory; the
# interpolated zero of the growth rate within 1%.
foreach(case parallel_free_slip parallel_no_slip perpendicular_free_slip)
  topofem_add_scene_test(active_fluid_a3_${case}_below ${S}/a3_${case}_below.prm
    CHECK ${CHECK} decays --source kinetic --skip 0.2)
  topofem_add_scene_test(active_fluid_a3_${case}_above ${S}/a3_${case}_above.prm
    CHECK sh -c "${CHECK_SH} grows --source kinetic --skip 0.2 && ${CHECK_SH} threshold ${B}/active_fluid_a3_${case}_below --source kinetic --skip 0.2")
  set_tests_properties(active_fluid_a3_${case}_above PROPERTIES DEPENDS active_fluid_a3_${case}_below)
endforeach()
# Growth rate above the threshold (free slip, parallel), 0.5%; the sign flips.
topofem_add_scene_test(active_fluid_a3_parallel_free_slip_growth ${S}/a3_parallel_free_slip_growth.prm
  CHECK ${CHECK} growth-rate --theory channel --source kinetic --skip 0.2 --tolerance 0.005)
topofem_add_scene_test(active_fluid_a3_parallel_flow_aligning_extensile ${S}/a3_parallel_flow_aligning_extensile.prm
  CHECK ${CHECK} grows --source kinetic --skip 0.2)
topofem_add_scene_test(active_fluid_a3_parallel_nu_minus_one ${S}/a3_parallel_nu_minus_one.prm
  CHECK ${CHECK} decays --source kinetic --skip 0.2)

# A5: energy balance every step; passive runs never raise F. The residual is
# the nodal renormalisation of |p| (a spatial error, the same at any dt and with
# either integrator, falling under refinement: active 1.17e-3 at level 4,
# 2.2e-4 at level 5), so both runs use level 5. -(h, d_t p_h) equals the
# physical powers to the Stokes tolerance (1e-10; measured 2.5e-10).
topofem_add_scene_test(active_fluid_a5_energy_balance_active ${S}/a5_energy_balance_active.prm
  CHECK sh -c "${CHECK_SH} energy-balance --max 1e-3 && ${CHECK_SH} power-identity --max 1e-7")
topofem_add_scene_test(active_fluid_a5_energy_balance_passive ${S}/a5_energy_balance_passive.prm
  CHECK sh -c "${CHECK_SH} energy-balance --max 1e-3 && ${CHECK_SH} monotone-energy && ${CHECK_SH} power-identity --max 1e-7")
# The same identity with every pair of it (defect cores, lambda, an external
# force with a nonzero mean): 1e-7 is 1000 x the Stokes tolerance, below the
# smallest defect it has caught (2.7e-6: co-rotation not damped in the cores;
# 4.1e-4: the pinned velocity DoF's load left out of the net force).
topofem_add_scene_test(active_fluid_a5_power_identity_periodic ${S}/a5_power_identity_periodic.prm
  CHECK ${CHECK} power-identity --max 1e-7)
# The free-slip channel's translation mode (old net force: 5.7e-3).
topofem_add_scene_test(active_fluid_a5_power_identity_free_slip ${S}/a5_power_identity_free_slip.prm
  CHECK ${CHECK} power-identity --max 1e-7)
# Navier-slip walls: the wall friction's dissipation (8% of the powers) is in the identity.
topofem_add_scene_test(active_fluid_a5_power_identity_navier_slip ${S}/a5_power_identity_navier_slip.prm
  CHECK ${CHECK} power-identity --max 1e-7)

# A6: lambda-zeta equivalence.
topofem_add_scene_test(active_fluid_a6_zeta ${S}/a6_zeta.prm)
topofem_add_scene_test(active_fluid_a6_lambda ${S}/a6_lambda.prm CHECK ${CHECK} same-as ${B}/active_fluid_a6_zeta --max 1e-9)
set_tests_properties(active_fluid_a6_lambda PROPERTIES DEPENDS active_fluid_a6_zeta)

# A8: spiral in an annulus (0.5%), aster flow-free at order >= 2.
topofem_add_scene_test(active_fluid_a8_spiral_annulus ${S}/a8_spiral_annulus.prm CHECK ${CHECK} velocity-error --max 0.005)
# The spiral in 3D: a hollow cylinder with periodic ends (0.5%).
topofem_add_scene_test(active_fluid_a8_spiral_hollow_cylinder ${S}/a8_spiral_hollow_cylinder.prm
  CHECK ${CHECK} velocity-error --max 0.005)
topofem_add_scene_test(active_fluid_a8_aster_coarse ${S}/a8_aster_coarse.prm)
topofem_add_scene_test(active_fluid_a8_aster_fine ${S}/a8_aster_fine.prm
  CHECK ${CHECK} order ${B}/active_fluid_a8_aster_coarse --min 2)
set_tests_properties(active_fluid_a8_aster_fine PROPERTIES DEPENDS active_fluid_a8_aster_coarse)
# The smooth-core aster in a full disk beyond t = 0 (20 steps, 'Nodal length = initial').
topofem_add_scene_test(active_fluid_a8_aster_disk_smooth_core_coarse ${S}/a8_aster_disk_smooth_core_coarse.prm)
topofem_add_scene_test(active_fluid_a8_aster_disk_smooth_core_fine ${S}/a8_aster_disk_smooth_core_fine.prm
  CHECK ${CHECK} order ${B}/active_fluid_a8_aster_disk_smooth_core_coarse --min 2)
set_tests_properties(active_fluid_a8_aster_disk_smooth_core_fine PROPERTIES DEPENDS active_fluid_a8_aster_disk_smooth_core_coarse)

# A8 in the full cylinder (3D, line defect with a smooth core on the axis): the
# aster's flow vanishes at order >= 2; the spiral's v_theta within 0.5%.
topofem_add_scene_test(active_fluid_a8_aster_cylinder_coarse ${S}/a8_aster_cylinder_coarse.prm)
topofem_add_scene_test(active_fluid_a8_aster_cylinder_fine ${S}/a8_aster_cylinder_fine.prm
  CHECK ${CHECK} order ${B}/active_fluid_a8_aster_cylinder_coarse --min 2)
set_tests_properties(active_fluid_a8_aster_cylinder_fine PROPERTIES DEPENDS active_fluid_a8_aster_cylinder_coarse)
topofem_add_scene_test(active_fluid_a8_spiral_cylinder ${S}/a8_spiral_cylinder.prm
  CHECK sh -c "${CHECK_SH} velocity-error --max 0.005 && ${CHECK_SH} spiral-rotation --spiral-angle 0.3 --core 0.3 --radius 1")
# The same spiral between no-slip lids (issue 7): the rotation deficit falls as 1/H.
topofem_add_scene_test(active_fluid_a8_spiral_cylinder_lids ${S}/a8_spiral_cylinder_lids.prm)
topofem_add_scene_test(active_fluid_a8_spiral_cylinder_lids_tall ${S}/a8_spiral_cylinder_lids_tall.prm
  CHECK ${CHECK} lid-deficit ${B}/active_fluid_a8_spiral_cylinder_lids --spiral-angle 0.3 --core 0.3 --radius 1
        --tolerance 0.1)
set_tests_properties(active_fluid_a8_spiral_cylinder_lids_tall PROPERTIES DEPENDS active_fluid_a8_spiral_cylinder_lids)

# The same periodic run on 2 processes agrees with the serial one.
topofem_add_scene_test(active_fluid_a6_zeta_mpi2 ${S}/a6_zeta.prm NPROC 2
  CHECK ${CHECK} same-as ${B}/active_fluid_a6_zeta --max 1e-6)
set_tests_properties(active_fluid_a6_zeta_mpi2 PROPERTIES DEPENDS active_fluid_a6_zeta)
# 3D, adaptive (refinement and coarsening, hanging nodes, repartitioning),
# twist term on, adaptive IMEX: 2 processes reproduce the serial run step for
# step (same steps, rejections and cells; F, kinetic energy, max |v| to 1e-6).
topofem_add_scene_test(active_fluid_mpi_3d_adaptive_np1 ${S}/mpi_3d_adaptive.prm
  CHECK ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/check_table.py statistics.csv Cells --min 200 --rows 1)
topofem_add_scene_test(active_fluid_mpi_3d_adaptive_np2 ${S}/mpi_3d_adaptive.prm NPROC 2
  CHECK ${CHECK} same-as ${B}/active_fluid_mpi_3d_adaptive_np1 --max 1e-6)
set_tests_properties(active_fluid_mpi_3d_adaptive_np2 PROPERTIES DEPENDS active_fluid_mpi_3d_adaptive_np1)

# 3D: the delta p_y branch of A1 (bend, Kt != Kb) and the pure twist branch;
# the slab threshold (A3, 1%) and its twist mode decaying at Kt q^2/gamma.
topofem_add_scene_test(active_fluid_a1_3d_bend ${S}/a1_3d_bend.prm CHECK ${CHECK} growth-rate --tolerance 0.005)
topofem_add_scene_test(active_fluid_a1_3d_twist ${S}/a1_3d_twist.prm
  CHECK ${CHECK} growth-rate --theory twist --tolerance 0.005)
topofem_add_scene_test(active_fluid_a3_3d_slab_below ${S}/a3_3d_slab_below.prm
  CHECK ${CHECK} decays --source kinetic --skip 0.2)
topofem_add_scene_test(active_fluid_a3_3d_slab_above ${S}/a3_3d_slab_above.prm
  CHECK sh -c "${CHECK_SH} grows --source kinetic --skip 0.2 && ${CHECK_SH} threshold ${B}/active_fluid_a3_3d_slab_below --source kinetic --skip 0.2")
set_tests_properties(active_fluid_a3_3d_slab_above PROPERTIES DEPENDS active_fluid_a3_3d_slab_below)
topofem_add_scene_test(active_fluid_a3_3d_slab_twist ${S}/a3_3d_slab_twist.prm
  CHECK ${CHECK} growth-rate --theory twist --skip 0.2 --tolerance 0.005)

# Out-of-plane buckling between no-slip plates (issue 7): the mode delta p_z =
# theta(z) cos(2 pi x) against the linearised eigenproblem (slab_linear_modes.py):
# threshold bracketed at 0.99 / 1.01 (1%), rate at 1.5 x threshold (0.5%, as A1/A3),
# and the in-plane delta p_y branch decaying at its rate there (1%: the coarse mesh and
# the explicit part of the bend cost 0.63%, measured by halving h and dt).
# The eigenproblem solver against its closed forms (free-slip A1, z-only no-slip A3, twist).
add_test(NAME active_fluid_slab_linear_modes COMMAND ${TOPOFEM_PYTHON} ${S}/slab_linear_modes.py)
set(SLAB --theory slab --skip 0.3)
topofem_shell_words(SLAB_SH ${SLAB})
topofem_add_scene_test(active_fluid_a3_3d_slab_bend_below ${S}/a3_3d_slab_bend_below.prm
  CHECK ${CHECK} decays ${SLAB})
topofem_add_scene_test(active_fluid_a3_3d_slab_bend_above ${S}/a3_3d_slab_bend_above.prm
  CHECK sh -c "${CHECK_SH} grows ${SLAB_SH} && ${CHECK_SH} threshold ${B}/active_fluid_a3_3d_slab_bend_below ${SLAB_SH}")
set_tests_properties(active_fluid_a3_3d_slab_bend_above PROPERTIES DEPENDS active_fluid_a3_3d_slab_bend_below)
topofem_add_scene_test(active_fluid_a3_3d_slab_bend_growth ${S}/a3_3d_slab_bend_growth.prm
  CHECK ${CHECK} growth-rate ${SLAB} --tolerance 0.005)
topofem_add_scene_test(active_fluid_a3_3d_slab_bend_in_plane ${S}/a3_3d_slab_bend_in_plane.prm
  CHECK ${CHECK} growth-rate ${SLAB} --tolerance 0.01)
# Both on 16 x 1 x 16 cells at dt = 0.0025 (minutes: label benchmark), 0.2%.
foreach(case growth in_plane)
  topofem_add_scene_test(active_fluid_a3_3d_slab_bend_${case}_fine ${S}/a3_3d_slab_bend_${case}_fine.prm
    CHECK ${CHECK} growth-rate ${SLAB} --tolerance 0.002 LABELS benchmark)
endforeach()

# Adaptive refinement on p: the pair keeps its two winding cells, cells gather
# at the cores, |p| = 1 at every independent node.
set(TABLE ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/check_table.py statistics.csv)
topofem_shell_words(TABLE_SH ${TABLE})
topofem_add_scene_test(active_fluid_adaptive_defect_pair ${S}/adaptive_defect_pair.prm
  CHECK sh -c "${TABLE_SH} Defects --min 2 --max 2 && ${TABLE_SH} Cells --min 100 --rows 1 && ${TABLE_SH} 'Max nodal ||p| - 1| outside cores' --max 1e-10")
# Refinement at the defects (issue 7): both cores in cells of the maximum level 6 from the fourth
# adaptation on (every 5 steps: the rows after step 20; they get there at the third); the defects
# and |p| = 1 kept.
topofem_add_scene_test(active_fluid_adaptive_defect_pair_cores ${S}/adaptive_defect_pair_cores.prm
  CHECK sh -c "${TABLE_SH} 'Min level at defects' --min 6 --skip 21 && ${TABLE_SH} Defects --min 2 --max 2 && ${TABLE_SH} 'Max nodal ||p| - 1| outside cores' --max 1e-10")

# Stiff and extreme cases (verification.md §E).
foreach(case e1_ten_times_threshold e1_hundred_times_threshold)
  topofem_add_scene_test(active_fluid_${case} ${S}/${case}.prm CHECK ${CHECK} stable --max 0.01)
endforeach()
foreach(case e2_anisotropic_viscosity_dominant e2_small_rotational_viscosity e3_kb_over_ks_100 e3_kb_over_ks_0.01)
  topofem_add_scene_test(active_fluid_${case} ${S}/${case}.prm CHECK ${CHECK} growth-rate --tolerance 0.005)
endforeach()

# The fully implicit flow coupling (Anderson-accelerated fixed point) at a large fixed dt:
# the mode decays at the rate of the BDF scheme applied to the A1 mode (not the
# extrapolated scheme's), which checks the BDF2 and BDF3 coefficients too.
foreach(order 2 3)
  topofem_add_scene_test(active_fluid_e2_implicit_coupling_bdf${order} ${S}/e2_implicit_coupling_bdf${order}.prm
    CHECK ${CHECK} growth-rate --scheme bdf${order} --skip 0.25 --tolerance 0.001)
endforeach()
# PI step control at the explicit stability limit: the rate holds, and the rejections
# stay below a third of the I control's 87.
topofem_add_scene_test(active_fluid_e2_explicit_pi_control ${S}/e2_explicit_pi_control.prm
  CHECK sh -c "${CHECK_SH} growth-rate --tolerance 0.005 && ${TABLE_SH} 'Rejected steps' --max 29")
# IMEX BDF3, adaptive: third order in the number of steps.
foreach(run reference coarse)
  topofem_add_scene_test(active_fluid_e2_bdf3_steps_${run} ${S}/e2_bdf3_steps_${run}.prm)
endforeach()
topofem_add_scene_test(active_fluid_e2_bdf3_steps_fine ${S}/e2_bdf3_steps_fine.prm
  CHECK ${CHECK} steps-order ${B}/active_fluid_e2_bdf3_steps_coarse
        --reference ${B}/active_fluid_e2_bdf3_steps_reference --min 2.8)
set_tests_properties(active_fluid_e2_bdf3_steps_fine PROPERTIES
  DEPENDS "active_fluid_e2_bdf3_steps_coarse;active_fluid_e2_bdf3_steps_reference")

# A10 (time part): IMEX BDF2 with fixed steps converges at second order.
topofem_add_scene_test(active_fluid_a10_time_order_reference ${S}/a10_time_order_reference.prm)
topofem_add_scene_test(active_fluid_a10_time_order_coarse ${S}/a10_time_order_coarse.prm)
topofem_add_scene_test(active_fluid_a10_time_order_fine ${S}/a10_time_order_fine.prm
  CHECK ${CHECK} time-order ${B}/active_fluid_a10_time_order_coarse
        --reference ${B}/active_fluid_a10_time_order_reference --min 1.8)
set_tests_properties(active_fluid_a10_time_order_fine PROPERTIES
  DEPENDS "active_fluid_a10_time_order_coarse;active_fluid_a10_time_order_reference")

# Time order on a large-amplitude field with flow and anchoring (the dish, fixed
# steps): the kinetic energy at t = 0.2 converges at the integrator's order.
foreach(scheme bdf2:1.8 abm2:1.8 bdf3:2.7)
  string(REPLACE ":" ";" scheme ${scheme})
  list(GET scheme 0 name)
  list(GET scheme 1 order)
  set(prefix active_fluid_dish_time_order_${name})
  topofem_add_scene_test(${prefix}_reference ${S}/dish_time_order_${name}_reference.prm)
  topofem_add_scene_test(${prefix}_coarse ${S}/dish_time_order_${name}_coarse.prm)
  topofem_add_scene_test(${prefix}_fine ${S}/dish_time_order_${name}_fine.prm
    CHECK ${CHECK} time-order ${B}/${prefix}_coarse --reference ${B}/${prefix}_reference
          --column "Kinetic energy" --min ${order})
  set_tests_properties(${prefix}_fine PROPERTIES DEPENDS "${prefix}_coarse;${prefix}_reference")
endforeach()

# A10 (space part): a steady manufactured solution of the full coupled system
# (activity with varying dmu, flow alignment, anisotropic viscosity, Ericksen
# and antisymmetric stresses, backflow, Ks != Kb; sources from
# a10_manufactured_sources.py) on 8^2, 16^2, 32^2 Q2 cells: the orders of the
# p errors (L2 >= 2.8, H1 >= 1.8) and of the velocity H1 error (>= 1.8) on the
# finest pair; the velocity L2 order is printed (see doc/active_fluid.md).
active_fluid_levels(a10_space 3 4 5 CHECK ${CHECK} space-rates
  --expect "Polarity error=2.8" --expect "Polarity H1 error=1.8" --expect "Velocity H1 error=1.8"
  --report "Velocity error")

# E4: full-disk aster with one Frank constant; each halving of h adds
# pi K ln 2 to F (1%, and closer than at the coarser pair), no NaN at r = 0.
active_fluid_levels(e4_aster_disk 2 3 4 CHECK ${CHECK} core-energy --tolerance 0.01)
# E4 in 3D: a line defect on the axis of the full cylinder, pi K ln 2 per unit
# length and halving of h (levels 1, 2, 3 at t = 0). Level 3 (6144 cells) takes
# minutes: benchmark label, not in CI.
active_fluid_levels(e4_aster_cylinder 1 2 3 CHECK ${CHECK} core-energy --tolerance 0.01)
set_tests_properties(active_fluid_e4_aster_cylinder_level1 active_fluid_e4_aster_cylinder_level2
  active_fluid_e4_aster_cylinder_level3 PROPERTIES LABELS benchmark)

# E5: a mesh h/4 at the coarse dt: IMEX stays finite and gives the A1 rate;
# the explicit integrator rejects steps and cuts dt by >= 16 (h^2), same rate.
topofem_add_scene_test(active_fluid_e5_fine_mesh_coarse_dt_imex ${S}/e5_fine_mesh_coarse_dt_imex.prm
  CHECK sh -c "${CHECK_SH} rejects-or-fixed && ${CHECK_SH} growth-rate --tolerance 0.005")
topofem_add_scene_test(active_fluid_e5_fine_mesh_coarse_dt_explicit ${S}/e5_fine_mesh_coarse_dt_explicit.prm
  CHECK sh -c "${CHECK_SH} rejects-or-fixed --min 16 && ${CHECK_SH} growth-rate --tolerance 0.005")

# Initial polarity from a file. Round trip: a run writes p, a second run on the
# same mesh starts from its last frame; its initial p equals the first run's
# final p to the single precision of the VTU files.
topofem_add_scene_test(active_fluid_roundtrip_first ${S}/roundtrip_first.prm)
configure_file(${S}/roundtrip_second.prm.in ${B}/roundtrip_second.prm @ONLY)
topofem_add_scene_test(active_fluid_roundtrip_second ${B}/roundtrip_second.prm)
set_tests_properties(active_fluid_roundtrip_second PROPERTIES DEPENDS active_fluid_roundtrip_first)
configure_file(${S}/roundtrip_compare.prm.in ${B}/roundtrip_compare.prm @ONLY)
topofem_add_scene_test(active_fluid_roundtrip_compare ${B}/roundtrip_compare.prm
  CHECK ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/compare/check_compare.py max polarity 1e-6)
set_tests_properties(active_fluid_roundtrip_compare PROPERTIES DEPENDS active_fluid_roundtrip_second)
# The same in 3D (two line defects): F, kinetic energy, max |v| of the start equal to 1e-6.
topofem_add_scene_test(active_fluid_roundtrip_3d_first ${S}/roundtrip_3d_first.prm)
configure_file(${S}/roundtrip_3d_second.prm.in ${B}/roundtrip_3d_second.prm @ONLY)
topofem_add_scene_test(active_fluid_roundtrip_3d_second ${B}/roundtrip_3d_second.prm
  CHECK sh -c "${CHECK_SH} same-as ${B}/active_fluid_roundtrip_3d_first --max 1e-6 && ${TABLE_SH} 'Defect line faces' --min 10 --max 10")
set_tests_properties(active_fluid_roundtrip_3d_second PROPERTIES DEPENDS active_fluid_roundtrip_3d_first)
# From TopoSPAM's t = 0 frames (Gd = 36, 54): the interpolated p against the
# stated initial condition; moving least squares converges at third order in
# the particle spacing.
topofem_add_scene_test(active_fluid_snapshot_m1_gd36 ${S}/snapshot_m1_gd36.prm)
topofem_add_scene_test(active_fluid_snapshot_m1_gd54 ${S}/snapshot_m1_gd54.prm
  CHECK ${CHECK} snapshot-order ${B}/active_fluid_snapshot_m1_gd36 --min 2.8)
set_tests_properties(active_fluid_snapshot_m1_gd54 PROPERTIES DEPENDS active_fluid_snapshot_m1_gd36)
# The same from OpenFPM CSV files of the exact initial condition.
add_test(NAME active_fluid_snapshot_csv_files COMMAND ${TOPOFEM_PYTHON} ${S}/write_particles_csv.py ${B} 36 54)
foreach(GD 36 54)
  configure_file(${S}/snapshot_csv.prm.in ${B}/snapshot_csv_gd${GD}.prm @ONLY)
endforeach()
topofem_add_scene_test(active_fluid_snapshot_csv_gd36 ${B}/snapshot_csv_gd36.prm)
topofem_add_scene_test(active_fluid_snapshot_csv_gd54 ${B}/snapshot_csv_gd54.prm
  CHECK ${CHECK} snapshot-order ${B}/active_fluid_snapshot_csv_gd36 --min 2.8)
set_tests_properties(active_fluid_snapshot_csv_gd36 PROPERTIES DEPENDS active_fluid_snapshot_csv_files)
set_tests_properties(active_fluid_snapshot_csv_gd54 PROPERTIES DEPENDS "active_fluid_snapshot_csv_gd36;active_fluid_snapshot_csv_files")
# Bad input: missing file, missing field, wrong dimension, conflicts.
add_test(NAME active_fluid_bad_input COMMAND ${S}/bad_input.sh $<TARGET_FILE:topofem> ${B}/bad_input)

# Viscoelastic active gel (upper-convected Maxwell stress, fem/maxwell_stress.h): the A1 bend
# mode's growth rate from the Maxwell linear theory, sigma = sigma_A1(eta + eta_p/(1 + sigma tau))
# (0.5%, fitted where the start from Sigma = 0 has relaxed), tau -> 0 approaching the viscous
# fluid of eta + eta_p at first order, the energy balance with the stored Maxwell energy, and
# stress relaxation at rest in closed form; the same on 2 processes.
set(GEL_RATE ${CHECK} growth-rate --skip 0.5 --tolerance 0.005)
topofem_add_scene_test(active_fluid_gel_a1_bend ${S}/gel_a1_bend.prm
  CHECK sh -c "${CHECK_SH} growth-rate --skip 0.5 --tolerance 0.005 && ${CHECK_SH} energy-balance --max 1e-4 --skip 0.25")
topofem_add_scene_test(active_fluid_gel_a1_bend_tau0.1 ${S}/gel_a1_bend_tau0.1.prm CHECK ${GEL_RATE})
topofem_add_scene_test(active_fluid_gel_a1_bend_tau0.05 ${S}/gel_a1_bend_tau0.05.prm
  CHECK sh -c "${CHECK_SH} growth-rate --skip 0.5 --tolerance 0.005 && ${CHECK_SH} viscous-limit ${B}/active_fluid_gel_a1_bend_tau0.1 --skip 0.5 --min 0.9 --max 1.1")
set_tests_properties(active_fluid_gel_a1_bend_tau0.05 PROPERTIES DEPENDS active_fluid_gel_a1_bend_tau0.1)
topofem_add_scene_test(active_fluid_gel_a1_bend_mpi2 ${S}/gel_a1_bend.prm NPROC 2
  CHECK ${CHECK} same-as ${B}/active_fluid_gel_a1_bend --max 1e-8)
set_tests_properties(active_fluid_gel_a1_bend_mpi2 PROPERTIES PROCESSORS 2 DEPENDS active_fluid_gel_a1_bend)
add_test(NAME active_fluid_gel_restart COMMAND ${S}/gel_restart.sh $<TARGET_FILE:topofem> ${B}/gel_restart ${S})
add_test(NAME active_fluid_gel_restart_mpi2
         COMMAND ${S}/gel_restart.sh $<TARGET_FILE:topofem> ${B}/gel_restart_mpi2 ${S} mpirun --allow-run-as-root --oversubscribe -np 2)
set_tests_properties(active_fluid_gel_restart_mpi2 PROPERTIES PROCESSORS 2)
topofem_add_scene_test(active_fluid_gel_relaxation ${S}/gel_relaxation.prm
  CHECK sh -c "${CHECK_SH} relaxation --tolerance 2e-3 && ${CHECK_SH} elastic-energy --tolerance 4e-3 && ${CHECK_SH} energy-balance --max 1e-3 --skip 0.15")
# The adaptive step: the gel's conformation joins the error estimate (at rest it alone
# controls the step), the error falls as tol^(2/3) (by 4 for 8 times the tolerance;
# asserted 3), and the A1 gel rate holds (0.5%).
topofem_add_scene_test(active_fluid_gel_relaxation_adaptive ${S}/gel_relaxation_adaptive.prm
  CHECK ${CHECK} relaxation --tolerance 2e-3)
topofem_add_scene_test(active_fluid_gel_relaxation_adaptive_fine ${S}/gel_relaxation_adaptive_fine.prm
  CHECK sh -c "${CHECK_SH} relaxation --tolerance 5e-4 && ${CHECK_SH} relaxation-order ${B}/active_fluid_gel_relaxation_adaptive --min 3")
set_tests_properties(active_fluid_gel_relaxation_adaptive_fine PROPERTIES DEPENDS active_fluid_gel_relaxation_adaptive)
topofem_add_scene_test(active_fluid_gel_a1_bend_adaptive ${S}/gel_a1_bend_adaptive.prm CHECK ${GEL_RATE})

# Checkpoint/restart: 16 steps at once and 8 + 8 with a restart give identical
# statistics and final state; changed parameters and a missing checkpoint refused.
add_test(NAME active_fluid_restart COMMAND ${S}/restart.sh $<TARGET_FILE:topofem> ${B}/restart ${S})
# SIGKILL at arbitrary phases of a run (5 kills), resumed with Resume = auto:
# the uninterrupted statistics to solver tolerance, every indexed frame complete.
add_test(NAME active_fluid_sigkill_resume COMMAND ${S}/sigkill_resume.sh $<TARGET_FILE:topofem> ${B}/sigkill_resume ${S})
add_test(NAME active_fluid_restart_mpi2
         COMMAND ${S}/restart.sh $<TARGET_FILE:topofem> ${B}/restart_mpi2 ${S} mpirun --allow-run-as-root --oversubscribe -np 2)

# 3D line defects: two straight lines through 4 layers of cells pierce 2 x 5
# faces and are traced as 2 lines of length 0.5 each (exact: the field does not
# depend on z, so the piercing points of all layers lie on one vertical).
topofem_add_scene_test(active_fluid_defect_lines_3d ${S}/defect_lines_3d.prm
  CHECK sh -c "${TABLE_SH} 'Defect line faces' --min 10 --max 10 && ${TABLE_SH} 'Defect lines' --min 2 --max 2 && ${TABLE_SH} 'Defect line length' --min 0.999999999999 --max 1.000000000001")
# Tracing (defects.h): the lines close through periodic faces (2 loops, 2 x 4
# distinct faces); adaptive meshes count each face once (integers) and keep the
# curves whole across faces with hanging children; a tilted line's traced length
# converges (error O(h): the piercing points are zeros of the interpolated,
# normalised field, measured 0.054 and 0.010 at h_z = 0.125 and 0.0625, bound
# h_z/2); a line leaving through a periodic face is joined with its image.
set(LINES ${TOPOFEM_PYTHON} ${S}/check_defect_lines.py .)
topofem_shell_words(LINES_SH ${LINES})
topofem_add_scene_test(active_fluid_defect_lines_periodic_3d ${S}/defect_lines_periodic_3d.prm
  CHECK sh -c "${TABLE_SH} 'Defect line faces' --min 8 --max 8 && ${LINES_SH} --lines 2 --closed 2 --pieces 2 --length 1")
topofem_add_scene_test(active_fluid_defect_lines_adaptive_3d ${S}/defect_lines_adaptive_3d.prm
  CHECK sh -c "${TABLE_SH} 'Defect line faces' --integer && ${TABLE_SH} Cells --min 65 --rows 1 && ${LINES_SH} --frame 2 --lines 2 --closed 2 --length 1")
topofem_add_scene_test(active_fluid_defect_line_tilted_adaptive_3d ${S}/defect_line_tilted_adaptive_3d.prm
  CHECK sh -c "${TABLE_SH} 'Defect line faces' --integer && ${TABLE_SH} Cells --min 65 --rows 1 && ${TABLE_SH} 'Defect lines' --min 1 --max 1")
# 3D refinement at the line (issue 7): with no Kelly fraction, only the pierced cells and their
# neighbours are refined; after the first adaptation every pierced cell is at level 3 and the
# line is still one line.
topofem_add_scene_test(active_fluid_defect_line_tilted_cores_3d ${S}/defect_line_tilted_cores_3d.prm
  CHECK sh -c "${TABLE_SH} 'Min level at defects' --min 3 --rows 1 && ${TABLE_SH} Cells --min 65 --rows 1 && ${TABLE_SH} 'Defect lines' --min 1 --max 1")
foreach(level_and_half_h 2:0.0625 3:0.03125)
  string(REPLACE ":" ";" level_and_half_h ${level_and_half_h})
  list(GET level_and_half_h 0 level)
  list(GET level_and_half_h 1 half_h)
  topofem_add_scene_test(active_fluid_defect_line_tilted_3d_level${level} ${S}/defect_line_tilted_3d_level${level}.prm
    CHECK ${LINES} --lines 1 --closed 0 --length 0.7071067811865476 --tolerance ${half_h})
endforeach()
# A9: the tilted aster in the cylinder escapes into the third dimension; F per
# unit height ends at 3 pi K (measured 6.8e-5 off at level 1; allowed 1e-3).
topofem_add_scene_test(active_fluid_a9_escape_cylinder ${S}/a9_escape_cylinder.prm
  CHECK ${CHECK} escaped-radial --tolerance 1e-3)
# 2D positions: the aster and antivortex found with their charges, 0.11 from the
# true positions at h = 1.25 (asserted within h/2).
topofem_add_scene_test(active_fluid_defect_points_2d ${S}/defect_points_2d.prm
  CHECK ${LINES} --points "3.1 5.1 1, 6.9 5.1 -1" --within 0.625)
foreach(nproc 1 2)
  topofem_add_scene_test(active_fluid_defect_lines_tilted_periodic_3d_np${nproc} ${S}/defect_lines_tilted_periodic_3d.prm
    NPROC ${nproc} CHECK ${LINES} --lines 2 --closed 0 --pieces 3 --length 1.4142135623730951 --tolerance 0.0625)
endforeach()

# TopoFEM started from TopoSPAM's M2 frame 1 and compared with its frame 4
# (issue 6): from the same state, the Gd = 54 frames differ from TopoFEM less
# than the Gd = 36 ones in p, v and pressure (TopoSPAM converges towards
# TopoFEM's answer, which is 15x closer to its own fine reference).
topofem_add_scene_test(active_fluid_compare_m2_from_snapshot_gd36 ${S}/compare_m2_from_snapshot_gd36.prm
  CHECK ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/compare/check_compare.py particles 1296)
topofem_add_scene_test(active_fluid_compare_m2_from_snapshot ${CMAKE_SOURCE_DIR}/prm/compare_m2_from_snapshot.prm
  CHECK ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/compare/check_compare.py particles 2916
        -- within ${B}/active_fluid_compare_m2_from_snapshot_gd36 polarity velocity pressure)
set_tests_properties(active_fluid_compare_m2_from_snapshot PROPERTIES DEPENDS active_fluid_compare_m2_from_snapshot_gd36)

# ALE (doc/ale.md): a passive drop relaxes as the Stokes model's; an active drop
# with uniform p deforms along (extensile) or across (contractile) p towards
# a* = zeta dmu R^2 / (4 sigma) at the rate sigma/(eta R).
set(MOVING ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/stokes/check_moving_mesh.py)
topofem_add_scene_test(active_fluid_ale_drop_passive ${S}/ale_drop_passive.prm
  CHECK ${MOVING} mode-rate . --mode 2 --tolerance 0.01)
topofem_add_scene_test(active_fluid_ale_drop_extensile ${S}/ale_drop_extensile.prm
  CHECK ${MOVING} approach . --target 0.01 --rate 1 --tolerance 0.01)
topofem_add_scene_test(active_fluid_ale_drop_contractile ${S}/ale_drop_contractile.prm
  CHECK ${MOVING} approach . --target=-0.01 --rate 1 --tolerance 0.01)
# Rigid translation of the whole box: the fixed box's run in the moving frame
# (F and the dissipations to 1e-8, measured 2-7e-10; the small active power
# to 1e-6, measured 5e-7: the flow carries U = 0.36 and is solved to 1e-10 of it).
topofem_add_scene_test(active_fluid_ale_translation_fixed ${S}/ale_translation_fixed.prm)
topofem_shell_words(MOVING_SH ${MOVING})
topofem_add_scene_test(active_fluid_ale_translation ${S}/ale_translation.prm
  CHECK sh -c "${MOVING_SH} same . ${B}/active_fluid_ale_translation_fixed 'Frank energy' 'Elastic dissipation' 'Viscous dissipation' Step 'Rejected steps' --rtol 1e-8 && ${MOVING_SH} same . ${B}/active_fluid_ale_translation_fixed 'Active power' --rtol 1e-6")
set_tests_properties(active_fluid_ale_translation PROPERTIES DEPENDS active_fluid_ale_translation_fixed)
# Two processes: the same extensile drop.
topofem_add_scene_test(active_fluid_ale_drop_extensile_mpi2 ${S}/ale_drop_extensile.prm NPROC 2
  CHECK ${MOVING} same . ${B}/active_fluid_ale_drop_extensile "Surface mode cos" Volume "Min Jacobian ratio" "Active power" --rtol 1e-8)
set_tests_properties(active_fluid_ale_drop_extensile_mpi2 PROPERTIES DEPENDS active_fluid_ale_drop_extensile PROCESSORS 2)
topofem_add_scene_test(active_fluid_ale_drop_passive_3d ${S}/ale_drop_passive_3d.prm
  CHECK ${MOVING} mode-rate . --dimension 3 --mode 2 --tolerance 0.03)
# Active drops in 3D (uniform p = e_z): a(t) = a* (1 - exp(-lambda_2 t)) with
# a* = 19 zeta dmu R^2/(60 sigma) = +-0.0126667 and lambda_2 = 20/19 (the passive 3D rate at
# this dt is 1.9% low, hence 3%).
topofem_add_scene_test(active_fluid_ale_drop_extensile_3d ${S}/ale_drop_extensile_3d.prm
  CHECK ${MOVING} approach . --target 0.012666667 --rate 1.052631579 --tolerance 0.03)
topofem_add_scene_test(active_fluid_ale_drop_contractile_3d ${S}/ale_drop_contractile_3d.prm
  CHECK ${MOVING} approach . --target=-0.012666667 --rate 1.052631579 --tolerance 0.03)
# The 3D extensile drop on 2 processes: the same mode, volume, mesh quality and active power.
topofem_add_scene_test(active_fluid_ale_drop_extensile_3d_mpi2 ${S}/ale_drop_extensile_3d.prm NPROC 2
  CHECK ${MOVING} same . ${B}/active_fluid_ale_drop_extensile_3d "Surface mode cos" Volume "Min Jacobian ratio" "Active power" --rtol 1e-8)
set_tests_properties(active_fluid_ale_drop_extensile_3d_mpi2 PROPERTIES DEPENDS active_fluid_ale_drop_extensile_3d PROCESSORS 2)
# Adaptive refinement on the moving mesh (192 -> 576 cells): the same a(t).
topofem_add_scene_test(active_fluid_ale_drop_extensile_adaptive ${S}/ale_drop_extensile_adaptive.prm
  CHECK sh -c "${MOVING_SH} approach . --target 0.01 --rate 1 --tolerance 0.01 && ${TABLE_SH} Cells --min 500 --rows 1")
# Checkpoint/restart on a moving mesh with adaptive refinement: bit for bit, also on 2 processes.
add_test(NAME active_fluid_restart_ale COMMAND ${S}/restart.sh $<TARGET_FILE:topofem> ${B}/restart_ale ${S})
add_test(NAME active_fluid_restart_ale_mpi2
         COMMAND ${S}/restart.sh $<TARGET_FILE:topofem> ${B}/restart_ale_mpi2 ${S} mpirun --allow-run-as-root --oversubscribe -np 2)
set_tests_properties(active_fluid_restart_ale active_fluid_restart_ale_mpi2 PROPERTIES ENVIRONMENT RESTART_SCENE=restart_ale.prm)
# The same for IMEX BDF3 with the implicit flow coupling (its longer history in the checkpoint).
add_test(NAME active_fluid_restart_bdf3 COMMAND ${S}/restart.sh $<TARGET_FILE:topofem> ${B}/restart_bdf3 ${S})
set_tests_properties(active_fluid_restart_bdf3 PROPERTIES ENVIRONMENT RESTART_SCENE=restart_bdf3.prm)
set_tests_properties(active_fluid_restart_ale_mpi2 PROPERTIES PROCESSORS 2)
# Rigid rotation of the whole box: the fixed box's run in the turning frame up to
# the time error of turning p (differences at dt/2: F 7e-9, elastic dissipation
# 7e-7, second order in dt).
foreach(run ale_rotation_fixed ale_rotation ale_rotation_fine_fixed)
  topofem_add_scene_test(active_fluid_${run} ${S}/${run}.prm)
endforeach()
topofem_shell_words(ROTATION_RUNS ${B}/active_fluid_ale_rotation ${B}/active_fluid_ale_rotation_fixed . ${B}/active_fluid_ale_rotation_fine_fixed)
topofem_add_scene_test(active_fluid_ale_rotation_fine ${S}/ale_rotation_fine.prm
  CHECK sh -c "${MOVING_SH} frame-order 'Frank energy' --min 1.8 --max 1e-7 ${ROTATION_RUNS} && ${MOVING_SH} frame-order 'Elastic dissipation' --min 1.8 --max 2e-6 ${ROTATION_RUNS}")
set_tests_properties(active_fluid_ale_rotation_fine PROPERTIES
  DEPENDS "active_fluid_ale_rotation;active_fluid_ale_rotation_fixed;active_fluid_ale_rotation_fine_fixed")

# Rendered 3D views (scripts/render_3d.py, VTK offscreen under xvfb-run): a 3D run cut open,
# coloured, with director arrows and streamlines; the picture is not blank and shows the field,
# and bad calls fail with a message and leave no picture.
topofem_add_scene_test(active_fluid_render_3d ${S}/render_3d.prm
  CHECK ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/render_check.py ${CMAKE_SOURCE_DIR}/scripts/render_3d.py . view.png)
