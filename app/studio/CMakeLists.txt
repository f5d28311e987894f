# mocapblend_studio_lib: the studio's window-independent logic and panels (Dear ImGui, no window);
# mocapblend-studio: the GLFW window, the ImGui backends and the main loop.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET GLOBAL glfw3)  # the window; only the studio links it
find_package(nlohmann_json REQUIRED) # studio.json (studio_settings.cpp)

# Every .cpp here except the window's own files (main.cpp, studio_window.cpp) is window-independent logic: the
# studio, its panels (panels/: free functions over a context) and its tools (tools/: paint, markers, camera).
file(GLOB STUDIO_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/panels/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
list(REMOVE_ITEM STUDIO_LIB_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/studio_window.cpp)
add_library(mocapblend_studio_lib STATIC ${STUDIO_LIB_SOURCES})
target_include_directories(mocapblend_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(mocapblend_studio_lib PRIVATE nlohmann_json::nlohmann_json)
# Debian's libimgui.a holds the GLFW and OpenGL3 backends: it needs glfw, and dl for its GL loader.
target_link_libraries(mocapblend_studio_lib PUBLIC mocapblend_render PkgConfig::IMGUI PkgConfig::GLFW3
                      PkgConfig::EPOXY Threads::Threads ${CMAKE_DL_LIBS})
target_compile_options(mocapblend_studio_lib PRIVATE ${PROJECT_WARNINGS})
# GLFW must not pull in GL/gl.h: epoxy provides the GL declarations.
target_compile_definitions(mocapblend_studio_lib PUBLIC GLFW_INCLUDE_NONE)

add_executable(mocapblend-studio main.cpp studio_window.cpp)
target_link_libraries(mocapblend-studio PRIVATE mocapblend_studio_lib)
target_compile_options(mocapblend-studio PRIVATE ${PROJECT_WARNINGS})
# Shaders beside the binary, so a build tree runs anywhere; the source tree is the fallback.
add_custom_command(TARGET mocapblend-studio POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/shaders $<TARGET_FILE_DIR:mocapblend-studio>/shaders
  COMMENT "Copying shaders beside mocapblend-studio")
