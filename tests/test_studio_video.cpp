// ui + core/render: File ▸ Export ▸ Character Video driven as a user would — on a real project holding the
// bundled pip character and a small synthetic actor trained with the CLI, the answers to its questions supplied
// through the window's prompts, Cancel pressed on the real progress dialog — and core's renderCharacterVideo
// cancelled half-way, leaving nothing behind.
#include "core/pipeline/CharacterVideo.h"
#include "core/render/CharacterFolder.h"
#include "core/svg/SvgRasterizer.h"
#include "tests/support/CoartProcess.h"
#include "tests/support/ScriptedPrompts.h"
#include "ui/FileMenu.h"
#include "ui/MainWindow.h"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

using coart::ui::MainWindow;

namespace {

QString pipFolder() { return qEnvironmentVariable("COART_SOURCE_DIR") + "/characters/pip"; }

/// Frames actually decoded (the container's count may be an estimate).
int decodedFrames(const QString& path, cv::Size* size = nullptr)
{
    cv::VideoCapture video(path.toStdString(), cv::CAP_FFMPEG);
    if (!video.isOpened())
        return -1;
    int n = 0;
    cv::Mat frame;
    while (video.read(frame)) {
        if (size)
            *size = frame.size();
        ++n;
    }
    return n;
}

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestStudioVideo : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    coart::test::ScriptedPrompts prompts_; ///< answers the window's questions, collects its errors
    QStringList& errors_ = prompts_.errors;

    QString path(const QString& name) const { return dir_.filePath(name); }

    /// Everything in the test's folder, hidden files included (a staging file left behind would show here).
    QStringList entries() const
    {
        return QDir(dir_.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
    }

    void install(MainWindow& w) { prompts_.install(w); }
    void exportVideo(MainWindow& w, const QStringList& answers)
    {
        prompts_.trigger(w, "actionExportCharacterVideo", answers);
    }

    QStringList fromVideo(const QString& out) const
    {
        return {"pip", "ann (default)", "A video or an image", path("perf/performance.mkv"), out};
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, path("settings"));
        QCoreApplication::setOrganizationName("CoArtTest");
        QCoreApplication::setApplicationName("test_studio_video");
        // A small synthetic actor trained by the CLI, and pip, as a user would add them.
        using coart::test::runCoart;
        const auto check = [](const coart::test::CliRun& r) { QVERIFY2(r.code == 0, r.err.constData()); };
        check(runCoart({"synth", "session", "--identity", "3", "--seed", "1", "--markers", "--out", path("session")}));
        check(runCoart({"synth", "performance", "--identity", "3", "--seed", "2", "--seconds", "2", "--markers",
                        "--out", path("perf")}));
        check(runCoart({"new", path("p.coart")}));
        check(runCoart({"train", path("p.coart"), "--actor", "ann", "--session", path("session/manifest.json"),
                        "--folds", "0"}));
        check(runCoart({"character", "import", path("p.coart"), pipFolder()}));
        // A project with the character but no actor: nothing to analyse with.
        check(runCoart({"new", path("no-actor.coart")}));
        check(runCoart({"character", "import", path("no-actor.coart"), pipFolder()}));
    }

    void init() { errors_.clear(); }

    void enabledOnlyWithCharacterAndActor()
    {
        MainWindow w;
        install(w);
        QAction* a = w.findChild<QAction*>("actionExportCharacterVideo");
        QVERIFY(a);
        QVERIFY(!a->isEnabled()); // no project
        QVERIFY(w.openProject(path("no-actor.coart")));
        QVERIFY(!a->isEnabled());
        QVERIFY(w.openProject(path("p.coart")));
        QVERIFY(a->isEnabled());
    }

    void exportsOneFramePerInputFrame()
    {
        MainWindow w;
        install(w);
        QVERIFY(w.openProject(path("p.coart")));
        qint64 total = 0, last = 0;
        connect(w.fileMenu(), &coart::ui::FileMenu::taskProgress, this, [&](qint64 done, qint64 t, QProgressDialog*) {
            total = t;
            last = done;
        });
        const QStringList before = entries();
        exportVideo(w, fromVideo(path("pip.mp4")));
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        const int input = decodedFrames(path("perf/performance.mkv"));
        QCOMPARE(input, 60);
        cv::Size size;
        QCOMPARE(decodedFrames(path("pip.mp4"), &size), input);
        // pip's canvas, rounded down to even for H.264.
        const coart::Character pip =
            coart::loadCharacterFolder(pipFolder().toStdString(), coart::ui::svgRasterizer(), coart::defaultTemplate());
        QCOMPARE(size, cv::Size(pip.canvas().width & ~1, pip.canvas().height & ~1));
        // Analysis, then rendering, per frame.
        QCOMPARE(total, qint64(2 * input));
        QCOMPARE(last, total);
        // The MP4 and nothing else (no staging file).
        QStringList expected = before;
        expected << "pip.mp4";
        expected.sort();
        QCOMPARE(entries(), expected);
    }

    void exportsPngFramesOfAnImageFolder()
    {
        // The first 4 frames of the performance as PNG files.
        QVERIFY(QDir().mkpath(path("images")));
        cv::VideoCapture video(path("perf/performance.mkv").toStdString());
        cv::Mat frame;
        for (int i = 0; i < 4; ++i) {
            QVERIFY(video.read(frame));
            QVERIFY(cv::imwrite(path("images/%1.png").arg(i, 3, 10, QChar('0')).toStdString(), frame));
        }
        MainWindow w;
        install(w);
        QVERIFY(w.openProject(path("p.coart")));
        exportVideo(w, {"pip", "ann (default)", "A folder of images", path("images"), path("pngs/pip")});
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        QCOMPARE(QDir(path("pngs/pip")).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
                 (QStringList{"frame_00000.png", "frame_00001.png", "frame_00002.png", "frame_00003.png"}));
        // PNG frames keep the character's alpha.
        QCOMPARE(cv::imread(path("pngs/pip/frame_00000.png").toStdString(), cv::IMREAD_UNCHANGED).channels(), 4);
        QVERIFY(QDir(path("pngs")).removeRecursively());
        QVERIFY(QDir(path("images")).removeRecursively());
    }

    void cancelWhileRenderingLeavesNoFile()
    {
        MainWindow w;
        install(w);
        QVERIFY(w.openProject(path("p.coart")));
        // Past the 60 analysed frames: the MP4 is half-written when Cancel is pressed.
        bool pressed = false;
        connect(w.fileMenu(), &coart::ui::FileMenu::taskProgress, this,
                [&](qint64 done, qint64, QProgressDialog* dialog) {
                    if (done >= 70 && !dialog->wasCanceled()) {
                        dialog->findChild<QPushButton*>()->click();
                        pressed = true;
                    }
                });
        const QStringList before = entries();
        exportVideo(w, fromVideo(path("cancel.mp4")));
        QVERIFY(pressed);
        QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join("\n")));
        QVERIFY(!QFile::exists(path("cancel.mp4")));
        QCOMPARE(entries(), before);
    }

    void unwritableOutputIsReportedAndWritesNothing()
    {
        MainWindow w;
        install(w);
        QVERIFY(w.openProject(path("p.coart")));
        const QStringList before = entries();
        exportVideo(w, fromVideo(path("missing/pip.mp4")));
        QCOMPARE(errors_.size(), 1);
        QVERIFY2(errors_[0].startsWith("Cannot export character video: " + path("missing/pip.mp4")),
                 qPrintable(errors_[0]));
        // Neither a video nor a folder: refused, not taken for a folder name.
        exportVideo(w, fromVideo(path("pip.avi")));
        QCOMPARE(errors_.size(), 2);
        QVERIFY2(errors_[1].startsWith("Cannot export character video: " + path("pip.avi")), qPrintable(errors_[1]));
        QCOMPARE(entries(), before);
    }

    void cliRefusesABadOutputInOneLine()
    {
        // `coart render --actor` runs the same core function: the same checks, as the command's one-line error.
        for (const QString& out : {path("missing/pip.mp4"), path("pip.avi")}) {
            const coart::test::CliRun r = coart::test::runCoart({"render", path("p.coart"), "--character", "pip", "--actor",
                                                                 "ann", path("perf/performance.mkv"), "--out", out});
            QCOMPARE(r.code, 1);
            QVERIFY2(r.err.startsWith("coart render: " + out.toLocal8Bit() + ": "), r.err.constData());
            QCOMPARE(r.err.count('\n'), 1);
        }
        QVERIFY(!QFileInfo::exists(path("missing")));
        QVERIFY(!QFileInfo::exists(path("pip.avi")));
        // Nothing hidden either (the project's own -wal/-shm files come from its read-only open).
        QCOMPARE(QDir(dir_.path()).entryList({".*"}, QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
                 QStringList());
    }

    void coreCancelLeavesNothingBehind()
    {
        const coart::Character pip =
            coart::loadCharacterFolder(pipFolder().toStdString(), coart::ui::svgRasterizer(), coart::defaultTemplate());
        coart::MuscleCurves curves;
        for (int i = 0; i < 10; ++i) {
            curves.frames.push_back(i);
            curves.times.push_back(i / 30.0);
            std::vector<double> levels(coart::defaultTemplate().muscles.size(), 0.0);
            levels[9] = levels[10] = i / 10.0;
            curves.levels.push_back(levels);
        }
        coart::CharacterVideoOptions o;
        o.render.size = {120, 120};
        const auto stopAt = [](long long at) {
            return [at](long long done, long long) { return done < at; };
        };
        const QStringList before = entries();
        // An MP4 and a PNG folder two levels below a folder that does not exist.
        QVERIFY_THROWS_EXCEPTION(coart::StepCancelled,
                                 coart::renderCharacterVideo(pip, curves, path("core.mp4").toStdString(), o, stopAt(5)));
        QVERIFY_THROWS_EXCEPTION(
            coart::StepCancelled,
            coart::renderCharacterVideo(pip, curves, path("new/frames").toStdString(), o, stopAt(5)));
        QCOMPARE(entries(), before);

        // An existing video survives a cancelled render over it, and a completed one replaces it.
        const coart::CharacterVideoResult r = coart::renderCharacterVideo(pip, curves, path("core.mp4").toStdString(), o);
        QCOMPARE(r.frames, 10);
        QVERIFY(r.video);
        QCOMPARE(r.size, cv::Size(120, 120));
        const QByteArray video = fileBytes(path("core.mp4"));
        QVERIFY(!video.isEmpty());
        o.render.size = {80, 80};
        QVERIFY_THROWS_EXCEPTION(coart::StepCancelled,
                                 coart::renderCharacterVideo(pip, curves, path("core.mp4").toStdString(), o, stopAt(5)));
        QCOMPARE(fileBytes(path("core.mp4")), video);
        QCOMPARE(coart::renderCharacterVideo(pip, curves, path("core.mp4").toStdString(), o).frames, 10);
        cv::Size size;
        QCOMPARE(decodedFrames(path("core.mp4"), &size), 10);
        QCOMPARE(size, cv::Size(80, 80));

        // Side by side without the input frames is an error naming the output, before anything is written.
        o.sideBySide = true;
        try {
            coart::renderCharacterVideo(pip, curves, path("side.mp4").toStdString(), o);
            QFAIL("side by side without inputs rendered");
        } catch (const coart::Error& e) {
            QVERIFY2(QString(e.what()).startsWith(path("side.mp4")), e.what());
        }
        QVERIFY(!QFile::exists(path("side.mp4")));
        QVERIFY(QFile::remove(path("core.mp4")));
        QCOMPARE(entries(), before);
    }
};

QTEST_MAIN(TestStudioVideo)
#include "test_studio_video.moc"
