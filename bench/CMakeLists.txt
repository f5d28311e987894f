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
foreach(name engine_bench paint_bench retarget_bench export_bench formats_bench studio_feedback_bench basis_bench)
  mocapblend_add_bench(${name})
  if(TARGET ${name})
    target_link_libraries(${name} PRIVATE mocapblend_engine)
  endif()
endforeach()
if(TARGET export_bench)
  target_include_directories(export_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # ict_fixture.h
endif()
