#pragma once
// FramingMonitor — the training wizard's live picture before there is a model (issue 15, Source page): capture →
// face alignment → framing hints on a worker thread, newest frame wins. The live preview's LivePipeline needs a
// trained model to classify; an actor setting up a camera has none yet, and only needs to know whether the face
// is found and, if not, why (too dark, too far, head turned: core/face/FramingHints.h).
//
// The aligner is built on the worker thread, so dlib's predictor (about a second to load) never blocks the caller.
// A live source delivers its newest frame (core/io/LiveSource.h); a recorded one (a video, an image folder) is read
// frame by frame as fast as alignment allows and ends the stream at its end.
#include "core/face/FramingHints.h"
#include "core/io/FrameSource.h"

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace coart {

/// One looked-at frame.
struct FramingFrame {
    cv::Mat input;                  ///< the captured frame, 8-bit BGR or grey
    AlignedFace face;               ///< the aligner's result (points in image pixels; canonical images dropped)
    std::vector<std::string> hints; ///< framingHints(input, face): empty when the picture is good
    long long frames = 0;           ///< frames looked at so far, this one included
    long long dropped = 0;          ///< frames the source dropped so far (analysis slower than the camera)
    double fps = 0;                 ///< frames looked at per second over the last second
};

class FramingMonitor {
public:
    using FrameCallback = std::function<void(FramingFrame&& frame)>;
    /// Called once on the worker thread when it stops by itself: "" at the end of the stream, else the error (no
    /// camera, an unknown aligner, a broken pipeline…), naming the source.
    using EndCallback = std::function<void(const std::string& error)>;

    /// `aligner`: "landmarks" or "markers" (createAligner's names; an unknown one ends the stream with its error).
    explicit FramingMonitor(std::string aligner, FramingOptions options = {});
    /// Stops and joins the worker.
    ~FramingMonitor();
    FramingMonitor(const FramingMonitor&) = delete;
    FramingMonitor& operator=(const FramingMonitor&) = delete;

    /// Starts looking at `source` (a running monitor is stopped first). The callbacks run on the worker thread.
    void start(std::unique_ptr<FrameSource> source, FrameCallback onFrame, EndCallback onEnd = {});
    /// Opens `spec` (openLiveSource's forms: camera[:N…], gst:PIPELINE, a video played in real time) on the
    /// worker thread, so a slow camera or pipeline start never blocks the caller; a failure reaches onEnd.
    void start(std::string spec, FrameCallback onFrame, EndCallback onEnd = {});
    /// Stops the worker (and the source's capture) and joins it; no callback runs after it returns.
    void stop();
    bool running() const { return running_; }

private:
    void launch(std::function<std::unique_ptr<FrameSource>()> open, FrameCallback onFrame, EndCallback onEnd);
    /// The worker's loop; returns at the end of the stream or on stop(), throws on a source or aligner error.
    void run(const std::function<std::unique_ptr<FrameSource>()>& open, const FrameCallback& onFrame);

    std::string aligner_;
    FramingOptions options_;
    std::thread worker_;
    std::atomic<bool> running_{false};
    std::mutex mutex_;             // guards the two below
    bool stopping_ = false;
    FrameSource* source_ = nullptr; // the worker's open source, so stop() can end a live one's wait
};

} // namespace coart
