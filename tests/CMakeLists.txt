# One QtTest executable per module, registered with CTest and labelled by layer.
#   coart_add_test(NAME LABEL label SOURCES ... LIBS ...)
function(coart_add_test name)
  cmake_parse_arguments(T "" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  # The tests read and write video and images with OpenCV directly too, as an independent check of the programs'
  # own paths (which load videoio and imgcodecs from the media plugin, core/io/MediaPlugin.h).
  target_link_libraries(${name} PRIVATE ${T_LIBS} Qt6::Test opencv_imgcodecs opencv_videoio)
  coart_target_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  # A QSKIP shows in CTest as skipped (with QtTest's message naming the missing data), not inside a "Passed":
  # QtTest counts initTestCase/cleanupTestCase as passed, so the test is skipped when a slot skipped and none
  # failed. A failure still fails the test.
  set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "Totals: [0-9]+ passed, 0 failed, [1-9][0-9]* skipped")
  set(env "QT_QPA_PLATFORM=offscreen;COART_SOURCE_DIR=${PROJECT_SOURCE_DIR};COART_BIN_DIR=${PROJECT_BINARY_DIR}/bin")
  if(COART_SANITIZE)
    # `make sanitize`: a report ends the process (the test's or a `coart` it runs, which inherits this) with exit
    # code 86. ASan's and LSan's go to sanitizer-logs/, which the Makefile prints: a child's stderr is often
    # captured by the test, and an expected failure exit would hide a report in it. GCC 12's combined runtime
    # writes UBSan's to stderr whatever log_path says (measured), so the Makefile also counts "runtime error:" in
    # the CTest output. Third-party leaks: tests/sanitizers/lsan.supp.
    # The suite runs 2-3x slower under the sanitizers, hence the longer timeouts: CTest's, and QtTest's watchdog
    # (300 s per slot by default), which ended test_face's dlib fits on real faces at 300 s under a load of 2.
    set(logs "${PROJECT_BINARY_DIR}/sanitizer-logs")
    list(APPEND env
      "ASAN_OPTIONS=halt_on_error=1:exitcode=86:detect_leaks=1:log_path=${logs}/asan"
      "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:exitcode=86:log_path=${logs}/ubsan"
      "LSAN_OPTIONS=exitcode=86:suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp:print_suppressions=0"
      "QTEST_FUNCTION_TIMEOUT=1800000")
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 3")
  elseif(COART_TSAN)
    # `make tsan`: a data race ends the process (exit code 66) and is logged to tsan-logs/, which the Makefile
    # prints. Qt, OpenCV (with TBB) and dlib are not instrumented: the memory calls they make themselves
    # (memmove, new/delete inside Qt's and TBB's thread pools, QtTest's watchdog) are not judged
    # (ignore_noninstrumented_modules), so TSan reports what the project's code does; what remains of their own
    # synchronisation is in tests/sanitizers/tsan.supp, each entry with its reason. die_after_fork=0: the tests
    # start other programs (coart, a second writer) with QProcess, whose child starts a thread before its exec;
    # TSan would end that child, and the test with it.
    set(logs "${PROJECT_BINARY_DIR}/tsan-logs")
    list(APPEND env
      "TSAN_OPTIONS=halt_on_error=1:exitcode=66:second_deadlock_stack=1:ignore_noninstrumented_modules=1:die_after_fork=0:log_path=${logs}/tsan:suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/tsan.supp"
      "QTEST_FUNCTION_TIMEOUT=1800000")
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 5")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABEL}" TIMEOUT ${T_TIMEOUT} ENVIRONMENT "${env}")
endfunction()

coart_add_test(test_model LABEL core SOURCES test_model.cpp LIBS coart::core)
coart_add_test(test_train LABEL core SOURCES test_train.cpp LIBS coart::core coart::toy)
coart_add_test(test_analyze LABEL core SOURCES test_analyze.cpp LIBS coart::core coart::toy)
coart_add_test(test_ui LABEL ui SOURCES test_ui.cpp LIBS coart::ui)
add_dependencies(test_ui coart_example) # the start page opens it
coart_add_test(test_cli LABEL app SOURCES test_cli.cpp LIBS coart::core Qt6::Core)
add_dependencies(test_cli coart)
target_compile_definitions(test_cli PRIVATE COART_EXPECTED_VERSION="${COART_FULL_VERSION}")
coart_add_test(test_synth LABEL core SOURCES test_synth.cpp LIBS coart::core coart::synth Qt6::Core)
add_dependencies(test_synth coart)
# Training from natural footage (issue 28): the natural synthetic session, trained and analysed in process.
coart_add_test(test_natural LABEL core SOURCES test_natural.cpp LIBS coart::core coart::synth Qt6::Core)

# Canonical-frame test actor shared by the actor-level tests.
add_library(coart_testsupport STATIC support/ToyFace.h support/ToyFace.cpp)
target_link_libraries(coart_testsupport PUBLIC coart::core coart::synth)
coart_target_warnings(coart_testsupport)
coart_add_test(test_actor LABEL core SOURCES test_actor.cpp LIBS coart_testsupport)
coart_add_test(test_face LABEL core SOURCES test_face.cpp LIBS coart::core coart::synth Qt6::Core)
add_dependencies(test_face coart)
target_compile_definitions(test_face PRIVATE COART_DLIB_MODEL_PATH="${COART_DLIB_MODEL_PATH}") # DataPaths' fallback
coart_add_test(test_render LABEL core SOURCES test_render.cpp LIBS coart::core coart::svg libzip::zip)
add_dependencies(test_render coart)
# Characters in projects and character packs, through the CLI; the hostile zips are built with libzip.
coart_add_test(test_pack LABEL app SOURCES test_pack.cpp LIBS coart::core coart::db libzip::zip Qt6::Core)
add_dependencies(test_pack coart)

# db: the project file. The crash test SIGKILLs db_crash_child (a plain executable) at random moments.
coart_add_test(test_db LABEL db SOURCES test_db.cpp LIBS coart::db coart::toy opencv_videoio)
add_dependencies(test_db coart)
add_executable(db_crash_child db_crash_child.cpp)
set_target_properties(db_crash_child PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
target_link_libraries(db_crash_child PRIVATE coart::db coart::toy)
# It never touches video: without the FFmpeg libraries it starts in milliseconds, so the 200 kills stay quick.
target_link_options(db_crash_child PRIVATE -Wl,--as-needed)
coart_target_warnings(db_crash_child)
# The project file of every released schema version (tests/data/schema/, README there), the program that writes
# one, and the test that opens, migrates and round-trips each.
add_library(coart_schemafixtures STATIC support/SchemaFixtures.h support/SchemaFixtures.cpp)
target_link_libraries(coart_schemafixtures PUBLIC coart::db coart::toy opencv_videoio opencv_imgcodecs)
coart_target_warnings(coart_schemafixtures)
add_executable(make_schema_fixture make_schema_fixture.cpp)
set_target_properties(make_schema_fixture PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
target_link_libraries(make_schema_fixture PRIVATE coart_schemafixtures)
coart_target_warnings(make_schema_fixture)
coart_add_test(test_schema LABEL db SOURCES test_schema.cpp LIBS coart_schemafixtures)
coart_add_test(test_db_crash LABEL db SOURCES test_db_crash.cpp LIBS coart::db coart::toy opencv_videoio)
add_dependencies(test_db_crash db_crash_child)
coart_add_test(test_workflow LABEL app SOURCES test_workflow.cpp LIBS coart::core Qt6::Gui)
add_dependencies(test_workflow coart)
# Actor packs, "save a copy" and OpenFace-style curves, through the CLI and the db functions; hostile zips via libzip.
coart_add_test(test_actorpack LABEL app SOURCES test_actorpack.cpp LIBS coart::core coart::db libzip::zip Qt6::Core)
add_dependencies(test_actorpack coart)
# The studio's File menu on real projects; the synthetic actor and the screenshot come from the executables.
coart_add_test(test_studio_file LABEL ui SOURCES test_studio_file.cpp LIBS coart::ui)
add_dependencies(test_studio_file coart coart-studio)
# `make soak` only (label soak; `make test` leaves it out): the live preview streaming for two hours' worth of frames.
coart_add_test(soak_live LABEL soak SOURCES soak_live.cpp LIBS coart::ui TIMEOUT 21600)
add_dependencies(soak_live coart)
# QtTest's watchdog ends a slot after 5 minutes; the soak's one slot runs for as long as the stream does.
set_property(TEST soak_live APPEND PROPERTY ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=21600000")
# The studio beside other programs on one file: its file dialogs, SQLite's locks, `coart` writing, a second studio.
coart_add_test(test_studio_locks LABEL ui SOURCES test_studio_locks.cpp support/ScriptedPrompts.h LIBS coart::ui)
add_dependencies(test_studio_locks coart coart-studio)
coart_add_test(test_studio_steps LABEL ui SOURCES test_studio_steps.cpp support/ScriptedPrompts.h LIBS coart::ui)
add_dependencies(test_studio_steps coart coart_example)
coart_add_test(test_studio_video LABEL ui SOURCES test_studio_video.cpp support/ScriptedPrompts.h LIBS coart::ui)
add_dependencies(test_studio_video coart)
# The character authoring workspace: document, undo commands, editors, real drops and mouse drags.
coart_add_test(test_studio_edit LABEL ui SOURCES test_studio_edit.cpp support/ScriptedPrompts.h LIBS coart::ui coart::toy opencv_videoio)
# Live output over OSC: a liblo receiver in the test gets what the sender (and `coart analyze --osc`) sends.
coart_add_test(test_live LABEL core SOURCES test_live.cpp support/OscReceiver.h LIBS coart::core liblo::lo)
coart_add_test(test_live_cli LABEL app SOURCES test_live_cli.cpp support/OscReceiver.h LIBS coart::core liblo::lo Qt6::Core)
add_dependencies(test_live_cli coart)
# The real clip (../shared/data/real/single_face.mp4, skipped without it): neutral + smile through the CLI, dlib landmarks.
coart_add_test(test_realclip LABEL app SOURCES test_realclip.cpp LIBS coart::core Qt6::Core)
add_dependencies(test_realclip coart)
# Layered art (core/art): ORA written with libzip, PSD with ImageMagick's writer; the CLI's import-layered.
coart_add_test(test_art LABEL app SOURCES test_art.cpp LIBS coart::core coart::db libzip::zip ImageMagick::Magick++ Qt6::Core)
add_dependencies(test_art coart)
# The studio's own PSD/PSB reader: files written byte by byte (support/PsdWriter, also the fuzz seeds' writer) in
# every compression x depth x colour mode, ImageMagick's writer as a second source, malformed files, the neutral
# stand-in through `coart character import-layered`.
add_library(coart_psdwriter STATIC support/PsdWriter.h support/PsdWriter.cpp)
target_include_directories(coart_psdwriter PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(coart_psdwriter PUBLIC opencv_core PRIVATE ZLIB::ZLIB)
coart_target_warnings(coart_psdwriter)
coart_add_test(test_psd LABEL core SOURCES test_psd.cpp LIBS coart::core coart::db coart_psdwriter ImageMagick::Magick++ Qt6::Core)
add_dependencies(test_psd coart)
# Samples from video: Suggest on the synthetic actor's clips against its truth; `coart character extract`; demo.
coart_add_test(test_extract LABEL app SOURCES test_extract.cpp LIBS coart::core coart::db coart::synth libzip::zip Qt6::Core)
add_dependencies(test_extract coart)
# Frame sources (recorded: seek, truncation; live: GStreamer, real-time files, no camera) and the live pipeline.
coart_add_test(test_source LABEL core SOURCES test_source.cpp LIBS coart::core Qt6::Core)
# Video files read with FFmpeg directly (the video-file plugin): OpenCV's frames, rate and count, to the pixel.
coart_add_test(test_videofile LABEL core SOURCES test_videofile.cpp LIBS coart::core Qt6::Core)
coart_add_test(test_pipeline LABEL core SOURCES test_pipeline.cpp LIBS coart::core coart::toy Qt6::Core)
# Takes (coart analyze --take, coart take …) and sessions from one's own footage (coart session …), through the CLI.
coart_add_test(test_takes LABEL app SOURCES test_takes.cpp LIBS coart::core coart::db Qt6::Core)
add_dependencies(test_takes coart)
# The studio's live preview and take player: a synthetic actor trained through the CLI previews, records, renders.
coart_add_test(test_livepreview LABEL ui SOURCES test_livepreview.cpp support/ScriptedPrompts.h LIBS coart::ui opencv_videoio coart_speech)
add_dependencies(test_livepreview coart)
# The studio killed mid-take (issue 24): the take keeps every committed frame, the file opens clean.
coart_add_test(test_studio_crash LABEL ui SOURCES test_studio_crash.cpp support/ScriptedPrompts.h LIBS coart::ui)
add_dependencies(test_studio_crash coart)
# The take player with a take's sound and mouth cues (issue 25): playback without a sound card, cue fixes undone.
coart_add_test(test_takeplayer LABEL ui SOURCES test_takeplayer.cpp support/ScriptedPrompts.h LIBS coart::ui)
add_dependencies(test_takeplayer coart)
# The training-session wizard (issue 15) driven through its pages on the synthetic actor's footage, against
# `coart train` + `coart eval` on the same clips.
coart_add_test(test_wizard LABEL ui SOURCES test_wizard.cpp support/ScriptedPrompts.h support/CoartProcess.h LIBS coart::ui)
add_dependencies(test_wizard coart)
# What the fuzzers found (make fuzz): each input of tests/data/fuzz/TARGET/ through that target's reader, refused
# with a coart::Error.
coart_add_test(test_fuzz_regressions LABEL core SOURCES test_fuzz_regressions.cpp LIBS coart_fuzzreaders Qt6::Core)

# The install tree as the package ships it (DESTDIR staging), the installed programs, the desktop files' validators
# and the MIME database. It needs every file the install rules list, so it depends on their targets.
coart_add_test(test_install LABEL app SOURCES test_install.cpp LIBS coart::io Qt6::Core)
add_dependencies(test_install coart coart-studio coart_data coart_icons coart_debian_doc)
if(TARGET coart_man)
  add_dependencies(test_install coart_man)
endif()
if(TARGET coart_example)
  add_dependencies(test_install coart_example)
endif()
target_compile_definitions(test_install PRIVATE COART_CMAKE_COMMAND="${CMAKE_COMMAND}" COART_PLUGIN_DIR="${COART_PLUGIN_DIR}"
  COART_BUILD_DIR="${PROJECT_BINARY_DIR}" COART_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The voice (issue 25): audio decoding, voice activity, phoneme recognition, mouth cues and `coart lipsync`, on
# synthetic speech with known timing (espeak-ng) in the containers ffmpeg makes from it.
add_library(coart_speech STATIC support/EspeakSpeech.h support/EspeakSpeech.cpp)
target_link_libraries(coart_speech PUBLIC coart::lipsync PRIVATE espeak-ng::espeak-ng)
coart_target_warnings(coart_speech)
coart_add_test(test_voice LABEL core SOURCES test_voice.cpp LIBS coart::core coart::svg coart_speech Qt6::Core TIMEOUT 300)
add_dependencies(test_voice coart)
# The accuracy and speed figures of docs/lipsync.md (run by hand: build/tests/lipsync_eval).
add_executable(lipsync_eval lipsync_eval.cpp)
set_target_properties(lipsync_eval PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
target_link_libraries(lipsync_eval PRIVATE coart::lipsync coart::face coart_speech)
coart_target_warnings(lipsync_eval)
