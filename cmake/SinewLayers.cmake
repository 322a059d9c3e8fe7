# SPDX-License-Identifier: BSD-3-Clause
# The layers of sinew as CMake targets. The table of layers and of what each may use is the one in
# docs/architecture.md (between the sinew-layers markers); this file reads it, so the diagram and
# the build cannot disagree.
#
#   sinew_add_layer(<name> [HEADER_ONLY] [SOURCES src...] [DEPS layer...]
#                   [PUBLIC_LIBS lib...] [PRIVATE_LIBS lib...])
#
# declares the target sinew_<name> (alias sinew::sinew_<name>): a shared library of SOURCES, or an
# interface target when HEADER_ONLY, linking the layers in DEPS publicly. A DEPS entry that is not
# below <name> in the table (upward, sideways, unknown) is a configure error naming both layers.
# Third-party libraries go in PUBLIC_LIBS / PRIVATE_LIBS, never in DEPS.
include_guard(GLOBAL)

if(NOT SINEW_LAYERS_TABLE)
  set(SINEW_LAYERS_TABLE "${CMAKE_CURRENT_LIST_DIR}/../docs/architecture.md")
endif()

# Reads the table once into global properties: SINEW_LAYERS (names, lowest first) and
# SINEW_LAYER_USES_<name> (the layers <name> uses directly).
function(_sinew_read_layer_table)
  get_property(done GLOBAL PROPERTY SINEW_LAYERS SET)
  if(done)
    return()
  endif()
  set_property(DIRECTORY "${CMAKE_SOURCE_DIR}" APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${SINEW_LAYERS_TABLE}")
  file(STRINGS "${SINEW_LAYERS_TABLE}" lines)
  set(inside FALSE)
  set(layers "")
  foreach(line IN LISTS lines)
    if(line MATCHES "sinew-layers: begin")
      set(inside TRUE)
    elseif(line MATCHES "sinew-layers: end")
      set(inside FALSE)
    elseif(inside AND line MATCHES "^\\| `([a-z_]+)` \\|([^|]*)\\|")
      set(name "${CMAKE_MATCH_1}")
      string(REGEX MATCHALL "`[a-z_]+`" uses "${CMAKE_MATCH_2}")
      string(REPLACE "`" "" uses "${uses}")
      foreach(u IN LISTS uses)
        if(NOT u IN_LIST layers)
          message(FATAL_ERROR "${SINEW_LAYERS_TABLE}: layer ${name} uses ${u}, which is not listed above it")
        endif()
      endforeach()
      list(APPEND layers "${name}")
      set_property(GLOBAL PROPERTY SINEW_LAYER_USES_${name} "${uses}")
    endif()
  endforeach()
  if(NOT layers)
    message(FATAL_ERROR "${SINEW_LAYERS_TABLE}: no layer table between the sinew-layers markers")
  endif()
  set_property(GLOBAL PROPERTY SINEW_LAYERS "${layers}")
endfunction()

# out = every layer that <name> may use, directly or through the layers it uses.
function(sinew_layer_allowed name out)
  _sinew_read_layer_table()
  get_property(pending GLOBAL PROPERTY SINEW_LAYER_USES_${name})
  set(seen "")
  while(pending)
    list(POP_FRONT pending u)
    if(NOT u IN_LIST seen)
      list(APPEND seen "${u}")
      get_property(more GLOBAL PROPERTY SINEW_LAYER_USES_${u})
      list(APPEND pending ${more})
    endif()
  endwhile()
  set(${out} "${seen}" PARENT_SCOPE)
endfunction()

function(sinew_add_layer name)
  cmake_parse_arguments(L "HEADER_ONLY" "" "SOURCES;DEPS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  _sinew_read_layer_table()
  get_property(SINEW_LAYERS GLOBAL PROPERTY SINEW_LAYERS)
  if(NOT name IN_LIST SINEW_LAYERS)
    message(FATAL_ERROR "sinew_add_layer(${name}): ${name} is not a layer of docs/architecture.md "
                        "(layers: ${SINEW_LAYERS})")
  endif()
  sinew_layer_allowed(${name} allowed)
  foreach(dep IN LISTS L_DEPS)
    if(NOT dep IN_LIST allowed)
      message(FATAL_ERROR "sinew_add_layer(${name}): layer ${name} may not use layer ${dep} "
                          "(docs/architecture.md: ${name} may use ${allowed})")
    endif()
  endforeach()
  set(target sinew_${name})
  list(TRANSFORM L_DEPS PREPEND sinew_ OUTPUT_VARIABLE dep_targets)
  if(L_HEADER_ONLY)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} INTERFACE ${dep_targets} ${L_PUBLIC_LIBS})
  else()
    add_library(${target} SHARED ${L_SOURCES})
    target_include_directories(${target} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} PUBLIC ${dep_targets} ${L_PUBLIC_LIBS}
                                    PRIVATE ${L_PRIVATE_LIBS} $<BUILD_INTERFACE:sinew_flags>)
    # calls between a library's own functions may be inlined (no ELF interposition)
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
    # export sinew's symbols only (cmake/sinew.map): Eigen's instantiations stay inside the library
    set_target_properties(${target} PROPERTIES CXX_VISIBILITY_PRESET default VISIBILITY_INLINES_HIDDEN OFF
                                               LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/sinew.map)
    target_link_options(${target} PRIVATE -Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/sinew.map)
    set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  endif()
  add_library(sinew::${target} ALIAS ${target})
  set_property(TARGET ${target} PROPERTY EXPORT_NAME ${target})
  install(TARGETS ${target} EXPORT sinewTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set_property(GLOBAL APPEND PROPERTY SINEW_LAYER_TARGETS ${target})
endfunction()
