file(GLOB SOLVER_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(mocapblend_solver STATIC ${SOLVER_SOURCES})
target_include_directories(mocapblend_solver PUBLIC include PRIVATE src)
target_compile_features(mocapblend_solver PUBLIC cxx_std_20)
target_link_libraries(mocapblend_solver PUBLIC Eigen3::Eigen Threads::Threads)  # nothing else, ever
# (-fopenmp-simd: only the `omp simd` reductions of the active-set scans, no OpenMP runtime)
target_compile_options(mocapblend_solver PRIVATE ${PROJECT_WARNINGS} -fopenmp-simd)
