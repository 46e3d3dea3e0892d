# Tests assert numbers from theory, exact identities and invariants (see
# ../shared/spec/verification.md). Label slow studies "benchmark": scripts/test skips them.

set(TOPOFEM_PYTHON /usr/bin/python3)  # Debian's python3, with numpy and matplotlib

# topofem_add_unit_test(name source.cc LIBRARIES lib...): a C++ test program that
# exits non-zero when an assertion fails.
function(topofem_add_unit_test name source)
  cmake_parse_arguments(T "" "" "LIBRARIES;LABELS" ${ARGN})
  add_executable(test_${name} ${source})
  deal_ii_setup_target(test_${name})
  target_link_libraries(test_${name} -Wl,--no-as-needed ${T_LIBRARIES} -Wl,--as-needed)
  add_test(NAME ${name} COMMAND test_${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

# topofem_shell_words(out word...): the words joined into one quoted string for a
# `sh -c "..."` check (a CMake list inside a quoted string would keep its ';').
function(topofem_shell_words out)
  set(words "")
  foreach(word ${ARGN})
    string(APPEND words " '${word}'")
  endforeach()
  string(STRIP "${words}" words)
  set(${out} "${words}" PARENT_SCOPE)
endfunction()

# topofem_add_scene_test(name scene.prm [NPROC n] [CHECK command...] [LABELS ...]):
# runs `topofem scene.prm` with its output in the test's own directory, then the
# check command (run in that directory; "@OUT@" is replaced by the output directory).
function(topofem_add_scene_test name scene)
  cmake_parse_arguments(T "" "NPROC" "CHECK;LABELS" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set(run $<TARGET_FILE:topofem>)
  if(T_NPROC)
    set(run mpirun --allow-run-as-root --oversubscribe -np ${T_NPROC} ${run})
  endif()
  string(REPLACE "@OUT@" "${out}" check "${T_CHECK}")
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DSCENE=${scene} "-DRUN=${run}" "-DCHECK=${check}"
                   -P ${CMAKE_SOURCE_DIR}/tests/run_scene.cmake)
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

# Test folders and the library each needs (a partial developer build skips the others).
foreach(pair core:core mesh:fem stokes:fem fluid:fem active_fluid:active_fluid active_nematic:active_nematic vertex_model:vertex_model spring_lattice:spring_lattice extreme:spring_lattice compare:compare)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 folder)
  list(GET pair 1 library)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt AND TARGET topofem_${library})
    add_subdirectory(${folder})
  endif()
endforeach()
