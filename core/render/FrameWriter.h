#pragma once
// FrameWriter — where rendered frames go: an H.264 MP4 (fourcc avc1 through OpenCV's FFmpeg backend, mp4v when the
// encoder is unavailable) for a path ending in .mp4, otherwise a folder of PNGs frame_00000.png, … (created).
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <string>

namespace coart {

class FrameWriter {
public:
    /// Throws coart::Error when the file or folder cannot be created, or no MP4 encoder opens.
    FrameWriter(const std::filesystem::path& out, double fps, cv::Size size);

    /// `frame`: BGR or BGRA of the writer's size (BGRA keeps its alpha in PNGs and is flattened over white in
    /// video). Throws coart::Error naming the frame when it cannot be written.
    void write(const cv::Mat& frame);

    bool isVideo() const { return video_.isOpened(); }
    std::string fourcc() const { return fourcc_; } ///< "avc1", "mp4v" or "" for PNGs
    int written() const { return count_; }

private:
    std::filesystem::path out_;
    cv::Size size_;
    cv::VideoWriter video_;
    std::string fourcc_;
    int count_ = 0;
};

} // namespace coart
