#include "core/io/LiveSource.h"

#include "core/Error.h"
#include "core/io/VideoBackend.h"


#include <algorithm>
#include <regex>
#include <cmath>
#include <filesystem>

namespace coart {

using Clock = std::chrono::steady_clock;

LiveSource::LiveSource(std::string description, double fps, Grabber grab, double paceFps)
    : description_(std::move(description)), fps_(fps)
{
    thread_ = std::thread(&LiveSource::capture, this, std::move(grab), paceFps);
}

LiveSource::~LiveSource()
{
    stop();
    if (thread_.joinable())
        thread_.join();
}

void LiveSource::stop()
{
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    ready_.notify_all();
}

void LiveSource::capture(Grabber grab, double paceFps)
{
    const Clock::time_point start = Clock::now();
    Clock::time_point first;
    try {
        for (int index = 0;; ++index) {
            if (paceFps > 0) {
                // Frame i is due i / paceFps after the start; a late frame is grabbed at once (no catching up by
                // skipping: the consumer's slot does the dropping).
                const auto due = start + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(index / paceFps));
                std::unique_lock lock(mutex_);
                if (ready_.wait_until(lock, due, [&] { return stopping_; }))
                    break;
            } else {
                std::lock_guard lock(mutex_);
                if (stopping_)
                    break;
            }
            cv::Mat frame; // a fresh buffer each time: the pending one may still be read
            if (!grab(frame) || frame.empty())
                break;
            const Clock::time_point now = Clock::now();
            if (index == 0)
                first = now;
            FrameStamp s{index, paceFps > 0 ? index / paceFps : std::chrono::duration<double>(now - first).count(), now};
            {
                std::lock_guard lock(mutex_);
                if (hasPending_)
                    ++dropped_;
                pending_ = std::move(frame);
                pendingStamp_ = s;
                hasPending_ = true;
                ++captured_;
            }
            ready_.notify_all();
        }
    } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        error_ = e.what();
    }
    {
        std::lock_guard lock(mutex_);
        ended_ = true;
    }
    ready_.notify_all();
}

bool LiveSource::read(cv::Mat& frame)
{
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return hasPending_ || ended_ || stopping_; });
    if (stopping_)
        return false;
    if (hasPending_) {
        frame = std::move(pending_);
        pending_ = cv::Mat();
        hasPending_ = false;
        stamp_ = pendingStamp_;
        return true;
    }
    if (!error_.empty())
        throw Error(error_);
    return false;
}

FrameStamp LiveSource::stamp() const
{
    std::lock_guard lock(mutex_);
    return stamp_;
}

long long LiveSource::droppedFrames() const
{
    std::lock_guard lock(mutex_);
    return dropped_;
}

long long LiveSource::capturedFrames() const
{
    std::lock_guard lock(mutex_);
    return captured_;
}

namespace {

double usableFps(double fps) { return std::isfinite(fps) && fps > 0 && fps <= 1000 ? fps : 0; }

} // namespace

std::unique_ptr<LiveSource> openGStreamerSource(const std::string& pipeline)
{
    const std::string who = "GStreamer pipeline \"" + pipeline + "\"";
    if (!media::videoBackend().hasBackend(cv::CAP_GSTREAMER))
        throw Error(who + ": this OpenCV was built without its GStreamer backend");
    std::shared_ptr<media::Capture> capture = media::videoBackend().capture();
    if (!capture->open(pipeline, cv::CAP_GSTREAMER) || !capture->isOpened())
        throw Error(who + ": does not start (check the elements and that it ends in appsink)");
    const double fps = usableFps(capture->get(cv::CAP_PROP_FPS));
    return std::make_unique<LiveSource>(who, fps, [capture](cv::Mat& frame) { return capture->read(frame); });
}

std::unique_ptr<LiveSource> openRealtimeSource(const std::string& path, double fps)
{
    std::shared_ptr<FrameSource> file = openFrameSource(path);
    const double rate = file->fps() > 0 ? file->fps() : fps;
    if (!(rate > 0))
        throw Error(path + ": a frame rate is needed to play it in real time");
    return std::make_unique<LiveSource>(path + " (real time)", rate, [file](cv::Mat& frame) { return file->read(frame); },
                                        rate);
}

std::vector<std::string> cameraDevices()
{
    std::vector<std::string> devices;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator("/dev", ec)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("video", 0) == 0 && name.size() > 5 &&
            std::all_of(name.begin() + 5, name.end(), [](char c) { return c >= '0' && c <= '9'; }))
            devices.push_back(entry.path().string());
    }
    std::sort(devices.begin(), devices.end());
    return devices;
}

std::unique_ptr<LiveSource> openCamera(int device, cv::Size size, double fps)
{
    const std::string path = "/dev/video" + std::to_string(device);
    std::error_code ec;
    if (device < 0 || !std::filesystem::exists(path, ec)) {
        const auto present = cameraDevices();
        throw Error("no camera: " + path + " does not exist" +
                    (present.empty() ? std::string(" (this machine has no video device)")
                                     : " (present: " + present.front() + (present.size() > 1 ? ", …)" : ")")));
    }
    std::shared_ptr<media::Capture> capture = media::videoBackend().capture();
    if (!capture->open(device, cv::CAP_V4L2) || !capture->isOpened())
        throw Error(path + ": the camera cannot be opened (busy in another program, or not a capture device)");
    if (!size.empty()) {
        capture->set(cv::CAP_PROP_FRAME_WIDTH, size.width);
        capture->set(cv::CAP_PROP_FRAME_HEIGHT, size.height);
    }
    if (fps > 0)
        capture->set(cv::CAP_PROP_FPS, fps);
    return std::make_unique<LiveSource>(path, usableFps(capture->get(cv::CAP_PROP_FPS)), [capture, path](cv::Mat& frame) {
        if (!capture->read(frame) || frame.empty())
            throw Error(path + ": the camera stopped delivering frames (unplugged?)");
        return true;
    });
}

bool isCameraSpec(const std::string& spec)
{
    // "camera1.mp4" is a file: a camera is "camera" itself or "camera" followed by ':' or '@'.
    return spec == "camera" || spec.rfind("camera:", 0) == 0 || spec.rfind("camera@", 0) == 0;
}

bool isLiveSpec(const std::string& spec) { return isCameraSpec(spec) || spec.rfind("gst:", 0) == 0; }

std::unique_ptr<LiveSource> openLiveSource(const std::string& spec)
{
    if (isCameraSpec(spec)) {
        // camera, camera:N, camera:N@WxH, camera:N@WxH@FPS (the size and rate are asked of the device)
        static const std::regex pattern(R"(camera(?::(\d{1,3}))?(?:@(\d{2,5})x(\d{2,5})(?:@(\d{1,3}))?)?)");
        std::smatch m;
        if (!std::regex_match(spec, m, pattern))
            throw Error("\"" + spec + "\": a camera is camera:N, camera:N@WIDTHxHEIGHT or camera:N@WIDTHxHEIGHT@FPS "
                        "(N = 0 for /dev/video0)");
        const int device = m[1].matched ? std::stoi(m[1]) : 0;
        const cv::Size size = m[2].matched ? cv::Size(std::stoi(m[2]), std::stoi(m[3])) : cv::Size();
        return openCamera(device, size, m[4].matched ? std::stod(m[4]) : 0.0);
    }
    if (spec.rfind("gst:", 0) == 0)
        return openGStreamerSource(spec.substr(4));
    return openRealtimeSource(spec);
}

} // namespace coart
