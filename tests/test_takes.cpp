// Takes and sessions through the command line (issues 14 and 15), as a user runs them: `coart analyze --take`
// records a take frame by frame; `coart take list|show|remove|export|render` read it back (the export is the very
// file `coart analyze --out` writes); a truncated video keeps the take recorded before the damage; `coart
// session new|add|check` builds a training session from one long video with marked ranges that `coart train`
// takes unchanged, and refuses bad ranges, unknown gestures and unreadable videos in one line each.
#include "core/Error.h"
#include "core/audio/AudioDecoder.h"
#include "core/io/FrameSource.h"
#include "core/io/VideoWriter.h"
#include "db/MatrixBlob.h"
#include "db/Project.h"
#include "db/Sqlite.h"
#include "db/TakeAudio.h"
#include "db/TakeRecorder.h"
#include "tests/support/CoartProcess.h"
#include "tests/support/Ffmpeg.h"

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

using coart::test::ffmpeg;

// The streams of a media file as ffprobe reports them: codec_type → {codec_name, start_time, duration, sample_rate}.
QMap<QString, QJsonObject> probeStreams(const QString& file)
{
    QProcess probe;
    probe.start("ffprobe", {"-v", "error", "-show_entries", "stream=codec_type,codec_name,start_time,duration,sample_rate",
                            "-of", "json", file});
    QMap<QString, QJsonObject> streams;
    if (!probe.waitForFinished(30000) || probe.exitCode() != 0)
        return streams;
    for (const auto& st : QJsonDocument::fromJson(probe.readAllStandardOutput()).object()["streams"].toArray())
        streams[st.toObject()["codec_type"].toString()] = st.toObject();
    return streams;
}

// Seconds on the clip's clock of its first sample louder than half of full scale: the tone's onset.
double onsetOf(const coart::AudioClip& a)
{
    for (std::size_t i = 0; i < a.samples.size(); ++i)
        if (std::abs(a.samples[i]) > 0.25f)
            return a.start + static_cast<double>(i) / a.sampleRate;
    return -1;
}

// A sample exactly representable in 16 bits (FLAC keeps those exactly).
float step16(double v) { return static_cast<float>(std::lround(v * 32768) / 32768.0); }

} // namespace

class TestTakes : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }
    QString project() const { return path("p.coart"); }
    QString performance() const { return path("perf/performance.mkv"); }
    static constexpr int kFrames = 30; // one second at 30 fps
    static constexpr double kToneOnset = 0.5; // s: tone.mkv's sound starts on frame 15
    QString tone() const { return path("tone.mkv"); }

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
                      "has no sound and no mouth cues for --lipsync", "--audio FILE");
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

    // A take keeps the sound of the video it was analysed from (issue 25): tone.mkv is the performance with a 44.1 kHz
    // FLAC track, silent until a 1 kHz tone starts at 0.5 s (frame 15). The take stores it at its own rate, reports
    // it, exports it, and `take render` muxes it as AAC of the take's length with the onset on frame 15's time.
    void analyzedTakeKeepsItsSound()
    {
        const QByteArray muxed = ffmpeg({"-i", performance(), "-f", "lavfi", "-i",
                                         "aevalsrc=if(gte(t\\,0.5)\\,0.5*sin(2*PI*1000*t)\\,0):s=44100:d=1", "-map", "0:v",
                                         "-map", "1:a", "-c:v", "copy", "-c:a", "flac", tone()});
        QVERIFY2(muxed.isEmpty(), muxed.constData());
        const Run analyze = runCli({"analyze", project(), tone(), "--actor", "ann", "--take", "tone"});
        QVERIFY2(analyze.code == 0, analyze.err.constData());
        QVERIFY2(analyze.out.contains("with 1 s of sound (44100 Hz)"), analyze.out.constData());
        const QJsonObject show = jsonOf(runCli({"take", "show", project(), "tone", "--json"}));
        const QJsonObject audio = show["audio"].toObject();
        QCOMPARE(audio["sample_rate"].toInt(), 44100);
        QCOMPARE(audio["codec"].toString(), QString("flac"));
        QCOMPARE(audio["duration"].toDouble(), 1.0);
        QCOMPARE(audio["start"].toDouble(), 0.0);
        QVERIFY(audio["chunks"].toInt() >= 1);
        QCOMPARE(show["mouth_cues"].toInt(), 0);
        qInfo("1 s of a tone at 44.1 kHz stored in %d bytes", audio["bytes"].toInt());
        // A take without sound says so; the list reports both.
        QVERIFY(jsonOf(runCli({"take", "show", project(), "first", "--json"}))["audio"].isNull());
        const Run list = runCli({"take", "list", project()});
        QVERIFY2(list.out.contains("1 s of sound (44100 Hz flac)"), list.out.constData());

        // Exported, the sound is the video's own, sample for sample at 16 bits.
        QCOMPARE(runCli({"take", "export", project(), "tone", "--audio", path("tone.wav")}).code, 0);
        QCOMPARE(runCli({"take", "export", project(), "tone", "--audio", path("tone.flac")}).code, 0);
        const coart::AudioClip original = coart::decodeAudio(tone().toStdString(), {44100});
        for (const QString& f : {path("tone.wav"), path("tone.flac")}) {
            const coart::AudioClip back = coart::decodeAudio(f.toStdString(), {44100});
            QCOMPARE(back.samples.size(), original.samples.size());
            double worst = 0;
            for (std::size_t i = 0; i < back.samples.size(); ++i)
                worst = std::max(worst, static_cast<double>(std::abs(back.samples[i] - original.samples[i])));
            QVERIFY2(worst <= 0.5 / 32768 + 1e-7, qPrintable(QString("%1: off by %2").arg(f).arg(worst)));
        }

        // Rendered: an AAC track as long as the video, its onset on frame 15.
        const Run render = runCli({"take", "render", project(), "tone", "--character", "pip", "--out", path("tone.mp4")});
        QVERIFY2(render.code == 0, render.err.constData());
        QVERIFY2(render.out.contains("sound from the take"), render.out.constData());
        const auto streams = probeStreams(path("tone.mp4"));
        QCOMPARE(streams["audio"]["codec_name"].toString(), QString("aac"));
        const double videoSeconds = streams["video"]["duration"].toString().toDouble();
        QVERIFY2(std::abs(videoSeconds - kFrames / 30.0) < 0.5 / 30, qPrintable(QString::number(videoSeconds)));
        QVERIFY2(std::abs(streams["audio"]["duration"].toString().toDouble() - videoSeconds) <= 1 / 30.0,
                 qPrintable(streams["audio"]["duration"].toString()));
        QCOMPARE(streams["audio"]["sample_rate"].toString(), QString("44100"));
        const double onset = onsetOf(coart::decodeAudio(path("tone.mp4").toStdString(), {44100}));
        const double offsetFrames = (onset - kToneOnset) * 30;
        qInfo("tone onset in the rendered MP4 at %.4f s: %.3f frames from frame 15", onset, offsetFrames);
        QVERIFY2(std::abs(offsetFrames) < 1, qPrintable(QString::number(onset)));
        // --silent: no sound; PNG frames: none either, and no complaint (the take's sound is for an MP4).
        QCOMPARE(runCli({"take", "render", project(), "tone", "--character", "pip", "--silent", "--out",
                         path("tone-silent.mp4")}).code, 0);
        QVERIFY(!probeStreams(path("tone-silent.mp4")).contains("audio"));
        QVERIFY(probeStreams(path("tone-silent.mp4")).contains("video"));
        QCOMPARE(runCli({"take", "render", project(), "tone", "--character", "pip", "--out", path("tone-frames")}).code, 0);
        // Nothing to export: no cues (one line, the file not written).
        QVERIFY_FAILS(runCli({"take", "export", project(), "tone", "--cues", path("tone.json")}), "no mouth cues");
        QVERIFY(!QFile::exists(path("tone.json")));
        QVERIFY_FAILS(runCli({"take", "export", project(), "first", "--audio", path("first.wav")}), "has no sound");
        QVERIFY_FAILS(runCli({"take", "export", project(), "tone", "--audio", path("tone.mp3")}), "tone.mp3", ".wav or .flac");
    }

    // `coart analyze --take --lipsync` stores the cues of the video's voice (the very cues `coart lipsync` writes of
    // it); `take export --cues` writes them as Rhubarb's TSV and JSON; `take render --lipsync` uses them with the
    // take's own sound.
    void lipsyncTakeKeepsItsCues()
    {
        QProcess espeak;
        espeak.start("espeak-ng", {"-w", path("say.wav"), "Bob may bake a pie."});
        QVERIFY2(espeak.waitForFinished(30000) && espeak.exitCode() == 0, espeak.readAllStandardError().constData());
        const QByteArray muxed = ffmpeg({"-i", performance(), "-i", path("say.wav"), "-map", "0:v", "-map", "1:a",
                                         "-c:v", "copy", "-c:a", "libopus", "-shortest", path("say.mkv")});
        QVERIFY2(muxed.isEmpty(), muxed.constData());
        const Run analyze = runCli({"analyze", project(), path("say.mkv"), "--actor", "ann", "--take", "say", "--lipsync"});
        QVERIFY2(analyze.code == 0, analyze.err.constData());
        QVERIFY2(analyze.out.contains("mouth cues"), analyze.out.constData());
        const QJsonObject show = jsonOf(runCli({"take", "show", project(), "say", "--json"}));
        QVERIFY(show["mouth_cues"].toInt() > 3);
        QCOMPARE(show["audio"].toObject()["sample_rate"].toInt(), 48000); // Opus decodes at 48 kHz
        QCOMPARE(runCli({"take", "export", project(), "say", "--cues", path("say.tsv")}).code, 0);
        QCOMPARE(runCli({"take", "export", project(), "say", "--cues", path("say.json"), "--out", path("say.csv")}).code, 0);
        QCOMPARE(runCli({"lipsync", path("say.mkv"), "--out", path("lipsync.tsv"), "--recognizer", "phonetic", "--fps",
                         "30"}).code, 0);
        QCOMPARE(readAll(path("say.tsv")), readAll(path("lipsync.tsv")));
        const QJsonObject json = QJsonDocument::fromJson(readAll(path("say.json"))).object();
        QCOMPARE(json["mouthCues"].toArray().size(), show["mouth_cues"].toInt());
        QCOMPARE(readAll(path("say.csv")).count('\n'), 1 + kFrames);
        // The stored cues drive pip's mouth: the voiced frames differ from the same take rendered without --lipsync.
        const Run talk = runCli({"take", "render", project(), "say", "--character", "pip", "--lipsync", "--out",
                                 path("say.mp4")});
        QVERIFY2(talk.code == 0, talk.err.constData());
        QVERIFY2(talk.out.contains("sound from the take"), talk.out.constData());
        QCOMPARE(runCli({"take", "render", project(), "say", "--character", "pip", "--out", path("say-quiet.mp4")}).code, 0);
        cv::VideoCapture a(path("say.mp4").toStdString(), cv::CAP_FFMPEG), b(path("say-quiet.mp4").toStdString(), cv::CAP_FFMPEG);
        int changed = 0;
        for (cv::Mat fa, fb; a.read(fa) && b.read(fb);)
            changed += cv::norm(fa(cv::Rect(80, 318, 240, 100)), fb(cv::Rect(80, 318, 240, 100)), cv::NORM_INF) > 40;
        QVERIFY2(changed >= 5, qPrintable(QString("%1 frames show the voice").arg(changed)));
    }

    // In process: a recording's frames, sound and cues are written together at each flush; what is read back is
    // what was queued; a bad chunk is refused naming the take; a damaged stored chunk is an error, never noise.
    void recorderStoresSoundWithItsFrames()
    {
        const std::string file = path("recorder.coart").toStdString();
        {
            coart::db::Project p = coart::db::Project::create(file);
            coart::db::TakeRecorder rec(p, "live", 16, 30);
            coart::AudioClip expected{{}, 22050, 0.25, ""};
            for (int flush = 0; flush < 4; ++flush) {
                coart::AudioClip chunk{{}, 22050, 0.25 + 0.1 * flush, "mic"};
                for (int i = 0; i < 2205; ++i)
                    chunk.samples.push_back(step16(0.4 * std::sin((flush * 2205 + i) * 0.03)));
                expected.samples.insert(expected.samples.end(), chunk.samples.begin(), chunk.samples.end());
                for (int f = 0; f < 3; ++f) {
                    coart::CurveFrame frame;
                    frame.time = (flush * 3 + f) / 30.0;
                    frame.analysis.levels.assign(16, 0.5);
                    rec.queue(frame);
                }
                rec.queueAudio(chunk);
                if (flush == 2)
                    rec.queueCues({{0, 0.3, coart::MouthShape::X}, {0.3, 0.5, coart::MouthShape::D}});
                QVERIFY(rec.flush(coart::db::TakeRecorder::Wait::Yes));
                QCOMPARE(rec.audioSamples(), static_cast<long long>(expected.samples.size()));
                QCOMPARE(rec.frames(), 3LL * (flush + 1));
            }
            const coart::db::TakeAudioStore audio(p.connection());
            const coart::AudioClip back = audio.load(rec.id());
            QCOMPARE(back.sampleRate, 22050);
            QCOMPARE(back.start, 0.25);
            QVERIFY(back.samples == expected.samples);
            QCOMPARE(audio.info(rec.id())->chunks, 4);
            QCOMPARE(audio.cues(rec.id()).size(), std::size_t(2));
            QCOMPARE(audio.cues(rec.id())[1].shape, coart::MouthShape::D);
            // Another rate, or a chunk that goes back over the sound: refused naming the take, nothing written.
            const auto refused = [&](const coart::AudioClip& chunk, const QString& fragment) {
                rec.queueAudio(chunk);
                try {
                    rec.flush(coart::db::TakeRecorder::Wait::Yes);
                } catch (const coart::Error& e) {
                    return QString(e.what()).contains("take \"live\"") && QString(e.what()).contains(fragment);
                }
                return false;
            };
            QVERIFY(refused({std::vector<float>(100, 0.1f), 16000, 0.65, ""}, "16000 Hz after chunks at 22050 Hz"));
            QVERIFY(refused({std::vector<float>(100, 0.1f), 22050, 0.3, ""}, "overlaps"));
            QCOMPARE(audio.info(rec.id())->chunks, 4);
            // A changed byte in a stored chunk: its CRC-32 says so. The same with the CRC-32 recomputed: FLAC's own
            // frame CRC does (or the sample count, should the demuxer skip the frame).
            const auto damage = [&](bool fixCrc) {
                coart::db::Statement read(p.connection(), "SELECT data FROM take_audio WHERE chunk = 2");
                read.step();
                std::vector<std::uint8_t> data = read.getBlob(0);
                if (!fixCrc)
                    data[60] ^= 0x5a;
                coart::db::Statement write(p.connection(), fixCrc ? "UPDATE take_audio SET crc32 = ?2 WHERE chunk = 2"
                                                                  : "UPDATE take_audio SET data = ?1 WHERE chunk = 2");
                if (fixCrc)
                    write.bind(2, static_cast<long long>(coart::db::crc32(data.data(), data.size())));
                else
                    write.bindBlob(1, data);
                write.run();
                try {
                    audio.load(rec.id());
                } catch (const coart::Error& e) {
                    return QString(e.what());
                }
                return QString("no error");
            };
            QString why = damage(false);
            QVERIFY2(why.contains("take \"live\" audio chunk 2") && why.contains("CRC-32"), qPrintable(why));
            why = damage(true);
            QVERIFY2(why.contains("take \"live\" audio chunk 2") && why.contains("damaged"), qPrintable(why));
        }
        // From the command line: one line, exit 1, for a render and an export.
        QVERIFY_FAILS(runCli({"take", "export", QString::fromStdString(file), "live", "--audio", path("live.wav")}),
                      "audio chunk 2", "damaged");
        QVERIFY(!QFile::exists(path("live.wav")));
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
