add_test(NAME core_bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:topofem>
                                      ${CMAKE_CURRENT_BINARY_DIR}/bad_input)
