find_package(GTest REQUIRED)
include(GoogleTest)

# Where the real third-party data lives (beside the repository; CI has it too).
get_filename_component(MOCAPBLEND_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(MOCAPBLEND_SHARED_DATA "${MOCAPBLEND_SHARED_DATA}" CACHE PATH "Real test data (../shared/data)")

# One test executable per layer; each links exactly that layer.
function(mocapblend_add_test name layer_target)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE ${layer_target} GTest::gtest GTest::gtest_main)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  # Test builds keep asserts on, whatever the build type.
  # -Wno-restrict: GCC 12 reports a false -Wrestrict inside std::string concatenation at -O3 (GCC bug 105329)
  target_compile_options(test_${name} PRIVATE ${PROJECT_WARNINGS} -Wno-restrict -UNDEBUG)
  target_compile_definitions(test_${name} PRIVATE
    MOCAPBLEND_SHARED_DATA="${MOCAPBLEND_SHARED_DATA}"
    MOCAPBLEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MOCAPBLEND_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

find_library(ALGLIB_LIBRARY alglib)
find_path(ALGLIB_INCLUDE_DIR optimization.h PATH_SUFFIXES libalglib)

mocapblend_add_test(solver mocapblend_solver)
if(TARGET test_solver AND ALGLIB_LIBRARY)
  target_link_libraries(test_solver PRIVATE ${ALGLIB_LIBRARY})
  target_include_directories(test_solver PRIVATE ${ALGLIB_INCLUDE_DIR})
  target_compile_definitions(test_solver PRIVATE MOCAPBLEND_HAVE_ALGLIB=1)
endif()
mocapblend_add_test(engine mocapblend_engine)
add_subdirectory(layering)  # solver <- engine <- app, checked on the includes and the targets (label layering)
add_subdirectory(format)  # the C++ sources match .clang-format (label format)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
add_subdirectory(js)  # glTF export checked by the Khronos validator and three.js (node)
add_subdirectory(blender)  # glTF export imported into Blender (headless), checked against the CSV
if(TARGET mocapblend_render AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gl/CMakeLists.txt)
  add_subdirectory(ui)
  add_subdirectory(gl)
  add_subdirectory(kill)  # SIGKILLs during writes: the old set or the new one on disk
endif()
