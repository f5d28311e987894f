# A tree with the project's .clang-format, one file formatted to it and one not: scripts/check-format must fail
# and name only the bad one.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/engine/src)
configure_file(${SOURCE_DIR}/.clang-format ${WORK_DIR}/.clang-format COPYONLY)
file(WRITE ${WORK_DIR}/engine/src/good.cpp "int good() {\n  return 0;\n}\n")
file(WRITE ${WORK_DIR}/engine/src/bad.cpp "int  bad( ){return 0;}\n")
execute_process(COMMAND ${SOURCE_DIR}/scripts/check-format ${WORK_DIR} RESULT_VARIABLE result OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT result EQUAL 1)
  message(FATAL_ERROR "check-format exited ${result} on a tree with a badly formatted file (expected 1):\n${out}${err}")
endif()
if(NOT out MATCHES "1 of 2 files differ" OR NOT out MATCHES "engine/src/bad.cpp" OR out MATCHES "good.cpp")
  message(FATAL_ERROR "check-format did not name exactly engine/src/bad.cpp:\n${out}${err}")
endif()
message(STATUS "check-format named the badly formatted file: ${out}")
