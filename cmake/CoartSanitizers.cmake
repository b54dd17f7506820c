# Sanitizer builds (issue 17), each in a build folder of its own; see the README's "Hardening".
#
# COART_SANITIZE (`make sanitize`, build-sanitize/): everything — libraries, executables, tests — with
# AddressSanitizer (and LeakSanitizer) + UndefinedBehaviorSanitizer. -fno-sanitize-recover makes the first UB
# report end the process like an ASan report, so a report fails its test; float-cast-overflow (a double out of
# an int's range cast to int) is UB too but not in the compilers' default -fsanitize=undefined set.
#
# COART_FUZZ (`make fuzz`, build-fuzz/, clang only): the same sanitizers plus libFuzzer's coverage
# instrumentation (fuzzer-no-link) on every object; only the fuzz targets link libFuzzer itself (fuzz/).
option(COART_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer (make sanitize)" OFF)
option(COART_FUZZ "Build the libFuzzer targets in fuzz/ (clang; make fuzz)" OFF)
# COART_TSAN (`make tsan`, build-tsan/): ThreadSanitizer on everything we compile, for the tests whose threads
# share one project connection or frames (the worker beside the live preview, the live pipeline, the recorder).
option(COART_TSAN "Build with ThreadSanitizer (make tsan)" OFF)

set(COART_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
if(COART_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "COART_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(${COART_SANITIZER_FLAGS} -fsanitize=fuzzer-no-link)
  add_link_options(${COART_SANITIZER_FLAGS})
elseif(COART_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(COART_SANITIZE)
  add_compile_options(${COART_SANITIZER_FLAGS})
  add_link_options(${COART_SANITIZER_FLAGS})
endif()
