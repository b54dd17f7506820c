#include "core/pipeline/ClipWriter.h"

#include "core/Error.h"
#include "core/io/VideoWriter.h"

#include <memory>

namespace coart {

VideoInfo writeClip(FrameSource& source, const std::optional<FrameRange>& range, const std::filesystem::path& out,
                    double fps, const ClipFrameSink& onFrame)
{
    const std::string who = source.description();
    if (range && !range->valid())
        throw Error(who + ": the range " + std::to_string(range->first) + ":" + std::to_string(range->last) +
                    " must be FIRST:LAST with 0 <= FIRST <= LAST");
    if (range && source.frameCount() > 0 && range->last >= source.frameCount())
        throw Error(who + ": the range " + std::to_string(range->first) + ":" + std::to_string(range->last) +
                    " is past the last frame (" + std::to_string(source.frameCount() - 1) + ")");
    const double rate = source.fps() > 0 ? source.fps() : fps;
    int next = 0;
    if (range && range->first > 0) {
        if (source.canSeek()) {
            source.seek(range->first);
            next = range->first;
        }
    }
    std::unique_ptr<VideoWriter> writer;
    cv::Mat frame;
    while ((!range || next <= range->last) && source.read(frame)) {
        const int index = next++;
        if (range && index < range->first)
            continue;
        if (!writer)
            writer = std::make_unique<VideoWriter>(out, frame.size(), rate, frame.channels() == 3);
        writer->write(frame);
        if (onFrame && !onFrame(frame, writer->frames()))
            break;
    }
    if (!writer)
        throw Error(who + ": no frame to write into " + out.string());
    if (range && !source.isLive() && writer->frames() < range->length())
        throw Error(who + ": the video ended at frame " + std::to_string(next - 1) + ", before the range's last frame " +
                    std::to_string(range->last));
    const VideoInfo info{writer->frames(), rate, frame.size()};
    writer->close();
    return info;
}

} // namespace coart
