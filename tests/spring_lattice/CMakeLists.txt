# Spring-lattice tests (verification.md §D). Names start with "lattice_" so that
# `ctest -R lattice` selects them.
set(libs topofem_spring_lattice topofem_core)
topofem_add_unit_test(lattice_topospam_dome topospam_dome.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_topospam_replay topospam_replay.cc LIBRARIES ${libs})


add_executable(lattice_scene_driver scene_driver.cc)
deal_ii_setup_target(lattice_scene_driver)
target_link_libraries(lattice_scene_driver -Wl,--no-as-needed ${libs} -Wl,--as-needed)
topofem_add_unit_test(lattice_affine affine.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_cone cone.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_swelling swelling.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_bilayer bilayer.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_curvature curvature.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_relaxers relaxers.cc LIBRARIES ${libs})

# Scenes run through `topofem` when the FEM area is built; in subset builds
# (core;spring_lattice) through lattice_scene_driver, since the front end's
# default model (Stokes) lives in the FEM area.
set(check ${TOPOFEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_scene.py)
function(lattice_scene_test name scene)
  cmake_parse_arguments(T "" "" "CHECK;LABELS" ${ARGN})
  if(TARGET topofem_fem)
    topofem_add_scene_test(${name} ${CMAKE_SOURCE_DIR}/prm/${scene} CHECK ${T_CHECK} LABELS ${T_LABELS})
  else()
    set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DSCENE=${CMAKE_SOURCE_DIR}/prm/${scene}
                     "-DRUN=$<TARGET_FILE:lattice_scene_driver>" "-DCHECK=${T_CHECK}"
                     -P ${CMAKE_SOURCE_DIR}/tests/run_scene.cmake)
    if(T_LABELS)
      set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
    endif()
  endif()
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
