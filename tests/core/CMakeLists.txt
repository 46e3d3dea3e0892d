add_test(NAME core_bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:topofem>
                                      ${CMAKE_CURRENT_BINARY_DIR}/bad_input)

# Every scene users run from prm/ is a valid scene for this build.
add_test(NAME core_scenes_validate
         COMMAND sh -c "for f in ${CMAKE_SOURCE_DIR}/prm/*.prm; do $<TARGET_FILE:topofem> --validate \"$f\" > /dev/null || { echo \"invalid scene: $f\"; exit 1; }; done")

# doc/parameters.md is what `topofem --print-parameters` prints (scripts/parameter_reference.py).
add_test(NAME core_parameter_reference
         COMMAND ${TOPOFEM_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/parameter_reference.py $<TARGET_FILE:topofem> --check)

# The tutorial (doc/tutorial/run.sh) runs end to end and its checks against theory hold:
# the active defect pair annihilates before the passive one, the organoid's Omega_z follows the
# torque balance, the cone's half-angle is within 2 degrees; its pictures are drawn.
add_test(NAME core_tutorial
         COMMAND ${CMAKE_SOURCE_DIR}/doc/tutorial/run.sh $<TARGET_FILE_DIR:topofem> ${CMAKE_CURRENT_BINARY_DIR}/tutorial)
set_tests_properties(core_tutorial PROPERTIES TIMEOUT 600)

# A full disk (simulated by a file-size limit): the run stops with exit code 2 naming the frame
# and the cause; solution.pvd indexes only complete frames.
add_test(NAME core_disk_full COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disk_full.sh $<TARGET_FILE:topofem>
                                     ${CMAKE_CURRENT_BINARY_DIR}/disk_full ${CMAKE_SOURCE_DIR})
# The disk fills up during a checkpoint write (a file-size limit lowered while the active fluid
# runs): exit 2 naming the checkpoint and the cause, the previous checkpoint stays published and
# complete, nothing incomplete is left, and a run with Resume = auto continues from it.
add_test(NAME core_disk_full_checkpoint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_checkpoint.sh $<TARGET_FILE:topofem>
                                                ${CMAKE_CURRENT_BINARY_DIR}/disk_full_checkpoint ${CMAKE_SOURCE_DIR})
# The same for the vertex model's checkpoint (state.txt), with its frame output off (its frames
# are larger than its checkpoint).
add_test(NAME core_disk_full_checkpoint_vertex_model
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_checkpoint.sh $<TARGET_FILE:topofem>
                 ${CMAKE_CURRENT_BINARY_DIR}/disk_full_checkpoint_vertex_model ${CMAKE_SOURCE_DIR} "vertex model")
# And the spring lattice's (lattice.bin, relaxation.bin; before, a failed write left the
# incomplete directory beside the published one).
add_test(NAME core_disk_full_checkpoint_spring_lattice
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_checkpoint.sh $<TARGET_FILE:topofem>
                 ${CMAKE_CURRENT_BINARY_DIR}/disk_full_checkpoint_spring_lattice ${CMAKE_SOURCE_DIR} "spring lattice")
# The disk fills up while the vertex model or the spring lattice writes a frame: exit 2 naming
# the frame and the cause, every indexed frame complete, no temporary file left.
foreach(model "vertex model" "spring lattice")
  string(REPLACE " " "_" name "${model}")
  add_test(NAME core_disk_full_frames_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_frames.sh $<TARGET_FILE:topofem>
                   ${CMAKE_CURRENT_BINARY_DIR}/disk_full_frames_${name} ${CMAKE_SOURCE_DIR} "${model}")
endforeach()

# The inputs benchmarks/fuzz found to crash, hang or escape a file reader (fuzz_regressions/):
# each, named by a scene, is refused with exit code 1 and a message naming the scene's line and
# entry and the data file; no signal, no sanitizer report, nothing written.
add_test(NAME core_fuzz_regressions
         COMMAND ${TOPOFEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions.py $<TARGET_FILE:topofem>
                 ${CMAKE_CURRENT_BINARY_DIR}/fuzz_regressions)
set_tests_properties(core_fuzz_regressions PROPERTIES TIMEOUT 600)
