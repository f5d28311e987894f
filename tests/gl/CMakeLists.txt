# test_gl: the real renderer and the studio in an OpenGL 3.3 core window (under xvfb-run on CI), plus the
# mocapblend-studio executable itself for the screenshot test.
file(GLOB GL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_gl ${GL_TEST_SOURCES})
target_link_libraries(test_gl PRIVATE mocapblend_studio_lib GTest::gtest GTest::gtest_main)
target_include_directories(test_gl PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/ui
                           ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(test_gl PRIVATE ${PROJECT_WARNINGS} -UNDEBUG)
target_compile_definitions(test_gl PRIVATE
  MOCAPBLEND_SHARED_DATA="${MOCAPBLEND_SHARED_DATA}"
  MOCAPBLEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOCAPBLEND_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  MOCAPBLEND_STUDIO_EXE="$<TARGET_FILE:mocapblend-studio>")
add_dependencies(test_gl mocapblend-studio)
gtest_discover_tests(test_gl DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)
