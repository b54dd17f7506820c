# core/audio — sound in and out: the audio track of a media file decoded to mono float at one rate, on the video's clock,
# and an audio clip muxed into a rendered MP4 as AAC (FFmpeg's libavformat/libavcodec/libswresample, private:
# nothing above sees FFmpeg's headers).
coart_core_module(audio DEPS io
  PRIVATE_LIBS FFmpeg::audio
  SOURCES
  AudioClip.h
  FfmpegHandles.h
  AudioDecoder.h AudioDecoder.cpp
  AudioMuxer.h AudioMuxer.cpp)
