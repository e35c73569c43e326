# Helpers shared by every module: warnings, sanitizers, aliases, dependency guard.

function(bodyfollow_apply_flags target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(BODYFOLLOW_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(BODYFOLLOW_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# bodyfollow_module(<name> SOURCES ... DEPENDS ...): library bodyfollow_<name>, alias
# bodyfollow::<name>, public headers under src/<name>/include.
function(bodyfollow_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(bodyfollow_${name} ${ARG_SOURCES})
  add_library(bodyfollow::${name} ALIAS bodyfollow_${name})
  target_include_directories(bodyfollow_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(bodyfollow_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  bodyfollow_apply_flags(bodyfollow_${name})
endfunction()

# Fails configuration when <target> links anything outside ALLOWED (DESIGN.md module rules).
function(bodyfollow_check_links_only target)
  cmake_parse_arguments(ARG "" "" "ALLOWED" ${ARGN})
  foreach(prop LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(libs ${target} ${prop})
    if(NOT libs)
      continue()
    endif()
    foreach(lib IN LISTS libs)
      if(NOT lib IN_LIST ARG_ALLOWED)
        message(FATAL_ERROR "${target} may link only [${ARG_ALLOWED}] but links '${lib}' "
                            "(${prop}); see DESIGN.md, module rules")
      endif()
    endforeach()
  endforeach()
endfunction()
