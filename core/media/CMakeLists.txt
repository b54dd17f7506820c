# core/media — the heavy media libraries in one plugin, PREFIX/COART_PLUGIN_DIR/coart-media.so, which core/io and
# core/audio open on first use (core/io/MediaPlugin.h): OpenCV's videoio and imgcodecs (core/io/VideoBackend.h),
# FFmpeg's audio decoding, muxing, FLAC and resampling and GStreamer's live sound and playing
# (core/audio/AudioBackend.h). Linked into the programs, they and the ~230 libraries under them were loaded and
# relocated before main() on every run. Not a
# static module of the order: nothing links it; it uses only headers of io and audio (the interfaces, Error.h,
# AudioClip.h), so it holds no second copy of their code or state. Only its two entry points are exported.
add_library(coart_media MODULE
  OpenCvVideoBackend.cpp
  FfmpegHandles.h
  FfmpegAudio.h
  FfmpegAudioDecoder.cpp
  FfmpegAudioMuxer.cpp
  FfmpegFlacCodec.cpp
  FfmpegAudioResampler.cpp
  GstreamerChosen.h
  GstLiveAudio.cpp
  GstAudioPlayer.cpp
  MediaAudioBackend.cpp)
set_target_properties(coart_media PROPERTIES
  OUTPUT_NAME coart-media
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${COART_PLUGIN_DIR}"
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(coart_media PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(coart_media PRIVATE opencv_core opencv_imgcodecs opencv_videoio FFmpeg::audio GStreamer::app)
# Every symbol resolved at link time: a plugin that needs something the programs do not export fails the build,
# not a user's first video.
target_link_options(coart_media PRIVATE -Wl,--no-undefined)
coart_target_warnings(coart_media)

# The video-file plugin, PREFIX/COART_PLUGIN_DIR/coart-video-file.so (core/io/VideoFileBackend.h): video files
# read with FFmpeg's libavformat, libavcodec and libswscale directly, OpenCV's FFmpeg backend's frames without
# videoio: 134 shared libraries under it against the media plugin's 244, so a video's first frame does not load
# coart-media.so (docs/accuracy-and-benchmarks.md "Start-up"). OpenCV's core only for cv::Mat and cv::rotate.
add_library(coart_video_file MODULE
  FfmpegVideoFileBackend.cpp
  FfmpegHandles.h)
set_target_properties(coart_video_file PROPERTIES
  OUTPUT_NAME coart-video-file
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${COART_PLUGIN_DIR}"
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(coart_video_file PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(coart_video_file PRIVATE opencv_core FFmpeg::video)
target_link_options(coart_video_file PRIVATE -Wl,--no-undefined)
coart_target_warnings(coart_video_file)
