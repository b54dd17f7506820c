# What `cmake --install` puts where (FHS), and the same layout in the build tree, which is how the programs find
# their data from wherever they run (core/io/DataPaths.h: PREFIX/bin/coart reads PREFIX/share/coart-studio):
#
#   bin/coart, bin/coart-studio
#   lib/x86_64-linux-gnu/coart-studio/coart-media.so  the media plugin, loaded on first use (COART_PLUGIN_DIR)
#   lib/x86_64-linux-gnu/coart-studio/coart-video-file.so  the video-file plugin (FFmpeg alone), the same way
#   share/coart-studio/characters/NAME/…           the bundled characters (characters/ of the source tree)
#   share/coart-studio/templates/default.json     the default template (`coart template default`, at build time)
#   share/doc/coart-studio/                       README, CHANGELOG, docs/ (user guide, CLI reference, formats)
#
# The paths are fixed, not GNUInstallDirs' variables: DataPaths finds the data one level above bin/, so a
# prefix that moved bin/ or share/ elsewhere would break the lookup it exists for.

set(COART_STAGE_DATA "${PROJECT_BINARY_DIR}/share/coart-studio")
set(COART_STAGE_DOC "${PROJECT_BINARY_DIR}/share/doc")

# The build tree as a prefix: build/bin/coart and build/tests/test_x read build/share/coart-studio, whose
# characters are the source tree's (a link, so an edit to the art shows without a rebuild).
file(MAKE_DIRECTORY "${COART_STAGE_DATA}/templates" "${COART_STAGE_DOC}")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/characters" "${COART_STAGE_DATA}/characters" SYMBOLIC)
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/docs" "${COART_STAGE_DOC}/coart-studio" SYMBOLIC)

# Files the programs make for the package, at build time. coart_data is part of `all`, and of `make demo`'s
# targets (Makefile).
add_custom_command(OUTPUT "${COART_STAGE_DATA}/templates/default.json"
  COMMAND coart template default --out "${COART_STAGE_DATA}/templates/default.json"
  DEPENDS coart
  COMMENT "Writing the default template (coart template default)"
  VERBATIM)
add_custom_target(coart_data ALL DEPENDS "${COART_STAGE_DATA}/templates/default.json")

install(TARGETS coart coart-studio RUNTIME DESTINATION bin)
# A private plugin, not a library others link, in a folder of its own (dpkg-shlibdeps still reads its needs).
install(TARGETS coart_media coart_video_file LIBRARY DESTINATION "${COART_PLUGIN_DIR}")
# characters/tools holds the script that drew pip: source, not data.
install(DIRECTORY characters/ DESTINATION share/coart-studio/characters PATTERN tools EXCLUDE)
install(FILES "${COART_STAGE_DATA}/templates/default.json" DESTINATION share/coart-studio/templates)
install(DIRECTORY docs/ DESTINATION share/doc/coart-studio)
install(FILES README.md CHANGELOG.md DESTINATION share/doc/coart-studio)


# The example project the studio's start page opens (share/coart-studio/example/): made by the program itself, as
# a user would with the command line — a synthetic actor's training session, the actor trained from it, the bundled
# pip imported, an unseen performance analysed and recorded as a take — and that performance's video beside it for
# the live preview. Grey video at 15 fps keeps the clips inside the project small (13 MB, against 73 MB for the
# demo's colour session at 30 fps) and the build step at about 10 s. The take carries a voice, so that pip talks
# as well as emotes: dist/example/voice.flac, the words "Hello, I am Pip. Every drawing of my mouth follows your
# voice: watch me talk." spoken by espeak-ng (`espeak-ng -v en-us -s 150 -w voice.wav "…"`, then `ffmpeg -i
# voice.wav -ar 16000 -ac 1 -c:a flac voice.flac`), its mouth cues made by the phonetic recogniser, which needs
# no speech model at build time (docs/lipsync.md).
set(example_work "${PROJECT_BINARY_DIR}/example-work")
set(example_dir "${COART_STAGE_DATA}/example")
add_custom_command(OUTPUT "${example_dir}/example.coart" "${example_dir}/performance.mkv"
  COMMAND "${CMAKE_COMMAND}" -E rm -rf "${example_work}"
  COMMAND coart synth session --identity 3 --seed 1 --markers --fps 15 --grey --out "${example_work}/session"
  COMMAND coart synth performance --identity 3 --seed 2 --seconds 6 --markers --grey --out "${example_work}/performance"
  COMMAND coart new "${example_work}/example.coart"
  COMMAND coart train "${example_work}/example.coart" --actor synth-3 --session "${example_work}/session/manifest.json"
          --folds 0
  COMMAND coart character import "${example_work}/example.coart" "${PROJECT_SOURCE_DIR}/characters/pip"
  COMMAND coart analyze "${example_work}/example.coart" "${example_work}/performance/performance.mkv"
          --actor synth-3 --take performance --audio "${PROJECT_SOURCE_DIR}/dist/example/voice.flac" --lipsync
          --recognizer phonetic
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${example_dir}"
  # A -wal or -shm left beside an older example (a program that opened it in place) must not meet the new file.
  COMMAND "${CMAKE_COMMAND}" -E rm -f "${example_dir}/example.coart-wal" "${example_dir}/example.coart-shm"
  COMMAND "${CMAKE_COMMAND}" -E copy "${example_work}/example.coart" "${example_dir}/example.coart"
  COMMAND "${CMAKE_COMMAND}" -E copy "${example_work}/performance/performance.mkv" "${example_dir}/performance.mkv"
  COMMAND "${CMAKE_COMMAND}" -E rm -rf "${example_work}"
  DEPENDS coart "${PROJECT_SOURCE_DIR}/dist/example/voice.flac"
  COMMENT "Making the example project (coart synth, train, character import, analyze --take)"
  VERBATIM)
add_custom_target(coart_example ALL DEPENDS "${example_dir}/example.coart")
install(FILES "${example_dir}/example.coart" "${example_dir}/performance.mkv" DESTINATION share/coart-studio/example)
