# mocapblend_render: GL buffers, textures, shader programs and the renderer (GL caches of engine data).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET GLOBAL epoxy)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET GLOBAL glfw3)
find_package(glm REQUIRED)

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mocapblend_render STATIC ${RENDER_SOURCES})
target_include_directories(mocapblend_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(mocapblend_render PUBLIC mocapblend_engine PkgConfig::EPOXY PkgConfig::GLFW3 glm::glm)
target_compile_options(mocapblend_render PRIVATE ${PROJECT_WARNINGS})
# The source tree's shaders, used when no shaders/ folder sits beside the binary.
target_compile_definitions(mocapblend_render PRIVATE MOCAPBLEND_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
# GLFW must not pull in GL/gl.h: epoxy provides the GL declarations.
target_compile_definitions(mocapblend_render PUBLIC GLFW_INCLUDE_NONE)
