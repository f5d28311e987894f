# test_layering: the dependency direction (solver <- engine <- app) checked on the source tree, and on the CMake
# targets. Both run in milliseconds, with the label `layering` (ctest -L layering).

# 1. Includes: solver/ and engine/ stay headless and include nothing above them (layering_check.h has the rules).
add_executable(test_layering test_layering.cpp layering_check.cpp)
target_link_libraries(test_layering PRIVATE GTest::gtest GTest::gtest_main)
target_include_directories(test_layering PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_options(test_layering PRIVATE ${PROJECT_WARNINGS} -UNDEBUG)
target_compile_definitions(test_layering PRIVATE MOCAPBLEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_layering DISCOVERY_TIMEOUT 60 PROPERTIES LABELS layering)

# 2. Targets: what each layer's library links (LINK_LIBRARIES, INTERFACE_LINK_LIBRARIES) and the include folders it
# hands to its users (INTERFACE_INCLUDE_DIRECTORIES), written here at configure time (tests/ comes after app/ in the
# top CMakeLists.txt) and read by check_targets.cmake when the test runs. The render library must not link GLFW or
# ImGui, nor expose a folder from which studio/ or cli/ headers can be reached.
set(LAYER_TARGETS mocapblend_solver mocapblend_engine)
if(TARGET mocapblend_render)
  list(APPEND LAYER_TARGETS mocapblend_render)
endif()
set(target_lines "")
foreach(target IN LISTS LAYER_TARGETS)
  foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES INTERFACE_INCLUDE_DIRECTORIES)
    get_target_property(value ${target} ${property})
    if(NOT value)
      set(value "")
    endif()
    string(APPEND target_lines "${target}|${property}|${value}\n")
  endforeach()
endforeach()
set(LAYER_TARGETS_FILE ${CMAKE_CURRENT_BINARY_DIR}/layer_targets.txt)
file(WRITE ${LAYER_TARGETS_FILE} "${target_lines}")

set(CHECK_TARGETS -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_targets.cmake)
add_test(NAME layering_targets COMMAND ${CMAKE_COMMAND} -DTARGETS_FILE=${LAYER_TARGETS_FILE} ${CHECK_TARGETS})
# The same check on a bad graph (fixtures/bad_targets.txt): it must fail and name each offence.
add_test(NAME layering_targets_detects_bad_graph
         COMMAND ${CMAKE_COMMAND} -DTARGETS_FILE=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/bad_targets.txt ${CHECK_TARGETS})
set_tests_properties(layering_targets layering_targets_detects_bad_graph PROPERTIES LABELS layering)
set_tests_properties(layering_targets_detects_bad_graph PROPERTIES PASS_REGULAR_EXPRESSION
  "mocapblend_solver links mocapblend_engine.*mocapblend_engine links PkgConfig::EPOXY.*mocapblend_render links PkgConfig::GLFW3.*mocapblend_render links PkgConfig::IMGUI.*mocapblend_render exposes the include folder [^\n]*/app: its users.*the layer targets break")
