#pragma once
// VideoWriter — writes 8-bit frames to a video file through OpenCV's FFmpeg backend, with errors that name the
// file. The codec follows the extension: .mkv / .avi → FFV1 (lossless: training clips, tests, ground truth),
// .mp4 → H.264 (fourcc avc1, for exports people watch; mp4v when no H.264 encoder is available).
#include <opencv2/core.hpp>

#include <filesystem>
#include <memory>
#include <string>

namespace coart {

namespace media {
class Writer; // core/io/VideoBackend.h: OpenCV's cv::VideoWriter, in the media plugin
}

class VideoWriter {
public:
    /// Opens `path` for frames of `size` (CV_8UC3 BGR when `colour`, else CV_8UC1) at `fps` frames per second.
    /// Throws coart::Error naming the file for a bad size or fps, an unknown extension, or when the file cannot
    /// be opened for writing (missing folder, no permission, codec unavailable).
    VideoWriter(const std::filesystem::path& path, cv::Size size, double fps, bool colour = true);
    ~VideoWriter();
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    /// Appends one frame; throws coart::Error when its size or type differs from the one opened.
    void write(const cv::Mat& frame);
    /// Finishes the file (also done by the destructor); throws coart::Error when the file ended up missing or empty.
    void close();

    int frames() const { return frames_; }
    const std::filesystem::path& path() const { return path_; }
    const std::string& fourcc() const { return fourcc_; } ///< the codec that opened, e.g. "FFV1", "avc1"

private:
    std::filesystem::path path_;
    cv::Size size_;
    bool colour_;
    int frames_ = 0;
    std::string fourcc_;
    std::unique_ptr<media::Writer> writer_;
};

} // namespace coart
