#include "core/pipeline/LivePipeline.h"

#include "core/Error.h"
#include "core/io/LiveSource.h"
#include "core/pipeline/VoicedCurves.h"

#include <algorithm>
#include <chrono>
#include <deque>

namespace coart {

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

void add(LiveStageTimes& sum, const LiveStageTimes& t)
{
    sum.wait += t.wait;
    sum.align += t.align;
    sum.classify += t.classify;
    sum.compose += t.compose;
    sum.osc += t.osc;
    sum.latency += t.latency;
}

double percentile(std::vector<double>& v, double p)
{
    if (v.empty())
        return 0;
    const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

} // namespace

LivePipeline::LivePipeline(const ActorModel& model, LivePipelineOptions options)
    : options_(std::move(options)), analyzer_(model, options_.stream)
{
    for (const Character* c : options_.characters) {
        if (!c)
            throw Error("live pipeline: a character is missing");
        renderers_.emplace_back(*c, options_.render);
    }
    if (options_.osc)
        osc_ = std::make_unique<OscSender>(model.faceTemplate, *options_.osc);
    voice_ = options_.voice;
}

LivePipeline::~LivePipeline() { stop(); }

void LivePipeline::start(std::unique_ptr<FrameSource> source, FrameCallback onFrame, EndCallback onEnd)
{
    stop();
    if (!source)
        throw Error("live pipeline: no source");
    source_ = std::move(source);
    {
        std::lock_guard lock(mutex_);
        totals_ = {};
        latencies_.clear();
    }
    analyzer_.reset();
    for (auto& r : renderers_)
        r.setOptions(r.options());
    {
        std::lock_guard lock(transportMutex_);
        steps_ = 0;
        seekTo_ = -1; // a pause set before start() holds before the first frame
    }
    stopping_ = false;
    running_ = true;
    worker_ = std::thread([this, onFrame = std::move(onFrame), onEnd = std::move(onEnd)] {
        run(*source_, onFrame, onEnd);
    });
}

void LivePipeline::stop()
{
    {
        std::lock_guard lock(transportMutex_);
        stopping_ = true;
    }
    transportChanged_.notify_all(); // a worker held by a pause lets go
    if (auto* live = dynamic_cast<LiveSource*>(source_.get()))
        live->stop(); // a read() waiting for the next frame returns at once
    if (worker_.joinable())
        worker_.join();
    running_ = false;
    source_.reset();
}

void LivePipeline::setFilterOptions(const TemporalFilterOptions& options)
{
    std::lock_guard lock(mutex_);
    pendingFilter_ = options;
}

void LivePipeline::setRenderOptions(const RenderOptions& options)
{
    std::lock_guard lock(mutex_);
    pendingRender_ = options;
}

void LivePipeline::resetTracking()
{
    std::lock_guard lock(mutex_);
    pendingReset_ = true;
}

void LivePipeline::setOsc(std::optional<OscSenderOptions> options)
{
    // Built on the caller's thread, so a bad address is the caller's error, not the worker's.
    std::unique_ptr<OscSender> sender =
        options ? std::make_unique<OscSender>(analyzer_.analyzer().model().faceTemplate, std::move(*options)) : nullptr;
    std::lock_guard lock(mutex_);
    pendingOsc_ = std::move(sender);
}

void LivePipeline::setVoice(std::shared_ptr<const LiveVoice> voice)
{
    std::lock_guard lock(mutex_);
    pendingVoice_ = std::move(voice);
}

void LivePipeline::setPaused(bool paused)
{
    {
        std::lock_guard lock(transportMutex_);
        paused_ = paused;
        steps_ = 0;
    }
    transportChanged_.notify_all();
}

bool LivePipeline::paused() const
{
    std::lock_guard lock(transportMutex_);
    return paused_;
}

void LivePipeline::step()
{
    {
        std::lock_guard lock(transportMutex_);
        ++steps_;
    }
    transportChanged_.notify_all();
}

void LivePipeline::seek(int frame)
{
    {
        std::lock_guard lock(transportMutex_);
        seekTo_ = frame;
    }
    transportChanged_.notify_all();
}

bool LivePipeline::awaitTransport(FrameSource& source)
{
    std::unique_lock lock(transportMutex_);
    transportChanged_.wait(lock, [this] { return stopping_ || !paused_ || steps_ > 0 || seekTo_ >= 0; });
    if (stopping_)
        return false;
    if (seekTo_ >= 0) {
        const int to = seekTo_;
        seekTo_ = -1;
        source.seek(to);   // throws coart::Error naming the source for a frame it does not have
        analyzer_.reset(); // the frames before the cut say nothing about the ones after it
    } else if (paused_) {
        --steps_;
    }
    return true;
}

void LivePipeline::applyControls()
{
    std::lock_guard lock(mutex_);
    if (pendingFilter_) {
        analyzer_.setFilterOptions(*pendingFilter_);
        pendingFilter_.reset();
    }
    if (pendingRender_) {
        for (auto& r : renderers_)
            r.setOptions(*pendingRender_);
        pendingRender_.reset();
    }
    if (pendingReset_) {
        analyzer_.reset();
        pendingReset_ = false;
    }
    if (pendingOsc_) {
        osc_ = std::move(*pendingOsc_);
        pendingOsc_.reset();
    }
    if (pendingVoice_) {
        voice_ = std::move(*pendingVoice_);
        pendingVoice_.reset();
    }
}

LiveStats LivePipeline::stats() const
{
    LiveStats s;
    std::vector<double> latencies;
    {
        // Copied under the lock, sorted outside it: the worker takes this lock once a frame.
        std::lock_guard lock(mutex_);
        s = totals_;
        latencies.assign(latencies_.begin(), latencies_.end());
    }
    if (s.analysed > 0) {
        const double n = static_cast<double>(s.analysed);
        s.mean = {s.mean.wait / n, s.mean.align / n, s.mean.classify / n, s.mean.compose / n, s.mean.osc / n,
                  s.mean.latency / n};
        s.fps = s.seconds > 0 ? n / s.seconds : 0;
    }
    s.latencySamples = latencies.size();
    s.latencyMedian = percentile(latencies, 0.5);
    s.latency95 = percentile(latencies, 0.95);
    return s;
}

void LivePipeline::run(FrameSource& source, const FrameCallback& onFrame, const EndCallback& onEnd)
{
    const Clock::time_point start = Clock::now();
    const FaceTemplate& faceTemplate = analyzer_.analyzer().model().faceTemplate;
    // A frame's span, for the voice's closures shorter than a frame (shapeForFrame).
    const double frameSeconds = 1.0 / (source.fps() > 0 ? source.fps() : 30.0);
    std::deque<Clock::time_point> lastSecond;
    std::string error;
    try {
        long long analysed = 0;
        while (!stopping_) {
            LiveFrame out;
            if (!source.isLive() && !awaitTransport(source))
                break;
            const Clock::time_point waitFrom = Clock::now();
            if (!source.read(out.input))
                break;
            const Clock::time_point got = Clock::now();
            out.stamp = source.stamp();
            applyControls();
            StreamStageTimes st;
            out.curves = analyzer_.push(out.input, out.stamp.time, &out.aligned, &st);
            out.curves.frame = out.stamp.index;
            const Clock::time_point analysedAt = Clock::now();
            if (voice_)
                out.curves.mouthCue = voice_->shapeFor(out.stamp, frameSeconds);
            const std::optional<MouthShape>& cue = out.curves.mouthCue;
            for (std::size_t i = 0; i < renderers_.size(); ++i)
                out.characters.push_back(renderers_[i].render(
                    cue ? voicedLevels(*options_.characters[i], faceTemplate, *cue, out.curves.analysis.levels)
                        : out.curves.analysis.levels,
                    cue));
            const Clock::time_point composedAt = Clock::now();
            if (osc_)
                osc_->send(out.curves);
            const Clock::time_point done = Clock::now();
            out.times = {ms(waitFrom, got), st.align, st.classify, ms(analysedAt, composedAt), ms(composedAt, done),
                         ms(out.stamp.captured, done)};
            out.analysed = ++analysed;
            out.dropped = source.droppedFrames();
            lastSecond.push_back(done);
            while (done - lastSecond.front() > std::chrono::seconds(1))
                lastSecond.pop_front();
            out.fps = lastSecond.size() > 1 ? (lastSecond.size() - 1) / (ms(lastSecond.front(), done) / 1000.0) : 0;
            {
                std::lock_guard lock(mutex_);
                totals_.analysed = analysed;
                totals_.dropped = out.dropped;
                totals_.seconds = ms(start, done) / 1000.0;
                add(totals_.mean, out.times);
                latencies_.push_back(out.times.latency);
                if (latencies_.size() > kLatencyWindow)
                    latencies_.pop_front();
            }
            if (onFrame)
                onFrame(std::move(out));
        }
    } catch (const std::exception& e) {
        error = e.what();
    }
    {
        std::lock_guard lock(mutex_);
        totals_.dropped = source.droppedFrames();
    }
    running_ = false;
    if (onEnd && !stopping_)
        onEnd(error);
}

} // namespace coart
