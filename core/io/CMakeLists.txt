target_sources(coart_core PRIVATE
  FrameSource.h FrameSource.cpp)
target_link_libraries(coart_core PUBLIC opencv_imgcodecs opencv_videoio)
