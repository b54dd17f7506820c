# The one version: project(VERSION) in the top-level CMakeLists.txt, plus the git revision when the source is a
# git checkout — "0.1.0+g8fd40ac" ("….dirty" with uncommitted changes to tracked files), or "0.1.0" from a
# tarball. core/Version.h carries both (coart --version, coart-studio --version, Help ▸ About, a new project's
# created_by); the package and the AppStream release use PROJECT_VERSION.
#
# The revision is read when CMake configures; a commit or checkout re-runs the configure step (the git HEAD and
# its reflog are configure dependencies), and `make build` configures every time, so it does not go stale.
set(COART_GIT_REVISION "")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --short=7 HEAD
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE rev OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE rc ERROR_QUIET)
  # Only the source tree's own repository: a tarball unpacked inside some other checkout is not a checkout.
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --show-toplevel
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE top OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rc EQUAL 0 AND rev AND top)
    file(REAL_PATH "${top}" top)
    file(REAL_PATH "${PROJECT_SOURCE_DIR}" src)
  endif()
  if(rc EQUAL 0 AND rev AND top STREQUAL src)
    set(COART_GIT_REVISION "g${rev}")
    execute_process(COMMAND "${GIT_EXECUTABLE}" diff --quiet HEAD --
      WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" RESULT_VARIABLE dirty ERROR_QUIET)
    if(NOT dirty EQUAL 0)
      string(APPEND COART_GIT_REVISION ".dirty")
    endif()
    execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --absolute-git-dir
      WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE gitdir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    foreach(f HEAD logs/HEAD)
      if(EXISTS "${gitdir}/${f}")
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${gitdir}/${f}")
      endif()
    endforeach()
  endif()
endif()
if(COART_GIT_REVISION)
  set(COART_FULL_VERSION "${PROJECT_VERSION}+${COART_GIT_REVISION}")
else()
  set(COART_FULL_VERSION "${PROJECT_VERSION}")
endif()
message(STATUS "CoArt Studio ${COART_FULL_VERSION}")
