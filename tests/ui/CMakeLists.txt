# test_ui: the studio's panels for N frames on a headless ImGui context with the mock renderer (no window, no GL).
file(GLOB UI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_ui ${UI_TEST_SOURCES})
target_link_libraries(test_ui PRIVATE mocapblend_studio_lib GTest::gtest GTest::gtest_main)
target_include_directories(test_ui PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(test_ui PRIVATE ${PROJECT_WARNINGS} -UNDEBUG)
target_compile_definitions(test_ui PRIVATE
  MOCAPBLEND_SHARED_DATA="${MOCAPBLEND_SHARED_DATA}"
  MOCAPBLEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOCAPBLEND_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(test_ui DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)
