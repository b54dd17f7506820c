# Fuzzing (issue 17; `make fuzz`, README "Hardening"). coart_fuzzreaders — every reader of untrusted input fed
# one input's bytes — is built in every build: tests/test_fuzz_regressions replays what the fuzzers found through
# it. The libFuzzer executables, one per reader, only with COART_FUZZ (clang, build-fuzz/).
add_library(coart_fuzzreaders STATIC FuzzReaders.h FuzzReaders.cpp)
target_link_libraries(coart_fuzzreaders PUBLIC coart::core coart::db)
# The character folder target reads the bundled character's art from the source tree.
target_compile_definitions(coart_fuzzreaders PRIVATE COART_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
coart_target_warnings(coart_fuzzreaders)

if(COART_FUZZ)
  add_library(coart_zipmutator STATIC ZipMutator.h ZipMutator.cpp)
  target_include_directories(coart_zipmutator PUBLIC "${PROJECT_SOURCE_DIR}")
  target_link_libraries(coart_zipmutator PUBLIC libzip::zip)
  coart_target_warnings(coart_zipmutator)
  set(COART_FUZZ_TARGETS session-manifest template-json character-folder character-pack actor-pack curves-csv
      truth-csv osc-mapping project-file layered-art)
  set(executables)
  foreach(t IN LISTS COART_FUZZ_TARGETS)
    add_executable(fuzz-${t} FuzzMain.cpp)
    target_compile_definitions(fuzz-${t} PRIVATE COART_FUZZ_TARGET="${t}")
    target_link_libraries(fuzz-${t} PRIVATE coart_fuzzreaders coart_zipmutator)
    target_link_options(fuzz-${t} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz-${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
    coart_target_warnings(fuzz-${t})
    list(APPEND executables fuzz-${t})
  endforeach()
  add_custom_target(coart_fuzzers DEPENDS ${executables})
endif()

if(COART_FUZZ)
  # The layered-art seeds (the program has no ORA/PSD writer of its own).
  add_executable(coart-fuzz-layered-seeds LayeredSeeds.cpp)
  target_link_libraries(coart-fuzz-layered-seeds PRIVATE coart::render coart::io ImageMagick::Magick++)
  set_target_properties(coart-fuzz-layered-seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
  coart_target_warnings(coart-fuzz-layered-seeds)
  add_dependencies(coart_fuzzers coart-fuzz-layered-seeds)
endif()
