// Frame sources (issue 14, core/io): recorded videos and image folders seek and step exactly (the studio's
// scrubbing), a truncated video says so instead of ending quietly, and live sources — a GStreamer pipeline and a
// video played at real-time speed — deliver frames on their own clock on their own thread, keep the newest and
// count the ones a slow consumer never took. There is no camera on these machines: "no camera" is tested.
#include "core/Error.h"
#include "core/io/FrameSource.h"
#include "core/io/ImageFile.h"
#include "core/io/LiveSource.h"
#include "core/io/MediaPlugin.h"
#include "core/io/SizeText.h"
#include "core/io/VideoWriter.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio/registry.hpp>

#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <iterator>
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

    // First, before anything here opens a video: a photo, a PNG written and read back, and a folder of images as a
    // frame source need no media plugin (core/io/MediaPlugin.h) — the start-up of `coart analyze PHOTO`.
    void stillImagesNeedNoMediaPlugin()
    {
        QVERIFY(!coart::mediaPluginLoaded());
        cv::Mat3b image(48, 64, cv::Vec3b(30, 120, 200));
        cv::circle(image, {32, 24}, 12, cv::Scalar(250, 250, 250), cv::FILLED);
        QVERIFY(cv::imwrite(path("still.jpg"), image)); // OpenCV's own writer, linked into the test itself
        QVERIFY(coart::writeImage(path("still.png"), image));
        QCOMPARE(cv::norm(coart::readImage(path("still.png")), image, cv::NORM_INF), 0.0);
        QVERIFY(coart::canReadImage(path("still.jpg")));
        for (const char* file : {"still.png", "still.jpg"}) {
            auto source = coart::openFrameSource(path(file));
            cv::Mat frame;
            QVERIFY(source->read(frame));
            QCOMPARE(frame.size(), image.size());
        }
        QVERIFY(!coart::mediaPluginLoaded());
        std::ifstream maps("/proc/self/maps");
        const std::string mapped((std::istreambuf_iterator<char>(maps)), std::istreambuf_iterator<char>());
        QVERIFY(mapped.find("coart-media.so") == std::string::npos);
        // A video does load it.
        writeVideo(path("needs-plugin.mkv"), 3, size_, 30);
        QVERIFY(coart::mediaPluginLoaded());
    }

    // PNG and JPEG read by core/io (libpng, libjpeg) give OpenCV's pixels, PNG written there OpenCV's bytes: every
    // pixel type the programs store, each compression they use, real photos and the documentation's screenshots.
    void pngAndJpegAreOpenCvsToTheByte()
    {
        cv::RNG rng(7);
        std::vector<cv::Mat> images;
        for (int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3, CV_16UC4}) {
            cv::Mat m(37, 53, type); // odd sizes: row padding
            rng.fill(m, cv::RNG::UNIFORM, 0, CV_MAT_DEPTH(type) == CV_8U ? 256 : 65536);
            images.push_back(m);
        }
        cv::Mat smooth(120, 160, CV_8UC3); // compressible, as art is
        for (int y = 0; y < smooth.rows; ++y)
            for (int x = 0; x < smooth.cols; ++x)
                smooth.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(x), uchar(y), uchar((x + y) / 2));
        images.push_back(smooth);
        const std::vector<std::vector<int>> params = {
            {}, {cv::IMWRITE_PNG_COMPRESSION, 3}, {cv::IMWRITE_PNG_COMPRESSION, 9},
            {cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_FILTERED}};
        std::vector<std::vector<uchar>> files;
        for (const cv::Mat& m : images)
            for (const auto& p : params) {
                std::vector<uchar> ours, theirs;
                QVERIFY(coart::encodeImage(".png", m, ours, p));
                QVERIFY(cv::imencode(".png", m, theirs, p));
                QVERIFY2(ours == theirs, qPrintable(QString("type %1, %2 params").arg(m.type()).arg(p.size())));
                files.push_back(theirs);
            }
        const std::size_t firstJpeg = files.size();
        for (int quality : {75, 95}) {
            std::vector<uchar> jpg;
            cv::Mat grey;
            cv::cvtColor(smooth, grey, cv::COLOR_BGR2GRAY);
            QVERIFY(cv::imencode(".jpg", smooth, jpg, {cv::IMWRITE_JPEG_QUALITY, quality}));
            files.push_back(jpg);
            QVERIFY(cv::imencode(".jpg", grey, jpg, {cv::IMWRITE_JPEG_QUALITY, quality}));
            files.push_back(jpg);
        }
        auto readAll = [](const QString& file) {
            QFile f(file);
            const QByteArray b = f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
            return std::vector<uchar>(b.begin(), b.end());
        };
        const QStringList realImages =
            QDir("/usr/share/doc/libdlib19.1/examples/faces").entryInfoList({"*.jpg"}, QDir::Files).isEmpty()
                ? QStringList()
                : QStringList{"/usr/share/doc/libdlib19.1/examples/faces/2008_002506.jpg",
                              "/usr/share/doc/libdlib19.1/examples/faces/2009_004587.jpg"};
        QStringList all = realImages;
        const QString source = qEnvironmentVariable("COART_SOURCE_DIR");
        QVERIFY2(!source.isEmpty(), "COART_SOURCE_DIR is not set (ctest sets it)");
        for (const QFileInfo& f : QDir(source + "/docs/images").entryInfoList({"*.png"}, QDir::Files))
            all << f.filePath();
        QVERIFY(all.size() > 10); // the documentation's screenshots are in the source tree
        for (const QString& f : all)
            files.push_back(readAll(f));
        for (const auto& bytes : files)
            for (int flags : {cv::IMREAD_UNCHANGED, cv::IMREAD_COLOR}) {
                const cv::Mat ours = coart::decodeImage(bytes, flags), theirs = cv::imdecode(bytes, flags);
                QVERIFY(!theirs.empty());
                QCOMPARE(ours.type(), theirs.type());
                QCOMPARE(ours.size(), theirs.size());
                QCOMPARE(cv::norm(ours, theirs, cv::NORM_INF), 0.0);
            }
        for (const QString& f : realImages)
            QCOMPARE(cv::norm(coart::readImage(f.toStdString()), cv::imread(f.toStdString()), cv::NORM_INF), 0.0);
        // Damaged files read as cv::imread reads them, never a crash: a PNG cut short is nothing; a JPEG cut short is
        // what libjpeg decodes with its end inserted (cv::imread's file source does the same; cv::imdecode's buffer
        // source leaves the missing rows undefined instead, so files are compared).
        for (const std::size_t i : {std::size_t(0), firstJpeg})
            for (const std::size_t keep : {files[i].size() / 3, files[i].size() - 2, std::size_t(12)}) {
                const std::string file = path(i == 0 ? "cut.png" : "cut.jpg");
                std::ofstream(file, std::ios::binary | std::ios::trunc)
                    .write(reinterpret_cast<const char*>(files[i].data()), static_cast<std::streamsize>(keep));
                const cv::Mat ours = coart::readImage(file, cv::IMREAD_UNCHANGED);
                const cv::Mat theirs = cv::imread(file, cv::IMREAD_UNCHANGED);
                QCOMPARE(ours.empty(), theirs.empty());
                if (!ours.empty())
                    QCOMPARE(cv::norm(ours, theirs, cv::NORM_INF), 0.0);
            }
        QVERIFY(coart::decodeImage(std::vector<uchar>(files[0].begin(), files[0].begin() + 100)).empty());
    }

    // Formats core/io does not decode itself go to OpenCV in the media plugin, with OpenCV's results.
    void otherFormatsGoThroughThePlugin()
    {
        cv::Mat3b image(20, 30, cv::Vec3b(1, 2, 3));
        QVERIFY(coart::writeImage(path("other.bmp"), image));
        QVERIFY(coart::canReadImage(path("other.bmp")));
        QCOMPARE(cv::norm(coart::readImage(path("other.bmp")), image, cv::NORM_INF), 0.0);
        QVERIFY(!coart::canReadImage(path("other.txt")));
        QVERIFY(coart::readImage(path("missing.png")).empty());
    }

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
