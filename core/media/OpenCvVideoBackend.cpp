// The media plugin's video and image backend: OpenCV's videoio and imgcodecs behind core/io/VideoBackend.h.
#include "core/io/VideoBackend.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>

namespace coart::media {

namespace {

class OpenCvCapture final : public Capture {
public:
    bool open(const std::string& name, int api) override { return capture_.open(name, api); }
    bool open(int index, int api) override { return capture_.open(index, api); }
    bool isOpened() const override { return capture_.isOpened(); }
    bool grab() override { return capture_.grab(); }
    bool read(cv::Mat& frame) override { return capture_.read(frame); }
    double get(int property) const override { return capture_.get(property); }
    bool set(int property, double value) override { return capture_.set(property, value); }
    void release() override { capture_.release(); }

private:
    cv::VideoCapture capture_;
};

class OpenCvWriter final : public Writer {
public:
    bool open(const std::string& file, int api, int fourcc, double fps, cv::Size size, bool colour) override
    {
        return writer_.open(file, api, fourcc, fps, size, colour);
    }
    bool isOpened() const override { return writer_.isOpened(); }
    void write(const cv::Mat& frame) override { writer_.write(frame); }
    void release() override { writer_.release(); }

private:
    cv::VideoWriter writer_;
};

class OpenCvVideoBackend final : public VideoBackend {
public:
    std::unique_ptr<Capture> capture() const override { return std::make_unique<OpenCvCapture>(); }
    std::unique_ptr<Writer> writer() const override { return std::make_unique<OpenCvWriter>(); }
    bool hasBackend(int api) const override
    {
        return cv::videoio_registry::hasBackend(static_cast<cv::VideoCaptureAPIs>(api));
    }
    bool haveImageReader(const std::string& file) const override { return cv::haveImageReader(file); }
    cv::Mat imread(const std::string& file, int flags) const override { return cv::imread(file, flags); }
    cv::Mat imdecode(const std::vector<unsigned char>& bytes, int flags) const override
    {
        return cv::imdecode(bytes, flags);
    }
    bool imwrite(const std::string& file, const cv::Mat& image, const std::vector<int>& params) const override
    {
        return cv::imwrite(file, image, params);
    }
    bool imencode(const std::string& ext, const cv::Mat& image, std::vector<unsigned char>& bytes,
                  const std::vector<int>& params) const override
    {
        return cv::imencode(ext, image, bytes, params);
    }
};

} // namespace

} // namespace coart::media

extern "C" __attribute__((visibility("default"))) const coart::media::VideoBackend* coart_media_video_backend()
{
    static const coart::media::OpenCvVideoBackend backend;
    return &backend;
}
