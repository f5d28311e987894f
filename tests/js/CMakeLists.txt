# The glTF export checked by real consumers: the Khronos glTF-Validator and three.js (npm packages, installed into
# tests/js/node_modules by scripts/setup.sh's `npm ci`). gltf_fixture writes the files and the engine's expected
# positions; the node checks read them. Without node or node_modules they skip (exit 77), and fail under CI.
add_executable(gltf_fixture gltf_fixture.cpp)
target_link_libraries(gltf_fixture PRIVATE mocapblend_engine)
target_include_directories(gltf_fixture PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # ict_fixture.h
find_package(nlohmann_json REQUIRED)
target_link_libraries(gltf_fixture PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(gltf_fixture PRIVATE ${PROJECT_WARNINGS} -Wno-restrict)

set(GLTF_JS_OUT ${CMAKE_CURRENT_BINARY_DIR}/gltf)
add_test(NAME gltf_js_fixture COMMAND gltf_fixture ${GLTF_JS_OUT} ${PROJECT_SOURCE_DIR} ${MOCAPBLEND_SHARED_DATA})
set_tests_properties(gltf_js_fixture PROPERTIES FIXTURES_SETUP gltf_js_files LABELS js)

foreach(name sample sample_global ict)
  add_test(NAME gltf_validator_${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_node_check.sh validate.mjs ${GLTF_JS_OUT} ${name})
  add_test(NAME gltf_three_playback_${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_node_check.sh three_playback.mjs ${GLTF_JS_OUT} ${name})
  set_tests_properties(gltf_validator_${name} gltf_three_playback_${name} PROPERTIES
                       FIXTURES_REQUIRED gltf_js_files SKIP_RETURN_CODE 77 LABELS js)
endforeach()
