# The executables, thin over the libraries: coart (CLI), coart-studio (GUI), coart-bench (benchmarks).

add_executable(coart)
target_sources(coart PRIVATE
  coart/main.cpp
  coart/Commands.h
  coart/CmdTemplate.cpp
  coart/CmdDemo.cpp
  coart/CmdTrain.cpp
  coart/AnalysisSource.h
  coart/CmdAnalyze.cpp
  coart/CmdEval.cpp
  coart/CmdSynth.cpp
  coart/CmdAlign.cpp
  coart/CharacterSource.h
  coart/CmdCharacter.cpp
  coart/CmdRender.cpp
  coart/CmdNew.cpp
  coart/CmdInfo.cpp
  coart/CmdExport.cpp
  coart/CmdImport.cpp)
# coart::svg for the SVG rasteriser (QtSvg) that character art needs, no widgets; coart::toy (and so the
# synthetic actor) for `coart demo` and `coart synth`.
target_link_libraries(coart PRIVATE coart::core coart::db coart::svg coart::toy CLI11::CLI11)
coart_target_warnings(coart)
target_sources(coart PRIVATE coart/CmdOscMapping.cpp) # live output over OSC (core/live)
# Characters from layered drawings (core/art) and from an actor's clips (db/VideoExtraction).
target_sources(coart PRIVATE coart/CmdCharacterLayered.cpp coart/CmdCharacterExtract.cpp)
# Takes (issue 14) and training sessions built from one's own footage (issue 15).
target_sources(coart PRIVATE coart/CurvesOutput.h coart/RenderOutput.h coart/CmdTake.cpp coart/CmdSession.cpp)
# The voice: mouth cues from audio (issue 25, core/audio, core/lipsync).
target_sources(coart PRIVATE coart/CmdLipsync.cpp coart/VoiceOptions.h)

add_executable(coart-studio studio/main.cpp)
target_link_libraries(coart-studio PRIVATE coart::ui)
coart_target_warnings(coart-studio)

if(COART_BUILD_BENCH)
  add_executable(coart-bench)
  target_sources(coart-bench PRIVATE
    bench/main.cpp
    bench/BenchTrain.cpp
    bench/BenchSynth.cpp
    bench/BenchFace.cpp
    bench/BenchFacePhoto.h
    bench/BenchFacePhoto.cpp
    bench/BenchRender.cpp
    bench/BenchDb.cpp
    bench/BenchActor.cpp
    bench/BenchStudio.cpp)
  # The benchmarks' fixtures read photos and write clips with OpenCV directly (opencv_imgcodecs, opencv_videoio).
  target_link_libraries(coart-bench PRIVATE coart::core coart::db coart::toy benchmark::benchmark opencv_imgcodecs
                        opencv_videoio)
  # BM_OscSendFrame's receiver socket is a liblo server.
  target_sources(coart-bench PRIVATE bench/BenchLive.cpp bench/BenchPipeline.cpp)
  target_link_libraries(coart-bench PRIVATE liblo::lo)
  # BM_ReadOpenRaster / BM_ImportLayeredOra: layered art import (core/art).
  target_sources(coart-bench PRIVATE bench/BenchArt.cpp)
  coart_target_warnings(coart-bench)
endif()
