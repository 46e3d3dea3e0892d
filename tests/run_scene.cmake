# Runs one scene into a fresh output directory, then its check command.
# Variables: OUT (output directory), SCENE, RUN (the topofem command line), CHECK.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
# The scene's own "Output directory" is overridden by running in OUT with a copy
# that includes the original and resets the directory.
get_filename_component(scene_abs ${SCENE} ABSOLUTE)
file(WRITE ${OUT}.prm "include ${scene_abs}\nset Output directory = ${OUT}\n")
execute_process(COMMAND ${RUN} ${OUT}.prm WORKING_DIRECTORY ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "topofem ${SCENE} failed with exit code ${rc}")
endif()
if(CHECK)
  # `sh -c "..."` takes one string: more words mean a CMake list was expanded
  # inside it, and sh would run only its first word (a check that cannot fail).
  list(GET CHECK 0 first)
  list(LENGTH CHECK words)
  if(first STREQUAL "sh" AND words GREATER 3)
    message(FATAL_ERROR "check of ${SCENE}: 'sh -c' got ${words} words; join command lists with topofem_shell_words()")
  endif()
  execute_process(COMMAND ${CHECK} WORKING_DIRECTORY ${OUT} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check of ${SCENE} failed: ${CHECK}")
  endif()
endif()
