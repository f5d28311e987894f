find_package(benchmark REQUIRED)
find_library(ALGLIB_LIBRARY alglib REQUIRED)
find_path(ALGLIB_INCLUDE_DIR optimization.h PATH_SUFFIXES libalglib REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(DLIB REQUIRED IMPORTED_TARGET dlib-1)

function(mocapblend_add_bench name)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    return()
  endif()
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE benchmark::benchmark)
  # -Wno-restrict: GCC 12's false -Wrestrict in std::string concatenation at -O3 (GCC bug 105329), as in tests/
  target_compile_options(${name} PRIVATE ${PROJECT_WARNINGS} -Wno-restrict)
  target_compile_definitions(${name} PRIVATE MOCAPBLEND_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
endfunction()

mocapblend_add_bench(solver_bench solver_bench_problem.cpp alglib_qp_peer.cpp dlib_qp_peer.cpp)
if(TARGET solver_bench)
  # DLIB_LDFLAGS_OTHER (libblas, ...) again as libraries: the imported target passes them as link options ahead of
  # the objects, where --as-needed drops them, and Debian's dlib is built with DLIB_USE_BLAS (cblas_dgemv).
  target_link_libraries(solver_bench PRIVATE mocapblend_solver ${ALGLIB_LIBRARY} PkgConfig::DLIB ${DLIB_LDFLAGS_OTHER})
  target_include_directories(solver_bench PRIVATE ${ALGLIB_INCLUDE_DIR})
endif()
# the engine's benchmarks
foreach(name engine_bench paint_bench retarget_bench export_bench formats_bench studio_feedback_bench basis_bench
             mask_suggestion_bench)
  mocapblend_add_bench(${name})
  if(TARGET ${name})
    target_link_libraries(${name} PRIVATE mocapblend_engine)
  endif()
endforeach()
foreach(name export_bench mask_suggestion_bench)
  if(TARGET ${name})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # ict_fixture.h
  endif()
endforeach()

# The figures of docs/RESULTS.md (a program, not a benchmark): needs ../shared/data and the CLI.
add_executable(animface_results results/animface_results.cpp results/plot_png.cpp)
target_link_libraries(animface_results PRIVATE mocapblend_engine)
target_include_directories(animface_results PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${CMAKE_CURRENT_SOURCE_DIR}/results)
target_compile_options(animface_results PRIVATE ${PROJECT_WARNINGS} -Wno-restrict -Wno-missing-field-initializers)
target_compile_definitions(animface_results PRIVATE MOCAPBLEND_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  MOCAPBLEND_CLI="$<TARGET_FILE:mocapblend>")
add_dependencies(animface_results mocapblend)
find_package(nlohmann_json REQUIRED)
target_link_libraries(animface_results PRIVATE nlohmann_json::nlohmann_json)
add_executable(figure2_results results/figure2_results.cpp results/plot_png.cpp)
target_link_libraries(figure2_results PRIVATE mocapblend_engine nlohmann_json::nlohmann_json)
target_include_directories(figure2_results PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${CMAKE_CURRENT_SOURCE_DIR}/results)
target_compile_options(figure2_results PRIVATE ${PROJECT_WARNINGS} -Wno-restrict -Wno-missing-field-initializers)
target_compile_definitions(figure2_results PRIVATE MOCAPBLEND_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
