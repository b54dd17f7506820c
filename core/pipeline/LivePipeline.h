#pragma once
// LivePipeline — the live preview's engine, without Qt: capture → analysis on a worker thread → results handed
// to a callback. DESIGN.md's data flow for one frame, at camera rate:
//
//   FrameSource (live: its own capture thread, newest frame wins, drops counted)
//     → worker thread: StreamAnalyzer (align → normalise → classify → temporal filter, eqs 2–4)
//                      → the voice's mouth cue for the frame, when a LiveVoice listens (core/pipeline/LiveVoice)
//                      → CharacterRenderer per character (the same mixes and compositing as `coart render`; the
//                        voice's drawing or opened mouth as `coart render --lipsync` gives it: VoicedCurves)
//                      → OscSender (the same sender as `coart analyze --osc`; with the voice, its visemes)
//     → onFrame(LiveFrame) on the worker thread: the caller (the studio) keeps the latest and shows it.
//
// Nothing is copied from the CLI's paths: a recorded source through this pipeline yields exactly the curves of
// `coart analyze` (analyzeSource) frame for frame, because both push every frame through one StreamAnalyzer.
// Each frame carries the stages' durations and the capture-to-result latency; stats() sums them up.
#include "core/analyze/StreamAnalyzer.h"
#include "core/io/FrameSource.h"
#include "core/live/OscSender.h"
#include "core/pipeline/LiveVoice.h"
#include "core/render/RenderCurves.h"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace coart {

struct LivePipelineOptions {
    StreamOptions stream;
    /// Characters composited every frame (the preview can show two at once); each must outlive the pipeline.
    std::vector<const Character*> characters;
    RenderOptions render;
    std::optional<OscSenderOptions> osc; ///< live OSC/VMC output when set
    /// The voice drives the mouth when set: each frame's CurveFrame::mouthCue is its shape (LiveVoice::shapeFor).
    std::shared_ptr<const LiveVoice> voice;
};

/// Milliseconds on the steady clock.
struct LiveStageTimes {
    double wait = 0;     ///< the worker waiting for (live) or decoding (recorded) the frame
    double align = 0;    ///< alignment and lighting (StreamStageTimes)
    double classify = 0; ///< regions and temporal filter
    double compose = 0;  ///< every character's composite
    double osc = 0;      ///< the OSC send
    double latency = 0;  ///< from the frame's capture to the moment it is handed to onFrame
};

/// One analysed frame, as the preview shows it.
struct LiveFrame {
    CurveFrame curves;   ///< `frame` is the stream's frame number (live: with gaps where frames were dropped)
    FrameStamp stamp;
    cv::Mat input;       ///< the captured frame, 8-bit BGR
    AlignedFace aligned; ///< points, transform, canonical and normalised images (the overlay)
    std::vector<cv::Mat> characters; ///< CV_8UC4, one per LivePipelineOptions::characters
    LiveStageTimes times;
    long long analysed = 0; ///< frames analysed so far, this one included
    long long dropped = 0;  ///< frames the source dropped so far
    double fps = 0;         ///< frames analysed per second over the last second
};

/// Totals since start(): means of the stage times, and the latency's median and 95th percentile.
struct LiveStats {
    long long analysed = 0, dropped = 0;
    double seconds = 0;   ///< from start() to the last frame
    double fps = 0;       ///< analysed / seconds
    LiveStageTimes mean;
    double latencyMedian = 0, latency95 = 0; ///< over the last LivePipeline::kLatencyWindow frames
    std::size_t latencySamples = 0;          ///< how many that is now (≤ kLatencyWindow)
};

class LivePipeline {
public:
    /// How many frames the latency median and 95th percentile are taken over: a minute at 30 fps. Every buffer
    /// of the live path is bounded like this one, so a stream of hours keeps its memory flat.
    static constexpr std::size_t kLatencyWindow = 1800;

    using FrameCallback = std::function<void(LiveFrame&& frame)>;
    /// Called once on the worker thread when it stops by itself: "" at the end of the stream, else the error (a
    /// truncated video, a camera unplugged…), naming the source.
    using EndCallback = std::function<void(const std::string& error)>;

    /// Builds the analyser, the renderers and the OSC sender. Throws coart::Error for a bad model, character or
    /// OSC address, before anything runs.
    LivePipeline(const ActorModel& model, LivePipelineOptions options);
    /// Stops and joins the worker.
    ~LivePipeline();
    LivePipeline(const LivePipeline&) = delete;
    LivePipeline& operator=(const LivePipeline&) = delete;

    /// Starts the worker on `source` (a running pipeline is stopped first). The callbacks run on the worker thread.
    void start(std::unique_ptr<FrameSource> source, FrameCallback onFrame, EndCallback onEnd = {});
    /// Stops the worker (a live source's capture with it) and joins it; no callback runs after it returns.
    void stop();
    bool running() const { return running_; }
    LiveStats stats() const;

    // Controls applied live, from the next frame (thread-safe).
    void setFilterOptions(const TemporalFilterOptions& options);
    void setRenderOptions(const RenderOptions& options);
    /// Forgets the face track and the smoothing: the next frame starts afresh (the preview's "reset").
    void resetTracking();
    /// Turns OSC output on (a sender for `options`, built here: throws coart::Error on a bad address) or off.
    void setOsc(std::optional<OscSenderOptions> options);
    /// The voice that drives the mouth from the next frame (null: the face alone).
    void setVoice(std::shared_ptr<const LiveVoice> voice);

    // Transport for recorded sources (a video, an image folder; a live source ignores it: its frames come anyway).
    /// Holds the worker before its next frame, or lets it go on.
    void setPaused(bool paused);
    bool paused() const;
    /// While paused: lets exactly one more frame through.
    void step();
    /// Continues from frame `frame` (paused or not: a paused pipeline shows that one frame and holds again). The
    /// tracking and smoothing start afresh, as after a cut. A frame outside the video ends the stream with the
    /// source's error, naming it.
    void seek(int frame);

private:
    void run(FrameSource& source, const FrameCallback& onFrame, const EndCallback& onEnd);
    /// Recorded sources: waits while paused, then applies a pending seek. False when stop() was called.
    bool awaitTransport(FrameSource& source);
    void applyControls();

    LivePipelineOptions options_;
    StreamAnalyzer analyzer_;
    std::vector<CharacterRenderer> renderers_;
    std::unique_ptr<OscSender> osc_;
    std::shared_ptr<const LiveVoice> voice_;

    std::thread worker_;
    std::unique_ptr<FrameSource> source_;
    std::atomic<bool> running_{false}, stopping_{false};

    mutable std::mutex transportMutex_;
    std::condition_variable transportChanged_;
    bool paused_ = false;
    int steps_ = 0;     // frames still allowed through while paused
    int seekTo_ = -1;   // the next frame to read, when a seek is pending

    mutable std::mutex mutex_; // guards the pending controls and the statistics
    std::optional<TemporalFilterOptions> pendingFilter_;
    std::optional<RenderOptions> pendingRender_;
    bool pendingReset_ = false;
    std::optional<std::unique_ptr<OscSender>> pendingOsc_;
    std::optional<std::shared_ptr<const LiveVoice>> pendingVoice_;
    LiveStats totals_;       // sums in `mean` until stats() divides
    std::deque<double> latencies_; // the last kLatencyWindow frames' latencies (a stream runs for hours)
};

} // namespace coart
