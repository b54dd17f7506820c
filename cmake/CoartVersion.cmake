# The one version: project(VERSION) in the top-level CMakeLists.txt, plus the git revision when the source is a
# git checkout — "0.1.0~git20261222.143005.c1b5d4e" ("….dirty" with uncommitted changes to tracked files), or
# "0.1.0" from a tarball. core/Version.h carries it (coart --version, coart-studio --version, Help ▸ About, a new
# project's created_by), and so do the Debian package's Version field and its changelog; the AppStream release
# is PROJECT_VERSION.
#
# The revision's form is a Debian version's, so the package can carry the same string (dpkg --validate-version):
#   - "~": dpkg sorts it before the release, "0.1.0~git… < 0.1.0". project(VERSION) names the release being
#     prepared (CHANGELOG.md's entries are "Unreleased", no release is tagged), so a checkout's package is a
#     snapshot on the way to it, and the release's package upgrades it (with "+" apt would take it for a
#     downgrade).
#   - the commit's date and time (UTC, committer's, not the build's: the same commit gives the same version):
#     successive snapshots sort in commit order, which a hash alone does not;
#   - the abbreviated hash names the commit.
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
    execute_process(COMMAND "${CMAKE_COMMAND}" -E env TZ=UTC0
                            "${GIT_EXECUTABLE}" log -1 --format=%cd --date=format-local:%Y%m%d.%H%M%S HEAD
      WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE when OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    set(COART_GIT_REVISION "git${when}.${rev}")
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
  set(COART_FULL_VERSION "${PROJECT_VERSION}~${COART_GIT_REVISION}")
else()
  set(COART_FULL_VERSION "${PROJECT_VERSION}")
endif()
message(STATUS "CoArt Studio ${COART_FULL_VERSION}")
