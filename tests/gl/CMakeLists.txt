# test_gl: the real renderer and the studio in an OpenGL 3.3 core window (under xvfb-run on CI), plus the
# mocapblend-studio executable itself for the screenshot test.
# test_gl_input (input/): real X input (XTest) and the idle studio's CPU. Each of its tests runs on a display of its
# own (xvfb-run as the test launcher): keyboard focus and a quiet display cannot be shared with the GL tests that
# run beside them and open windows of their own.
find_package(X11 REQUIRED)

function(mocapblend_add_gl_test target)
  add_executable(${target} ${ARGN})
  # (GLFW directly too: the tests open their own windows, tests/gl/gl_test_context.h)
  target_link_libraries(${target} PRIVATE mocapblend_studio_lib PkgConfig::GLFW3 GTest::gtest GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/ui
                             ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE ${PROJECT_WARNINGS} -UNDEBUG)
  target_compile_definitions(${target} PRIVATE
    MOCAPBLEND_SHARED_DATA="${MOCAPBLEND_SHARED_DATA}"
    MOCAPBLEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MOCAPBLEND_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    MOCAPBLEND_STUDIO_EXE="$<TARGET_FILE:mocapblend-studio>")
  add_dependencies(${target} mocapblend-studio)
endfunction()

file(GLOB GL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
mocapblend_add_gl_test(test_gl ${GL_TEST_SOURCES})
# Under ASan: Mesa's DRI driver is dlclosed when a GL program ends (glfwTerminate, as mocapblend-studio does), and the
# memory it still held then shows as LSan leaks from an "<unknown module>" that tests/lsan.supp cannot name. Preloaded
# into the GL tests (and the studio they start), the driver stays loaded to the end and its memory stays reachable.
set(GL_TEST_ENV "")
if(ASAN OR FUZZ)
  find_file(MESA_SWRAST_DRI swrast_dri.so PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri NO_DEFAULT_PATH)
  if(MESA_SWRAST_DRI)
    set(GL_TEST_ENV ENVIRONMENT "LD_PRELOAD=${MESA_SWRAST_DRI}")
  endif()
endif()
gtest_discover_tests(test_gl DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl ${GL_TEST_ENV})

file(GLOB GL_INPUT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/input/*.cpp)
mocapblend_add_gl_test(test_gl_input ${GL_INPUT_TEST_SOURCES})
# X11 for XTest (loaded at run time: input/x_test_input.h)
target_link_libraries(test_gl_input PRIVATE X11::X11 ${CMAKE_DL_LIBS})
set_target_properties(test_gl_input PROPERTIES CROSSCOMPILING_EMULATOR "xvfb-run;-a;-s;-screen 0 1280x800x24")
# (one at a time: concurrent `xvfb-run -a` can pick the same display number)
gtest_discover_tests(test_gl_input DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl RESOURCE_LOCK own_xvfb_display
                     ${GL_TEST_ENV})
