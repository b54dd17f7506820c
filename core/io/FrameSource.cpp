#include "core/io/FrameSource.h"

#include "core/Error.h"
#include "core/io/ImageFile.h"
#include "core/io/VideoFileBackend.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

namespace coart {

void FrameSource::seek(int)
{
    throw Error(description() + ": this source cannot seek (a live source or a stream of unknown length)");
}

namespace {

namespace fs = std::filesystem;

std::string outOfRange(const std::string& who, int index, int count)
{
    return who + ": frame " + std::to_string(index) + " is outside the " + std::to_string(count) + " frames (0.." +
           std::to_string(count - 1) + ")";
}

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
        const std::string& file = files_[next_];
        frame = readImage(file, cv::IMREAD_COLOR);
        if (frame.empty())
            throw Error(file + ": cannot read the image (truncated or unsupported)");
        stamp_ = {static_cast<int>(next_++), 0, std::chrono::steady_clock::now()};
        return true;
    }
    double fps() const override { return 0; }
    int frameCount() const override { return static_cast<int>(files_.size()); }
    std::string description() const override { return description_; }
    FrameStamp stamp() const override { return stamp_; }
    bool canSeek() const override { return true; }
    void seek(int index) override
    {
        if (index < 0 || index >= frameCount())
            throw Error(outOfRange(description_, index, frameCount()));
        next_ = static_cast<std::size_t>(index);
        stamp_.index = index - 1;
    }
    int position() const override { return static_cast<int>(next_); }

private:
    std::string description_;
    std::vector<std::string> files_;
    std::size_t next_ = 0;
    FrameStamp stamp_;
};

class VideoFileSource : public FrameSource {
public:
    explicit VideoFileSource(const std::string& path) : path_(path), capture_(media::videoFileBackend().capture())
    {
        if (!capture_->open(path, cv::CAP_FFMPEG) || !capture_->isOpened())
            throw Error(path + ": neither an image nor a video the program can read");
        fps_ = capture_->get(cv::CAP_PROP_FPS);
        if (!std::isfinite(fps_) || fps_ <= 0 || fps_ > 1000)
            fps_ = 0;
        const auto fourcc = static_cast<unsigned>(capture_->get(cv::CAP_PROP_FOURCC));
        // Intra-only codecs by the tag OpenCV reports: AVI's and MP4's own, else FFmpeg's name (FFV1 in Matroska).
        for (const char* intra : {"FFV1", "ffv1", "MJPG", "HFYU", "png ", "MPNG"})
            intraOnly_ |= fourcc == static_cast<unsigned>(media::fourcc(intra[0], intra[1], intra[2], intra[3]));
        const double n = capture_->get(cv::CAP_PROP_FRAME_COUNT);
        count_ = std::isfinite(n) && n > 0 ? static_cast<int>(n) : -1;
        // A video that opens but yields nothing is as useless as one that does not open: say so now.
        if (!capture_->read(first_) || first_.empty())
            throw Error(path + ": the video has no readable frames");
    }
    bool read(cv::Mat& frame) override
    {
        if (!first_.empty()) {
            frame = first_;
            first_ = cv::Mat();
        } else if (!capture_->read(frame) || frame.empty()) {
            // The container said how many frames there are: stopping well before that is a damaged file, not
            // the end. Counts estimated from the duration can be a little over (core/io/VideoProbe counts by
            // grabbing for that reason), hence the slack: 2 frames or 2 %, whichever is more.
            if (count_ > 0 && next_ < count_ - std::max(2, count_ / 50))
                throw Error(path_ + ": the video stops at frame " + std::to_string(next_) + " of the " +
                            std::to_string(count_) + " its header states (truncated or damaged)");
            return false;
        }
        stamp_ = {next_, fps_ > 0 ? next_ / fps_ : 0, std::chrono::steady_clock::now()};
        ++next_;
        return true;
    }
    double fps() const override { return fps_; }
    int frameCount() const override { return count_; }
    std::string description() const override { return path_; }
    FrameStamp stamp() const override { return stamp_; }
    bool canSeek() const override { return count_ > 0; }
    void seek(int index) override
    {
        if (count_ <= 0)
            FrameSource::seek(index);
        if (index < 0 || index >= count_)
            throw Error(outOfRange(path_, index, count_));
        if (index == next_)
            return;
        if (!first_.empty()) { // the frame the constructor read: the capture itself is one further
            first_ = cv::Mat();
            ++next_;
        }
        if (intraOnly_ && (index < next_ || index - next_ > kDecodeAhead)) {
            // Every frame is a key frame: the container's seek lands exactly.
            if (!capture_->set(cv::CAP_PROP_POS_FRAMES, index))
                throw Error(path_ + ": cannot seek to frame " + std::to_string(index));
            next_ = index;
        } else {
            // Inter-frame codecs (H.264 …): OpenCV's seek can land a frame off (measured on our own H.264 MP4s),
            // so go back to the start when needed and decode forward, which is exact.
            if (index < next_) {
                if (!capture_->open(path_, cv::CAP_FFMPEG))
                    throw Error(path_ + ": cannot be reopened to seek to frame " + std::to_string(index));
                next_ = 0;
            }
            while (next_ < index && capture_->grab())
                ++next_;
            if (next_ != index)
                throw Error(path_ + ": the video stops at frame " + std::to_string(next_) + " before frame " +
                            std::to_string(index) + " (truncated or damaged)");
        }
        stamp_.index = index - 1;
    }
    int position() const override { return next_; }

private:
    static constexpr int kDecodeAhead = 32;
    std::string path_;
    std::unique_ptr<media::Capture> capture_; // FFmpeg, in the video-file plugin (OpenCV's frames)
    cv::Mat first_;
    double fps_ = 0;
    int count_ = -1;
    int next_ = 0; // the index of the frame the next read() returns
    bool intraOnly_ = false; // a codec whose every frame is a key frame
    FrameStamp stamp_;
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
            if (entry.is_regular_file(ec) && canReadImage(entry.path().string()))
                files.push_back(entry.path().string());
        if (files.empty())
            throw Error(path + ": the folder has no images OpenCV can read");
        std::sort(files.begin(), files.end());
        return std::make_unique<ImageListSource>(path, std::move(files));
    }
    if (canReadImage(path))
        return std::make_unique<ImageListSource>(path, std::vector<std::string>{path});
    return std::make_unique<VideoFileSource>(path);
}

} // namespace coart
