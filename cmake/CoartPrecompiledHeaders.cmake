# Precompiled headers (COART_PCH) for a build without ccache — a fresh machine's first `make demo`.
#
# Nearly every translation unit includes, through core/io's public headers, the standard library, Eigen,
# nlohmann::json and OpenCV's core: about 180,000 of a typical file's 200,000 preprocessed lines
# (db/TakeStore.cpp: libstdc++ 107,000, Eigen 39,000, json 18,000, OpenCV 14,000), parsed again for every file.
# A precompiled header parses them once per group of targets that share the compiler flags GCC checks a PCH
# against (definitions, -fPIC):
#   - coart_io's, reused by every other core module and by coart::db (no definitions, no -fPIC);
#   - coart_svg's, reused by coart (Qt Gui's definitions and -fPIC).
# The studio's widgets (coart_ui) have none yet: `make demo NO_GUI=1`, which was measured, does not build them.
# CMake adds -Winvalid-pch, so with COART_WERROR a PCH that GCC refused would fail the build rather than be
# silently ignored.
#
# AUTO (the default) turns them on only when the build has no compiler launcher: ccache does not cache a compile
# that uses a precompiled header unless its sloppiness is relaxed (pch_defines, time_macros), so with ccache the
# compile commands stay exactly what they were and every developer's cache keeps hitting. A build with PCH can
# hide a missing #include (the PCH brought it in); the builds with ccache — the CI's among them — have none and
# catch it.
set(COART_PCH AUTO CACHE STRING "Precompiled headers: AUTO (on without a compiler launcher such as ccache), ON, OFF")
set_property(CACHE COART_PCH PROPERTY STRINGS AUTO ON OFF)
if(COART_PCH STREQUAL "AUTO")
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    set(COART_USE_PCH OFF)
  else()
    set(COART_USE_PCH ON)
  endif()
else()
  set(COART_USE_PCH ${COART_PCH})
endif()
message(STATUS "Precompiled headers: ${COART_USE_PCH} (COART_PCH=${COART_PCH})")

# The headers most files include (counted with grep over core/ db/ app/ ui/), all reachable from coart::io.
set(COART_PCH_HEADERS
  <algorithm> <array> <chrono> <cmath> <cstdint> <filesystem> <functional> <map> <memory> <optional> <sstream>
  <string> <vector>
  <Eigen/Core> <nlohmann/json.hpp> <opencv2/core.hpp> <opencv2/imgproc.hpp>)

#   coart_target_pch(target [REUSE_FROM other]): target's precompiled header — its own, or other's, which must
#   have the same definitions and -fPIC.
function(coart_target_pch target)
  cmake_parse_arguments(P "" "REUSE_FROM" "" ${ARGN})
  if(NOT COART_USE_PCH)
    return()
  endif()
  # GCC 12 loses the system-header status of libstdc++'s code that comes from a precompiled header and reports
  # the false -Wstringop-overflow and -Warray-bounds of its string concatenation's memcpy (the family of
  # CoartWarnings.cmake's -Wrestrict, GCC bug 105329) in project code: core/model/TruthCsv.cpp and
  # core/render/CharacterFolder.cpp, which build without a warning when the same headers are not precompiled.
  # Warning flags only, the code generated is the same; the builds without PCH (ccache's, CI's) keep both.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-stringop-overflow -Wno-array-bounds)
  endif()
  if(P_REUSE_FROM)
    target_precompile_headers(${target} REUSE_FROM ${P_REUSE_FROM})
  else()
    target_precompile_headers(${target} PRIVATE ${COART_PCH_HEADERS})
  endif()
endfunction()
