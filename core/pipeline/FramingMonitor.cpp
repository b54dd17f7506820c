#include "core/pipeline/FramingMonitor.h"

#include "core/Error.h"
#include "core/io/LiveSource.h"

#include <chrono>
#include <deque>

namespace coart {

FramingMonitor::FramingMonitor(std::string aligner, FramingOptions options)
    : aligner_(std::move(aligner)), options_(options)
{
}

FramingMonitor::~FramingMonitor() { stop(); }

void FramingMonitor::start(std::unique_ptr<FrameSource> source, FrameCallback onFrame, EndCallback onEnd)
{
    if (!source)
        throw Error("framing monitor: no source");
    auto shared = std::make_shared<std::unique_ptr<FrameSource>>(std::move(source));
    launch([shared] { return std::move(*shared); }, std::move(onFrame), std::move(onEnd));
}

void FramingMonitor::start(std::string spec, FrameCallback onFrame, EndCallback onEnd)
{
    launch([spec = std::move(spec)]() -> std::unique_ptr<FrameSource> { return openLiveSource(spec); },
           std::move(onFrame), std::move(onEnd));
}

void FramingMonitor::launch(std::function<std::unique_ptr<FrameSource>()> open, FrameCallback onFrame,
                            EndCallback onEnd)
{
    stop();
    {
        std::lock_guard lock(mutex_);
        stopping_ = false;
    }
    running_ = true;
    worker_ = std::thread([this, open = std::move(open), onFrame = std::move(onFrame), onEnd = std::move(onEnd)] {
        std::string error;
        try {
            run(open, onFrame);
        } catch (const std::exception& e) {
            error = e.what();
        }
        bool stopped = false;
        {
            std::lock_guard lock(mutex_);
            stopped = stopping_;
        }
        running_ = false;
        if (onEnd && !stopped) // stop() asked for it: no callback after it returns
            onEnd(error);
    });
}

void FramingMonitor::run(const std::function<std::unique_ptr<FrameSource>()>& open, const FrameCallback& onFrame)
{
    using Clock = std::chrono::steady_clock;
    const std::unique_ptr<FrameSource> source = open();
    const std::unique_ptr<FaceAligner> align = createAligner(aligner_);
    {
        std::lock_guard lock(mutex_);
        if (stopping_)
            return;
        source_ = source.get();
    }
    // Unpublished before `source` is destroyed (declared after it), so stop() never reaches a dead source.
    struct Unpublish {
        FramingMonitor& m;
        ~Unpublish()
        {
            std::lock_guard lock(m.mutex_);
            m.source_ = nullptr;
        }
    } unpublish{*this};
    std::deque<Clock::time_point> lastSecond; // the frames' times, for the rate shown
    long long frames = 0;
    for (;;) {
        {
            std::lock_guard lock(mutex_);
            if (stopping_)
                return;
        }
        FramingFrame f;
        if (!source->read(f.input))
            return;
        f.face = align->align(f.input);
        f.face.canonical.release(); // only the points and the verdict are shown
        f.face.normalised.release();
        f.hints = framingHints(f.input, f.face, options_);
        f.frames = ++frames;
        f.dropped = source->droppedFrames();
        const Clock::time_point now = Clock::now();
        lastSecond.push_back(now);
        while (now - lastSecond.front() > std::chrono::seconds(1))
            lastSecond.pop_front();
        f.fps = static_cast<double>(lastSecond.size());
        onFrame(std::move(f));
    }
}

void FramingMonitor::stop()
{
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
        if (auto* live = dynamic_cast<LiveSource*>(source_))
            live->stop(); // a read() waiting for the next frame returns at once
    }
    if (worker_.joinable())
        worker_.join();
    running_ = false;
}

} // namespace coart
