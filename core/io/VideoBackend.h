#pragma once
// VideoBackend — what core/io needs of OpenCV's videoio and imgcodecs, behind an interface that the media plugin
// implements (core/io/MediaPlugin.h: those libraries are loaded on first use, not at start-up). The calls mirror
// OpenCV's own (cv::VideoCapture, cv::VideoWriter, cv::imread …), with OpenCV's enums for backends, properties and
// flags, so code moves to them line for line. Code reads video through FrameSource / LiveSource / VideoProbe,
// writes it through VideoWriter and images through ImageFile; a Writer of its own only for a codec VideoWriter
// does not choose (core/face/AlignJob's MJPG preview, core/toy's fixtures).
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp> // enums only (CAP_*, CAP_PROP_*): nothing here links libopencv_videoio

#include <memory>
#include <string>
#include <vector>

namespace coart::media {

/// A video capture: cv::VideoCapture's calls.
class Capture {
public:
    virtual ~Capture() = default;
    virtual bool open(const std::string& name, int apiPreference) = 0;
    virtual bool open(int index, int apiPreference) = 0;
    virtual bool isOpened() const = 0;
    virtual bool grab() = 0;
    virtual bool read(cv::Mat& frame) = 0;
    virtual double get(int property) const = 0;
    virtual bool set(int property, double value) = 0;
    virtual void release() = 0;
};

/// A video writer: cv::VideoWriter's calls.
class Writer {
public:
    virtual ~Writer() = default;
    virtual bool open(const std::string& file, int apiPreference, int fourcc, double fps, cv::Size size, bool colour) = 0;
    virtual bool isOpened() const = 0;
    virtual void write(const cv::Mat& frame) = 0;
    virtual void release() = 0;
};

/// OpenCV's videoio and imgcodecs, as the plugin provides them.
class VideoBackend {
public:
    virtual ~VideoBackend() = default;
    virtual std::unique_ptr<Capture> capture() const = 0;
    virtual std::unique_ptr<Writer> writer() const = 0;
    /// cv::videoio_registry::hasBackend
    virtual bool hasBackend(int api) const = 0;
    /// cv::haveImageReader
    virtual bool haveImageReader(const std::string& file) const = 0;
    virtual cv::Mat imread(const std::string& file, int flags) const = 0;
    virtual cv::Mat imdecode(const std::vector<unsigned char>& bytes, int flags) const = 0;
    virtual bool imwrite(const std::string& file, const cv::Mat& image, const std::vector<int>& params) const = 0;
    virtual bool imencode(const std::string& ext, const cv::Mat& image, std::vector<unsigned char>& bytes,
                          const std::vector<int>& params) const = 0;
};

/// The plugin's backend, loading the plugin on the first call. Throws coart::Error when it cannot be loaded.
const VideoBackend& videoBackend();

/// cv::VideoWriter::fourcc without linking videoio.
constexpr int fourcc(char c1, char c2, char c3, char c4)
{
    return (c1 & 255) + ((c2 & 255) << 8) + ((c3 & 255) << 16) + ((c4 & 255) << 24);
}

/// The name of the plugin's entry point: `extern "C" const coart::media::VideoBackend* coart_media_video_backend()`.
inline constexpr const char* kVideoBackendSymbol = "coart_media_video_backend";

} // namespace coart::media
