# libFuzzer targets over the engine's readers (FUZZ=ON with clang; scripts/fuzz builds and runs them), and the seed
# corpus generator. The regression inputs in regressions/<kind>/ are replayed by test_engine (FuzzRegressions).
add_executable(mocapblend_fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(mocapblend_fuzz_seeds PRIVATE mocapblend_engine)
target_compile_options(mocapblend_fuzz_seeds PRIVATE ${PROJECT_WARNINGS})
foreach(kind c3d trc csv obj png project)
  add_executable(fuzz_${kind} fuzz_${kind}.cpp)
  target_link_libraries(fuzz_${kind} PRIVATE mocapblend_engine)
  target_compile_options(fuzz_${kind} PRIVATE ${PROJECT_WARNINGS} -UNDEBUG)
  target_link_options(fuzz_${kind} PRIVATE -fsanitize=fuzzer)
endforeach()
