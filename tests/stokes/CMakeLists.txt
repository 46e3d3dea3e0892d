# Stokes / Taylor-Hood verification (verification.md §B). Rates are observed on
# the two finest levels and must match the theory for Q2/Q1: ||u-u_h||_0 ~ h^3,
# |u-u_h|_1 ~ h^2, ||p-p_h||_0 ~ h^2.
set(S ${CMAKE_CURRENT_SOURCE_DIR})
set(CHECK ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/check_table.py convergence.csv)
topofem_shell_words(CHECK_SH ${CHECK})
set(COMPARE ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/compare_tables.py)

set(OPTIMAL_RATES sh -c "${CHECK_SH} 'u L2 rate' --min 2.8 --rows 2 && ${CHECK_SH} 'u H1 rate' --min 1.8 --rows 2 && ${CHECK_SH} 'p L2 rate' --min 1.8 --rows 2")
set(ROUND_OFF sh -c "${CHECK_SH} 'u L2 error' --max 1e-10 && ${CHECK_SH} 'u H1 error' --max 1e-9 && ${CHECK_SH} 'p L2 error' --max 1e-9")

foreach(case step56_2d step56_3d taylor_couette_gmsh anisotropic_viscosity)
  topofem_add_scene_test(stokes_${case} ${S}/${case}.prm CHECK ${OPTIMAL_RATES})
endforeach()

# Straight-sided cells on the curved walls: the velocity L2 rate saturates at 2.
topofem_add_scene_test(stokes_taylor_couette_q1_mapping ${S}/taylor_couette_q1_mapping.prm
  CHECK ${CHECK} "u L2 rate" --min 1.8 --max 2.2 --rows 2)

# Poiseuille flow in the gmsh hex cylinder: u is quadratic, so the error is the
# geometry's; the cylindrical manifold and a Q2 mapping keep the optimal rates
# (straight-sided walls would cap the L2 rate at 2), p stays at round-off.
topofem_add_scene_test(stokes_pipe_poiseuille_gmsh ${S}/pipe_poiseuille_gmsh.prm
  CHECK sh -c "${CHECK_SH} 'u L2 rate' --min 2.8 --rows 1 && ${CHECK_SH} 'u H1 rate' --min 1.8 --rows 1 && ${CHECK_SH} 'p L2 error' --max 1e-9")

# Flows in the discrete space: exact to round-off on every level.
foreach(case poiseuille poiseuille_traction poiseuille_navier_slip couette_3d periodic_free_slip cylinder_rotation_free_slip)
  topofem_add_scene_test(stokes_${case} ${S}/${case}.prm CHECK ${ROUND_OFF})
endforeach()

# Periodic with a body force of nonzero mean: the uniform part is removed at
# every DoF (the pinned one's load included), so the rates stay optimal and
# p_h = 0 (with the pinned node's load dropped: u L2 rate 2.1, p error 3e-3).
topofem_add_scene_test(stokes_periodic_mean_force ${S}/periodic_mean_force.prm
  CHECK sh -c "${CHECK_SH} 'u L2 rate' --min 2.8 --rows 2 && ${CHECK_SH} 'u H1 rate' --min 1.8 --rows 2 && ${CHECK_SH} 'p L2 error' --max 1e-9")

# Corner singularity: uniform refinement converges at the singular rate alpha = 0.54
# in H1; adaptive refinement reaches the finest uniform error with >= 3x fewer DoFs.
topofem_add_scene_test(stokes_l_shape_uniform ${S}/l_shape_uniform.prm
  CHECK ${CHECK} "u H1 rate" --min 0.45 --max 0.65 --rows 2)
topofem_add_scene_test(stokes_l_shape_adaptive ${S}/l_shape_adaptive.prm
  CHECK ${COMPARE} dof-savings ${CMAKE_CURRENT_BINARY_DIR}/stokes_l_shape_uniform/convergence.csv
        convergence.csv "u H1 error" --factor 3)
set_tests_properties(stokes_l_shape_adaptive PROPERTIES DEPENDS stokes_l_shape_uniform)

# One and two MPI processes give the same errors.
topofem_add_scene_test(stokes_step56_2d_mpi2 ${S}/step56_2d.prm NPROC 2
  CHECK ${COMPARE} same ${CMAKE_CURRENT_BINARY_DIR}/stokes_step56_2d/convergence.csv convergence.csv
        "u L2 error" "u H1 error" "p L2 error" --rtol 1e-8)
set_tests_properties(stokes_step56_2d_mpi2 PROPERTIES DEPENDS stokes_step56_2d PROCESSORS 2)

topofem_add_unit_test(stokes_exact_solutions exact_solutions.cc LIBRARIES topofem_fem topofem_core)

topofem_add_scene_test(stokes_step56_2d_direct ${S}/step56_2d_direct.prm
  CHECK ${COMPARE} same ${CMAKE_CURRENT_BINARY_DIR}/stokes_step56_2d/convergence.csv convergence.csv
        "u L2 error" "u H1 error" "p L2 error" --rtol 1e-7)
set_tests_properties(stokes_step56_2d_direct PROPERTIES DEPENDS stokes_step56_2d)

# Rigid rotation of a disk: v = (-y, x) solves Stokes with p = const; the run
# folder holds everything a user opens.
topofem_add_scene_test(stokes_output_files ${S}/output_files.prm
  CHECK sh -c "test -s original.prm && test -s parameters.prm && test -s parameters.json && test -s log.txt && grep -q '# 1: Cycle' statistics && grep -q 'solution/solution_00001.pvtu' solution.pvd && test -s solution/solution_00001.0.vtu && grep -q vorticity solution/solution_00001.0.vtu")
topofem_add_scene_test(stokes_output_hdf5 ${S}/output_hdf5.prm NPROC 2
  CHECK sh -c "grep -q 'solution/solution-00001.h5' solution.xdmf && test -s solution/solution-00001.h5")
set_tests_properties(stokes_output_hdf5 PROPERTIES PROCESSORS 2)

# ALE (moving meshes, Stokes): prescribed wall motion with an exact solution at
# the Taylor-Hood rates and an area that stays 3 pi / 4; rigid translation and
# rotation of the whole domain reproduce the fixed-domain errors; a free drop
# relaxes at the small-amplitude rate n sigma / (2 eta R), and its area is
# conserved to an error of order 1 in dt.
set(MOVING ${TOPOFEM_PYTHON} ${S}/check_moving_mesh.py)
topofem_shell_words(MOVING_SH ${MOVING})
topofem_add_scene_test(stokes_ale_expanding_annulus ${S}/ale_expanding_annulus.prm)
topofem_add_scene_test(stokes_ale_expanding_annulus_level3 ${S}/ale_expanding_annulus_level3.prm)
set(B ${CMAKE_CURRENT_BINARY_DIR})
topofem_shell_words(ANNULUS_RUNS ${B}/stokes_ale_expanding_annulus ${B}/stokes_ale_expanding_annulus_level3 .)
topofem_add_scene_test(stokes_ale_expanding_annulus_level4 ${S}/ale_expanding_annulus_level4.prm
  CHECK sh -c "${MOVING_SH} rates 'u L2 error' --min 2.8 ${ANNULUS_RUNS} && ${MOVING_SH} rates 'u H1 error' --min 1.8 ${ANNULUS_RUNS} && ${MOVING_SH} rates 'p L2 error' --min 1.8 ${ANNULUS_RUNS} && ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/check_table.py statistics.csv 'Relative volume change' --min=-1e-10 --max 1e-10")
set_tests_properties(stokes_ale_expanding_annulus_level4 PROPERTIES
  DEPENDS "stokes_ale_expanding_annulus;stokes_ale_expanding_annulus_level3")
# (and the cells keep their shape: distortion 1 to round-off)
foreach(motion translation rotation)
  topofem_add_scene_test(stokes_ale_rigid_${motion}_fixed ${S}/ale_rigid_${motion}_fixed.prm)
endforeach()
foreach(motion translation rotation rotation_elastic)
  string(REGEX REPLACE "_elastic$" "" fixed ${motion})
  topofem_add_scene_test(stokes_ale_rigid_${motion} ${S}/ale_rigid_${motion}.prm
    CHECK sh -c "${MOVING_SH} same . ${B}/stokes_ale_rigid_${fixed}_fixed/convergence.csv 'u L2 error' 'u H1 error' 'p L2 error' --rtol 1e-8 && ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/check_table.py statistics.csv 'Max distortion' --max 1.000001")
  set_tests_properties(stokes_ale_rigid_${motion} PROPERTIES DEPENDS stokes_ale_rigid_${fixed}_fixed)
endforeach()
topofem_add_scene_test(stokes_ale_drop_mode2 ${S}/ale_drop_mode2.prm
  CHECK ${MOVING} mode-rate . --mode 2 --tolerance 0.01)
topofem_add_scene_test(stokes_ale_drop_mode3 ${S}/ale_drop_mode3.prm
  CHECK ${MOVING} mode-rate . --mode 3 --tolerance 0.01)
# The same drop on a mesh adapted every 20 steps (level 2 up to 4): the same rate, on more cells.
topofem_add_scene_test(stokes_ale_drop_mode3_adaptive ${S}/ale_drop_mode3_adaptive.prm
  CHECK sh -c "${MOVING_SH} mode-rate . --mode 3 --tolerance 0.01 && ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/check_table.py statistics.csv Cells --min 300 --rows 1")
foreach(dt 0.04 0.02)
  topofem_add_scene_test(stokes_ale_drop_mode3_dt${dt} ${S}/ale_drop_mode3_dt${dt}.prm)
endforeach()
add_test(NAME stokes_ale_drop_area_order
  COMMAND ${MOVING} rates "Relative volume change" --min 0.9
          ${B}/stokes_ale_drop_mode3_dt0.04 ${B}/stokes_ale_drop_mode3_dt0.02 ${B}/stokes_ale_drop_mode3)
set_tests_properties(stokes_ale_drop_area_order PROPERTIES
  DEPENDS "stokes_ale_drop_mode3;stokes_ale_drop_mode3_dt0.04;stokes_ale_drop_mode3_dt0.02")
topofem_add_scene_test(stokes_ale_drop_3d_mode2 ${S}/ale_drop_3d_mode2.prm
  CHECK ${MOVING} mode-rate . --dimension 3 --mode 2 --tolerance 0.03)
# Two processes: the same drop.
topofem_add_scene_test(stokes_ale_drop_mode3_mpi2 ${S}/ale_drop_mode3.prm NPROC 2
  CHECK ${MOVING} same . ${B}/stokes_ale_drop_mode3 "Surface mode cos" "Volume" "Min Jacobian ratio" --rtol 1e-8)
set_tests_properties(stokes_ale_drop_mode3_mpi2 PROPERTIES DEPENDS stokes_ale_drop_mode3 PROCESSORS 2)
topofem_add_scene_test(stokes_ale_drop_3d_mode2_mpi2 ${S}/ale_drop_3d_mode2.prm NPROC 2
  CHECK ${MOVING} same . ${B}/stokes_ale_drop_3d_mode2 "Surface mode cos" "Volume" "Min Jacobian ratio" --rtol 1e-8)
set_tests_properties(stokes_ale_drop_3d_mode2_mpi2 PROPERTIES DEPENDS stokes_ale_drop_3d_mode2 PROCESSORS 2)
# Bad moving-mesh input (Stokes and the active fluid): named entry, nothing written.
add_test(NAME stokes_ale_bad_input COMMAND ${S}/bad_input_moving_mesh.sh $<TARGET_FILE:topofem> ${B}/ale_bad_input)

# Checkpoint/restart of the moving-mesh (ALE) Stokes run: 20 steps at once and 10 + 10 with a
# restart give identical statistics and frames, also on 2 processes; changed parameters and
# checkpoints of a steady run are refused.
add_test(NAME stokes_ale_restart COMMAND ${S}/restart_moving.sh $<TARGET_FILE:topofem> ${B}/ale_restart ${S})
add_test(NAME stokes_ale_restart_mpi2
         COMMAND ${S}/restart_moving.sh $<TARGET_FILE:topofem> ${B}/ale_restart_mpi2 ${S}
                 mpirun --allow-run-as-root --oversubscribe -np 2)
set_tests_properties(stokes_ale_restart_mpi2 PROPERTIES PROCESSORS 2)
# SIGKILL at arbitrary moments of the moving-mesh run, resumed with Resume = auto: the
# uninterrupted statistics bit for bit (wall time excepted), every indexed frame complete.
add_test(NAME stokes_ale_sigkill_resume COMMAND ${S}/sigkill_resume_moving.sh $<TARGET_FILE:topofem> ${B}/ale_sigkill_resume ${S})
set_tests_properties(stokes_ale_sigkill_resume PROPERTIES TIMEOUT 600)

# Mesh-quality stops (distortion, det J) at the times the exact deformations predict.
add_test(NAME stokes_ale_mesh_quality_stop
         COMMAND ${S}/ale_mesh_quality_stop.sh $<TARGET_FILE:topofem> ${B}/ale_mesh_quality_stop ${S})
