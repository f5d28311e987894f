# The formatting check: every C++ source matches the committed .clang-format (scripts/check-format), and the check
# itself fails on a tree with a badly formatted file (so a check that stopped looking would fail here too).
find_program(CLANG_FORMAT_14 NAMES clang-format-14 clang-format)
if(NOT CLANG_FORMAT_14)
  message(STATUS "clang-format-14 not found: the format tests are not added (scripts/debian-packages.txt lists it)")
  return()
endif()
add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format ${PROJECT_SOURCE_DIR})
add_test(NAME format_check_detects_bad_file
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/bad_tree
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_detects_bad_file.cmake)
set_tests_properties(format_check format_check_detects_bad_file PROPERTIES LABELS format)
