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
