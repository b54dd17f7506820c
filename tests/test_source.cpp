// Frame sources (issue 14, core/io): recorded videos and image folders seek and step exactly (the studio's
// scrubbing), a truncated video says so instead of ending quietly, and live sources — a GStreamer pipeline and a
// video played at real-time speed — deliver frames on their own clock on their own thread, keep the newest and
// count the ones a slow consumer never took. There is no camera on these machines: "no camera" is tested.
#include "core/Error.h"
#include "core/io/FrameSource.h"
#include "core/io/LiveSource.h"
#include "core/io/SizeText.h"
#include "core/io/VideoWriter.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio/registry.hpp>

#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <thread>

namespace {

using namespace coart;

template <typename F>
QString errorOf(F&& f)
{
    try {
        f();
    } catch (const Error& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

// Frame i is a flat grey of 6·i with a bright square whose position also encodes i: in a lossless video frame i is
// recognised by its mean grey alone.
cv::Mat numberedFrame(int i, cv::Size size)
{
    cv::Mat f(size, CV_8UC3, cv::Scalar::all(6 * i));
    cv::rectangle(f, cv::Rect(4 + (i % 8) * 4, 4, 4, 4), cv::Scalar::all(255), cv::FILLED);
    return f;
}

int frameNumber(const cv::Mat& frame, cv::Size size)
{
    cv::Mat body = frame(cv::Rect(0, size.height / 2, size.width, size.height / 2));
    return cvRound(cv::mean(body)[0] / 6.0);
}

void writeVideo(const std::string& path, int frames, cv::Size size, double fps)
{
    VideoWriter w(path, size, fps);
    for (int i = 0; i < frames; ++i)
        w.write(numberedFrame(i, size));
    w.close();
}

// 60 frames of noise (every frame costs about the same bytes), then cut at half its bytes.
void writeTruncated(const std::string& path)
{
    const cv::Size size{320, 240};
    {
        VideoWriter w(path, size, 30);
        cv::Mat noise(size, CV_8UC3);
        cv::RNG rng(1);
        for (int i = 0; i < 60; ++i) {
            rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
            w.write(noise);
        }
    }
    std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
}

bool haveGStreamer() { return cv::videoio_registry::hasBackend(cv::CAP_GSTREAMER); }

} // namespace

class TestSource : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    std::string path(const char* name) const { return dir_.filePath(name).toStdString(); }
    const cv::Size size_{64, 48};

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void videoSeeksAndStepsExactly_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("FFV1 mkv (lossless)") << "clip.mkv";
        QTest::newRow("H.264 mp4") << "clip.mp4";
    }
    void videoSeeksAndStepsExactly()
    {
        QFETCH(QString, file);
        const std::string video = path(qPrintable(file));
        writeVideo(video, 40, size_, 30);
        auto source = openFrameSource(video);
        QVERIFY(!source->isLive());
        QVERIFY(source->canSeek());
        QCOMPARE(source->frameCount(), 40);
        QCOMPARE(source->position(), 0);
        cv::Mat f;
        std::vector<cv::Mat> sequential; // what reading from the start gives: a seek must land on the same frame
        while (source->read(f))
            sequential.push_back(f.clone());
        QCOMPARE(sequential.size(), std::size_t(40));
        if (file.endsWith(".mkv"))
            for (int i = 0; i < 40; ++i) // lossless: the very frames written
                QCOMPARE(frameNumber(sequential[std::size_t(i)], size_), i);
        // Long jumps both ways, steps and short hops forward; each lands exactly.
        for (int target : {30, 5, 6, 7, 39, 0, 20, 12, 1}) {
            source->seek(target);
            QCOMPARE(source->position(), target);
            QVERIFY(source->read(f));
            QCOMPARE(cv::norm(f, sequential[std::size_t(target)], cv::NORM_INF), 0.0);
            QCOMPARE(source->stamp().index, target);
            QCOMPARE(source->stamp().time, target / 30.0);
            QCOMPARE(source->position(), target + 1);
        }
        // Stepping on from a seek reads the following frames.
        source->seek(36);
        for (int i = 36; i < 40; ++i) {
            QVERIFY(source->read(f));
            QCOMPARE(cv::norm(f, sequential[std::size_t(i)], cv::NORM_INF), 0.0);
        }
        QVERIFY(!source->read(f));
        const QString why = errorOf([&] { source->seek(40); });
        QVERIFY2(why.contains(QString::fromStdString(video)) && why.contains("frame 40 is outside the 40 frames"),
                 qPrintable(why));
    }

    void imageFolderSeeks()
    {
        const std::string folder = path("images");
        std::filesystem::create_directory(folder);
        for (int i = 0; i < 5; ++i)
            cv::imwrite(folder + "/f" + std::to_string(i) + ".png", numberedFrame(i, size_));
        auto source = openFrameSource(folder);
        QVERIFY(source->canSeek());
        cv::Mat f;
        source->seek(3);
        QVERIFY(source->read(f));
        QCOMPARE(frameNumber(f, size_), 3);
        source->seek(0);
        QVERIFY(source->read(f));
        QCOMPARE(frameNumber(f, size_), 0);
        QCOMPARE(source->stamp().index, 0);
        QVERIFY(errorOf([&] { source->seek(-1); }).contains("frame -1 is outside the 5 frames"));
    }

    void truncatedVideoSaysSo()
    {
        const std::string video = path("truncated.mkv");
        writeTruncated(video);
        auto source = openFrameSource(video);
        QCOMPARE(source->frameCount(), 60); // the header still states the whole clip
        cv::Mat f;
        int read = 0;
        const QString why = errorOf([&] {
            while (source->read(f))
                ++read;
        });
        qInfo("truncated at half its bytes: %d frames read, then: %s", read, qPrintable(why));
        QVERIFY2(why.startsWith(QString::fromStdString(video)) && why.contains("truncated"), qPrintable(why));
        QVERIFY(read > 10 && read < 60); // measured: 29
    }

    void gstreamerSourceIsLiveAndCountsDrops()
    {
        if (!haveGStreamer())
            QSKIP("this OpenCV has no GStreamer backend");
        // 60 frames at 30 fps on the pipeline's own clock; the consumer takes one every 100 ms.
        auto source = openGStreamerSource("videotestsrc is-live=true num-buffers=60 ! "
                                          "video/x-raw,width=160,height=120,framerate=30/1 ! videoconvert ! "
                                          "video/x-raw,format=BGR ! appsink");
        QVERIFY(source->isLive());
        QVERIFY(!source->canSeek());
        QCOMPARE(source->fps(), 30.0);
        cv::Mat f;
        int delivered = 0, gaps = 0, last = -1;
        double lastTime = -1;
        while (source->read(f)) {
            QCOMPARE(f.size(), cv::Size(160, 120));
            QCOMPARE(f.type(), CV_8UC3);
            const FrameStamp s = source->stamp();
            QVERIFY(s.index > last && s.time > lastTime);
            gaps += s.index - last - 1; // the frames dropped in between
            last = s.index;
            lastTime = s.time;
            ++delivered;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        qInfo("GStreamer, 60 frames at 30 fps, consumer at 10 fps: %d delivered, %lld dropped", delivered,
              source->droppedFrames());
        QCOMPARE(source->capturedFrames(), 60LL);
        QCOMPARE(delivered + source->droppedFrames(), 60LL);
        QCOMPARE(static_cast<long long>(gaps) + (59 - last), source->droppedFrames());
        QVERIFY(source->droppedFrames() >= 20); // at least a third dropped (measured: 40 of 60)
    }

    void realtimeFileFollowsItsClock()
    {
        const std::string video = path("realtime.mkv");
        writeVideo(video, 15, size_, 30);
        auto source = openLiveSource(video); // a path: played in real time
        QVERIFY(source->isLive());
        const auto start = std::chrono::steady_clock::now();
        cv::Mat f;
        int n = 0;
        while (source->read(f)) {
            QCOMPARE(source->stamp().time, source->stamp().index / 30.0);
            QCOMPARE(frameNumber(f, size_), source->stamp().index);
            ++n;
        }
        // Pacing only ever waits: the 15th frame cannot arrive before 14/30 s.
        QVERIFY(std::chrono::steady_clock::now() - start >= std::chrono::milliseconds(14 * 1000 / 30));
        QCOMPARE(n + source->droppedFrames(), 15LL);
    }

    void truncatedLiveFileReportsOnRead()
    {
        const std::string video = path("truncated-live.mkv");
        writeTruncated(video);
        auto source = openRealtimeSource(video);
        cv::Mat f;
        const QString why = errorOf([&] {
            while (source->read(f)) {
            }
        });
        QVERIFY2(why.contains("truncated"), qPrintable(why));
    }

    void noCameraIsAClearError()
    {
        QString why = errorOf([] { openCamera(99); });
        QVERIFY2(why.startsWith("no camera: /dev/video99 does not exist"), qPrintable(why));
        if (cameraDevices().empty()) {
            why = errorOf([] { openLiveSource("camera"); });
            QVERIFY2(why == "no camera: /dev/video0 does not exist (this machine has no video device)", qPrintable(why));
        }
        why = errorOf([] { openLiveSource("camera:front"); });
        QVERIFY2(why.contains("camera:N"), qPrintable(why));
        // A size and a rate are asked of the device; the device itself is checked first.
        why = errorOf([] { openLiveSource("camera:99@640x480@30"); });
        QVERIFY2(why.startsWith("no camera: /dev/video99 does not exist"), qPrintable(why));
        for (const char* bad : {"camera:0@640", "camera:0@640x480@", "camera@x480", "camera:0@640x480@30@1"}) {
            why = errorOf([bad] { openLiveSource(bad); });
            QVERIFY2(why.contains("camera:N@WIDTHxHEIGHT@FPS"), qPrintable(why));
        }
        // Nothing else breaks: a live stream still opens afterwards.
        if (haveGStreamer()) {
            auto source = openLiveSource("gst:videotestsrc num-buffers=2 ! videoconvert ! video/x-raw,format=BGR ! appsink");
            cv::Mat f;
            QVERIFY(source->read(f));
        }
    }

    // A file whose name starts with "camera" is a file (it was refused as a bad camera spec).
    void aFileNamedCameraIsAFile()
    {
        QVERIFY(isCameraSpec("camera") && isCameraSpec("camera:1") && isCameraSpec("camera:0@640x480@30") &&
                isCameraSpec("camera@640x480"));
        QVERIFY(!isCameraSpec("camera1.mp4") && !isCameraSpec("cameras/take.mkv") && !isLiveSpec("camera1.mp4"));
        QVERIFY(isLiveSpec("gst:videotestsrc ! appsink"));
        writeVideo(path("camera1.mkv"), 5, size_, 30);
        const QString cwd = QDir::currentPath();
        QVERIFY(QDir::setCurrent(dir_.path()));
        std::unique_ptr<LiveSource> source;
        const QString why = errorOf([&] { source = openLiveSource("camera1.mkv"); });
        QDir::setCurrent(cwd);
        QVERIFY2(why.isEmpty(), qPrintable(why));
        cv::Mat f;
        QVERIFY(source->read(f));
        QCOMPARE(frameNumber(f, size_), 0);
    }

    // One size parser for --size, --canvas and the studio's canvas field: the same spellings everywhere.
    void sizesParseAlikeEverywhere()
    {
        QCOMPARE(parseSizeText("640x480", "--size"), cv::Size(640, 480));
        QCOMPARE(parseSizeText("640X480", "--size"), cv::Size(640, 480));
        QCOMPARE(parseSizeText(" 64 x 48 ", "--canvas"), cv::Size(64, 48));
        for (const char* bad : {"640", "640x", "x480", "640x480x3", "-640x480", "0x480", "big", "99999x2"}) {
            const QString why = errorOf([bad] { parseSizeText(bad, "--canvas", 1, 8192); });
            QVERIFY2(why.startsWith(QString("--canvas \"%1\": expected WIDTHxHEIGHT").arg(bad)), qPrintable(why));
        }
        QVERIFY(errorOf([] { parseSizeText("1x1", "--size", 2); }).contains("each side 2 to 8192"));
    }

    void badPipelineNamesIt()
    {
        if (!haveGStreamer())
            QSKIP("this OpenCV has no GStreamer backend");
        const QString why = errorOf([] { openGStreamerSource("nosuchelement ! appsink"); });
        QVERIFY2(why.contains("GStreamer pipeline \"nosuchelement ! appsink\": does not start"), qPrintable(why));
        QVERIFY(errorOf([&] { openLiveSource(path("missing.mp4")); }).contains("missing.mp4: no such file"));
    }
};

QTEST_GUILESS_MAIN(TestSource)
#include "test_source.moc"
