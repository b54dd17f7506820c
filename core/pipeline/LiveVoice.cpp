#include "core/pipeline/LiveVoice.h"

#include "core/Error.h"
#include "core/audio/LiveAudioSource.h"
#include "core/lipsync/PhoneRecognizer.h"

#include <algorithm>
#include <ctime>

namespace coart {

namespace {

using Clock = std::chrono::steady_clock;

// CPU seconds of the calling thread: what listening costs, without the GStreamer threads that deliver the sound.
double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double percentile(std::vector<double> v, double p)
{
    if (v.empty())
        return 0;
    const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

// Appends `c` to `track`, joining it to the last cue when both show the same shape.
void appendCue(MouthCueTrack& track, const MouthCue& c)
{
    if (c.end <= c.start)
        return;
    if (!track.empty() && track.back().shape == c.shape && track.back().end >= c.start) {
        track.back().end = std::max(track.back().end, c.end);
        return;
    }
    track.push_back(c);
}

// A frame this much newer than the analysed sound is not "the newest cue, a little late" any more: the sound has
// stalled, and the mouth rests rather than hold a shape.
constexpr double kHoldSeconds = 0.5;

} // namespace

void spliceCues(MouthCueTrack& into, const MouthCueTrack& newer, double from)
{
    MouthCueTrack merged;
    merged.reserve(into.size() + newer.size());
    for (MouthCue c : into) {
        if (c.start >= from)
            break;
        c.end = std::min(c.end, from);
        appendCue(merged, c);
    }
    for (MouthCue c : newer) {
        if (c.end <= from)
            continue;
        c.start = std::max(c.start, from);
        appendCue(merged, c);
    }
    into = std::move(merged);
}

LiveVoice::LiveVoice(const std::string& spec, LiveVoiceOptions options)
    : options_(std::move(options)), description_(spec)
{
    if (!(options_.updateSeconds > 0) || !(options_.windowSeconds > options_.settleSeconds + options_.updateSeconds) ||
        options_.settleSeconds < 0)
        throw Error("live voice: the window (" + std::to_string(options_.windowSeconds) +
                    " s) must be longer than the settled part plus one update");
    recognizer_ = makePhoneRecognizer(options_.lipSync.recognizer); // a missing model fails before listening
    live_ = true;
    source_ = std::make_unique<LiveAudioSource>(spec, 16000, options_.startTimeout);
    rate_ = source_->sampleRate();
    thread_ = std::thread(&LiveVoice::run, this);
}

LiveVoice::LiveVoice(const AudioClip& clip, LiveVoiceOptions options)
    : options_(std::move(options)), description_(clip.source)
{
    const LipSyncResult r = lipSync(clip, options_.lipSync);
    cues_ = r.cues;
    analysed_ = r.duration;
    recorded_ = clip;
    heard_ = clip.duration();
    ended_ = true;
}

LiveVoice::~LiveVoice() { stop(); }

void LiveVoice::stop()
{
    stopping_ = true;
    if (thread_.joinable())
        thread_.join(); // the next chunk is due within tens of ms; a stalled source times out in read()
    source_.reset();
}

double LiveVoice::timeOf(const FrameStamp& stamp) const
{
    std::lock_guard lock(mutex_);
    if (!live_)
        return stamp.time;
    return hasOrigin_ ? std::chrono::duration<double>(stamp.captured - origin_).count() : -1.0;
}

MouthShape LiveVoice::shapeFor(const FrameStamp& stamp, double frameSeconds) const
{
    double t = timeOf(stamp);
    std::lock_guard lock(mutex_);
    if (live_ && t > analysed_) {
        // Newer than the analysed sound: the newest cue (latency compensation), unless the sound has stalled or ended.
        if (ended_ || t - analysed_ > kHoldSeconds)
            return MouthShape::X;
        t = std::max(0.0, analysed_ - 1e-6);
    }
    return shapeForFrame(cues_, t, frameSeconds);
}

MouthCueTrack LiveVoice::cues() const
{
    std::lock_guard lock(mutex_);
    return cues_;
}

double LiveVoice::analysedUntil() const
{
    std::lock_guard lock(mutex_);
    return analysed_;
}

LiveVoiceStats LiveVoice::stats() const
{
    LiveVoiceStats s;
    std::vector<double> latencies;
    {
        std::lock_guard lock(mutex_);
        s.updates = updates_;
        s.heard = heard_;
        s.cpuPerSecond = heard_ > 0 ? cpu_ / heard_ : 0;
        s.ended = ended_;
        s.error = error_;
        latencies.assign(latencies_.begin(), latencies_.end());
    }
    s.latencyMedian = percentile(latencies, 0.5);
    s.latency95 = percentile(latencies, 0.95);
    return s;
}

void LiveVoice::keepAudio(bool on)
{
    std::lock_guard lock(mutex_);
    keeping_ = on;
    kept_ = on && !live_ ? recorded_ : AudioClip{};
}

AudioClip LiveVoice::takeAudio()
{
    std::lock_guard lock(mutex_);
    AudioClip taken = kept_;
    kept_.samples.clear();
    return taken;
}

bool LiveVoice::waitForEnd(std::chrono::milliseconds timeout) const
{
    std::unique_lock lock(mutex_);
    return endedChanged_.wait_for(lock, timeout, [this] { return ended_; });
}

void LiveVoice::update(const std::vector<float>& window, double windowStart, double end)
{
    AudioClip clip;
    clip.sampleRate = rate_;
    clip.start = windowStart;
    clip.source = description_;
    clip.samples = window;
    const LipSyncResult fresh = lipSync(clip, *recognizer_, options_.lipSync); // cues from 0: Ⓧ before the window
    std::lock_guard lock(mutex_);
    // Settled: everything before the window's context part (and never past what the cues already cover).
    const double keepBefore = std::min(windowStart > 0 ? windowStart + options_.settleSeconds : 0.0, analysed_);
    spliceCues(cues_, fresh.cues, keepBefore);
    // Bounded: cues older than keepSeconds go (a frame never asks that far back).
    const auto old = std::find_if(cues_.begin(), cues_.end(),
                                  [&](const MouthCue& c) { return c.end >= end - options_.keepSeconds; });
    cues_.erase(cues_.begin(), old);
    analysed_ = end;
}

void LiveVoice::run()
{
    const double cpuFrom = threadCpuSeconds();
    const auto windowSamples = static_cast<std::size_t>(options_.windowSeconds * rate_);
    std::vector<float> window; // the newest windowSeconds of sound
    long long total = 0;       // samples received
    const bool deviceLike = description_ == "mic" || description_ == "test";
    double lastUpdate = 0;
    try {
        bool more = true;
        while (more && !stopping_) {
            std::vector<float> chunk;
            more = source_->read(chunk);
            const Clock::time_point arrived = Clock::now();
            total += static_cast<long long>(chunk.size());
            const double end = static_cast<double>(total) / rate_;
            {
                std::lock_guard lock(mutex_);
                // A device hands a chunk over once its last sample is captured; a file played in real time (appsink
                // synchronised to the clock) when its first sample is due.
                const double heardUntil = deviceLike ? end : end - static_cast<double>(chunk.size()) / rate_;
                const Clock::time_point origin =
                    arrived - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(heardUntil));
                if (!hasOrigin_ || origin < origin_)
                    origin_ = origin;
                hasOrigin_ = true;
                heard_ = end;
                if (keeping_) {
                    if (kept_.samples.empty()) {
                        kept_.sampleRate = rate_;
                        kept_.source = description_;
                        kept_.start = end - static_cast<double>(chunk.size()) / rate_;
                    }
                    kept_.samples.insert(kept_.samples.end(), chunk.begin(), chunk.end());
                }
            }
            window.insert(window.end(), chunk.begin(), chunk.end());
            if (window.size() > windowSamples)
                window.erase(window.begin(), window.begin() + static_cast<std::ptrdiff_t>(window.size() - windowSamples));
            // At the end of a file the last sound is analysed however little of it there is.
            if (window.empty() || (more && end - lastUpdate < options_.updateSeconds))
                continue;
            update(window, end - static_cast<double>(window.size()) / rate_, end);
            lastUpdate = end;
            const double latency = 1000.0 * static_cast<double>(chunk.size()) / rate_ +
                                   std::chrono::duration<double, std::milli>(Clock::now() - arrived).count();
            std::lock_guard lock(mutex_);
            ++updates_;
            latencies_.push_back(latency);
            if (latencies_.size() > kLatencyWindow)
                latencies_.pop_front();
            cpu_ = threadCpuSeconds() - cpuFrom;
        }
    } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        error_ = e.what();
    }
    {
        std::lock_guard lock(mutex_);
        cpu_ = threadCpuSeconds() - cpuFrom;
        ended_ = true;
    }
    endedChanged_.notify_all();
}

} // namespace coart
