# test_kill: SIGKILLs `retarget`, `export-masks`, `place-markers` and the studio's save at random moments (writes
# slowed down by MOCAPBLEND_TEST_SLOW_WRITE_MS) and checks that what is on disk is the old set or the new one.
add_executable(test_kill test_kill.cpp)
target_link_libraries(test_kill PRIVATE mocapblend_studio_lib GTest::gtest)
target_include_directories(test_kill PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_options(test_kill PRIVATE ${PROJECT_WARNINGS} -Wno-restrict -UNDEBUG)
target_compile_definitions(test_kill PRIVATE MOCAPBLEND_CLI="$<TARGET_FILE:mocapblend>")
add_dependencies(test_kill mocapblend)
gtest_discover_tests(test_kill DISCOVERY_TIMEOUT 60 PROPERTIES LABELS kill)
