# core/ — the CoArt engine, one static library per folder (OpenCV's module layout). OpenCV, Eigen, dlib; never Qt
# Widgets or SQL (no module links them, so a stray include fails to build). The declared order, lowest first:
#
#     io → audio → lipsync → model → face, synth → train → analyze → render, live → art → pipeline
#                                                                                  (svg, toy: beside, see below)
#
# A module may use only the modules it declares (DEPS), all of them earlier in the order. Static archives do not
# resolve their symbols when they are made, so each module also gets a layer check: an executable that links
# the module's whole archive (every object, used or not) with nothing but its declared dependencies. A call into
# a module that is not declared — an upward one — leaves an undefined reference and fails the normal build.
#
# coart::core aggregates the production modules, so `target_link_libraries(x coart::core)` keeps working. The
# synthetic actor (synth) and the toy evaluations and fixtures (toy) are test-and-demo code: only what links
# coart::synth / coart::toy pulls them in. coart::svg rasterises SVG art with QtSvg (Qt Gui, no widgets) for
# the CLI and the studio; it is the one core module with Qt, and not part of coart::core.

#   coart_core_module(NAME DEPS module... [LIBS public-libs...] [PRIVATE_LIBS libs...] SOURCES ...)
function(coart_core_module name)
  cmake_parse_arguments(M "" "" "DEPS;LIBS;PRIVATE_LIBS;SOURCES" ${ARGN})
  set(target coart_${name})
  add_library(${target} STATIC ${M_SOURCES})
  add_library(coart::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC "${PROJECT_SOURCE_DIR}")
  foreach(dep IN LISTS M_DEPS)
    target_link_libraries(${target} PUBLIC coart_${dep})
  endforeach()
  target_link_libraries(${target} PUBLIC ${M_LIBS} PRIVATE ${M_PRIVATE_LIBS})
  coart_target_warnings(${target})
  # The layer check (see above): built with everything else, so an undeclared dependency breaks `make build`.
  add_executable(${target}_layer_check "${PROJECT_SOURCE_DIR}/core/LayerCheck.cpp")
  set_target_properties(${target}_layer_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/layer-check")
  target_link_libraries(${target}_layer_check PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${target}>")
  target_link_options(${target}_layer_check PRIVATE -Wl,--no-undefined)
  coart_target_warnings(${target}_layer_check)
endfunction()

add_subdirectory(io)
add_subdirectory(audio)
add_subdirectory(media) # the plugin core/io and core/audio load on first use (core/media/CMakeLists.txt)
add_subdirectory(lipsync)
add_subdirectory(model)
add_subdirectory(face)
add_subdirectory(synth)
add_subdirectory(train)
add_subdirectory(analyze)
add_subdirectory(render)
add_subdirectory(live)
add_subdirectory(art)
add_subdirectory(pipeline)
add_subdirectory(svg)
add_subdirectory(toy)

add_library(coart_core INTERFACE)
add_library(coart::core ALIAS coart_core)
target_link_libraries(coart_core INTERFACE
  coart_io coart_audio coart_lipsync coart_model coart_face coart_train coart_analyze coart_render coart_live coart_art coart_pipeline)
