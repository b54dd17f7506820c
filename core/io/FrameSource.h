#pragma once
// FrameSource — a stream of frames from a video file, a single image or a folder of images, behind one
// interface so the aligner, the CLI and the studio read them the same way. A camera (or the Qt test pattern of
// a machine without one) is another implementation, added in ui/ where Qt Multimedia lives.
#include <opencv2/core.hpp>

#include <memory>
#include <string>

namespace coart {

class FrameSource {
public:
    virtual ~FrameSource() = default;
    /// The next frame (8-bit BGR) into `frame`; false at the end of the stream. Throws coart::Error when a
    /// frame that should be there cannot be read (naming the file).
    virtual bool read(cv::Mat& frame) = 0;
    /// Frames per second; 0 when unknown (images: the caller chooses).
    virtual double fps() const = 0;
    /// Number of frames; -1 when unknown (some video containers do not say).
    virtual int frameCount() const = 0;
    /// Where the frames come from (a path, a device name), for messages.
    virtual std::string description() const = 0;
};

/// Opens `path`: a folder → its images in name order (files OpenCV cannot decode are skipped); a file → an image
/// when it decodes as one (recognised by content, not extension), else a video through OpenCV's FFmpeg backend.
/// Throws coart::Error naming the path when it does not exist, is an empty folder, or is neither image nor video.
std::unique_ptr<FrameSource> openFrameSource(const std::string& path);

} // namespace coart
