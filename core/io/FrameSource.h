#pragma once
// FrameSource — a stream of frames from a video file, a single image, a folder of images, a camera or a live
// stream, behind one interface so the aligner, the CLI and the studio read them the same way.
//
// Two kinds (isLive()):
//   - recorded sources (openFrameSource: files, images, folders) hand out every frame, in order, as fast as the
//     consumer asks; they can seek (scrubbing in the studio);
//   - live sources (core/io/LiveSource.h: a camera, a GStreamer pipeline, a video played at real-time speed)
//     capture on their own thread at their own clock, keep only the newest frame, and count the frames the
//     consumer was too slow to take (droppedFrames()). read() waits for the next frame on the consumer's thread,
//     which must therefore never be a UI thread.
#include <opencv2/core.hpp>

#include <chrono>
#include <memory>
#include <string>

namespace coart {

/// Where and when the frame the last read() returned was taken.
struct FrameStamp {
    int index = -1;  ///< 0-based number in the stream (live: counting the frames dropped before it)
    double time = 0; ///< seconds: index / fps for recorded sources, the capture clock for live ones
    std::chrono::steady_clock::time_point captured; ///< when it was decoded or grabbed (for latency)
};

class FrameSource {
public:
    virtual ~FrameSource() = default;
    /// The next frame (8-bit BGR) into `frame`; false at the end of the stream. Throws coart::Error when a
    /// frame that should be there cannot be read (naming the file: a damaged or truncated video, a camera that
    /// stopped delivering).
    virtual bool read(cv::Mat& frame) = 0;
    /// Frames per second; 0 when unknown (images: the caller chooses).
    virtual double fps() const = 0;
    /// Number of frames; -1 when unknown (some video containers do not say; live sources).
    virtual int frameCount() const = 0;
    /// Where the frames come from (a path, a device name, a pipeline), for messages.
    virtual std::string description() const = 0;
    /// The stamp of the frame the last successful read() returned (index -1 before the first).
    virtual FrameStamp stamp() const = 0;

    /// Frames arrive on their own clock (see the header comment).
    virtual bool isLive() const { return false; }
    /// Live sources: frames captured but never handed out because a newer one replaced them. 0 for recorded ones.
    virtual long long droppedFrames() const { return 0; }

    /// Recorded sources: whether seek() works (videos and image lists do).
    virtual bool canSeek() const { return false; }
    /// Makes the next read() return frame `index` (0-based). Throws coart::Error naming the source when it cannot
    /// seek or `index` is outside 0..frameCount()-1.
    virtual void seek(int index);
    /// The index of the frame the next read() returns.
    virtual int position() const { return stamp().index + 1; }
};

/// Opens `path`: a folder → its images in name order (files OpenCV cannot decode are skipped); a file → an image
/// when it decodes as one (recognised by content, not extension), else a video read with FFmpeg
/// (core/io/VideoFileBackend.h: OpenCV's FFmpeg backend's frames, without loading videoio).
/// Throws coart::Error naming the path when it does not exist, is an empty folder, or is neither image nor video.
/// A video that stops before the frame count its container states throws from read() (truncated).
std::unique_ptr<FrameSource> openFrameSource(const std::string& path);

} // namespace coart
