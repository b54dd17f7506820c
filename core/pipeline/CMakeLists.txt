# core/pipeline — what ties analysis to rendering: a character video from curves or from an actor analysing a
# video first (`coart render`, the studio's File ▸ Export ▸ Character Video). The top of the order.
coart_core_module(pipeline DEPS io model face analyze render SOURCES
  CharacterVideo.h CharacterVideo.cpp
  ClipFrames.h ClipFrames.cpp)
