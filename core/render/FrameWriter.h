#pragma once
// FrameWriter — where rendered frames go: an H.264 MP4 (core/io/VideoWriter: avc1, mp4v when the encoder is
// unavailable) for a path ending in .mp4, otherwise a folder of PNGs frame_00000.png, … (created).
#include "core/io/VideoWriter.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <memory>
#include <string>

namespace coart {

class FrameWriter {
public:
    /// Throws coart::Error when the file or folder cannot be created, or no MP4 encoder opens.
    FrameWriter(const std::filesystem::path& out, double fps, cv::Size size);

    /// `frame`: BGR or BGRA of the writer's size (BGRA keeps its alpha in PNGs and is flattened over white in
    /// video). Throws coart::Error naming the frame when it cannot be written.
    void write(const cv::Mat& frame);

    bool isVideo() const { return video_ != nullptr; }
    std::string fourcc() const { return video_ ? video_->fourcc() : std::string(); } ///< "avc1", "mp4v" or "" for PNGs
    int written() const { return count_; }

private:
    std::filesystem::path out_;
    cv::Size size_;
    std::unique_ptr<VideoWriter> video_; // the MP4 case; null for PNG frames
    int count_ = 0;
};

} // namespace coart
