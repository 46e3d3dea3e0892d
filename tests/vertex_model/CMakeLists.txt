# Vertex-model tests: numbers from theory (verification.md §C), exact identities
# and invariants. Unit tests link the library; scene tests run a .prm and check
# its statistics with /usr/bin/python3.

set(VM_LIBS topofem_vertex_model topofem_core)

add_executable(vertex_scene_driver scene_driver.cc)
deal_ii_setup_target(vertex_scene_driver)
target_link_libraries(vertex_scene_driver -Wl,--no-as-needed ${VM_LIBS} -Wl,--as-needed)

# vertex_scene_test(name scene.prm CHECK command... [LABELS ...]) as
# topofem_add_scene_test, but run by vertex_scene_driver.
function(vertex_scene_test name scene)
  cmake_parse_arguments(T "" "" "CHECK;LABELS" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  string(REPLACE "@OUT@" "${out}" check "${T_CHECK}")
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DSCENE=${scene}
                   "-DRUN=$<TARGET_FILE:vertex_scene_driver>" "-DCHECK=${check}"
                   -P ${CMAKE_SOURCE_DIR}/tests/run_scene.cmake)
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

topofem_add_unit_test(vertex_geometry_and_forces geometry_and_forces.cc LIBRARIES ${VM_LIBS})
topofem_add_unit_test(vertex_rotation rotation.cc LIBRARIES ${VM_LIBS})
topofem_add_unit_test(vertex_t1_transitions t1_transitions.cc LIBRARIES ${VM_LIBS})
topofem_add_unit_test(vertex_readers readers.cc LIBRARIES ${VM_LIBS})
