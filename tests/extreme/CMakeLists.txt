# Stress suite (verification.md §E): each case is stable and converging, or stops cleanly with an
# explained message and no NaN in its outputs. The active fluid's cases E1-E5 are in
# tests/active_fluid (active_fluid_e1_* ... _e5_*); E6 for the vertex model and the spring
# lattice are here. Names start with "extreme_".
set(S ${CMAKE_CURRENT_SOURCE_DIR})
set(B ${CMAKE_CURRENT_BINARY_DIR})
set(EXTREME ${TOPOFEM_PYTHON} ${S}/check_extreme.py)
topofem_shell_words(EXTREME_SH ${EXTREME})

topofem_add_scene_test(extreme_vertex_large_traction ${S}/vertex_large_traction.prm
  CHECK sh -c "${EXTREME_SH} vertex-valid --min-t1 50 && ${EXTREME_SH} finite-data")
add_test(NAME extreme_vertex_tearing_traction
         COMMAND ${S}/clean_stop.sh $<TARGET_FILE:topofem> ${S}/vertex_tearing_traction.prm ${B}/vertex_tearing_traction
                 "is inverted" "lower it")
topofem_add_scene_test(extreme_lattice_stretch_two_oversized_steps ${S}/lattice_stretch_two_oversized_steps.prm
  CHECK sh -c "${EXTREME_SH} energy-descent && ${EXTREME_SH} finite-data")
topofem_add_scene_test(extreme_lattice_contraction_half ${S}/lattice_contraction_half.prm
  CHECK sh -c "${EXTREME_SH} energy-descent --converged && ${EXTREME_SH} finite-data")
add_test(NAME extreme_lattice_overdamped_unstable_step
         COMMAND ${S}/clean_stop.sh $<TARGET_FILE:topofem> ${S}/lattice_overdamped_unstable_step.prm
                 ${B}/lattice_overdamped_unstable_step "diverged" "no relaxed shape is written")
add_test(NAME extreme_nematic_runaway_step
         COMMAND ${S}/clean_stop.sh $<TARGET_FILE:topofem> ${S}/nematic_runaway_step.prm ${B}/nematic_runaway_step
                 "Q ran away" "use a smaller 'Time step' or the adaptive step")
