# The headless core: no GL, no GLFW, no ImGui. Sources are globbed so that each file owns one job.
find_package(tinyobjloader REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PNG REQUIRED)  # libpng-dev: 16-bit mask PNG export (stb_image_write only writes 8-bit)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
# libtinygltf-dev: header-only here, compiled once in src/gltf_tinygltf.cpp (include engine/gltf_tinygltf.h)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)

file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(mocapblend_engine STATIC ${ENGINE_SOURCES})
target_include_directories(mocapblend_engine PUBLIC include PRIVATE src ${STB_INCLUDE_DIR})
target_compile_features(mocapblend_engine PUBLIC cxx_std_20)
target_link_libraries(mocapblend_engine
  PUBLIC mocapblend_solver Eigen3::Eigen Threads::Threads
  PRIVATE tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json ${STB_LIBRARY} PNG::PNG)
target_compile_options(mocapblend_engine PRIVATE ${PROJECT_WARNINGS})
