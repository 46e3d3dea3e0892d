# Spring-lattice tests (verification.md §D). Names start with "lattice_" so that
# `ctest -R lattice` selects them.
set(libs topofem_spring_lattice topofem_core)
topofem_add_unit_test(lattice_topospam_dome topospam_dome.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_topospam_replay topospam_replay.cc LIBRARIES ${libs})


topofem_add_unit_test(lattice_affine affine.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_cone cone.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_swelling swelling.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_bilayer bilayer.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_curvature curvature.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_relaxers relaxers.cc LIBRARIES ${libs})

set(check ${TOPOFEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_scene.py)
function(lattice_scene_test name scene)
  topofem_add_scene_test(${name} ${CMAKE_SOURCE_DIR}/prm/${scene} ${ARGN})
endfunction()

lattice_scene_test(lattice_scene_cone cone.prm CHECK ${check} cone 1.25 1 2)
lattice_scene_test(lattice_scene_dome_topospam dome_topospam.prm CHECK ${check} converged)
lattice_scene_test(lattice_scene_sphere_cap_swelling sphere_cap_swelling.prm CHECK ${check} sphere 1 0.02
                   LABELS benchmark)
foreach(scene econe_saddle hyperbolic_swelling corrugated leg_disc_evagination wing_disc_pattern)
  lattice_scene_test(lattice_scene_${scene} ${scene}.prm CHECK ${check} converged LABELS benchmark)
endforeach()
topofem_add_unit_test(lattice_inputs inputs.cc LIBRARIES ${libs})

# Performance (benchmarks/spring_lattice): ~2 minutes, not part of CI.
topofem_add_unit_test(lattice_benchmark ${CMAKE_SOURCE_DIR}/benchmarks/spring_lattice/lattice_benchmark.cc
                      LIBRARIES ${libs} LABELS benchmark)
target_include_directories(test_lattice_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
topofem_add_unit_test(lattice_viscosity viscosity.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_gradient gradient.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_resume resume.cc LIBRARIES ${libs})
add_test(NAME lattice_sigkill_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sigkill_resume.sh $<TARGET_FILE:topofem>
                                             ${CMAKE_CURRENT_BINARY_DIR}/sigkill_resume ${CMAKE_CURRENT_SOURCE_DIR})
