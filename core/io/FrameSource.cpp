#include "core/io/FrameSource.h"

#include "core/Error.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

namespace coart {
namespace {

namespace fs = std::filesystem;

// A list of image files (one for a single image).
class ImageListSource : public FrameSource {
public:
    ImageListSource(std::string description, std::vector<std::string> files)
        : description_(std::move(description)), files_(std::move(files))
    {
    }
    bool read(cv::Mat& frame) override
    {
        if (next_ >= files_.size())
            return false;
        const std::string& file = files_[next_++];
        frame = cv::imread(file, cv::IMREAD_COLOR);
        if (frame.empty())
            throw Error(file + ": cannot read the image (truncated or unsupported)");
        return true;
    }
    double fps() const override { return 0; }
    int frameCount() const override { return static_cast<int>(files_.size()); }
    std::string description() const override { return description_; }

private:
    std::string description_;
    std::vector<std::string> files_;
    std::size_t next_ = 0;
};

class VideoFileSource : public FrameSource {
public:
    explicit VideoFileSource(const std::string& path) : path_(path)
    {
        if (!capture_.open(path, cv::CAP_FFMPEG) || !capture_.isOpened())
            throw Error(path + ": neither an image nor a video OpenCV can read");
        fps_ = capture_.get(cv::CAP_PROP_FPS);
        if (!std::isfinite(fps_) || fps_ <= 0 || fps_ > 1000)
            fps_ = 0;
        const double n = capture_.get(cv::CAP_PROP_FRAME_COUNT);
        count_ = std::isfinite(n) && n > 0 ? static_cast<int>(n) : -1;
        // A video that opens but yields nothing is as useless as one that does not open: say so now.
        if (!capture_.read(first_) || first_.empty())
            throw Error(path + ": the video has no readable frames");
    }
    bool read(cv::Mat& frame) override
    {
        if (!first_.empty()) {
            frame = first_;
            first_ = cv::Mat();
            return true;
        }
        return capture_.read(frame) && !frame.empty();
    }
    double fps() const override { return fps_; }
    int frameCount() const override { return count_; }
    std::string description() const override { return path_; }

private:
    std::string path_;
    cv::VideoCapture capture_;
    cv::Mat first_;
    double fps_ = 0;
    int count_ = -1;
};

} // namespace

std::unique_ptr<FrameSource> openFrameSource(const std::string& path)
{
    std::error_code ec;
    if (path.empty())
        throw Error("no input given (a video, an image or a folder of images)");
    if (!fs::exists(path, ec))
        throw Error(path + ": no such file or folder");
    if (fs::is_directory(path, ec)) {
        std::vector<std::string> files;
        for (const auto& entry : fs::directory_iterator(path, ec))
            if (entry.is_regular_file(ec) && cv::haveImageReader(entry.path().string()))
                files.push_back(entry.path().string());
        if (files.empty())
            throw Error(path + ": the folder has no images OpenCV can read");
        std::sort(files.begin(), files.end());
        return std::make_unique<ImageListSource>(path, std::move(files));
    }
    if (cv::haveImageReader(path))
        return std::make_unique<ImageListSource>(path, std::vector<std::string>{path});
    return std::make_unique<VideoFileSource>(path);
}

} // namespace coart
