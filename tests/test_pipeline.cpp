// The live pipeline (issue 14, core/pipeline): capture → analysis on a worker thread → callback. On a recorded
// source it must give exactly what `coart analyze` computes (analyzeSource) and what `coart render` composes
// (renderCurves), frame for frame; on a live source slowed by its consumer, frames are dropped, counted, and the
// newest frame wins; a source that fails mid-stream reaches the end callback with its message. Also the training
// wizard's FramingMonitor (no model yet): every frame of a face looked at, a missing source named, stop() final.
#include "core/Error.h"
#include "core/analyze/StreamAnalyzer.h"
#include "core/io/FrameSource.h"
#include "core/io/LiveSource.h"
#include "core/pipeline/FramingMonitor.h"
#include "core/pipeline/LivePipeline.h"
#include "core/render/RenderCurves.h"
#include "core/synth/PerformanceGenerator.h"
#include "core/synth/SessionGenerator.h"
#include "core/toy/ToyFixtures.h"
#include "core/train/ActorTrainer.h"
#include "core/train/SessionLoader.h"

#include <opencv2/videoio/registry.hpp>

#include <QTemporaryDir>
#include <QtTest>

#include <condition_variable>
#include <filesystem>
#include <future>
#include <thread>

namespace {

using namespace coart;
namespace fs = std::filesystem;

// Runs `pipeline` on `source` to its end; the frames delivered and the end message.
struct Run {
    std::vector<LiveFrame> frames;
    std::string error;
};

Run runToEnd(LivePipeline& pipeline, std::unique_ptr<FrameSource> source,
             std::chrono::milliseconds perFrame = std::chrono::milliseconds(0))
{
    Run run;
    std::promise<std::string> ended;
    pipeline.start(
        std::move(source),
        [&](LiveFrame&& f) {
            run.frames.push_back(std::move(f));
            if (perFrame.count())
                std::this_thread::sleep_for(perFrame); // analysis "falls behind"
        },
        [&](const std::string& error) { ended.set_value(error); });
    run.error = ended.get_future().get();
    pipeline.stop();
    return run;
}

} // namespace

class TestPipeline : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    ActorModel model_;
    std::string performance_;

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        const fs::path root = dir_.path().toStdString();
        // A small marker session (15 fps) keeps synthesis and training quick.
        SessionOptions so;
        so.identity = 5;
        so.seed = 1;
        so.markers = true;
        so.fps = 15;
        const SessionManifest manifest = generateSession(so, root / "session");
        SessionLoadOptions lo;
        lo.aligner = "markers";
        const std::vector<TrainingClip> clips = loadSession(manifest, defaultTemplate(), lo);
        ActorTrainingOptions to;
        to.normalisation = normalisationOf(lo);
        to.crossValidationFolds = 0;
        model_ = trainActor("ann", defaultTemplate(), clips, to);
        PerformanceOptions po;
        po.identity = 5;
        po.seed = 2;
        po.seconds = 2;
        po.markers = true;
        generatePerformance(po, root / "perf");
        performance_ = (root / "perf" / "performance.mkv").string();
    }

    void recordedSourceEqualsAnalyzeAndRender()
    {
        const std::vector<CurveFrame> expected = [&] {
            auto source = openFrameSource(performance_);
            return analyzeSource(*source, model_, {});
        }();
        const Character character = testing::flatCharacter(model_.faceTemplate, {128, 128});
        LivePipelineOptions o;
        o.characters = {&character};
        o.render.blend = BlendMode::Linear;
        o.render.crossFadeFrames = 3;
        LivePipeline pipeline(model_, o);
        const Run run = runToEnd(pipeline, openFrameSource(performance_));
        QCOMPARE(run.error, std::string());
        QCOMPARE(run.frames.size(), expected.size());
        QCOMPARE(run.frames.size(), std::size_t(60));
        MuscleCurves curves;
        for (const CurveFrame& f : expected)
            curves.levels.push_back(f.analysis.levels);
        std::vector<cv::Mat> rendered;
        renderCurves(character, curves, o.render, [&](int, const cv::Mat& m) { rendered.push_back(m.clone()); });
        int changes = 0;
        for (std::size_t i = 0; i < expected.size(); ++i) {
            const LiveFrame& got = run.frames[i];
            QCOMPARE(got.curves.frame, expected[i].frame);
            QCOMPARE(got.curves.time, expected[i].time);
            QCOMPARE(got.curves.analysis.found, expected[i].analysis.found);
            QCOMPARE(got.curves.analysis.levels, expected[i].analysis.levels); // exactly: the same code
            QCOMPARE(got.characters.size(), std::size_t(1));
            QCOMPARE(cv::norm(got.characters[0], rendered[i], cv::NORM_INF), 0.0);
            QCOMPARE(got.input.size(), cv::Size(360, 240));
            QCOMPARE(got.analysed, static_cast<long long>(i + 1));
            QCOMPARE(got.dropped, 0LL);
            changes += i > 0 && cv::norm(got.characters[0], run.frames[i - 1].characters[0], cv::NORM_INF) > 0;
        }
        QVERIFY(changes > 10); // the character moves with the performance (measured: most frames differ)
        const LiveStats s = pipeline.stats();
        QCOMPARE(s.analysed, 60LL);
        QVERIFY(s.mean.align > 0 && s.mean.classify > 0 && s.mean.compose > 0 && s.latencyMedian > 0);
        qInfo("recorded, 360x240, markers: %.0f fps; mean ms align %.2f, classify %.2f, compose %.2f; latency median "
              "%.2f ms", s.fps, s.mean.align, s.mean.classify, s.mean.compose, s.latencyMedian);
    }

    void slowConsumerDropsAndTheNewestFrameWins()
    {
        LivePipeline pipeline(model_, {});
        // The performance played at 30 fps while each result takes the consumer 100 ms.
        const Run run = runToEnd(pipeline, openRealtimeSource(performance_), std::chrono::milliseconds(100));
        QCOMPARE(run.error, std::string());
        const LiveStats s = pipeline.stats();
        qInfo("live at 30 fps, consumer at 10 fps: %lld analysed, %lld dropped", s.analysed, s.dropped);
        QCOMPARE(s.analysed, static_cast<long long>(run.frames.size()));
        QCOMPARE(s.analysed + s.dropped, 60LL); // every frame captured was either analysed or dropped
        QVERIFY(s.dropped >= 20);               // measured: ~40 of 60
        int gaps = 0;
        for (std::size_t i = 1; i < run.frames.size(); ++i) {
            const int step = run.frames[i].curves.frame - run.frames[i - 1].curves.frame;
            QVERIFY(step >= 1);
            gaps += step - 1;
        }
        QCOMPARE(static_cast<long long>(gaps + run.frames.front().curves.frame + 59 - run.frames.back().curves.frame),
                 s.dropped);
    }

    void failureMidStreamReachesTheEndCallback()
    {
        const std::string broken = dir_.filePath("broken.mkv").toStdString();
        fs::copy_file(performance_, broken);
        fs::resize_file(broken, fs::file_size(broken) / 2);
        LivePipeline pipeline(model_, {});
        const Run run = runToEnd(pipeline, openFrameSource(broken));
        QVERIFY2(run.error.find(broken) == 0 && run.error.find("truncated") != std::string::npos, run.error.c_str());
        QVERIFY(!run.frames.empty() && run.frames.size() < 60); // the frames before the damage were delivered
    }

    void stopEndsALiveStreamAndControlsApply()
    {
        const Character character = testing::flatCharacter(model_.faceTemplate, {128, 128});
        LivePipelineOptions o;
        o.characters = {&character, &character}; // two characters side by side
        LivePipeline pipeline(model_, o);
        std::mutex m;
        std::condition_variable cv;
        std::vector<LiveFrame> got;
        bool ended = false;
        pipeline.start(openRealtimeSource(performance_), [&](LiveFrame&& f) {
            std::lock_guard lock(m);
            got.push_back(std::move(f));
            cv.notify_all();
        }, [&](const std::string&) { ended = true; });
        {
            std::unique_lock lock(m);
            QVERIFY(cv.wait_for(lock, std::chrono::seconds(30), [&] { return got.size() >= 5; }));
        }
        pipeline.resetTracking();
        pipeline.stop(); // long before the 2 s stream ends
        QVERIFY(!pipeline.running());
        QVERIFY(!ended); // stop() is not an end of the stream: no end callback
        const std::size_t n = got.size();
        QVERIFY(n >= 5 && n < 60);
        QCOMPARE(got.back().characters.size(), std::size_t(2));
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        QCOMPARE(got.size(), n); // nothing after stop()
        QVERIFY(errorOf([&] {
                    OscSenderOptions bad;
                    bad.endpoint = {"no-such-host.invalid", 9000};
                    pipeline.setOsc(bad);
                }).find("no-such-host.invalid") != std::string::npos);
    }

private:
    template <typename F>
    static std::string errorOf(F&& f)
    {
        try {
            f();
        } catch (const Error& e) {
            return e.what();
        }
        return {};
    }

private slots:
    void framingMonitorLooksAtEveryFrameOfAFace()
    {
        // A recorded source: every frame in order, the synthetic actor's markers found in each, no hint (the
        // marker aligner has 4 points, so only the picture's brightness and the face's presence are judged).
        FramingMonitor monitor("markers");
        std::vector<FramingFrame> got;
        std::promise<std::string> ended;
        monitor.start(openFrameSource(performance_), [&](FramingFrame&& f) { got.push_back(std::move(f)); },
                      [&](const std::string& e) { ended.set_value(e); });
        QCOMPARE(ended.get_future().get(), std::string());
        monitor.stop();
        QCOMPARE(int(got.size()), openFrameSource(performance_)->frameCount());
        for (std::size_t i = 0; i < got.size(); ++i) {
            QCOMPARE(got[i].frames, static_cast<long long>(i + 1));
            QVERIFY2(got[i].face.found && got[i].face.points.size() == 4, std::to_string(i).c_str());
            QVERIFY2(got[i].hints.empty(), got[i].hints.empty() ? "" : got[i].hints.front().c_str());
            QVERIFY(got[i].face.canonical.empty()); // only points and verdicts are handed over
        }
    }

    void framingMonitorSaysWhyThereIsNoFace()
    {
        if (!cv::videoio_registry::hasBackend(cv::CAP_GSTREAMER))
            QSKIP("this OpenCV has no GStreamer backend (needed for a black live test stream)");
        FramingMonitor blank("markers");
        std::promise<std::vector<std::string>> hints;
        std::atomic<bool> once{false};
        blank.start("gst:videotestsrc is-live=true pattern=black ! video/x-raw,width=160,height=120,framerate=15/1 ! "
                    "videoconvert ! video/x-raw,format=BGR ! appsink",
                    [&](FramingFrame&& f) {
                        if (!once.exchange(true))
                            hints.set_value(f.hints);
                    },
                    [&](const std::string& e) {
                        if (!once.exchange(true))
                            hints.set_value({"ended: " + e});
                    });
        const std::vector<std::string> h = hints.get_future().get();
        blank.stop();
        QVERIFY2(h.size() == 2 && h[0].find("too dark") == 0 && h[1].find("no face found") == 0,
                 h.empty() ? "" : h.front().c_str());
    }

    void framingMonitorNamesAMissingSourceAndStops()
    {
        const std::string missing = dir_.filePath("no-such.mkv").toStdString();
        FramingMonitor monitor("markers");
        std::promise<std::string> ended;
        monitor.start(missing, [](FramingFrame&&) {}, [&](const std::string& e) { ended.set_value(e); });
        const std::string error = ended.get_future().get();
        QVERIFY2(error.find(missing) != std::string::npos, error.c_str());
        monitor.stop();
        QVERIFY(!monitor.running());

        // stop() on a live source ends its wait at once; no callback after it returns.
        std::atomic<int> frames{0};
        std::atomic<bool> endCalled{false};
        monitor.start(openRealtimeSource(performance_), [&](FramingFrame&&) { ++frames; },
                      [&](const std::string&) { endCalled = true; });
        QTRY_VERIFY_WITH_TIMEOUT(frames >= 3, 20000);
        monitor.stop();
        const int n = frames;
        std::this_thread::sleep_for(std::chrono::milliseconds(150));
        QCOMPARE(int(frames), n);
        QVERIFY(!endCalled);
        QVERIFY(!monitor.running());
    }
};

QTEST_GUILESS_MAIN(TestPipeline)
#include "test_pipeline.moc"
