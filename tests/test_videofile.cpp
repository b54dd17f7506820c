// Video files read with FFmpeg directly (core/io/VideoFileBackend.h, the coart-video-file.so plugin) give OpenCV's
// FFmpeg backend's frames to the pixel, its frame rate, frame count and size, on every kind of clip the programs
// meet: H.264 with sound, odd sizes, 4:4:4 and 10-bit, full-range MJPEG, BT.709-tagged video, rotation metadata
// (a phone filmed upright), variable frame rate, FFV1 and VP9 — made here with the ffmpeg tool — and the real clips
// in ../shared/data/real when present. A video's first frame loads this plugin only, not the media plugin with
// videoio; seeks land where reading from the start lands; a file that is no video is named.
#include "core/Error.h"
#include "core/io/FrameSource.h"
#include "core/io/MediaPlugin.h"
#include "core/io/VideoFileBackend.h"

#include "support/Ffmpeg.h"

#include <opencv2/videoio.hpp>

#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace {

using namespace coart;

const char* const kRealClips = "/../shared/data/real/";

QString realClip(const char* name)
{
    return QString::fromLocal8Bit(qgetenv("COART_SOURCE_DIR")) + kRealClips + name;
}

} // namespace

class TestVideoFile : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }

    // A clip made with ffmpeg from its test pattern (and a tone when `sound`), `seconds` long.
    QString make(const QString& name, const QString& pattern, const QStringList& encode, double seconds = 1.5,
                 bool sound = false)
    {
        QStringList args{"-f", "lavfi", "-i", pattern};
        if (sound)
            args << "-f" << "lavfi" << "-i" << "sine=frequency=440:sample_rate=48000";
        args << "-t" << QString::number(seconds) << encode << path(name);
        const QByteArray why = test::ffmpeg(args);
        if (!why.isEmpty())
            qFatal("%s", why.constData());
        return path(name);
    }
    // `source` with its video stream's display matrix turned by `degrees` (stream copy: the same coded frames).
    QString rotated(const QString& source, int degrees, const QString& name)
    {
        const QByteArray why = test::ffmpeg({"-i", source, "-c", "copy", "-metadata:s:v:0",
                                             "rotate=" + QString::number(degrees), path(name)});
        if (!why.isEmpty())
            qFatal("%s", why.constData());
        return path(name);
    }

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    // First, before anything here writes a video through the media plugin: a video's first frame, its frame rate
    // and count come from the video-file plugin alone.
    void aVideoNeedsOnlyTheVideoFilePlugin()
    {
        const QString clip = make("first.mp4", "testsrc2=size=320x240:rate=30", {"-c:v", "libx264"}, 1.0, true);
        QVERIFY(!mediaPluginLoaded(Plugin::Media));
        auto source = openFrameSource(clip.toStdString());
        cv::Mat frame;
        QVERIFY(source->read(frame));
        QCOMPARE(frame.size(), cv::Size(320, 240));
        QCOMPARE(source->fps(), 30.0);
        QCOMPARE(source->frameCount(), 30);
        QVERIFY(mediaPluginLoaded(Plugin::VideoFile));
        QVERIFY(!mediaPluginLoaded(Plugin::Media));
        std::ifstream maps("/proc/self/maps");
        const std::string mapped((std::istreambuf_iterator<char>(maps)), std::istreambuf_iterator<char>());
        QVERIFY(mapped.find("coart-video-file.so") != std::string::npos);
        QVERIFY(mapped.find("coart-media.so") == std::string::npos);
    }

    void framesAreOpenCvs_data()
    {
        QTest::addColumn<QString>("clip");
        const QString bars = "testsrc2=size=320x240:rate=30";
        QTest::newRow("H.264 mp4 with AAC sound")
            << make("h264.mp4", bars, {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-c:a", "aac"}, 2.0, true);
        QTest::newRow("H.264 4:4:4, odd size 321x241")
            << make("odd444.mp4", "testsrc2=size=320x240:rate=30,scale=321:241", {"-c:v", "libx264", "-pix_fmt", "yuv444p"});
        QTest::newRow("H.264 10-bit") << make("h264-10bit.mkv", bars, {"-c:v", "libx264", "-pix_fmt", "yuv420p10le"});
        QTest::newRow("H.264 BT.709, full range")
            << make("bt709.mp4", bars,
                    {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-colorspace", "bt709", "-color_primaries", "bt709",
                     "-color_trc", "bt709", "-color_range", "pc"});
        QTest::newRow("FFV1 mkv, odd size 333x187")
            << make("odd.mkv", "testsrc2=size=320x240:rate=25,scale=333:187", {"-c:v", "ffv1", "-pix_fmt", "yuv420p"});
        QTest::newRow("MJPEG avi, full-range 4:2:2")
            << make("mjpeg.avi", bars, {"-c:v", "mjpeg", "-pix_fmt", "yuvj422p", "-q:v", "3"});
        QTest::newRow("MPEG-4 part 2 with B-frames")
            << make("mpeg4.avi", bars, {"-c:v", "mpeg4", "-bf", "2", "-q:v", "4"});
        QTest::newRow("VP9 webm") << make("vp9.webm", "testsrc2=size=160x120:rate=24", {"-c:v", "libvpx-vp9", "-b:v", "200k"}, 1.0);
        QTest::newRow("variable frame rate")
            << make("vfr.mp4", bars,
                    {"-vf", "setpts='if(lt(N,15),N,N*2+7)/30/TB'", "-fps_mode", "vfr", "-c:v", "libx264"}, 2.0);
        for (int degrees : {90, 180, 270})
            QTest::newRow(qPrintable(QString("rotation metadata %1°").arg(degrees)))
                << rotated(path("h264.mp4"), degrees, QString("rotated%1.mp4").arg(degrees));
        for (const char* real : {"single_face.mp4", "WolfgangLanger_Pexels.mp4"})
            QTest::newRow(real) << realClip(real);
        QTest::newRow("single_face.mp4 rotated 90°") << QString("real-rotated");
    }

    void framesAreOpenCvs()
    {
        QFETCH(QString, clip);
        if (clip == "real-rotated") {
            if (!QFileInfo::exists(realClip("single_face.mp4")))
                QSKIP("../shared/data/real/single_face.mp4 is not here (development checkouts only)");
            clip = rotated(realClip("single_face.mp4"), 90, "single_face-rotated.mp4");
        }
        if (!QFileInfo::exists(clip))
            QSKIP(qPrintable(clip + " is not here (development checkouts only)"));
        const std::string file = clip.toStdString();
        cv::VideoCapture opencv(file, cv::CAP_FFMPEG); // OpenCV's own, linked into the test
        QVERIFY(opencv.isOpened());
        const std::unique_ptr<media::Capture> ours = media::videoFileBackend().capture();
        QVERIFY(ours->open(file, cv::CAP_FFMPEG));
        for (int property : {cv::CAP_PROP_FPS, cv::CAP_PROP_FRAME_COUNT, cv::CAP_PROP_FRAME_WIDTH,
                             cv::CAP_PROP_FRAME_HEIGHT, cv::CAP_PROP_FOURCC, cv::CAP_PROP_ORIENTATION_META})
            QVERIFY2(ours->get(property) == opencv.get(property),
                     qPrintable(QString("property %1: %2, OpenCV %3")
                                    .arg(property)
                                    .arg(ours->get(property), 0, 'g', 17)
                                    .arg(opencv.get(property), 0, 'g', 17)));
        // Every frame, through FrameSource as the programs read it.
        auto source = openFrameSource(file);
        QCOMPARE(source->fps(), opencv.get(cv::CAP_PROP_FPS));
        QCOMPARE(source->frameCount(), int(opencv.get(cv::CAP_PROP_FRAME_COUNT)));
        cv::Mat expected, got;
        int frames = 0;
        cv::Size size;
        while (opencv.read(expected)) {
            size = expected.size();
            QVERIFY2(source->read(got), qPrintable(QString("frame %1: OpenCV has it, FrameSource ended").arg(frames)));
            QCOMPARE(got.type(), expected.type());
            QCOMPARE(got.size(), expected.size());
            QVERIFY2(cv::norm(got, expected, cv::NORM_INF) == 0,
                     qPrintable(QString("frame %1 differs by up to %2").arg(frames).arg(cv::norm(got, expected, cv::NORM_INF))));
            ++frames;
        }
        QCOMPARE(size, cv::Size(int(ours->get(cv::CAP_PROP_FRAME_WIDTH)), int(ours->get(cv::CAP_PROP_FRAME_HEIGHT))));
        QVERIFY(!source->read(got));
        QVERIFY(frames > 0);
        qInfo("%d frames of %dx%d, %.3f fps, the same", frames, size.width, size.height, source->fps());
    }

    // FrameSource's seeks land on the frame reading from the start gives: intra-only codecs seek in the container
    // (the FFV1 and MJPEG rows), the others decode forward.
    void seeksLandWhereReadingLands_data()
    {
        QTest::addColumn<QString>("clip");
        QTest::newRow("FFV1 mkv") << path("odd.mkv");
        QTest::newRow("MJPEG avi") << path("mjpeg.avi");
        QTest::newRow("H.264 mp4") << path("h264.mp4");
        QTest::newRow("rotated H.264") << path("rotated90.mp4");
    }
    void seeksLandWhereReadingLands()
    {
        QFETCH(QString, clip);
        auto source = openFrameSource(clip.toStdString());
        QVERIFY(source->canSeek());
        std::vector<cv::Mat> sequential;
        cv::Mat f;
        while (source->read(f))
            sequential.push_back(f.clone());
        const int n = int(sequential.size());
        QCOMPARE(n, source->frameCount());
        for (int target : {n - 3, 2, 3, 4, n - 1, 0, n / 2, 7, 1}) {
            source->seek(target);
            QCOMPARE(source->position(), target);
            QVERIFY(source->read(f));
            QVERIFY2(cv::norm(f, sequential[std::size_t(target)], cv::NORM_INF) == 0,
                     qPrintable(QString("seek to %1 landed elsewhere").arg(target)));
            QCOMPARE(source->stamp().index, target);
        }
        source->seek(n - 2);
        for (int i = n - 2; i < n; ++i) {
            QVERIFY(source->read(f));
            QCOMPARE(cv::norm(f, sequential[std::size_t(i)], cv::NORM_INF), 0.0);
        }
        QVERIFY(!source->read(f));
    }

    // A file that is neither image nor video, named like a video, is named in the error; the plugin's capture
    // refuses it and stays closed.
    void notAVideoSaysWhich()
    {
        const QString text = path("notes.mp4");
        std::ofstream(text.toStdString()) << "these are notes, not a video\n";
        QString why;
        try {
            openFrameSource(text.toStdString());
        } catch (const Error& e) {
            why = QString::fromStdString(e.what());
        }
        QVERIFY2(why.startsWith(text) && why.contains("neither an image nor a video"), qPrintable(why));
        const std::unique_ptr<media::Capture> ours = media::videoFileBackend().capture();
        QVERIFY(!ours->open(text.toStdString(), cv::CAP_FFMPEG));
        QVERIFY(!ours->isOpened());
        QVERIFY(!ours->grab());
    }
};

QTEST_GUILESS_MAIN(TestVideoFile)
#include "test_videofile.moc"
