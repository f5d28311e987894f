# End-to-end tests of the real `mocapblend` binary on real files (the bundled sample it writes, the shared data).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_cli ${sources})
target_link_libraries(test_cli PRIVATE GTest::gtest GTest::gtest_main)
target_include_directories(test_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
# -Wno-restrict: GCC 12's false -Wrestrict in std::string concatenation at -O3 (GCC bug 105329), as in ../CMakeLists.txt
target_compile_options(test_cli PRIVATE ${PROJECT_WARNINGS} -Wno-restrict)
target_compile_definitions(test_cli PRIVATE
  MOCAPBLEND_CLI="$<TARGET_FILE:mocapblend>"
  MOCAPBLEND_SHARED_DATA="${MOCAPBLEND_SHARED_DATA}"
  MOCAPBLEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli mocapblend)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
