#include "core/io/VideoProbe.h"

#include "core/Error.h"

#include "core/io/VideoFileBackend.h"

#include <cmath>

namespace coart {

VideoInfo probeVideo(const std::filesystem::path& file)
{
    const std::unique_ptr<media::Capture> cap = media::videoFileBackend().capture();
    if (!cap->open(file.string(), cv::CAP_FFMPEG) || !cap->isOpened())
        throw Error(file.string() + ": cannot open as a video");
    VideoInfo info;
    info.fps = cap->get(cv::CAP_PROP_FPS);
    info.size = {static_cast<int>(cap->get(cv::CAP_PROP_FRAME_WIDTH)), static_cast<int>(cap->get(cv::CAP_PROP_FRAME_HEIGHT))};
    // The container's frame count can be missing or approximate: count by grabbing (cheap, no decoding).
    int frames = 0;
    while (cap->grab())
        ++frames;
    info.frameCount = frames;
    if (frames == 0 || info.size.area() <= 0)
        throw Error(file.string() + ": the video has no frames");
    if (!std::isfinite(info.fps) || info.fps <= 0)
        info.fps = 0;
    return info;
}

} // namespace coart
