#include "core/io/VideoWriter.h"

#include "core/Error.h"
#include "core/io/VideoBackend.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>
#include <system_error>

namespace coart {

namespace {

// The codecs to try, in order, for the file's extension.
std::vector<std::string> fourccsFor(const std::filesystem::path& path)
{
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".mkv" || ext == ".avi")
        return {"FFV1"};
    if (ext == ".mp4")
        return {"avc1", "mp4v"}; // MPEG-4 part 2 when FFmpeg has no H.264 encoder
    throw Error(path.string() + ": unsupported video extension \"" + ext + "\" (use .mkv or .avi for lossless FFV1, .mp4 for H.264)");
}

} // namespace

VideoWriter::VideoWriter(const std::filesystem::path& path, cv::Size size, double fps, bool colour)
    : path_(path), size_(size), colour_(colour), writer_(media::videoBackend().writer())
{
    if (size.width <= 0 || size.height <= 0)
        throw Error(path.string() + ": video frame size " + std::to_string(size.width) + "x" + std::to_string(size.height) + " is invalid");
    if (!(fps > 0 && fps <= 1000))
        throw Error(path.string() + ": frame rate " + std::to_string(fps) + " is outside (0, 1000]");
    const std::vector<std::string> codes = fourccsFor(path);
    const auto parent = path.parent_path();
    std::error_code ec;
    if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
        throw Error(path.string() + ": cannot write video, folder " + parent.string() + " does not exist");
    for (const auto& c : codes)
        if (writer_->open(path.string(), cv::CAP_FFMPEG, media::fourcc(c[0], c[1], c[2], c[3]), fps, size, colour) &&
            writer_->isOpened()) {
            fourcc_ = c;
            return;
        }
    throw Error(path.string() + ": cannot open for writing (permission, disk or codec problem)");
}

VideoWriter::~VideoWriter()
{
    if (writer_->isOpened())
        writer_->release();
}

void VideoWriter::write(const cv::Mat& frame)
{
    const int type = colour_ ? CV_8UC3 : CV_8UC1;
    if (frame.size() != size_ || frame.type() != type)
        throw Error(path_.string() + ": frame " + std::to_string(frames_) + " is " + std::to_string(frame.cols) + "x" +
                    std::to_string(frame.rows) + " with " + std::to_string(frame.channels()) + " channel(s), the video is " +
                    std::to_string(size_.width) + "x" + std::to_string(size_.height) + " with " + (colour_ ? "3" : "1"));
    if (!writer_->isOpened())
        throw Error(path_.string() + ": video is already closed");
    writer_->write(frame);
    ++frames_;
}

void VideoWriter::close()
{
    if (!writer_->isOpened())
        return;
    writer_->release();
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(path_, ec);
    if (ec || (frames_ > 0 && bytes == 0))
        throw Error(path_.string() + ": video was not written (missing or empty after closing)");
}

} // namespace coart
