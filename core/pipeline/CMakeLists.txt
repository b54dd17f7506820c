# core/pipeline — what ties analysis to rendering and live output: a character video from curves or from an actor
# analysing a video first (`coart render`, the studio's File ▸ Export ▸ Character Video), frames of clips, and the
# live pipeline (capture → analysis → characters → OSC on a worker thread: the studio's live preview). The top of
# the order. With sound, a character video's MP4 gets the audio muxed in (core/audio).
coart_core_module(pipeline DEPS io audio lipsync model face analyze render live SOURCES
  CharacterVideo.h CharacterVideo.cpp
  VoicedCurves.h VoicedCurves.cpp
  ClipFrames.h ClipFrames.cpp
  LiveVoice.h LiveVoice.cpp
  VoiceTake.h VoiceTake.cpp
  LivePipeline.h LivePipeline.cpp
  ClipWriter.h ClipWriter.cpp
  FramingMonitor.h FramingMonitor.cpp)
