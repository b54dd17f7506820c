#pragma once
// VideoProbe — what a clip's media is (frame count, frame rate, frame size), read with FFmpeg (core/io/VideoFileBackend.h)
// when a clip is imported (so the project can list clips without decoding them) or added to a session being
// built (core/model/SessionBuilder.h).
#include <opencv2/core.hpp>

#include <filesystem>

namespace coart {

struct VideoInfo {
    int frameCount = 0;
    double fps = 0;
    cv::Size size;
};

/// Throws coart::Error naming the file when it cannot be opened as a video or has no frames.
VideoInfo probeVideo(const std::filesystem::path& file);

} // namespace coart
