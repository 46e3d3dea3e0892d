# Spring-lattice tests (verification.md §D). Names start with "lattice_" so that
# `ctest -R lattice` selects them.
set(libs topofem_spring_lattice topofem_core)
topofem_add_unit_test(lattice_topospam_dome topospam_dome.cc LIBRARIES ${libs})
topofem_add_unit_test(lattice_topospam_replay topospam_replay.cc LIBRARIES ${libs})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/explore_tmp.cc)
  add_executable(explore_tmp explore_tmp.cc)
  deal_ii_setup_target(explore_tmp)
  target_link_libraries(explore_tmp ${libs})
endif()
