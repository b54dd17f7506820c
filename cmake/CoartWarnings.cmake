# coart_target_warnings(target): the project's warning set, errors in CI.
function(coart_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 at -O3 reports false -Wrestrict / -Wstringop-overread inside libstdc++'s string concatenation and
    # Eigen::umeyama (GCC bugs 105329, 105651): they point into system headers, not at project code.
    target_compile_options(${target} PRIVATE -Wno-restrict -Wno-stringop-overread)
  endif()
  if(COART_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
