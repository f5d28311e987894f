# libFuzzer targets over the engine's readers (FUZZ=ON with clang; scripts/fuzz builds and runs them), and the seed
# corpus generator. The regression inputs in regressions/<kind>/ are replayed by test_engine (FuzzRegressions).
# The targets link only the readers' sources (mocapblend_fuzz_readers), so a fuzz-only build compiles a fifth of the
# engine; the seed generator uses the writers and links the whole engine.
add_executable(mocapblend_fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(mocapblend_fuzz_seeds PRIVATE mocapblend_engine)
target_compile_options(mocapblend_fuzz_seeds PRIVATE ${PROJECT_WARNINGS})

if(NOT FUZZ)
  return()
endif()
find_package(tinyobjloader REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PNG REQUIRED)
set(ENGINE_SRC ${PROJECT_SOURCE_DIR}/engine/src)
add_library(mocapblend_fuzz_readers STATIC
  ${ENGINE_SRC}/c3d_parameters.cpp ${ENGINE_SRC}/c3d_reader.cpp ${ENGINE_SRC}/trc_reader.cpp
  ${ENGINE_SRC}/csv_take_reader.cpp ${ENGINE_SRC}/take_labels.cpp ${ENGINE_SRC}/take_line_reader.cpp
  ${ENGINE_SRC}/take_text_numbers.cpp ${ENGINE_SRC}/take_text_rows.cpp ${ENGINE_SRC}/take_units.cpp
  ${ENGINE_SRC}/obj_mesh_reader.cpp ${ENGINE_SRC}/mask_png_reader.cpp ${ENGINE_SRC}/project.cpp
  ${ENGINE_SRC}/atomic_file.cpp ${ENGINE_SRC}/file_transaction.cpp ${ENGINE_SRC}/input_file.cpp
  ${ENGINE_SRC}/printable.cpp ${ENGINE_SRC}/region_influence.cpp)  # project.cpp checks the masks' shape lists
target_include_directories(mocapblend_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/engine/include
                           PRIVATE ${ENGINE_SRC} ${STB_INCLUDE_DIR})
target_link_libraries(mocapblend_fuzz_readers PUBLIC mocapblend_solver Eigen3::Eigen Threads::Threads
                      PRIVATE tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json ${STB_LIBRARY} PNG::PNG)
target_compile_options(mocapblend_fuzz_readers PRIVATE -UNDEBUG)
foreach(kind c3d trc csv obj png project)
  add_executable(fuzz_${kind} fuzz_${kind}.cpp)
  target_link_libraries(fuzz_${kind} PRIVATE mocapblend_fuzz_readers)
  target_compile_options(fuzz_${kind} PRIVATE ${PROJECT_WARNINGS} -UNDEBUG)
  target_link_options(fuzz_${kind} PRIVATE -fsanitize=fuzzer)
endforeach()
