# Comparison against meshfree results (issue 6): readers of every shipped
# reference format, exact point evaluation of TopoFEM output, differences on
# constructed data, and TopoFEM against TopoSPAM's M1 frames.
set(S ${CMAKE_CURRENT_SOURCE_DIR})
set(B ${CMAKE_CURRENT_BINARY_DIR})
set(CHECK ${TOPOFEM_PYTHON} ${S}/check_compare.py)
set(LIBS topofem_compare topofem_fem topofem_core VTK::IOXML VTK::CommonCore VTK::CommonDataModel)

topofem_add_unit_test(compare_readers readers.cc LIBRARIES ${LIBS})
topofem_add_unit_test(compare_metrics metrics.cc LIBRARIES ${LIBS})
topofem_add_unit_test(compare_cell_statistics cell_statistics.cc LIBRARIES ${LIBS})
topofem_add_unit_test(compare_fem_evaluation fem_evaluation.cc LIBRARIES ${LIBS})
# The same on 2 processes: each writes its piece of the mesh, both evaluate all of it.
add_test(NAME compare_fem_evaluation_mpi2
         COMMAND mpirun --allow-run-as-root --oversubscribe -np 2 $<TARGET_FILE:test_compare_fem_evaluation>)
# 3 pieces, read by 3 processes and by 2 (one of them reads two pieces).
add_test(NAME compare_fem_evaluation_mpi3
         COMMAND mpirun --allow-run-as-root --oversubscribe -np 3 $<TARGET_FILE:test_compare_fem_evaluation>)

# TopoSPAM's own resolution change (M1, Gd 36 -> 54 at their 18^2 common
# particles): the reference README's 1.3% (p) and 3.3% (v, as is); and, with
# the velocity up to its uniform part (a null mode on the periodic domain), the
# change the comparison below uses.
topofem_add_scene_test(compare_topospam_resolution_as_is ${S}/resolution_as_is.prm
  CHECK ${CHECK} particles 324 -- near polarity 0.013 0.0005 -- near velocity 0.033 0.0005)
topofem_add_scene_test(compare_topospam_resolution ${CMAKE_SOURCE_DIR}/prm/compare_topospam_resolution.prm
  CHECK ${CHECK} particles 324)

# TopoFEM (16^2 Q2 cells) against TopoSPAM for M1 at t = 0.5. TopoFEM's level 4
# is within 0.1% (v) of its level 6 (doc/performance.md), about 25x closer than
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

# Vertex-model frames compared by cell statistics. A frame against itself: zero.
set(ORGANOID ${CMAKE_SOURCE_DIR}/../shared/reference/topospam/vertex_model/organoid_run)
topofem_add_scene_test(compare_cells_self ${S}/cells_self.prm
  CHECK ${CHECK} all-max 1e-12 -- value junctions "Rotation angle" 0 1e-6)
# A frame against a copy moved by rotation 0.4 about (1, -2, 0.5) and translation (0.3, -1.2, 2):
# every statistic equal (to round-off), the junctions equal after the removal, the motion
# recovered; the spherical areas of either frame sum to 4 pi R^2 (10 digits, as statistics.csv).
add_test(NAME compare_cells_rigid_motion_copy
         COMMAND ${TOPOFEM_PYTHON} ${S}/rigid_copy.py ${ORGANOID}/frame_100.json ${B}/moved_frame_100.json)
configure_file(${S}/cells_rigid_motion.prm.in ${B}/cells_rigid_motion.prm @ONLY)
topofem_add_scene_test(compare_cells_rigid_motion ${B}/cells_rigid_motion.prm
  CHECK ${CHECK} all-max 1e-12
        -- value junctions "Rotation angle" 0.4 1e-12
        -- value junctions "Rotation axis x" "1/sqrt(5.25)" 1e-9 -- value junctions "Rotation axis y" "-2/sqrt(5.25)" 1e-9
        -- value junctions "Rotation axis z" "0.5/sqrt(5.25)" 1e-9
        -- value junctions "Translation x" 0.3 1e-9 -- value junctions "Translation y" -1.2 1e-9
        -- value junctions "Translation z" 2 1e-9
        -- value area "Meshfree mean" "4*pi*row('radius','Meshfree mean')**2/200" 1e-9
        -- value area "FEM mean" "4*pi*row('radius','FEM mean')**2/200" 1e-9
        -- files cells.csv difference.vtp maps/cell_statistics.png)
set_tests_properties(compare_cells_rigid_motion PROPERTIES DEPENDS compare_cells_rigid_motion_copy)

# TopoSPAM's organoid at t = 200 against TopoFEM's run of the same runcard (the vertex model
# runs first). Asserted are identities only: the mean neighbour count of a closed trivalent
# network, 6 - 12/Nc (Euler); the radius of both, sqrt(Nc A0 / 4 pi) (the sphere constraint);
# and TopoFEM's frame evaluated by the comparison gives TopoFEM's own statistics at t = 200
# (W, polarity and rotational order, shape index mean and std, mean area; 10 digits).
if(TARGET topofem_vertex_model)
  topofem_add_scene_test(compare_organoid_topospam ${CMAKE_SOURCE_DIR}/prm/compare_organoid_topospam.prm
    CHECK ${CHECK} value neighbours "Meshfree mean" "6-12/200" 1e-12 -- value neighbours "FEM mean" "6-12/200" 1e-12
          -- value radius "Meshfree mean" "sqrt(200/(4*pi))" 1e-9 -- value radius "FEM mean" "sqrt(200/(4*pi))" 1e-8
          -- run-statistics fem_run/statistics 200 1e-9 "energy:FEM mean=energy"
             "polarity order:FEM mean=polarity order" "rotational order:FEM mean=rotational order"
             "shape index:FEM mean=mean shape index" "shape index:FEM std=shape index std" "area:FEM mean=mean area"
          -- files cells.csv difference.vtp maps/cell_statistics.png)
  # The same two runs at t = 0, both relaxed from random200v1 before any noise: the spherical
  # cell areas of either sum to 4 pi R^2, Euler's 6 - 12/Nc.
  configure_file(${S}/organoid_start.prm.in ${B}/organoid_start.prm @ONLY)
  topofem_add_scene_test(compare_organoid_start ${B}/organoid_start.prm
    CHECK ${CHECK} value area "Meshfree mean" "4*pi*row('radius','Meshfree mean')**2/200" 1e-9
          -- value area "FEM mean" "4*pi*row('radius','FEM mean')**2/200" 1e-9
          -- value neighbours "Meshfree mean" "6-12/200" 1e-12 -- value neighbours "FEM mean" "6-12/200" 1e-12)
  set_tests_properties(compare_organoid_start PROPERTIES DEPENDS compare_organoid_topospam)
endif()

# 3D maps: slices of a 9^3 lattice (lattice_3d.py). The mid-plane with the 'auto' thickness
# (the lattice spacing) holds one layer, 81 particles; the plane x = 0.25 of thickness 0.3 three.
add_test(NAME compare_maps_3d_lattice COMMAND ${TOPOFEM_PYTHON} ${S}/lattice_3d.py ${B})
configure_file(${S}/maps_3d.prm.in ${B}/maps_3d.prm @ONLY)
configure_file(${S}/maps_3d_plane.prm.in ${B}/maps_3d_plane.prm @ONLY)
topofem_add_scene_test(compare_maps_3d ${B}/maps_3d.prm
  CHECK ${CHECK} particles 729 -- files maps/density.png maps/velocity.png -- slice density 81 -- slice velocity 81)
topofem_add_scene_test(compare_maps_3d_plane ${B}/maps_3d_plane.prm
  CHECK ${CHECK} files maps/density.png maps/velocity.png -- slice density 243 -- slice velocity 243)
set_tests_properties(compare_maps_3d compare_maps_3d_plane PROPERTIES DEPENDS compare_maps_3d_lattice)
