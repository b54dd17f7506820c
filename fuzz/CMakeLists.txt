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
      truth-csv osc-mapping project-file layered-art layered-psd)
  # The readers without db, for the targets that need no project: they build and run before db does.
  add_library(coart_fuzzreaders_nodb STATIC FuzzReaders.h FuzzReaders.cpp)
  target_link_libraries(coart_fuzzreaders_nodb PUBLIC coart::render coart::live coart::art)
  target_compile_definitions(coart_fuzzreaders_nodb PRIVATE COART_FUZZ_NO_DB COART_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  coart_target_warnings(coart_fuzzreaders_nodb)
  set(executables)
  foreach(t IN LISTS COART_FUZZ_TARGETS)
    add_executable(fuzz-${t} FuzzMain.cpp)
    target_compile_definitions(fuzz-${t} PRIVATE COART_FUZZ_TARGET="${t}")
    if(t STREQUAL "actor-pack" OR t STREQUAL "project-file")
      target_link_libraries(fuzz-${t} PRIVATE coart_fuzzreaders coart_zipmutator)
    else()
      target_link_libraries(fuzz-${t} PRIVATE coart_fuzzreaders_nodb coart_zipmutator)
    endif()
    target_link_options(fuzz-${t} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz-${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
    coart_target_warnings(fuzz-${t})
    list(APPEND executables fuzz-${t})
  endforeach()
  add_custom_target(coart_fuzzers DEPENDS ${executables})
  list(FILTER executables EXCLUDE REGEX "fuzz-(actor-pack|project-file)")
  add_custom_target(coart_fuzzers_nodb DEPENDS ${executables})
endif()

if(COART_FUZZ)
  # The layered-art and layered-psd seeds (the program has no ORA/PSD writer of its own): ImageMagick's PSD, and
  # the tests' byte-by-byte PSD writer for every compression, depth and colour mode the reader knows.
  add_executable(coart-fuzz-layered-seeds LayeredSeeds.cpp "${PROJECT_SOURCE_DIR}/tests/support/PsdWriter.cpp")
  target_include_directories(coart-fuzz-layered-seeds PRIVATE "${PROJECT_SOURCE_DIR}")
  target_link_libraries(coart-fuzz-layered-seeds PRIVATE coart::render coart::io ImageMagick::Magick++ ZLIB::ZLIB
                        opencv_imgcodecs)
  set_target_properties(coart-fuzz-layered-seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
  coart_target_warnings(coart-fuzz-layered-seeds)
  add_dependencies(coart_fuzzers coart-fuzz-layered-seeds)
endif()
