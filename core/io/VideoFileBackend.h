#pragma once
// VideoFileBackend — video files read with FFmpeg directly, in a plugin of their own (core/media's
// PREFIX/COART_PLUGIN_DIR/coart-video-file.so: libavformat, libavcodec, libswscale), so that reading a video does
// not load the media plugin (core/io/MediaPlugin.h) with OpenCV's videoio and everything under it: a video's
// first frame costs FFmpeg's libraries alone. Its captures give OpenCV 4.6's FFmpeg backend's frames to the pixel —
// the same decoder, the same BGR conversion, the stream's rotation applied — and its frame rate and count
// (tests/test_videofile.cpp compares them on every kind of clip the programs read). Cameras, GStreamer pipelines
// and writing stay with VideoBackend.
//
// A capture opens files only (`open(path, cv::CAP_FFMPEG or cv::CAP_ANY)`). `get` answers CAP_PROP_FPS,
// CAP_PROP_FRAME_COUNT, CAP_PROP_FRAME_WIDTH/HEIGHT (as shown: a quarter turn swaps them), CAP_PROP_FOURCC,
// CAP_PROP_POS_FRAMES and CAP_PROP_ORIENTATION_META; `set(CAP_PROP_POS_FRAMES, i)` makes the next grab() return
// the frame shown at i / fps from the first (exact for a constant frame rate).
#include "core/io/VideoBackend.h"

#include <memory>

namespace coart::media {

class VideoFileBackend {
public:
    virtual ~VideoFileBackend() = default;
    virtual std::unique_ptr<Capture> capture() const = 0;
};

/// The plugin's backend, loading the plugin on the first call. Throws coart::Error when it cannot be loaded.
const VideoFileBackend& videoFileBackend();

/// The plugin's entry point: `extern "C" const coart::media::VideoFileBackend* coart_video_file_backend()`.
inline constexpr const char* kVideoFileBackendSymbol = "coart_video_file_backend";

} // namespace coart::media
