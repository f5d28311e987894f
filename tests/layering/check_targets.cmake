# check_targets.cmake: the layer libraries' CMake targets keep the dependency direction (solver <- engine <- app).
#   cmake -DTARGETS_FILE=<file> -DSOURCE_DIR=<source tree> -P check_targets.cmake
# TARGETS_FILE has one line per target and property, `target|PROPERTY|value` (value: the raw CMake list, generator
# expressions unevaluated; "@SOURCE_DIR@" stands for SOURCE_DIR). tests/layering/CMakeLists.txt writes it from the
# real targets; fixtures/bad_targets.txt is a bad graph the check must reject.
# Rules (LINK_LIBRARIES and INTERFACE_LINK_LIBRARIES, PRIVATE links included):
#   mocapblend_solver links nothing of the engine, the app, GL, GLFW or ImGui;
#   mocapblend_engine links nothing of the app, GL, GLFW or ImGui (no epoxy, no glm either);
#   mocapblend_render links neither GLFW nor ImGui nor the studio (the window is app/studio's);
#   no layer hands its users (INTERFACE_INCLUDE_DIRECTORIES) a folder that is app/, the source root, or any folder
#   holding studio/ or cli/.
# Prints one line per offence and fails; prints "layer targets keep solver <- engine <- app" otherwise.
cmake_minimum_required(VERSION 3.25)

if(NOT TARGETS_FILE OR NOT EXISTS "${TARGETS_FILE}" OR NOT SOURCE_DIR)
  message(FATAL_ERROR "check_targets.cmake: pass -DTARGETS_FILE=<existing file> and -DSOURCE_DIR=<source tree>")
endif()

set(window_links "glfw|imgui|mocapblend_studio_lib|mocapblend-studio|^mocapblend$")
set(gpu_links "${window_links}|epoxy|^gl$|^opengl|glad|glew|glm|x11|mocapblend_render")
set(forbidden_mocapblend_render "${window_links}")
set(forbidden_mocapblend_engine "${gpu_links}")
set(forbidden_mocapblend_solver "${gpu_links}|mocapblend_engine|tinyobjloader|nlohmann|png|stb")

# "$<LINK_ONLY:x>", "$<BUILD_INTERFACE:x>" -> "x"; "$<INSTALL_INTERFACE:x>" -> "" (not used in a build tree).
function(plain_entry entry out)
  if(entry MATCHES "^\\$<INSTALL_INTERFACE:")
    set(entry "")
  endif()
  string(REGEX REPLACE "^\\$<(LINK_ONLY|BUILD_INTERFACE|BUILD_LOCAL_INTERFACE):(.*)>$" "\\2" entry "${entry}")
  set(${out} "${entry}" PARENT_SCOPE)
endfunction()

set(offences "")
file(STRINGS "${TARGETS_FILE}" lines)
list(LENGTH lines line_count)
if(line_count EQUAL 0)
  message(FATAL_ERROR "check_targets.cmake: ${TARGETS_FILE} lists no targets")
endif()
foreach(line IN LISTS lines)
  string(REPLACE "@SOURCE_DIR@" "${SOURCE_DIR}" line "${line}")
  if(NOT line MATCHES "^([^|]+)\\|([^|]+)\\|(.*)$")
    message(FATAL_ERROR "check_targets.cmake: ${TARGETS_FILE}: not `target|PROPERTY|value`: ${line}")
  endif()
  set(target "${CMAKE_MATCH_1}")
  set(property "${CMAKE_MATCH_2}")
  set(values "${CMAKE_MATCH_3}")
  foreach(raw IN LISTS values)
    plain_entry("${raw}" entry)
    if(entry STREQUAL "")
      continue()
    endif()
    if(property MATCHES "LINK_LIBRARIES$")
      string(TOLOWER "${entry}" lower)
      if(DEFINED forbidden_${target} AND lower MATCHES "${forbidden_${target}}")
        list(APPEND offences "${target} links ${entry} (${property})")
      endif()
    elseif(property STREQUAL "INTERFACE_INCLUDE_DIRECTORIES")
      get_filename_component(dir "${entry}" REALPATH)
      get_filename_component(app_dir "${SOURCE_DIR}/app" REALPATH)
      get_filename_component(root_dir "${SOURCE_DIR}" REALPATH)
      if(dir STREQUAL app_dir OR dir STREQUAL root_dir OR IS_DIRECTORY "${dir}/studio" OR IS_DIRECTORY "${dir}/cli"
         OR IS_DIRECTORY "${dir}/app/studio")
        list(APPEND offences "${target} exposes the include folder ${entry}: its users could include studio/ or cli/ headers")
      endif()
    endif()
  endforeach()
endforeach()

if(offences)
  list(LENGTH offences count)
  foreach(offence IN LISTS offences)
    message("${offence}")
  endforeach()
  message(FATAL_ERROR "${count} offences: the layer targets break solver <- engine <- app (docs/ARCHITECTURE.md)")
endif()
message("layer targets keep solver <- engine <- app (${line_count} properties checked)")
