# core/render — characters and compositing (paper §6). Reads PNG art (core/io/ImageFile), writes video (core/io/VideoWriter) and
# reads and writes character packs (zip via core/io/ZipArchive).
coart_core_module(render DEPS io lipsync model SOURCES
  Character.h Character.cpp
  MouthShapes.h MouthShapes.cpp
  FeatherMask.h FeatherMask.cpp
  StateMapping.h StateMapping.cpp
  StateCrossFade.h StateCrossFade.cpp
  Compositor.h Compositor.cpp
  CharacterFolder.h CharacterFolder.cpp
  CharacterCodec.h CharacterCodec.cpp
  CharacterPack.h CharacterPack.cpp
  VideoCharacter.h VideoCharacter.cpp
  VideoSamples.h VideoSamples.cpp
  CharacterSheet.h CharacterSheet.cpp
  CurvesCsv.h CurvesCsv.cpp
  FrameWriter.h FrameWriter.cpp
  RenderCurves.h RenderCurves.cpp
  AlphaResize.h AlphaResize.cpp
  SampleArt.h SampleArt.cpp
  CharacterEditing.h CharacterEditing.cpp)
