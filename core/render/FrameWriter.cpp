#include "core/render/FrameWriter.h"

#include "core/Error.h"
#include "core/io/ImageFile.h"
#include "core/render/Compositor.h"


#include <cstdio>

namespace coart {

FrameWriter::FrameWriter(const std::filesystem::path& out, double fps, cv::Size size) : out_(out), size_(size)
{
    if (size.width <= 0 || size.height <= 0)
        throw Error(out.string() + ": frame size is not positive");
    if (out.extension() == ".mp4" || out.extension() == ".MP4") {
        // H.264 wants even dimensions; callers choose the size, so say so instead of letting FFmpeg fail.
        if (size.width % 2 || size.height % 2)
            throw Error(out.string() + ": MP4 frames need an even width and height, got " +
                        std::to_string(size.width) + "x" + std::to_string(size.height));
        video_ = std::make_unique<VideoWriter>(out, size, fps);
        return;
    }
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (!std::filesystem::is_directory(out))
        throw Error(out.string() + ": cannot create the folder for PNG frames");
}

void FrameWriter::write(const cv::Mat& frame)
{
    if (frame.size() != size_ || (frame.type() != CV_8UC3 && frame.type() != CV_8UC4))
        throw Error(out_.string() + ": frame " + std::to_string(count_) + " is not an 8-bit BGR(A) image of " +
                    std::to_string(size_.width) + "x" + std::to_string(size_.height));
    if (video_) {
        video_->write(frame.type() == CV_8UC4 ? flatten(frame, cv::Scalar(255, 255, 255)) : frame);
    } else {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05d.png", count_);
        if (!writeImage((out_ / name).string(), frame))
            throw Error((out_ / name).string() + ": cannot write");
    }
    ++count_;
}

} // namespace coart
