# mocapblend_render: GL buffers, textures, shader programs and the renderer (GL caches of engine data).
# It links the engine and the GL loader (epoxy) and nothing of the window: GLFW belongs to app/studio.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET GLOBAL epoxy)
find_package(glm REQUIRED)

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mocapblend_render STATIC ${RENDER_SOURCES})
# Its headers are included as "render/<file>.h". The include folder handed to users holds only a `render` link to
# this folder, not app/ itself, so a user of the renderer cannot reach "studio/..." or "cli/..." headers through it.
set(RENDER_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${RENDER_INCLUDE_DIR})
set(render_link ${RENDER_INCLUDE_DIR}/render)
set(render_link_target "")
if(IS_SYMLINK ${render_link})
  file(READ_SYMLINK ${render_link} render_link_target)
endif()
if(NOT render_link_target STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  if(IS_SYMLINK ${render_link})
    file(REMOVE ${render_link})
  elseif(EXISTS ${render_link})
    file(REMOVE_RECURSE ${render_link})
  endif()
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${render_link} SYMBOLIC)
endif()
target_include_directories(mocapblend_render PUBLIC ${RENDER_INCLUDE_DIR})
target_link_libraries(mocapblend_render PUBLIC mocapblend_engine PkgConfig::EPOXY glm::glm)
target_compile_options(mocapblend_render PRIVATE ${PROJECT_WARNINGS})
# The source tree's shaders, used when no shaders/ folder sits beside the binary.
target_compile_definitions(mocapblend_render PRIVATE MOCAPBLEND_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
