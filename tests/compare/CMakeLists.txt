# Comparison against meshfree results (issue 6): readers of every shipped
# reference format, exact point evaluation of TopoFEM output, differences on
# constructed data, and TopoFEM against TopoSPAM's M1 frames.
set(S ${CMAKE_CURRENT_SOURCE_DIR})
set(B ${CMAKE_CURRENT_BINARY_DIR})
set(CHECK ${TOPOFEM_PYTHON} ${S}/check_compare.py)
set(LIBS topofem_compare topofem_fem topofem_core VTK::IOXML VTK::CommonCore VTK::CommonDataModel)

topofem_add_unit_test(compare_readers readers.cc LIBRARIES ${LIBS})
topofem_add_unit_test(compare_metrics metrics.cc LIBRARIES ${LIBS})
topofem_add_unit_test(compare_fem_evaluation fem_evaluation.cc LIBRARIES ${LIBS})
# The same on 2 processes: each writes its piece of the mesh, both evaluate all of it.
add_test(NAME compare_fem_evaluation_mpi2
         COMMAND mpirun --allow-run-as-root --oversubscribe -np 2 $<TARGET_FILE:test_compare_fem_evaluation>)

# TopoSPAM's own resolution change (M1, Gd 36 -> 54 at their 18^2 common
# particles): the reference README's 1.3% (p) and 3.3% (v, as is); and, with
# the velocity up to its uniform part (a null mode on the periodic domain), the
# change the comparison below uses.
topofem_add_scene_test(compare_topospam_resolution_as_is ${S}/resolution_as_is.prm
  CHECK ${CHECK} particles 324 -- near polarity 0.013 0.0005 -- near velocity 0.033 0.0005)
topofem_add_scene_test(compare_topospam_resolution ${CMAKE_SOURCE_DIR}/prm/compare_topospam_resolution.prm
  CHECK ${CHECK} particles 324)

# TopoFEM (16^2 Q2 cells) against TopoSPAM for M1 at t = 0.5. TopoFEM's level 4
# is within 0.2% (v) of its level 6 (doc/performance.md), about 15x closer than
# TopoSPAM's own Gd 36 -> 54 change, so the difference is TopoSPAM's error. Its
# Gd = 54 frame must differ less than its Gd = 36 frame (it converges towards
# TopoFEM) and by no more than its own Gd 36 -> 54 change (the level that change
# suggests; the bound on the Gd = 54 error for an order >= 1.71): p, v (up to its
# uniform part), and the pressure (TopoFEM's Pi + f against TopoSPAM's
# 04-Pressure + 21-FrankEnergy, up to a constant).
topofem_add_scene_test(compare_m1_topospam_gd54 ${CMAKE_SOURCE_DIR}/prm/compare_m1_topospam.prm
  CHECK ${CHECK} particles 2916 -- files difference.vtp maps/polarity.png maps/velocity.png maps/pressure.png)
configure_file(${S}/m1_gd36.prm.in ${B}/m1_gd36.prm @ONLY)
topofem_add_scene_test(compare_m1_topospam_gd36 ${B}/m1_gd36.prm
  CHECK ${CHECK} particles 1296
        -- converging ${B}/compare_m1_topospam_gd54 ${B}/compare_topospam_resolution 1 polarity velocity pressure)
set_tests_properties(compare_m1_topospam_gd36 PROPERTIES
  DEPENDS "compare_m1_topospam_gd54;compare_topospam_resolution")

# The comparison of a TopoFEM run with itself: its output nodes (as particles,
# every copy on every patch, periodic edges included) against the same frame.
configure_file(${S}/self.prm.in ${B}/self.prm @ONLY)
topofem_add_scene_test(compare_self ${B}/self.prm
  CHECK ${CHECK} max polarity 1e-12 -- max velocity 1e-12 -- max pressure 1e-12)
set_tests_properties(compare_self PROPERTIES DEPENDS compare_m1_topospam_gd54)

# The M1 comparison on 2 processes (the TopoFEM run and the evaluation split)
# gives the serial numbers.
topofem_add_scene_test(compare_m1_topospam_gd54_mpi2 ${S}/m1_no_maps.prm NPROC 2
  CHECK ${CHECK} same-as ${B}/compare_m1_topospam_gd54 1e-5)
set_tests_properties(compare_m1_topospam_gd54_mpi2 PROPERTIES DEPENDS compare_m1_topospam_gd54)

# Bad input: file, line, entry; non-zero exit; nothing written.
foreach(part 1 2)
  add_test(NAME compare_bad_input_${part} COMMAND ${S}/bad_input.sh $<TARGET_FILE:topofem> ${B}/bad_input_${part} ${part})
endforeach()

# Scattered-data interpolation of a meshfree frame (the start of a FEM run from a snapshot).
topofem_add_unit_test(compare_meshfree_function meshfree_function.cc LIBRARIES ${LIBS})

# Rigid-motion removal in a scene: TopoSPAM's dome nodes against a copy moved by
# a known rotation and translation compare to round-off.
configure_file(${S}/rigid_motion.prm.in ${B}/rigid_motion.prm @ONLY)
add_test(NAME compare_rigid_motion_copy
         COMMAND ${TOPOFEM_PYTHON} ${S}/rigid_copy.py
                 ${CMAKE_SOURCE_DIR}/../shared/reference/topospam/spring_lattice_dome/nodes_final_topospam.csv ${B}/moved.csv)
topofem_add_scene_test(compare_rigid_motion ${B}/rigid_motion.prm CHECK ${CHECK} max positions 1e-12)
set_tests_properties(compare_rigid_motion PROPERTIES DEPENDS compare_rigid_motion_copy)
