// core/audio + core/lipsync + `coart lipsync`: the voice drives the mouth. Real files throughout: espeak-ng speaks
// English with known phoneme timing (tests/support/EspeakSpeech), ffmpeg turns the WAV into the containers users
// bring (MP4/AAC, MKV/Opus, a video whose audio starts late), FFmpeg's libraries decode them, PocketSphinx and the
// phonetic recogniser hear them. Behaviour is asserted, never timings.
#include "core/Error.h"
#include "core/audio/AudioDecoder.h"
#include "core/analyze/VoiceMouth.h"
#include "core/lipsync/LipSync.h"
#include "core/lipsync/MouthCueBuilder.h"
#include "core/lipsync/MouthCueFile.h"
#include "core/lipsync/PhoneShapes.h"
#include "core/model/FaceTemplate.h"
#include "core/pipeline/VoicedCurves.h"
#include "core/render/CharacterFolder.h"
#include "core/render/FeatherMask.h"
#include "core/render/RenderCurves.h"
#include "core/svg/SvgRasterizer.h"
#include "tests/support/CoartProcess.h"
#include "tests/support/CsvTable.h"
#include "tests/support/EspeakSpeech.h"
#include "tests/support/Ffmpeg.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QElapsedTimer>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

using namespace coart;

namespace {

// Consonants at the start, middle and end of words, each closure between two vowels or next to another consonant.
const char* kDialog = "Bob bought my big maple table. Mum may bake a pumpkin pie.";
constexpr double kLeadingSilence = 0.6; // s before the speech: silence the cues must show as X

using coart::test::ffmpeg;

bool overlaps(const MouthCue& c, double from, double to) { return c.start < to && from < c.end; }

double voiceOnset(const LipSyncResult& r) { return r.voice.empty() ? -1 : r.voice.front().start; }

} // namespace

class TestVoice : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QString wav_;
    test::Speech speech_;
    std::unique_ptr<PhoneRecognizer> sphinx_;

    QString path(const QString& name) const { return dir_.filePath(name); }

private slots:
    void initTestCase()
    {
        if (QStandardPaths::findExecutable("ffmpeg").isEmpty())
            QFAIL("ffmpeg is not on PATH (Debian package ffmpeg; `make deps`)");
        wav_ = path("speech.wav");
        speech_ = test::speakToWav(kDialog, wav_.toStdString(), 150, kLeadingSilence);
        QVERIFY(speech_.duration > 3);
        sphinx_ = makePhoneRecognizer("pocketsphinx"); // loaded once: half a second each time
    }

    void decodesWavToMonoSixteenKilohertz()
    {
        const AudioClip clip = decodeAudio(wav_.toStdString());
        QCOMPARE(clip.sampleRate, 16000);
        QCOMPARE(clip.start, 0.0);
        QVERIFY2(std::abs(clip.duration() - speech_.duration) < 0.02, qPrintable(QString::number(clip.duration())));
        float peak = 0;
        for (const float s : clip.samples)
            peak = std::max(peak, std::abs(s));
        QVERIFY(peak > 0.05f && peak <= 1.0f); // the speech is there, in [-1, 1]
        // The leading silence decodes as silence.
        for (size_t i = 0; i < static_cast<size_t>(0.5 * 16000); ++i)
            QVERIFY(std::abs(clip.samples[i]) < 1e-3f);
    }

    // A phone's or video's track: AAC in MP4, Opus in MKV, WMA in WMV; the same voice comes out of each.
    void decodesTheContainersUsersBring_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QStringList>("codec");
        QTest::addColumn<double>("tolerance"); // s the voice may move
        QTest::newRow("MP4/AAC") << "speech.mp4" << QStringList{"-c:a", "aac", "-b:a", "96k"} << 0.03;
        QTest::newRow("MKV/Opus") << "speech.mkv" << QStringList{"-c:a", "libopus", "-b:a", "48k"} << 0.03;
        // WMA's decoder delay (about 2048 samples) is signalled nowhere in ASF: players hear it ~45 ms late too.
        QTest::newRow("WMV/WMA") << "speech.wmv" << QStringList{"-c:a", "wmav2"} << 0.06;
        QTest::newRow("FLAC") << "speech.flac" << QStringList{"-c:a", "flac"} << 0.03;
        QTest::newRow("OGG/Vorbis") << "speech.ogg" << QStringList{"-c:a", "libvorbis"} << 0.03;
    }
    void decodesTheContainersUsersBring()
    {
        QFETCH(QString, file);
        QFETCH(QStringList, codec);
        QFETCH(double, tolerance);
        const QByteArray failed = ffmpeg(QStringList{"-i", wav_} + codec + QStringList{path(file)});
        if (failed.contains("Unknown encoder"))
            QSKIP(failed.constData());
        QVERIFY2(failed.isEmpty(), failed.constData());
        const AudioClip clip = decodeAudio(path(file).toStdString());
        QCOMPARE(clip.sampleRate, 16000);
        QVERIFY2(std::abs(clip.end() - speech_.duration) < 0.1, qPrintable(QString::number(clip.end())));
        // The same voice: it starts where the WAV's does.
        LipSyncOptions o;
        o.recognizer = "phonetic";
        const double wavOnset = voiceOnset(lipSync(decodeAudio(wav_.toStdString()), o));
        const double onset = voiceOnset(lipSync(clip, o));
        QVERIFY2(std::abs(onset - wavOnset) < tolerance, qPrintable(QString("%1 vs %2").arg(onset).arg(wavOnset)));
    }

    // A real phone clip's MP3 track in MP4 (../shared, optional: a user's clone does not have it).
    void decodesTheRealClipsMp3()
    {
        const QString clip = QString(qgetenv("COART_SOURCE_DIR")) + "/../shared/data/real/single_face.mp4";
        if (!QFile::exists(clip))
            QSKIP("../shared/data/real/single_face.mp4 is not there (development data only)");
        const AudioClip a = decodeAudio(clip.toStdString());
        QCOMPARE(a.sampleRate, 16000);
        QVERIFY2(std::abs(a.start) < 0.03, qPrintable(QString::number(a.start)));
        QVERIFY2(std::abs(a.end() - 2.42) < 0.05, qPrintable(QString::number(a.end()))); // ffprobe: 2.419 s
    }

    // A video whose audio starts 0.5 s after its first frame: the clip's start says so, and the cues stay X until
    // the voice comes, on the video's clock.
    void lateAudioKeepsItsOffset()
    {
        const QString late = path("late.mp4");
        const QByteArray failed = ffmpeg({"-f", "lavfi", "-i", "testsrc=duration=5:size=64x64:rate=25", "-itsoffset",
                                          "0.5", "-i", wav_, "-map", "0:v", "-map", "1:a", "-c:v", "libx264", "-c:a",
                                          "aac", "-shortest", late});
        QVERIFY2(failed.isEmpty(), failed.constData());
        const AudioClip clip = decodeAudio(late.toStdString());
        // The container's time of the first sample: 0.5 s, less the AAC encoder's 1024 priming samples that FFmpeg
        // places before it (46 ms at the WAV's 22.05 kHz) — the voice itself must land exactly (below).
        QVERIFY2(clip.start > 0.44 && clip.start < 0.51, qPrintable(QString::number(clip.start)));
        LipSyncOptions o;
        o.recognizer = "phonetic";
        const LipSyncResult r = lipSync(clip, o);
        const double wavOnset = voiceOnset(lipSync(decodeAudio(wav_.toStdString()), o));
        QVERIFY2(std::abs(voiceOnset(r) - (wavOnset + 0.5)) < 0.04, qPrintable(QString::number(voiceOnset(r))));
        QCOMPARE(r.cues.front().start, 0.0); // the track starts at the first frame
        QCOMPARE(r.cues.front().shape, MouthShape::X);
        QVERIFY(r.cues.front().end > 0.5 + kLeadingSilence - 0.15);
    }

    // Each M, B and P that espeak-ng said shows a closure (A) around it. From the true phonemes the cue rules must
    // keep every closure where it is (held for its whole phoneme, led by the anticipation, never merged away). From
    // what PocketSphinx heard, given the dialogue, every closure of the text must be there, within a syllable
    // (0.25 s) of its sound: the recognisers' timing on synthetic speech is what docs/lipsync.md measures. (The
    // phonetic recogniser's gestures align to the text less well: its dialogue closures are not promised.)
    void closureOnEveryMbp_data()
    {
        QTest::addColumn<QString>("recognizer");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("true phonemes") << "" << 0.0;
        QTest::newRow("pocketsphinx, dialogue") << "pocketsphinx" << 0.25;
    }
    void closureOnEveryMbp()
    {
        QFETCH(QString, recognizer);
        QFETCH(double, tolerance);
        LipSyncOptions o;
        o.recognizer = recognizer.toStdString();
        o.dialog = kDialog;
        LipSyncResult r;
        if (recognizer.isEmpty()) {
            r.phones = speech_.phones;
            r.cues = MouthCueBuilder(o.cues).build(speech_.phones, 0, speech_.duration);
        } else {
            r = lipSync(decodeAudio(wav_.toStdString()), *sphinx_, o);
        }
        int closures = 0;
        for (const TimedPhone& p : speech_.phones) {
            if (p.phone != "M" && p.phone != "B" && p.phone != "P")
                continue;
            ++closures;
            // The cue leads its sound (anticipation); rounding to centiseconds moves a boundary by 5 ms.
            const double from = p.start - o.cues.lead - o.cues.closureLead - 0.006 - tolerance,
                         to = p.end + 0.006 + tolerance;
            const bool closed = std::any_of(r.cues.begin(), r.cues.end(), [&](const MouthCue& c) {
                return c.shape == MouthShape::A && overlaps(c, from, to);
            });
            QString near; // what was heard and shown around it, for the failure message
            for (const TimedPhone& h : r.phones)
                if (h.end > from - 0.2 && h.start < to + 0.2)
                    near += QString(" %1@%2").arg(h.phone.c_str()).arg(h.start);
            near += " | cues";
            for (const MouthCue& c : r.cues)
                if (overlaps(c, from - 0.2, to + 0.2))
                    near += QString(" %1@%2").arg(shapeLetter(c.shape)).arg(c.start);
            QVERIFY2(closed, qPrintable(QString("no closure for %1 at %2-%3 s; heard%4")
                                            .arg(p.phone.c_str()).arg(p.start).arg(p.end).arg(near)));
        }
        QVERIFY(closures >= 12); // the dialogue has 15 (espeak-ng may merge some)
    }

    // Silence before, between sentences and after the speech is X; the rules of the track hold.
    void silenceIsRestAndTheTrackIsWellFormed_data()
    {
        QTest::addColumn<QString>("recognizer");
        QTest::newRow("pocketsphinx") << "pocketsphinx";
        QTest::newRow("phonetic") << "phonetic";
    }
    void silenceIsRestAndTheTrackIsWellFormed()
    {
        QFETCH(QString, recognizer);
        LipSyncOptions o;
        const auto phonetic = makePhoneRecognizer("phonetic");
        const LipSyncResult r =
            lipSync(decodeAudio(wav_.toStdString()), recognizer == "phonetic" ? *phonetic : *sphinx_, o);
        QVERIFY(r.cues.size() > 10);
        QCOMPARE(r.cues.front().shape, MouthShape::X);
        QVERIFY(r.cues.front().end > kLeadingSilence - 0.15); // the silence before the voice, less anticipation
        QVERIFY(r.cues.front().end <= kLeadingSilence + 0.1);
        QCOMPARE(r.cues.back().shape, MouthShape::X); // espeak-ng ends with a pause
        QVERIFY(std::abs(r.cues.back().end - speech_.duration) < 0.011);
        bool speaking = false;
        for (size_t i = 0; i < r.cues.size(); ++i) {
            const MouthCue& c = r.cues[i];
            if (i > 0)
                QCOMPARE(c.start, r.cues[i - 1].end); // contiguous
            if (i > 0)
                QVERIFY(c.shape != r.cues[i - 1].shape); // merged
            // No shape shorter than a frame (24 fps, times in centiseconds) unless a closure.
            if (c.shape != MouthShape::A)
                QVERIFY2(c.end - c.start >= 1.0 / o.cues.fps - 0.0051,
                         qPrintable(QString("%1 at %2-%3").arg(shapeLetter(c.shape)).arg(c.start).arg(c.end)));
            speaking = speaking || (c.shape != MouthShape::X && c.shape != MouthShape::A);
        }
        QVERIFY(speaking);
        // The pause between the two sentences (espeak-ng's "_:") is a rest.
        for (const TimedPhone& p : speech_.phones)
            if (p.phone == "SIL" && p.end - p.start > 0.3 && p.start > kLeadingSilence + 0.5 &&
                p.end < speech_.duration - 0.3)
                QVERIFY2(std::any_of(r.cues.begin(), r.cues.end(),
                                     [&](const MouthCue& c) {
                                         return c.shape == MouthShape::X && overlaps(c, p.start + 0.05, p.end - 0.1);
                                     }),
                         qPrintable(QString("no rest in the pause at %1-%2 s").arg(p.start).arg(p.end)));
    }

    void silentFileYieldsOnlyRest()
    {
        const QString silent = path("silent.wav");
        const QByteArray failed = ffmpeg({"-f", "lavfi", "-i", "anullsrc=r=44100:cl=stereo", "-t", "2", silent});
        QVERIFY2(failed.isEmpty(), failed.constData());
        for (const char* recognizer : {"pocketsphinx", "phonetic"}) {
            const coart::test::CliRun run =
                coart::test::runCoart({"lipsync", silent, "--out", path("silent.tsv"), "--recognizer", recognizer});
            QVERIFY2(run.code == 0, run.err.constData());
            const MouthCueTrack cues = readMouthCueFile(path("silent.tsv").toStdString());
            QCOMPARE(cues.size(), size_t(1));
            QCOMPARE(cues[0].shape, MouthShape::X);
            QCOMPARE(cues[0].start, 0.0);
            QCOMPARE(cues[0].end, 2.0);
            QVERIFY2(run.out.contains(", 0.00 s voiced, 0 phones"), run.out.constData());
        }
        // Near-silence (hiss at -70 dB) is no voice either.
        const QString hiss = path("hiss.wav");
        QVERIFY(ffmpeg({"-f", "lavfi", "-i", "anoisesrc=a=0.0003:d=2", hiss}).isEmpty());
        LipSyncOptions o;
        o.recognizer = "phonetic";
        const LipSyncResult r = lipSync(decodeAudio(hiss.toStdString()), o);
        QCOMPARE(r.cues.size(), size_t(1));
        QCOMPARE(r.cues[0].shape, MouthShape::X);
    }

    // Damaged and wrong files are refused with a message that names the file and says what is wrong.
    void badFilesAreRefused_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("reason");
        QTest::newRow("garbage") << "garbage.wav" << QByteArray(4000, '\x5a') << "not a media file";
        QByteArray header("RIFF\x24\x10\x00\x00WAVEfmt ", 16);
        QTest::newRow("truncated WAV header") << "cut.wav" << header << "not a media file";
        QTest::newRow("empty") << "empty.mp3" << QByteArray() << "not a media file";
    }
    void badFilesAreRefused()
    {
        QFETCH(QString, file);
        QFETCH(QByteArray, content);
        QFETCH(QString, reason);
        QFile f(path(file));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(content);
        f.close();
        try {
            decodeAudio(path(file).toStdString());
            QFAIL("decoded a damaged file");
        } catch (const Error& e) {
            QVERIFY2(QString(e.what()).startsWith(path(file) + ": " + reason), e.what());
        }
        const coart::test::CliRun run = coart::test::runCoart({"lipsync", path(file), "--out", path("x.json")});
        QCOMPARE(run.code, 1);
        QVERIFY2(run.err.startsWith("coart lipsync: " + path(file).toUtf8() + ": "), run.err.constData());
        QCOMPARE(run.err.count('\n'), 1);
        QVERIFY(!QFile::exists(path("x.json")));
    }

    void videoWithoutAudioIsRefused()
    {
        const QString mute = path("mute.mp4");
        QVERIFY(ffmpeg({"-f", "lavfi", "-i", "testsrc=duration=1:size=64x64:rate=25", "-c:v", "libx264", mute}).isEmpty());
        try {
            decodeAudio(mute.toStdString());
            QFAIL("decoded a file without audio");
        } catch (const Error& e) {
            QCOMPARE(QString(e.what()), mute + ": has no audio stream");
        }
        try {
            decodeAudio(path("missing.wav").toStdString());
            QFAIL("decoded a missing file");
        } catch (const Error& e) {
            QCOMPARE(QString(e.what()), path("missing.wav") + ": no such file");
        }
    }

    // `coart lipsync`: Rhubarb's JSON and TSV, the shape set, the bad options.
    void cliWritesRhubarbFormats()
    {
        const QString json = path("cues.json"), tsv = path("cues.tsv");
        coart::test::CliRun run = coart::test::runCoart({"lipsync", wav_, "--out", json, "--recognizer", "phonetic"});
        QVERIFY2(run.code == 0, run.err.constData());
        QFile f(json);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject j = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(j["metadata"].toObject()["soundFile"].toString(), wav_);
        QVERIFY(std::abs(j["metadata"].toObject()["duration"].toDouble() - speech_.duration) < 0.011);
        const QJsonArray cues = j["mouthCues"].toArray();
        QVERIFY(cues.size() > 10);
        QCOMPARE(cues.first().toObject()["start"].toDouble(), 0.0);
        for (const auto& c : cues) {
            const QJsonObject o = c.toObject();
            QCOMPARE(o.keys(), (QStringList{"end", "start", "value"}));
            QVERIFY(QString("ABCDEFGHX").contains(o["value"].toString()) && o["value"].toString().size() == 1);
        }
        // TSV: one "start<TAB>shape" line per cue and the closing line, the same cues as the JSON.
        run = coart::test::runCoart({"lipsync", wav_, "--out", tsv, "--recognizer", "phonetic"});
        QVERIFY2(run.code == 0, run.err.constData());
        const MouthCueTrack fromTsv = readMouthCueFile(tsv.toStdString()), fromJson = readMouthCueFile(json.toStdString());
        QCOMPARE(fromTsv.size(), fromJson.size());
        for (size_t i = 0; i < fromTsv.size(); ++i) {
            QCOMPARE(fromTsv[i].shape, fromJson[i].shape);
            QCOMPARE(fromTsv[i].start, fromJson[i].start);
        }
        QFile t(tsv);
        QVERIFY(t.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = t.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), static_cast<qsizetype>(fromTsv.size() + 1));
        QVERIFY(QRegularExpression("^0\\.00\\t[A-HX]$").match(QString(lines.first())).hasMatch());
        QVERIFY(lines.last().endsWith("\tX"));
        // --shapes ABCDEF: a character without G, H, X gets their fallbacks (B, C, A), nothing else.
        run = coart::test::runCoart({"lipsync", wav_, "--out", json, "--recognizer", "phonetic", "--shapes", "ABCDEF"});
        QVERIFY2(run.code == 0, run.err.constData());
        for (const MouthCue& c : readMouthCueFile(json.toStdString()))
            QVERIFY(c.shape != MouthShape::G && c.shape != MouthShape::H && c.shape != MouthShape::X);
    }

    void cliRefusesBadOptions_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("reason");
        QTest::newRow("format") << QStringList{"--out", "cues.xml"} << "unknown mouth-cue format \".xml\"";
        QTest::newRow("shapes") << QStringList{"--out", "c.json", "--shapes", "ABCDX"} << "lack the basic shape E";
        QTest::newRow("letter") << QStringList{"--out", "c.json", "--shapes", "ABCDEFQ"} << "\"Q\" is not a mouth shape";
    }
    void cliRefusesBadOptions()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, reason);
        for (QString& a : args)
            if (a.contains('.'))
                a = path(a);
        const coart::test::CliRun run = coart::test::runCoart(QStringList{"lipsync", wav_} + args);
        QCOMPARE(run.code, 1);
        QVERIFY2(run.err.startsWith("coart lipsync: ") && run.err.contains(reason.toUtf8()), run.err.constData());
        QCOMPARE(run.err.count('\n'), 1);
        QVERIFY(coart::test::runCoart({"lipsync", wav_, "--out", path("c.json"), "--recognizer", "rhubarb"}).code != 0);
    }

    void cueFilesRefuseDamage()
    {
        const QString bad = path("bad.tsv");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("0.00\tX\n0.50\tQ\n1.00\tX\n");
        f.close();
        try {
            readMouthCueFile(bad.toStdString());
            QFAIL("read a cue file with a bad shape");
        } catch (const Error& e) {
            QVERIFY2(QString(e.what()).startsWith(bad + ": line 2: "), e.what());
        }
    }

    // `coart render --audio --lipsync`: a character without mouth drawings (pip) talks — its mouth opens on the
    // voice's open shapes and rests on X — in an MP4 whose AAC track is as long as the video and in sync with it.
    void renderTalksWithSound()
    {
        constexpr double fps = 24;
        const int frames = static_cast<int>(speech_.duration * fps);
        QFile csv(path("still.csv")); // the face does nothing: every muscle at 0
        QVERIFY(csv.open(QIODevice::WriteOnly));
        QByteArray header = "frame,time";
        for (const auto& m : defaultTemplate().muscles)
            header += "," + QByteArray::fromStdString(m.name);
        csv.write(header + "\n");
        for (int i = 0; i < frames; ++i)
            csv.write(QByteArray::number(i) + "," + QByteArray::number(i / fps, 'f', 5) +
                      QByteArray(",0").repeated(static_cast<int>(defaultTemplate().muscles.size())) + "\n");
        csv.close();
        const QString pip = QString(qgetenv("COART_SOURCE_DIR")) + "/characters/pip", mp4 = path("talk.mp4");
        const QStringList render{"render", "--folder", pip, "--curves", csv.fileName(), "--size", "200x240"};
        coart::test::CliRun run = coart::test::runCoart(render + QStringList{"--audio", wav_, "--lipsync", "--out", mp4});
        QVERIFY2(run.code == 0, run.err.constData());
        QVERIFY2(run.out.contains("sound from"), run.out.constData());
        // The streams, as ffprobe sees them.
        QProcess probe;
        probe.start("ffprobe", {"-v", "error", "-show_entries", "stream=codec_type,codec_name,start_time,duration",
                                "-of", "json", mp4});
        QVERIFY(probe.waitForFinished(30000) && probe.exitCode() == 0);
        QJsonObject video, audio;
        for (const auto& st : QJsonDocument::fromJson(probe.readAllStandardOutput()).object()["streams"].toArray())
            (st.toObject()["codec_type"].toString() == "audio" ? audio : video) = st.toObject();
        QCOMPARE(audio["codec_name"].toString(), QString("aac"));
        const double videoSeconds = video["duration"].toString().toDouble();
        QVERIFY2(std::abs(videoSeconds - frames / fps) < 0.5 / fps, qPrintable(QString::number(videoSeconds)));
        QVERIFY2(std::abs(audio["duration"].toString().toDouble() - videoSeconds) <= 1 / fps,
                 qPrintable(audio["duration"].toString()));
        QVERIFY(std::abs(audio["start_time"].toString().toDouble() - video["start_time"].toString().toDouble()) <=
                1 / fps);
        // The sound inside it is where it was: the voice starts when the WAV's does.
        LipSyncOptions o;
        o.recognizer = "phonetic";
        o.cues.fps = fps;
        const LipSyncResult wav = lipSync(decodeAudio(wav_.toStdString()), o);
        QVERIFY(std::abs(voiceOnset(lipSync(decodeAudio(mp4.toStdString()), o)) - voiceOnset(wav)) < 0.03);
        // The mouth: frames whose cue is open differ from the resting first frame around the mouth; rest frames don't.
        cv::VideoCapture in(mp4.toStdString(), cv::CAP_FFMPEG);
        std::vector<cv::Mat> shown;
        for (cv::Mat f; in.read(f);)
            shown.push_back(f(cv::Rect(50, 150, 100, 70)).clone()); // pip's mouth and chin at 200x240
        QCOMPARE(static_cast<int>(shown.size()), frames);
        int open = 0, rest = 0;
        for (int i = 1; i < frames; ++i) {
            const MouthShape cue = shapeForFrame(wav.cues, i / fps, 1 / fps);
            const double change = cv::mean(cv::abs(shown[static_cast<size_t>(i)] - shown[0]) +
                                           cv::abs(shown[0] - shown[static_cast<size_t>(i)]))[0];
            if (shapeOpenness(cue) >= 0.5) {
                ++open;
                QVERIFY2(change > 2, qPrintable(QString("frame %1 (%2) barely changed: %3").arg(i).arg(shapeLetter(cue)).arg(change)));
            } else if (cue == MouthShape::X) {
                ++rest;
                QVERIFY2(change < 1, qPrintable(QString("rest frame %1 changed: %2").arg(i).arg(change)));
            }
        }
        QVERIFY(open > 5 && rest > 5);
        // PNG frames cannot carry sound; --lipsync needs the voice.
        run = coart::test::runCoart(render + QStringList{"--audio", wav_, "--out", path("frames")});
        QCOMPARE(run.code, 1);
        QVERIFY2(run.err.contains("needs an .mp4 output"), run.err.constData());
        run = coart::test::runCoart(render + QStringList{"--lipsync", "--out", path("x.mp4")});
        QCOMPARE(run.code, 1);
        QCOMPARE(run.err.count('\n'), 1);
    }

    // A character with mouth drawings (pip) talks with them (issue 25). Driven by a smiling face and the spoken WAV's
    // cues, rendered in process: every frame whose cue is voiced shows that cue's drawing in the mouth area, pixel
    // for pixel where the area's feathered mask is full, instead of the smile; every silent (X) frame is exactly the
    // face's own blend; the face's levels are not raised by the voice (the drawing opens the mouth). Then `coart
    // render --lipsync` writes the same as an MP4 with sound: its voiced frames' mouths are nearer the cue's drawing
    // than the face's smile.
    void talkingCharacterShowsItsDrawings()
    {
        const Character pip = loadCharacterFolder(QString(qgetenv("COART_SOURCE_DIR")).toStdString() + "/characters/pip",
                                                  ui::svgRasterizer());
        QVERIFY(pip.mouth.talks());
        const FaceTemplate t = defaultTemplate();
        constexpr double fps = 24;
        const int frames = static_cast<int>(speech_.duration * fps);
        MuscleCurves face;
        for (int i = 0; i < frames; ++i) {
            face.frames.push_back(i);
            face.times.push_back(i / fps);
            std::vector<double> levels(t.muscles.size(), 0.0);
            levels[static_cast<std::size_t>(t.muscleIndex("zygomaticus-major-left"))] = 0.7;
            levels[static_cast<std::size_t>(t.muscleIndex("zygomaticus-major-right"))] = 0.7;
            face.levels.push_back(levels);
        }
        LipSyncOptions o;
        o.recognizer = "phonetic";
        o.cues.fps = fps;
        const LipSyncResult heard = lipSync(decodeAudio(wav_.toStdString()), o);
        MuscleCurves voiced = face;
        voiceTheCurves(pip, t, heard.cues, voiced);
        QVERIFY(voiced.levels == face.levels);
        QCOMPARE(static_cast<int>(voiced.mouth.size()), frames);
        std::vector<cv::Mat> talking, smiling;
        renderCurves(pip, voiced, {}, [&](int, const cv::Mat& f) { talking.push_back(f.clone()); });
        renderCurves(pip, face, {}, [&](int, const cv::Mat& f) { smiling.push_back(f.clone()); });
        const cv::Mat1b full = featherMask(pip.mouth.mask, pip.featherPixels) >= 1.0f;
        int spoken = 0, silent = 0;
        for (int i = 0; i < frames; ++i) {
            const MouthShape cue = voiced.mouth[static_cast<std::size_t>(i)];
            QCOMPARE(cue, shapeForFrame(heard.cues, i / fps, 1 / fps));
            const std::string what = "frame " + std::to_string(i) + " (" + shapeLetter(cue) + ")";
            if (cue == MouthShape::X) {
                ++silent;
                QVERIFY2(cv::norm(talking[static_cast<std::size_t>(i)], smiling[static_cast<std::size_t>(i)], cv::NORM_INF) == 0,
                         what.c_str());
                continue;
            }
            ++spoken;
            const cv::Mat mouth = talking[static_cast<std::size_t>(i)](pip.mouth.area);
            const cv::Mat& drawing = *pip.mouth.drawingFor(cue);
            QVERIFY2(cv::norm(mouth, drawing, cv::NORM_INF, full) == 0, what.c_str());
            QVERIFY2(cv::norm(smiling[static_cast<std::size_t>(i)](pip.mouth.area), drawing, cv::NORM_L1, full) > 0,
                     what.c_str());
        }
        QVERIFY2(spoken > 20 && silent > 5, qPrintable(QString("%1 spoken, %2 silent").arg(spoken).arg(silent)));

        // The same through the CLI, into an MP4 with the sound.
        QFile csv(path("smile.csv"));
        QVERIFY(csv.open(QIODevice::WriteOnly));
        QByteArray header = "frame,time";
        for (const auto& m : t.muscles)
            header += "," + QByteArray::fromStdString(m.name);
        csv.write(header + "\n");
        for (int i = 0; i < frames; ++i) {
            QByteArray row = QByteArray::number(i) + "," + QByteArray::number(i / fps, 'f', 5);
            for (const double v : face.levels[static_cast<std::size_t>(i)])
                row += "," + QByteArray::number(v);
            csv.write(row + "\n");
        }
        csv.close();
        const QString mp4 = path("pip-talks.mp4");
        const coart::test::CliRun run = coart::test::runCoart(
            {"render", "--folder", QString(qgetenv("COART_SOURCE_DIR")) + "/characters/pip", "--curves", csv.fileName(),
             "--audio", wav_, "--lipsync", "--out", mp4});
        QVERIFY2(run.code == 0, run.err.constData());
        QVERIFY2(run.out.contains("sound from"), run.out.constData());
        cv::VideoCapture in(mp4.toStdString(), cv::CAP_FFMPEG);
        int compared = 0;
        for (int i = 0; i < frames; ++i) {
            cv::Mat f;
            QVERIFY(in.read(f));
            const MouthShape cue = voiced.mouth[static_cast<std::size_t>(i)];
            if (cue == MouthShape::X)
                continue;
            cv::Mat drawn, smiled, shown = f(pip.mouth.area);
            cv::cvtColor(*pip.mouth.drawingFor(cue), drawn, cv::COLOR_BGRA2BGR);
            cv::cvtColor(smiling[static_cast<std::size_t>(i)](pip.mouth.area), smiled, cv::COLOR_BGRA2BGR);
            const double toDrawing = cv::norm(shown, drawn, cv::NORM_L1, full), toSmile = cv::norm(shown, smiled, cv::NORM_L1, full);
            QVERIFY2(toDrawing < toSmile, qPrintable(QString("frame %1 (%2): %3 from the drawing, %4 from the smile")
                                                         .arg(i).arg(shapeLetter(cue)).arg(toDrawing).arg(toSmile)));
            ++compared;
        }
        QCOMPARE(compared, spoken);
    }

    // `coart analyze --lipsync`: the cues join the face's curves, frame by frame, from the video's own track or from
    // --audio, and the voice opens the lips and jaw on the open shapes.
    void analyzeJoinsTheCues()
    {
        const QByteArray failed = coart::test::makeSmallTrainedActor(dir_.path(), 5);
        QVERIFY2(failed.isEmpty(), failed.constData());
        const QString talking = path("talking.mkv"); // the synthetic actor's video with the speech as its track
        const QByteArray muxed = ffmpeg({"-i", path("perf/performance.mkv"), "-i", wav_, "-map", "0:v", "-map", "1:a",
                                         "-c:v", "copy", "-c:a", "libopus", talking});
        QVERIFY2(muxed.isEmpty(), muxed.constData());
        const QStringList analyze{"analyze", path("p.coart"), "--actor", "ann"};
        coart::test::CliRun run =
            coart::test::runCoart(analyze + QStringList{talking, "--out", path("talk.csv"), "--lipsync"});
        QVERIFY2(run.code == 0, run.err.constData());
        const coart::test::CsvTable t = coart::test::readCsvTable(path("talk.csv"));
        QVERIFY(t.column.contains("mouth_cue") && t.rows.size() >= 140);
        int open = 0;
        bool restAtStart = true;
        for (int i = 0; i < t.rows.size(); ++i) {
            const QString cue = t.rows[i][t.column["mouth_cue"]];
            QVERIFY(cue.size() == 1 && QString("ABCDEFGHX").contains(cue));
            const double openness = shapeOpenness(shapeFromLetter(cue[0].toLatin1()));
            QVERIFY(t.value(i, "lips-apart-left") >= openness - 1e-4 && t.value(i, "lips-apart-right") >= openness - 1e-4);
            QVERIFY(t.value(i, "jaw-drop") >= jawDropOfOpenness(openness) - 1e-4);
            open += openness >= 0.5;
            if (t.value(i, "time") < kLeadingSilence - 0.2)
                restAtStart = restAtStart && cue == "X";
        }
        QVERIFY(open > 10);
        QVERIFY(restAtStart); // the silence before the voice
        // The silent video with the voice from a file; JSON carries the cue per frame too.
        run = coart::test::runCoart(analyze + QStringList{path("perf/performance.mkv"), "--out", path("talk.json"),
                                                          "--lipsync", "--audio", wav_});
        QVERIFY2(run.code == 0, run.err.constData());
        QFile json(path("talk.json"));
        QVERIFY(json.open(QIODevice::ReadOnly));
        const QJsonArray frames = QJsonDocument::fromJson(json.readAll()).object()["frames"].toArray();
        QVERIFY(frames.size() >= 140);
        QVERIFY(std::all_of(frames.begin(), frames.end(), [](const QJsonValue& f) {
            return f.toObject()["mouth_cue"].toString().size() == 1;
        }));
        // A video without sound, and --audio without --lipsync, are refused in one line.
        run = coart::test::runCoart(analyze + QStringList{path("perf/performance.mkv"), "--out", path("x.csv"), "--lipsync"});
        QCOMPARE(run.code, 1);
        QVERIFY2(run.err.contains("has no audio stream") && run.err.count('\n') == 1, run.err.constData());
        run = coart::test::runCoart(analyze + QStringList{talking, "--out", path("x.csv"), "--audio", wav_});
        QCOMPARE(run.code, 1);
        QVERIFY(!QFile::exists(path("x.csv")));
    }

    // `coart lipsync --live`: GStreamer's test tone, a file played in real time (the same cues as offline, no sooner
    // than the file lasts), and a clear refusal where there is no microphone.
    void liveSources()
    {
        coart::test::CliRun run = coart::test::runCoart({"lipsync", "--live", "test", "--seconds", "0.5", "--out", path("tone.tsv")});
        QVERIFY2(run.code == 0, run.err.constData());
        QVERIFY2(run.out.contains("live: ") && run.out.contains("cue latency median"), run.out.constData());
        QElapsedTimer clock;
        clock.start();
        run = coart::test::runCoart({"lipsync", "--live", wav_, "--seconds", "60", "--out", path("live.tsv")});
        QVERIFY2(run.code == 0, run.err.constData());
        QVERIFY2(clock.elapsed() > 1000 * (speech_.duration - 0.3), qPrintable(QString::number(clock.elapsed())));
        run = coart::test::runCoart({"lipsync", wav_, "--recognizer", "phonetic", "--out", path("offline.tsv")});
        QVERIFY2(run.code == 0, run.err.constData());
        const MouthCueTrack live = readMouthCueFile(path("live.tsv").toStdString()),
                            offline = readMouthCueFile(path("offline.tsv").toStdString());
        QVERIFY(live.size() > 10);
        QVERIFY(std::abs(live.back().end - offline.back().end) < 0.06);
        QCOMPARE(live.front().shape, MouthShape::X);
        QVERIFY2(std::abs(live.front().end - offline.front().end) < 0.05,
                 qPrintable(QString("%1 vs %2").arg(live.front().end).arg(offline.front().end)));
        // No capture device on this machine (and on CI): refused at once, in one line.
        clock.restart();
        run = coart::test::runCoart({"lipsync", "--live", "mic", "--seconds", "1", "--out", path("mic.tsv")});
        if (run.code == 0)
            QSKIP("this machine has a microphone");
        QCOMPARE(run.code, 1);
        QVERIFY2(run.err.startsWith("coart lipsync: no microphone") && run.err.count('\n') == 1, run.err.constData());
        QVERIFY(clock.elapsed() < 10000);
    }

    // Mouth drawings cross-fade (issue 25, --cross-fade N): from Ⓒ to Ⓓ over 4 frames every frame's mouth lies between
    // the two drawings (each pixel and channel where the area's mask is full) and comes nearer Ⓓ each frame until
    // it is Ⓓ; a closure one frame long is drawn whole, however the fade stood, then fades out; without a
    // cross-fade the drawings switch at once.
    void mouthDrawingsCrossFade()
    {
        const Character pip = loadCharacterFolder(QString(qgetenv("COART_SOURCE_DIR")).toStdString() + "/characters/pip",
                                                  ui::svgRasterizer());
        QVERIFY(pip.mouth.talks());
        const std::vector<double> rest(defaultTemplate().muscles.size(), 0.0);
        const cv::Mat1b full = featherMask(pip.mouth.mask, pip.featherPixels) >= 1.0f;
        const cv::Rect area = pip.mouth.area;
        const cv::Mat &a = *pip.mouth.drawingFor(MouthShape::A), &c = *pip.mouth.drawingFor(MouthShape::C),
                      &d = *pip.mouth.drawingFor(MouthShape::D);
        QVERIFY(cv::norm(c, d, cv::NORM_L1, full) > 0);
        RenderOptions o;
        o.crossFadeFrames = 4;
        CharacterRenderer fading(pip, o);
        for (int i = 0; i < 4; ++i)
            fading.render(rest, MouthShape::C);
        QCOMPARE(cv::norm(fading.render(rest, MouthShape::C)(area), c, cv::NORM_INF, full), 0.0);
        double toD = cv::norm(c, d, cv::NORM_L1, full);
        for (int i = 1; i <= 4; ++i) {
            const cv::Mat m = fading.render(rest, MouthShape::D)(area);
            int outside = 0;
            for (int y = 0; y < m.rows; ++y)
                for (int x = 0; x < m.cols; ++x) {
                    if (!full(y, x))
                        continue;
                    const auto &p = m.at<cv::Vec4b>(y, x), &pc = c.at<cv::Vec4b>(y, x), &pd = d.at<cv::Vec4b>(y, x);
                    for (int ch = 0; ch < 3; ++ch)
                        outside += p[ch] + 1 < std::min(pc[ch], pd[ch]) || p[ch] > std::max(pc[ch], pd[ch]) + 1;
                }
            QVERIFY2(outside == 0, qPrintable(QString("frame %1: %2 values outside the two drawings").arg(i).arg(outside)));
            const double now = cv::norm(m, d, cv::NORM_L1, full);
            if (i < 4)
                QVERIFY2(now > 0 && now < toD, qPrintable(QString("frame %1: %2 from D, before %3").arg(i).arg(now).arg(toD)));
            else
                QCOMPARE(now, 0.0);
            toD = now;
        }
        fading.render(rest, MouthShape::C); // a fade toward C under way
        QCOMPARE(cv::norm(fading.render(rest, MouthShape::A)(area), a, cv::NORM_INF, full), 0.0);
        const cv::Mat after = fading.render(rest, MouthShape::D)(area);
        QVERIFY(cv::norm(after, a, cv::NORM_L1, full) > 0 && cv::norm(after, d, cv::NORM_L1, full) > 0);
        // Silence fades back to the face's mouth too: partly the drawing, partly the face.
        CharacterRenderer face(pip, {});
        const cv::Mat faceMouth = face.render(rest)(area);
        for (int i = 0; i < 5; ++i)
            fading.render(rest, MouthShape::D);
        const cv::Mat fadingOut = fading.render(rest, MouthShape::X)(area);
        QVERIFY(cv::norm(fadingOut, d, cv::NORM_L1, full) > 0 && cv::norm(fadingOut, faceMouth, cv::NORM_L1, full) > 0);
        CharacterRenderer hard(pip, {});
        hard.render(rest, MouthShape::C);
        QCOMPARE(cv::norm(hard.render(rest, MouthShape::D)(area), d, cv::NORM_INF, full), 0.0);
    }

    // A frame sees a closure shorter than itself (the rule that lets closures be short).
    void framesSeeShortClosures()
    {
        const MouthCueTrack cues{{0, 0.5, MouthShape::C}, {0.5, 0.52, MouthShape::A}, {0.52, 1, MouthShape::D}};
        QCOMPARE(shapeForFrame(cues, 0.25, 1 / 24.0), MouthShape::C);
        QCOMPARE(shapeForFrame(cues, 0.5 + 1 / 48.0, 1 / 24.0), MouthShape::A); // the frame spans the closure
        QCOMPARE(shapeForFrame(cues, 0.7, 1 / 24.0), MouthShape::D);
        QCOMPARE(shapeForFrame(cues, 2.0, 1 / 24.0), MouthShape::X);
        QCOMPARE(shapesOfPhone("AY1").second.value(), MouthShape::B); // stress ignored, diphthong's second shape
        QVERIFY(isSilencePhone("+NSN+"));
    }
};

QTEST_GUILESS_MAIN(TestVoice)
#include "test_voice.moc"
