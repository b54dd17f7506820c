target_sources(coart_core PRIVATE
  VideoWriter.h VideoWriter.cpp
  TextFile.h TextFile.cpp
  FrameSource.h FrameSource.cpp)
