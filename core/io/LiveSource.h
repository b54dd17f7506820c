#pragma once
// LiveSource — frames that arrive on their own clock: a camera, a GStreamer pipeline, or a video file played at
// real-time speed (so the live path can be exercised on machines without a camera). A capture thread grabs
// frames as the device delivers them and keeps only the newest one; read() (on the consumer's thread: the
// analysis worker, never a UI thread) takes it, waiting when there is none yet. A frame replaced before anyone
// took it is dropped and counted: when analysis falls behind, the consumer always gets the latest frame and
// latency stays bounded by one frame plus the analysis time, instead of growing with a queue.
//
// Cameras go through OpenCV's V4L2 backend rather than Qt Multimedia: the engine (core/) has no Qt, so the
// studio's preview, `coart` and the benchmarks share one capture path and one threading model, and a camera is
// just another FrameSource. (Qt Multimedia's QCamera delivers a test pattern when there is no device, which
// hides the "no camera" case we want to report.)
#include "core/io/FrameSource.h"

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace coart {

class LiveSource : public FrameSource {
public:
    /// Grabs the next frame on the capture thread: true with a frame, false at the end of the stream; throws
    /// coart::Error when the device fails (the message reaches read()).
    using Grabber = std::function<bool(cv::Mat& frame)>;

    /// Starts the capture thread at once. `paceFps` > 0 paces the grabs at that rate on a steady clock (a file
    /// played in real time: frame i is captured at i / paceFps s, and stamped so); 0 lets the device's own
    /// clock pace them (camera, GStreamer `is-live=true`), stamped with the capture time.
    LiveSource(std::string description, double fps, Grabber grab, double paceFps = 0);
    /// Stops and joins the capture thread.
    ~LiveSource() override;
    LiveSource(const LiveSource&) = delete;
    LiveSource& operator=(const LiveSource&) = delete;

    /// Waits for a frame newer than the last one returned; false once the stream has ended (or stop() was called)
    /// and no frame is pending. Throws coart::Error with the capture thread's message when the device failed.
    bool read(cv::Mat& frame) override;
    /// Ends the stream: the capture thread stops and a read() waiting on another thread returns false.
    void stop();

    double fps() const override { return fps_; }
    int frameCount() const override { return -1; }
    std::string description() const override { return description_; }
    FrameStamp stamp() const override;
    bool isLive() const override { return true; }
    long long droppedFrames() const override;
    /// Frames the capture thread has grabbed so far (taken + dropped + the one pending).
    long long capturedFrames() const;

private:
    void capture(Grabber grab, double paceFps);

    std::string description_;
    double fps_;
    mutable std::mutex mutex_;
    std::condition_variable ready_;
    cv::Mat pending_;
    FrameStamp pendingStamp_, stamp_;
    bool hasPending_ = false, ended_ = false, stopping_ = false;
    std::string error_;
    long long captured_ = 0, dropped_ = 0;
    std::thread thread_;
};

/// A GStreamer pipeline ending in `appsink` through OpenCV's GStreamer backend, e.g.
/// `videotestsrc is-live=true ! video/x-raw,width=640,height=480,framerate=30/1 ! videoconvert !
/// video/x-raw,format=BGR ! appsink`. Throws coart::Error naming the pipeline when OpenCV has no GStreamer
/// backend or the pipeline does not start.
std::unique_ptr<LiveSource> openGStreamerSource(const std::string& pipeline);

/// A video file (or image folder, at `fps` when it has none) played at real-time speed: it behaves like a camera
/// pointed at the video. Throws coart::Error as openFrameSource does.
std::unique_ptr<LiveSource> openRealtimeSource(const std::string& path, double fps = 30);

/// The V4L2 camera devices present (/dev/video*), in order; empty when there is none.
std::vector<std::string> cameraDevices();

/// Opens camera `device` (/dev/videoN) through V4L2, asking for `size` and `fps` when given (the camera may
/// choose the nearest it has). Throws coart::Error "no camera: …" when the device does not exist, and names the
/// device when it is busy or cannot deliver a frame. A camera unplugged while running makes read() throw.
std::unique_ptr<LiveSource> openCamera(int device = 0, cv::Size size = {}, double fps = 0);

/// True for a camera spec (camera, camera:N, camera:N@WxH[@FPS], camera@WxH…) — not for a file whose name starts
/// with "camera" (camera1.mp4).
bool isCameraSpec(const std::string& spec);
/// A camera or a GStreamer pipeline (gst:…): a source that runs in real time whatever the options say.
bool isLiveSpec(const std::string& spec);

/// What the studio's source field and `--source` options accept: "camera", "camera:N", "camera:N@WxH" or
/// "camera:N@WxH@FPS" (openCamera, asking the device for that size and rate),
/// "gst:PIPELINE" (openGStreamerSource), or a path played in real time (openRealtimeSource).
std::unique_ptr<LiveSource> openLiveSource(const std::string& spec);

} // namespace coart
