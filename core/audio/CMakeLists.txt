# core/audio — sound in and out: the audio track of a media file decoded to mono float at one rate, on the video's clock,
# and an audio clip muxed into a rendered MP4 as AAC (FFmpeg's libavformat/libavcodec/libswresample), a clip as FLAC
# in memory, resampled, written as WAV/FLAC, and live sound — a microphone, a test tone, a file played in real time —
# through GStreamer's appsink, and a clip played through GStreamer's autoaudiosink. FFmpeg and GStreamer
# are in the media plugin (core/media), loaded on first use: these files forward to its AudioBackend.
coart_core_module(audio DEPS io
  SOURCES
  AudioClip.h
  AudioBackend.h AudioBackend.cpp
  AudioDecoder.h AudioDecoder.cpp
  AudioMuxer.h AudioMuxer.cpp
  FlacCodec.h FlacCodec.cpp
  AudioResampler.h AudioResampler.cpp
  AudioFileWriter.h AudioFileWriter.cpp
  LiveAudioSource.h LiveAudioSource.cpp
  AudioPlayer.h AudioPlayer.cpp)
