// Takes and sessions through the command line (issues 14 and 15), as a user runs them: `coart analyze --take`
// records a take frame by frame; `coart take list|show|remove|export|render` read it back (the export is the very
// file `coart analyze --out` writes); a truncated video keeps the take recorded before the damage; `coart
// session new|add|check` builds a training session from one long video with marked ranges that `coart train`
// takes unchanged, and refuses bad ranges, unknown gestures and unreadable videos in one line each.
#include "core/io/FrameSource.h"
#include "core/io/VideoWriter.h"
#include "tests/support/CoartProcess.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/videoio.hpp>

#include <filesystem>

namespace {

using Run = coart::test::CliRun;

Run runCli(const QStringList& args) { return coart::test::runCoart(args); }

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QJsonObject jsonOf(const Run& r) { return QJsonDocument::fromJson(r.out).object(); }

// A failed command: exit code 1 and exactly one line on stderr that contains every fragment.
bool failsWithOneLine(const Run& r, const QStringList& fragments, QString* why)
{
    const QString err = QString::fromUtf8(r.err).trimmed();
    *why = QString("exit %1, stderr: %2").arg(r.code).arg(err);
    if (r.code != 1 || err.isEmpty() || err.contains('\n'))
        return false;
    for (const QString& f : fragments)
        if (!err.contains(f))
            return false;
    return true;
}

#define QVERIFY_FAILS(run, ...)                                                                                        \
    do {                                                                                                               \
        QString why_;                                                                                                  \
        QVERIFY2(failsWithOneLine(run, QStringList{__VA_ARGS__}, &why_), qPrintable(why_));                            \
    } while (0)

// Appends every frame of `inputs` to one video `out` (FFV1): "one long video" of several clips.
int concatenate(const QStringList& inputs, const QString& out)
{
    std::unique_ptr<coart::VideoWriter> writer;
    int frames = 0;
    cv::Mat f;
    for (const QString& in : inputs) {
        auto source = coart::openFrameSource(in.toStdString());
        while (source->read(f)) {
            if (!writer)
                writer = std::make_unique<coart::VideoWriter>(out.toStdString(), f.size(), source->fps());
            writer->write(f);
            ++frames;
        }
    }
    writer->close();
    return frames;
}

int frameCountOf(const QString& video) { return coart::openFrameSource(video.toStdString())->frameCount(); }

} // namespace

class TestTakes : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }
    QString project() const { return path("p.coart"); }
    QString performance() const { return path("perf/performance.mkv"); }
    static constexpr int kFrames = 30; // one second at 30 fps

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        const QByteArray error = coart::test::makeSmallTrainedActor(dir_.path(), 1);
        QVERIFY2(error.isEmpty(), error.constData());
        const Run character = runCli({"character", "import", project(),
                                      qEnvironmentVariable("COART_SOURCE_DIR") + "/characters/pip"});
        QVERIFY2(character.code == 0, character.err.constData());
        // The take every slot reads: the performance analysed into curves.csv and recorded as "first" at once.
        const Run analyze = runCli({"analyze", project(), performance(), "--actor", "ann", "--out", path("curves.csv"),
                                    "--take", "first"});
        QVERIFY2(analyze.code == 0, analyze.err.constData());
        QVERIFY2(analyze.out.contains("→ take \"first\""), analyze.out.constData());
    }

    void analyzeTakeExportsTheAnalyzeFile()
    {
        // The same columns and the same writer: the files are byte for byte the same, frame for frame.
        QCOMPARE(runCli({"take", "export", project(), "first", "--out", path("take.csv")}).code, 0);
        const QByteArray csv = readAll(path("curves.csv"));
        QCOMPARE(csv.count('\n'), 1 + kFrames);
        QCOMPARE(readAll(path("take.csv")), csv);
        // JSON and OpenFace columns too.
        QCOMPARE(runCli({"analyze", project(), performance(), "--actor", "ann", "--out", path("curves.json")}).code, 0);
        QCOMPARE(runCli({"take", "export", project(), "first", "--out", path("take.json")}).code, 0);
        QCOMPARE(readAll(path("take.json")), readAll(path("curves.json")));
        QCOMPARE(runCli({"analyze", project(), performance(), "--actor", "ann", "--out", path("of.csv"), "--columns",
                         "openface"}).code, 0);
        QCOMPARE(runCli({"take", "export", project(), "first", "--out", path("take-of.csv"), "--columns", "openface"}).code, 0);
        QCOMPARE(readAll(path("take-of.csv")), readAll(path("of.csv")));

        const Run list = runCli({"take", "list", project(), "--json"});
        QCOMPARE(list.code, 0);
        QJsonObject first;
        for (const auto& t : QJsonDocument::fromJson(list.out).array())
            if (t.toObject()["name"] == "first")
                first = t.toObject();
        QCOMPARE(first["frames"].toInt(), kFrames);
        QCOMPARE(first["model"].toString(), QString("ann/default"));
        const QJsonObject show = jsonOf(runCli({"take", "show", project(), "first", "--json"}));
        QCOMPARE(show["frames"].toInt(), kFrames);
        QCOMPARE(show["muscle_levels"].toArray().size(), 19); // the default template's muscles
        double peak = 0;
        for (const auto& m : show["muscle_levels"].toArray())
            peak = std::max(peak, m.toObject()["peak"].toDouble());
        QVERIFY(peak > 0.3); // the performance moves the face (measured: a muscle near 1)
    }

    void takeRendersLikeRender()
    {
        const Run take = runCli({"take", "render", project(), "first", "--character", "pip", "--out", path("take-frames")});
        QVERIFY2(take.code == 0, take.err.constData());
        QVERIFY2(QString::fromUtf8(take.out).contains(QString("%1 frames of character \"pip\" driven by take \"first\"").arg(kFrames)),
                 take.out.constData());
        QCOMPARE(QDir(path("take-frames")).entryList({"*.png"}).size(), kFrames);
        // `coart render` of the exported curves: the same renderer, so the same frames wherever the CSV's five
        // decimals do not move a level across a state boundary (measured: all of them).
        QCOMPARE(runCli({"take", "export", project(), "first", "--out", path("render-curves.csv")}).code, 0);
        QCOMPARE(runCli({"render", project(), "--character", "pip", "--curves", path("render-curves.csv"), "--out",
                         path("render-frames")}).code, 0);
        int same = 0;
        for (const QString& png : QDir(path("take-frames")).entryList({"*.png"}))
            same += readAll(path("take-frames/" + png)) == readAll(path("render-frames/" + png));
        QVERIFY2(same >= kFrames - 1, qPrintable(QString("%1 of %2 frames identical").arg(same).arg(kFrames)));
        QVERIFY(readAll(path("take-frames/frame_00000.png")) != readAll(path("take-frames/frame_00029.png")));
    }

    // `coart take render --audio F --lipsync` (issue 25): the voice in F drives pip's mouth with its drawings. Against
    // the same take rendered with the sound but without --lipsync: the frames whose cue (`coart lipsync`, Rhubarb's
    // TSV) is voiced differ in pip's mouth area (80,318 240x100), the silent ones match; --lipsync without --audio
    // is refused in one line.
    void takeRenderTalksWithTheVoice()
    {
        // The words after 0.5 s of silence (ffmpeg's adelay): the take's first frames are silent, the rest voiced.
        QProcess espeak;
        espeak.start("espeak-ng", {"-w", path("words.wav"), "Hello, Bob. Maybe a big pie?"});
        QVERIFY2(espeak.waitForFinished(30000) && espeak.exitCode() == 0, espeak.readAllStandardError().constData());
        QProcess delay;
        delay.start("ffmpeg", {"-hide_banner", "-loglevel", "error", "-y", "-i", path("words.wav"), "-af", "adelay=500",
                               path("hello.wav")});
        QVERIFY2(delay.waitForFinished(30000) && delay.exitCode() == 0, delay.readAllStandardError().constData());
        const Run talk = runCli({"take", "render", project(), "first", "--character", "pip", "--audio", path("hello.wav"),
                                 "--lipsync", "--out", path("talk.mp4")});
        QVERIFY2(talk.code == 0, talk.err.constData());
        QVERIFY2(talk.out.contains("sound from"), talk.out.constData());
        QCOMPARE(runCli({"take", "render", project(), "first", "--character", "pip", "--audio", path("hello.wav"),
                         "--out", path("quiet.mp4")}).code, 0);
        QCOMPARE(runCli({"lipsync", path("hello.wav"), "--out", path("hello.tsv"), "--recognizer", "phonetic", "--fps",
                         "30"}).code, 0);
        std::vector<std::pair<double, char>> cues; // start, shape
        for (const QByteArray& line : readAll(path("hello.tsv")).trimmed().split('\n')) {
            const QList<QByteArray> cells = line.split('\t');
            QCOMPARE(cells.size(), 2);
            cues.emplace_back(cells[0].toDouble(), cells[1].at(0));
        }
        cv::VideoCapture a(path("talk.mp4").toStdString(), cv::CAP_FFMPEG), b(path("quiet.mp4").toStdString(), cv::CAP_FFMPEG);
        const cv::Rect mouth(80, 318, 240, 100);
        int voiced = 0, silent = 0;
        for (int i = 0; i < kFrames; ++i) {
            cv::Mat fa, fb;
            QVERIFY(a.read(fa) && b.read(fb));
            const double t = i / 30.0;
            char shape = 'X';
            for (const auto& [start, s] : cues)
                if (start <= t + 1e-9)
                    shape = s;
            cv::Mat diff;
            cv::absdiff(fa(mouth), fb(mouth), diff);
            const double change = cv::mean(diff)[0];
            // A closure between two other shapes can fall inside a frame (the frame then shows it): test the
            // frames whose cue is the same at their start and end.
            char atEnd = 'X';
            for (const auto& [start, s] : cues)
                if (start <= t + 1 / 30.0 - 1e-9)
                    atEnd = s;
            if (shape != atEnd)
                continue;
            if (shape == 'X') {
                ++silent;
                QVERIFY2(change < 1.0, qPrintable(QString("silent frame %1 changed: %2").arg(i).arg(change)));
            } else {
                ++voiced;
                // Ⓐ, closed, differs least from pip's resting mouth (measured: 2.5 of 255 on average over the area).
                QVERIFY2(change > 1.5, qPrintable(QString("frame %1 (%2) barely changed: %3").arg(i).arg(shape).arg(change)));
            }
        }
        QVERIFY2(voiced >= 6 && silent >= 6, qPrintable(QString("%1 voiced, %2 silent frames").arg(voiced).arg(silent)));
        QVERIFY_FAILS(runCli({"take", "render", project(), "first", "--character", "pip", "--lipsync", "--out",
                              path("x.mp4")}),
                      "--lipsync needs the voice in --audio FILE");
    }

    void truncatedVideoKeepsTheTakeSoFar()
    {
        const QString broken = path("broken.mkv");
        QVERIFY(QFile::copy(performance(), broken));
        std::filesystem::resize_file(broken.toStdString(), std::filesystem::file_size(broken.toStdString()) / 2);
        const Run r = runCli({"analyze", project(), broken, "--actor", "ann", "--take", "broken", "--out",
                              path("broken.csv")});
        QVERIFY_FAILS(r, broken, "truncated", "take \"broken\" keeps the");
        QVERIFY(!QFile::exists(path("broken.csv"))); // the curves file is written whole or not at all
        const QJsonObject show = jsonOf(runCli({"take", "show", project(), "broken", "--json"}));
        const int kept = show["frames"].toInt();
        qInfo("truncated at half its bytes: the take keeps %d of %d frames", kept, kFrames);
        QVERIFY(kept > 0 && kept < kFrames);
        QVERIFY(QString::fromUtf8(r.err).contains(QString("keeps the %1 frames").arg(kept)));
        // What it kept is the analysis of those frames: the first rows of the whole video's CSV.
        QCOMPARE(runCli({"take", "export", project(), "broken", "--out", path("broken-take.csv")}).code, 0);
        const QList<QByteArray> whole = readAll(path("curves.csv")).split('\n');
        const QList<QByteArray> partial = readAll(path("broken-take.csv")).trimmed().split('\n');
        QCOMPARE(partial.size(), 1 + kept);
        for (int i = 0; i <= kept; ++i)
            QCOMPARE(partial[i], whole[i]);
    }

    void takeErrorsAndRemove()
    {
        QVERIFY_FAILS(runCli({"take", "show", project(), "nope"}), project(), "no take \"nope\"", "first");
        QVERIFY_FAILS(runCli({"analyze", project(), performance(), "--actor", "ann", "--take", "first"}),
                      "take \"first\" exists already");
        QVERIFY_FAILS(runCli({"take", "render", project(), "first", "--character", "nobody", "--out", path("x.mp4")}),
                      "nobody");
        QVERIFY_FAILS(runCli({"take", "export", project(), "first", "--out", path("x.txt")}), "x.txt", ".csv or .json");
        QCOMPARE(runCli({"analyze", project(), performance(), "--actor", "ann", "--take", "spare"}).code, 0);
        const Run remove = runCli({"take", "remove", project(), "spare"});
        QVERIFY2(remove.code == 0, remove.err.constData());
        QVERIFY(remove.out.contains("removed take \"spare\""));
        QVERIFY_FAILS(runCli({"take", "show", project(), "spare"}), "no take \"spare\"");
    }

    void sessionFromOneLongVideoTrains()
    {
        // neutral, smile and eye-blink one after the other in one video, as someone would film them.
        const QStringList parts{path("session/neutral.mkv"), path("session/smile.mkv"), path("session/eye-blink.mkv")};
        const int n0 = frameCountOf(parts[0]), n1 = frameCountOf(parts[1]);
        const int total = concatenate(parts, path("long.mkv"));
        const QString s = path("mine");
        QCOMPARE(runCli({"session", "new", "--actor", "me", "--out", s}).code, 0);
        const Run neutral = runCli({"session", "add", s, "--gesture", "neutral", "--video", path("long.mkv"), "--range",
                                    QString("0:%1").arg(n0 - 1)});
        QVERIFY2(neutral.code == 0, neutral.err.constData());
        QCOMPARE(runCli({"session", "add", s, "--gesture", "smile", "--video", path("long.mkv"), "--range",
                         QString("%1:%2").arg(n0).arg(n0 + n1 - 1)}).code, 0);
        QCOMPARE(runCli({"session", "add", s, "--gesture", "eye-blink", "--video", path("long.mkv"), "--range",
                         QString("%1:%2").arg(n0 + n1).arg(total - 1)}).code, 0);
        const Run check = runCli({"session", "check", s});
        QVERIFY2(check.code == 0, check.err.constData());
        // One copy of the long video serves the three clips; the manifest names it relative to the folder.
        QCOMPARE(QDir(s).entryList(QDir::Files), QStringList({"long.mkv", "manifest.json"}));
        const QJsonObject manifest = QJsonDocument::fromJson(readAll(s + "/manifest.json")).object();
        const QJsonArray clips = manifest["clips"].toArray();
        QCOMPARE(clips.size(), 3);
        for (const auto& c : clips) {
            QCOMPARE(c.toObject()["file"].toString(), QString("long.mkv"));
            QCOMPARE(c.toObject()["frames"].toInt(), total); // read from the video itself
            QCOMPARE(c.toObject()["size"].toArray()[0].toInt(), 360);
        }
        QCOMPARE(clips[1].toObject()["muscles"].toArray().size(), 2); // the smile's two zygomatici
        const Run train = runCli({"train", project(), "--actor", "me", "--session", s + "/manifest.json", "--aligner",
                                  "markers", "--folds", "0", "--json"});
        QVERIFY2(train.code == 0, train.err.constData());
        QStringList untrained;
        for (const auto& r : jsonOf(train)["untrained_regions"].toArray())
            untrained << r.toString();
        // Smile trains the mouth corners, the blink the eyes; the other five regions stay untrained.
        QCOMPARE(untrained.size(), 5);
        QVERIFY(!untrained.contains("mouth-left") && !untrained.contains("eye-right"));
    }

    void sessionRefusesBadInputInOneLine()
    {
        const QString s = path("bad");
        QCOMPARE(runCli({"session", "new", "--actor", "me", "--out", s}).code, 0);
        QVERIFY_FAILS(runCli({"session", "new", "--actor", "me", "--out", s}), s, "a session is already there");
        const QString video = performance();
        QVERIFY_FAILS(runCli({"session", "add", s, "--gesture", "wink", "--video", video}), "unknown gesture \"wink\"",
                      "smile");
        QVERIFY_FAILS(runCli({"session", "add", s, "--gesture", "smile", "--video", video, "--range", "5:999"}), video,
                      "range 5:999 is not within the video's 30 frames (0:29)");
        QVERIFY_FAILS(runCli({"session", "add", s, "--gesture", "smile", "--video", video, "--range", "9:3"}),
                      "range 9:3 must be FIRST:LAST");
        QVERIFY_FAILS(runCli({"session", "add", s, "--gesture", "smile", "--video", video, "--range", "nine"}),
                      "--range \"nine\" is not FIRST:LAST");
        QVERIFY_FAILS(runCli({"session", "add", s, "--gesture", "smile", "--video", video, "--range", "5:20",
                              "--bounded", "2:10"}), "bounded 2:10", "within the range 5:20");
        QFile text(path("notes.mp4"));
        QVERIFY(text.open(QIODevice::WriteOnly));
        text.write("not a video");
        text.close();
        QVERIFY_FAILS(runCli({"session", "add", s, "--gesture", "smile", "--video", path("notes.mp4")}), "notes.mp4",
                      "cannot open as a video");
        QVERIFY_FAILS(runCli({"session", "add", s, "--gesture", "smile", "--video", path("missing.mp4")}),
                      "missing.mp4: no such video");
        // Refused additions changed nothing: no clips, no media.
        QCOMPARE(QDir(s).entryList(QDir::Files), QStringList({"manifest.json"}));
        QCOMPARE(runCli({"session", "add", s, "--gesture", "smile", "--video", video}).code, 0);
        QVERIFY_FAILS(runCli({"session", "check", s}), "no neutral clip");
        QVERIFY(QFile::remove(s + "/performance.mkv")); // the linked video gone
        QVERIFY_FAILS(runCli({"session", "check", s}), "clip \"smile\"", "is missing");
    }

    void realClipTwoMarkedRangesTrain()
    {
        const QString video = qEnvironmentVariable("COART_SOURCE_DIR") + "/../shared/data/real/single_face.mp4";
        if (!QFile::exists(video))
            QSKIP(qPrintable("the real clip " + video + " is absent (../shared is not part of a user's clone)"));
        // test_realclip's ranges: neutral up to frame 11, the smile rising in 12–45.
        const QString s = path("real");
        QCOMPARE(runCli({"session", "new", "--actor", "man", "--out", s}).code, 0);
        QCOMPARE(runCli({"session", "add", s, "--gesture", "neutral", "--video", video, "--range", "0:11"}).code, 0);
        QCOMPARE(runCli({"session", "add", s, "--gesture", "smile", "--video", video, "--range", "12:45"}).code, 0);
        const Run check = runCli({"session", "check", s});
        QVERIFY2(check.code == 0, check.err.constData());
        QVERIFY2(check.out.contains("72 frames, 640x360"), check.out.constData());
        const Run train = runCli({"train", project(), "--actor", "man", "--session", s + "/manifest.json", "--aligner",
                                  "landmarks", "--folds", "0", "--json"});
        QVERIFY2(train.code == 0, train.err.constData());
        QStringList untrained;
        for (const auto& r : jsonOf(train)["untrained_regions"].toArray())
            untrained << r.toString();
        QCOMPARE(untrained.size(), 7);
        QVERIFY(!untrained.contains("mouth-left") && !untrained.contains("mouth-right"));
    }
};

QTEST_GUILESS_MAIN(TestTakes)
#include "test_takes.moc"
