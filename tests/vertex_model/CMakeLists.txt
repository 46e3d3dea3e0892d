# Vertex-model tests: numbers from theory (verification.md §C), exact identities
# and invariants. Unit tests link the library; scene tests run a .prm and check
# its statistics with /usr/bin/python3.

set(VM_LIBS topofem_vertex_model topofem_core)

topofem_add_unit_test(vertex_geometry_and_forces geometry_and_forces.cc LIBRARIES ${VM_LIBS})
topofem_add_unit_test(vertex_rotation rotation.cc LIBRARIES ${VM_LIBS})
topofem_add_unit_test(vertex_t1_transitions t1_transitions.cc LIBRARIES ${VM_LIBS})
topofem_add_unit_test(vertex_t2_transitions t2_transitions.cc LIBRARIES ${VM_LIBS})
topofem_add_unit_test(vertex_readers readers.cc LIBRARIES ${VM_LIBS})
topofem_add_unit_test(vertex_envelope_ldlt envelope_ldlt.cc LIBRARIES ${VM_LIBS})

set(CHECK ${TOPOFEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_statistics.py)
# Single hexagon: area deviation decays at sqrt(3) K A0 / xi = 1.2 sqrt(3).
topofem_add_scene_test(vertex_hexagon_relaxation ${CMAKE_SOURCE_DIR}/prm/hexagon_relaxation.prm
  CHECK ${CHECK} decay-rate "rms area deviation" 2.0784610 0.005)
topofem_add_unit_test(vertex_model_runs model_runs.cc LIBRARIES ${VM_LIBS})
# Linearly implicit Rosenbrock: hexagon decay rate, organoid Omega_z(t) within
# 1 % of a tight reference, torque identity.
# Rigidity transition: tension below the polygon bound, floppy ground state at p0 = 4.
topofem_add_unit_test(vertex_rigidity_transition rigidity_transition.cc LIBRARIES ${VM_LIBS})
topofem_add_unit_test(vertex_implicit_integrator implicit_integrator.cc LIBRARIES ${VM_LIBS})
# The organoid scene (TopoSPAM's runcard): Omega_z follows the torque balance
# (3/2)(Nc/Nv) F Phi/(xi R) within 4% (|c_a| < R by ~(l/2R)^2 ~ 2% and the
# moment of inertia sum (R^2 I - X X^T) is (2/3) Nv R^2 I only on average), and
# the torque identity holds to round-off at every step.
topofem_add_scene_test(vertex_organoid_rotation ${CMAKE_SOURCE_DIR}/prm/organoid_rotation.prm
  CHECK ${CHECK} rotation-rate 0.04 200 396 0.02 1 3.9894228 -- max "max torque residual" 1e-12)
# Its last frame as a rendered 3D view (scripts/render_3d.py, VTK offscreen): the tissue's
# polygons shaded by shape index with polarity arrows; not blank, the field shown, bad calls refused.
add_test(NAME vertex_render_3d
         COMMAND ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/render_check.py ${CMAKE_SOURCE_DIR}/scripts/render_3d.py
                 ${CMAKE_CURRENT_BINARY_DIR}/vertex_organoid_rotation ${CMAKE_CURRENT_BINARY_DIR}/vertex_render_3d.png)
set_tests_properties(vertex_render_3d PROPERTIES DEPENDS vertex_organoid_rotation)

# The same scene with the Rosenbrock integrator (steps capped by the frame interval 2).
topofem_add_scene_test(vertex_organoid_rotation_rosenbrock ${CMAKE_SOURCE_DIR}/prm/organoid_rotation_rosenbrock.prm
  CHECK ${CHECK} rotation-rate 0.04 200 396 0.02 1 3.9894228 -- max "max torque residual" 1e-12)

# Periodic checkpoints: SIGKILL at arbitrary moments, resumed with Resume = auto, gives the
# uninterrupted statistics.csv bit for bit (wall times excepted) and the same complete frames;
# changed parameters and a missing checkpoint are refused. Explicit Euler (1500 steps) and
# Dormand-Prince (393 steps).
add_test(NAME vertex_model_sigkill_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sigkill_resume.sh $<TARGET_FILE:topofem>
                 ${CMAKE_CURRENT_BINARY_DIR}/sigkill_resume ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME vertex_model_sigkill_resume_dormand_prince
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sigkill_resume.sh $<TARGET_FILE:topofem>
                 ${CMAKE_CURRENT_BINARY_DIR}/sigkill_resume_dormand_prince ${CMAKE_CURRENT_SOURCE_DIR}
                 Dormand-Prince 150 30)
# Rosenbrock: relaxed start, tolerance 3e-4, dense output (no frame landing), a checkpoint every
# step (~250 steps, ~60 % of them reuse the factorisation in use): a resumed run rebuilds that
# factorisation from the checkpoint (its positions and step), so it refactorises where the
# uninterrupted run does; at least one resume must continue with the rebuilt factorisation.
add_test(NAME vertex_model_sigkill_resume_rosenbrock
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sigkill_resume.sh $<TARGET_FILE:topofem>
                 ${CMAKE_CURRENT_BINARY_DIR}/sigkill_resume_rosenbrock ${CMAKE_CURRENT_SOURCE_DIR}
                 Rosenbrock 150 15
                 "  subsection Initial tissue\\n    set Relax before the run = true\\n  end\\n  subsection Time stepping\\n    set Tolerance          = 3e-4\\n    set Interpolate frames = true\\n  end\\n  subsection Checkpoint\\n    set Every steps = 1\\n  end")
set_tests_properties(vertex_model_sigkill_resume vertex_model_sigkill_resume_dormand_prince
                     vertex_model_sigkill_resume_rosenbrock PROPERTIES TIMEOUT 600)

# Benchmarks (not in CI): sources in benchmarks/vertex_model/.
topofem_add_unit_test(vertex_bench_step_cost ${CMAKE_SOURCE_DIR}/benchmarks/vertex_model/step_cost.cc
  LIBRARIES ${VM_LIBS} LABELS benchmark)
topofem_add_unit_test(vertex_bench_integrators ${CMAKE_SOURCE_DIR}/benchmarks/vertex_model/integrator_accuracy.cc
  LIBRARIES ${VM_LIBS} LABELS benchmark)
topofem_add_unit_test(vertex_bench_rigidity ${CMAKE_SOURCE_DIR}/benchmarks/vertex_model/rigidity.cc
  LIBRARIES ${VM_LIBS} LABELS benchmark)
add_test(NAME vertex_model_same_seed COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/same_seed.sh $<TARGET_FILE:topofem>
                                             ${CMAKE_CURRENT_BINARY_DIR}/same_seed ${CMAKE_CURRENT_SOURCE_DIR})
