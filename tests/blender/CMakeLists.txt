# The glTF export checked in Blender: the .glb of the bundled sample imported by Blender's own glTF importer (Debian's
# blender 3.4, run headless), its shape keys and action compared with the CSV of the same solve. Without blender the
# checks skip (exit 77), and fail under CI (scripts/debian-packages.txt lists blender and python3-numpy).
set(BLENDER_CHECK_OUT ${CMAKE_CURRENT_BINARY_DIR}/take)
set(BLENDER_CHECK sh ${CMAKE_CURRENT_SOURCE_DIR}/run_blender_check.sh)
add_test(NAME blender_gltf_export COMMAND ${BLENDER_CHECK} export $<TARGET_FILE:mocapblend> ${BLENDER_CHECK_OUT})
set_tests_properties(blender_gltf_export PROPERTIES FIXTURES_SETUP blender_files LABELS blender)
add_test(NAME blender_gltf_import COMMAND ${BLENDER_CHECK} check ${BLENDER_CHECK_OUT})
add_test(NAME blender_gltf_detects_mismatch COMMAND ${BLENDER_CHECK} detects-mismatch ${BLENDER_CHECK_OUT})
set_tests_properties(blender_gltf_import blender_gltf_detects_mismatch PROPERTIES
                     FIXTURES_REQUIRED blender_files SKIP_RETURN_CODE 77 LABELS blender TIMEOUT 300)
