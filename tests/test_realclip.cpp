// A real clip end to end through the command line: ../shared/data/real/single_face.mp4 (640x360, 30 fps, 72
// frames; a man goes from neutral to a smile in the second half) with the landmarks aligner (real dlib on a real
// face). A session of two clips of that one video — neutral from its first frames, "smile" from a later range —
// trains the two mouth regions only (the other seven stay untrained); analysing the whole clip must then show the
// zygomaticus level rising in the second half while the first frames stay neutral.
//
// The clip, looked at frame by frame: neutral up to frame ~16, the smile rises over frames ~17–31 and is held to
// the end. What is held out and what is not: training sees frames 0–kNeutralLast as neutral and, of the smile
// clip's range kSmileFirst–kSmileLast, only the bounded gesture (onset → peak) detected in it automatically
// (measured: onsets at frames 15 and 16, the two mouth regions' own). So frames kNeutralLast+1 .. onset−1 (neutral,
// inside the smile clip but before its gesture) and kSmileLast+1 .. 71 (the held smile) are never trained on; the
// test asserts the onsets that make this true. The first-third vs last-third comparison runs over the whole clip,
// and its last third lies entirely in the held-out smile.
//
// The Pexels clip (../shared/data/real/WolfgangLanger_Pexels.mp4, 640x360, 23.976 fps, 472 frames: an actress with
// her eyes shut and a frown, hands over her face, then a laugh with a quick blink, her eyes closing at the end) is
// trained from ranges marked in it with `coart session`, as a user would: what the eyes do on frames no range
// covers is the test.
#include "core/analyze/BehaviourMetrics.h"
#include "core/model/FrameRange.h"
#include "tests/support/CoartProcess.h"
#include "tests/support/CsvTable.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <map>
#include <optional>

namespace {

constexpr int kFrames = 72;
constexpr int kNeutralLast = 11;
constexpr int kLastNeutral = 16; // the last frame before the smile starts (seen in the video)
constexpr int kFirstOnset = 14, kLastOnset = 18; // where a detected onset may lie: measured 15 and 16
constexpr int kSmileFirst = 12;
constexpr int kSmileLast = 45;

QString sharedDir() { return qEnvironmentVariable("COART_SOURCE_DIR") + "/../shared"; }

QJsonArray range(int first, int last) { return QJsonArray{first, last}; }

// The default template's 16 muscles, in its order (core/model/FaceTemplate.cpp).
QJsonArray templateMuscles()
{
    QJsonArray a;
    for (const char* m : {"frontalis-left", "frontalis-centre", "frontalis-right", "corrugator-supercilii",
                          "orbicularis-oculi-left", "orbicularis-oculi-right", "eyelid-left", "eyelid-right",
                          "levator-labii-superioris", "zygomaticus-major-left", "zygomaticus-major-right",
                          "buccinator-left", "buccinator-right", "depressor-anguli-oris-left",
                          "depressor-anguli-oris-right", "mentalis"})
        a.append(m);
    return a;
}

QJsonObject clip(const QString& name, const QString& gesture, const QJsonArray& muscles, int first, int last)
{
    return {{"name", name}, {"gesture", gesture}, {"muscles", muscles}, {"file", "single_face.mp4"},
            {"frames", kFrames}, {"fps", 30}, {"size", QJsonArray{640, 360}}, {"range", range(first, last)}};
}

QString pexelsClip() { return sharedDir() + "/data/real/WolfgangLanger_Pexels.mp4"; }

/// A session of the Pexels clip marked as a user would (`coart session new/add/check`: neutral 229-240, the smile
/// 240-262, the laugh's open mouth 262-282, the eyes from `eyeRange`), trained with the landmarks aligner into a
/// new project in `dir`; per entry its strongest training frame over the gate and the video frames it was
/// trained on (the bounded gesture detected in its clip).
struct PexelsTraining {
    int code = -1;
    QByteArray err;
    QString project;
    std::map<QString, double> peak;
    std::map<QString, coart::FrameRange> trained;
    QJsonObject report; ///< `coart train --json`'s
};

PexelsTraining trainPexels(const QTemporaryDir& dir, const char* eyeRange)
{
    using coart::test::runCoart;
    PexelsTraining t;
    const QString video = pexelsClip(), s = dir.filePath("session");
    // A failed step leaves code -1 and says which step in err.
    const auto step = [&t](const QStringList& args) {
        const auto r = runCoart(args);
        if (r.code != 0)
            t.err = "coart " + args.join(' ').toUtf8() + " failed: " + r.err;
        return r.code == 0;
    };
    if (!step({"session", "new", "--actor", "wolf", "--out", s}))
        return t;
    const std::pair<const char*, const char*> ranges[] = {
        {"neutral", "229:240"}, {"smile", "240:262"}, {"mouth-open", "262:282"}, {"eye-blink", eyeRange}};
    std::map<QString, int> first;
    for (const auto& [gesture, r] : ranges) {
        if (!step({"session", "add", s, "--gesture", gesture, "--video", video, "--range", r}))
            return t;
        first[gesture] = QString(r).section(':', 0, 0).toInt();
    }
    t.project = dir.filePath("p.coart");
    if (!step({"session", "check", s}) || !step({"new", t.project}))
        return t;
    const auto train = runCoart({"train", t.project, "--actor", "wolf", "--session", s + "/manifest.json",
                                 "--aligner", "landmarks", "--json", "--folds", "0"});
    t.code = train.code;
    t.err = train.err;
    t.report = QJsonDocument::fromJson(train.out).object();
    for (const auto& r : t.report["regions"].toArray())
        for (const auto& e : r.toObject()["entries"].toArray()) {
            const QJsonObject o = e.toObject();
            const QString entry = o["entry"].toString();
            t.peak[entry] = o["peak_over_gate"].toDouble(-1);
            const int base = first.at(o["clip"].toString());
            t.trained[entry] = {base + o["range"].toArray()[0].toInt(), base + o["range"].toArray()[1].toInt()};
            qInfo("%s: strongest training frame %.2f of the neutral gate, trained on %d-%d", qPrintable(entry),
                  t.peak[entry], t.trained[entry].first, t.trained[entry].last);
        }
    return t;
}

} // namespace

class TestRealClip : public QObject {
    Q_OBJECT

    QTemporaryDir closingEyesDir_;
    std::optional<PexelsTraining> closingEyes_;

    /// The Pexels session with the eyes trained from where the actress closes them slowly while smiling, at the end
    /// (415-471), trained once for the slots that analyse it.
    const PexelsTraining& closingEyes()
    {
        if (!closingEyes_)
            closingEyes_ = trainPexels(closingEyesDir_, "415:471");
        return *closingEyes_;
    }

private slots:
    void smileRisesInTheSecondHalf()
    {
        const QString video = sharedDir() + "/data/real/single_face.mp4";
        if (!QFile::exists(video))
            QSKIP(qPrintable("the real clip " + video + " is absent (../shared is not part of a user's clone)"));
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QVERIFY(QFile::copy(video, dir.filePath("single_face.mp4"))); // manifests name files beside them
        const QJsonObject manifest{
            {"format", "coart-session"},
            {"version", 1},
            {"actor", "single-face"},
            {"source", "recorded"},
            {"muscles", templateMuscles()},
            {"clips", QJsonArray{clip("neutral", "neutral", {}, 0, kNeutralLast),
                                 clip("smile", "smile", {"zygomaticus-major-left", "zygomaticus-major-right"},
                                      kSmileFirst, kSmileLast)}}};
        QFile mf(dir.filePath("manifest.json"));
        QVERIFY(mf.open(QIODevice::WriteOnly));
        mf.write(QJsonDocument(manifest).toJson());
        mf.close();

        using coart::test::runCoart;
        const QString project = dir.filePath("p.coart");
        QCOMPARE(runCoart({"new", project}).code, 0);
        const auto train = runCoart({"train", project, "--actor", "man", "--session", mf.fileName(), "--aligner",
                                     "landmarks", "--json", "--folds", "0"});
        QVERIFY2(train.code == 0, train.err.constData());
        const QJsonObject report = QJsonDocument::fromJson(train.out).object();
        // The session covers the two mouth regions; the other seven are reported untrained, not refused.
        QStringList untrained;
        for (const auto& r : report["untrained_regions"].toArray())
            untrained << r.toString();
        QCOMPARE(untrained.size(), 7);
        QVERIFY(!untrained.contains("mouth-left") && !untrained.contains("mouth-right"));
        for (const auto& c : report["clips"].toArray())
            QVERIFY2(c.toObject()["found"].toInt() >= c.toObject()["frames"].toInt() - 1,
                     "dlib lost the face in the real clip");

        const auto analyze = runCoart({"analyze", project, video, "--actor", "man", "--out", dir.filePath("curves.csv")});
        QVERIFY2(analyze.code == 0, analyze.err.constData());
        const coart::test::CsvTable curves = coart::test::readCsvTable(dir.filePath("curves.csv"));
        QCOMPARE(curves.rows.size(), kFrames);
        QVERIFY(curves.column.contains("zygomaticus-major-left") && curves.column.contains("mouth-left.state"));

        auto smile = [&](int frame) {
            return 0.5 * (curves.value(frame, "zygomaticus-major-left") + curves.value(frame, "zygomaticus-major-right"));
        };
        auto meanSmile = [&](int first, int last) {
            double s = 0;
            for (int f = first; f <= last; ++f)
                s += smile(f);
            return s / (last - first + 1);
        };
        const int third = kFrames / 3;
        const double early = meanSmile(0, third - 1), late = meanSmile(kFrames - third, kFrames - 1);
        // The detected gestures (clip frames + kSmileFirst = video frames): the onset bounds the held-out neutral.
        int onset = kFrames;
        QString ranges;
        for (const auto& r : report["regions"].toArray())
            for (const auto& e : r.toObject()["entries"].toArray()) {
                const QJsonArray detected = e.toObject()["range"].toArray();
                const int first = detected[0].toInt() + kSmileFirst, last = detected[1].toInt() + kSmileFirst;
                ranges += QString(" %1 [%2, %3]").arg(r.toObject()["region"].toString()).arg(first).arg(last);
                QVERIFY2(first >= kFirstOnset && first <= kLastOnset, qPrintable("onset" + ranges));
                QVERIFY2(last > first + 5 && last <= kSmileLast, qPrintable("peak" + ranges));
                onset = std::min(onset, first);
            }
        QVERIFY(onset < kFrames); // the mouth regions were trained
        const double heldOutNeutral = meanSmile(kNeutralLast + 1, onset - 1);
        const double heldOutSmile = meanSmile(kSmileLast + 1, kFrames - 1);
        // Mouth regions neutral on the neutral frames: state -1 in curves.csv.
        int neutralMouth = 0;
        for (int f = 0; f <= kLastNeutral; ++f)
            neutralMouth += curves.value(f, "mouth-left.state") < 0 && curves.value(f, "mouth-right.state") < 0;
        // Untrained regions stay neutral on every frame, smile or not.
        int untrainedActive = 0;
        for (int f = 0; f < kFrames; ++f)
            for (const char* m : {"frontalis-left", "orbicularis-oculi-left", "eyelid-right", "mentalis"})
                untrainedActive += curves.value(f, m) != 0.0;
        QString trace;
        for (int f = 0; f < kFrames; f += 4)
            trace += QString(" %1:%2").arg(f).arg(smile(f), 0, 'f', 2);
        qInfo("real clip: detected smile (video frames):%s", qPrintable(ranges));
        qInfo("real clip: mean zygomaticus level, frames 0-%d %.3f, frames %d-%d %.3f; held-out neutral %d-%d %.3f, "
              "held-out smile %d-%d %.3f; mouth neutral on %d/%d neutral frames", third - 1, early, kFrames - third,
              kFrames - 1, late, kNeutralLast + 1, onset - 1, heldOutNeutral, kSmileLast + 1, kFrames - 1,
              heldOutSmile, neutralMouth, kLastNeutral + 1);
        qInfo("smile level by frame:%s", qPrintable(trace));
        // Measured: 0.090 → 0.858; held-out smile 0.869, held-out neutral 0.000, mouth neutral on 17/17 frames.
        QVERIFY2(late > early + 0.6, "the smile level does not rise clearly in the second half");
        QVERIFY(heldOutSmile > 0.75);
        QVERIFY(heldOutNeutral < 0.05);
        QVERIFY(neutralMouth >= kLastNeutral); // all 17 measured; one may flicker
        QCOMPARE(untrainedActive, 0);
    }

    void aBlinkTheGateHoldsIsReported()
    {
        // The Pexels clip (a performance, not a training session: eyes shut, hands over the face, laughter), trained
        // as a user would from ranges of it marked with `coart session`: neutral 229-240 (the hand just gone, the
        // eyes looking up), the smile 240-262, the laugh's open mouth 262-282, a blink inside the laugh 282-293
        // (frames seen in `coart align --out` pictures: both lids nearly shut on frame 288 alone). Measured: the
        // blink's strongest frame reaches 0.97 of the eye regions' neutral gate, so analysis never reports an
        // eyelid, not even on the blink it was trained on; the smile clears its gate. Training must say so, and what
        // it says must be what analysis then does.
        const QString video = pexelsClip();
        if (!QFile::exists(video))
            QSKIP(qPrintable("the real clip " + video + " is absent (../shared is not part of a user's clone)"));
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const PexelsTraining t = trainPexels(dir, "282:293");
        QVERIFY2(t.code == 0, t.err.constData());
        QVERIFY(t.peak.count("eyelid-left") && t.peak.count("eyelid-right") && t.peak.count("jaw-drop") &&
                t.peak.count("zygomaticus-major-left"));
        // The blink's bounded gesture ends on its one most-closed frame, 288 (measured 282-288 on both eyes): a
        // one-frame peak survives the detector's 3-frame median (core/train/BoundedGesture).
        QCOMPARE(t.trained.at("eyelid-left").last, 288);
        QCOMPARE(t.trained.at("eyelid-right").last, 288);
        // Measured: eyelids 0.97 / 0.96, and the jaw (from the laugh) 0.50; smiles 1.12 / 1.15, lips apart 1.15 / 1.38.
        for (const auto& [muscle, clip] : {std::pair{"eyelid-left", "eye-blink"}, {"eyelid-right", "eye-blink"},
                                           {"jaw-drop", "mouth-open"}}) {
            QVERIFY2(t.peak.at(muscle) > 0 && t.peak.at(muscle) <= 1.0, muscle);
            QVERIFY2(t.err.contains(QByteArray(muscle) + " from clip \"" + clip + "\" stays below the region's neutral gate"),
                     t.err.constData());
        }
        QVERIFY(t.peak.at("zygomaticus-major-left") > 1.0 && t.peak.at("zygomaticus-major-right") > 1.0);
        QVERIFY2(!t.err.contains("zygomaticus") && !t.err.contains("lips-apart"), t.err.constData());

        // Analysis agrees: raw (unsmoothed) levels on the frames each entry was trained on.
        using coart::test::runCoart;
        const auto analyze = runCoart({"analyze", t.project, video, "--actor", "wolf", "--raw", "--out", dir.filePath("c.csv")});
        QVERIFY2(analyze.code == 0, analyze.err.constData());
        const coart::test::CsvTable curves = coart::test::readCsvTable(dir.filePath("c.csv"));
        const auto maxOver = [&](const QString& muscle, const coart::FrameRange& r) {
            double m = 0;
            for (int f = r.first; f <= r.last; ++f)
                m = std::max(m, curves.value(f, muscle));
            return m;
        };
        QCOMPARE(maxOver("eyelid-left", t.trained.at("eyelid-left")), 0.0);
        QCOMPARE(maxOver("eyelid-right", t.trained.at("eyelid-right")), 0.0);
        // The jaw's appearance stays under its gate too, but the landmarks' mouth opening drives it (issue 28), and
        // training says so: on its own training frames the jaw opens.
        QVERIFY2(t.err.contains("jaw-drop from clip \"mouth-open\" stays below the region's neutral gate (its "
                                "strongest frame reaches"), t.err.constData());
        QVERIFY2(t.err.contains("its appearance will never report it, the landmarks' mouth opening will"),
                 t.err.constData());
        QVERIFY(maxOver("jaw-drop", t.trained.at("jaw-drop")) > 0.5);
        QVERIFY(maxOver("zygomaticus-major-left", t.trained.at("zygomaticus-major-left")) > 0.5);
        QVERIFY(maxOver("zygomaticus-major-right", t.trained.at("zygomaticus-major-right")) > 0.5);
    }

    void eyesShutReachBothEyesOfTheCharacter()
    {
        // The same clip, the eyes trained instead from where the actress closes them slowly while smiling, at the
        // end (415-471): the closure is full, so it clears the gate. Then the frames no range covers are the test:
        // 0-60 her eyes are shut with a frown (another expression, another head pose), 141-228 they are open and
        // looking around with a hand over the mouth, 288 is the quick blink of the laugh (both lids nearly shut).
        const QString video = pexelsClip();
        if (!QFile::exists(video))
            QSKIP(qPrintable("the real clip " + video + " is absent (../shared is not part of a user's clone)"));
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const PexelsTraining& t = closingEyes();
        QVERIFY2(t.code == 0, t.err.constData());
        // Measured: 2.02 / 1.88, detected 418-449 and 417-449; no warning names an eyelid.
        QVERIFY(t.peak.at("eyelid-left") > 1.5 && t.peak.at("eyelid-right") > 1.5);
        QVERIFY2(!t.err.contains("eyelid"), t.err.constData());
        for (const char* eye : {"eyelid-left", "eyelid-right"})
            QVERIFY(t.trained.at(eye).first > 240); // nothing below is trained on but the neutral and mouth ranges

        // Smoothed levels, as the character is driven.
        using coart::test::runCoart;
        const auto analyze = runCoart({"analyze", t.project, video, "--actor", "wolf", "--out", dir.filePath("c.csv")});
        QVERIFY2(analyze.code == 0, analyze.err.constData());
        const coart::test::CsvTable curves = coart::test::readCsvTable(dir.filePath("c.csv"));
        QCOMPARE(curves.rows.size(), 472);
        struct Count { int both = 0, either = 0, frames = 0; double left = 0, right = 0; };
        const auto count = [&](int first, int last) {
            Count c;
            for (int f = first; f <= last; ++f) {
                const double l = curves.value(f, "eyelid-left"), r = curves.value(f, "eyelid-right");
                c.both += l > 0 && r > 0;
                c.either += l > 0 || r > 0;
                c.left += l / (last - first + 1);
                c.right += r / (last - first + 1);
                ++c.frames;
            }
            return c;
        };
        const Count shut = count(0, 60), open = count(141, 228);
        qInfo("eyes shut 0-60: both eyelids on %d/%d frames, one or both on %d, mean levels %.2f / %.2f", shut.both,
              shut.frames, shut.either, shut.left, shut.right);
        qInfo("eyes open 141-228: both eyelids on %d/%d frames, one or both on %d, mean levels %.2f / %.2f", open.both,
              open.frames, open.either, open.left, open.right);
        qInfo("the laugh's blink, 286-290 (left/right):%s", qPrintable([&] {
                  QString s;
                  for (int f = 286; f <= 290; ++f)
                      s += QString(" %1:%2/%3").arg(f).arg(curves.value(f, "eyelid-left"), 0, 'f', 2)
                               .arg(curves.value(f, "eyelid-right"), 0, 'f', 2);
                  return s;
              }()));
        // Measured: shut — both on 59/61, one or both on 59, means 0.58 / 0.90; open — both on 1/88, one or both on
        // 4 (fingers at an eye's corner on 144-145, a half-shut eye on 153 and 202), means 0.00 / 0.04; the blink
        // 0.31 / 0.82 on frame 288. Without the gesture partners' gate (FrameAnalyzer.h) both eyes were on only
        // 54 of the shut frames and the blink was one eye's (0.00 / 0.82).
        QVERIFY(shut.both >= 0.9 * shut.frames);
        QVERIFY(shut.left > 0.45 && shut.right > 0.45);
        QVERIFY2(curves.value(288, "eyelid-left") > 0 && curves.value(288, "eyelid-right") > 0,
                 "the laugh's blink reaches one eye of the character only");
        QVERIFY(open.both <= 0.05 * open.frames);
        QVERIFY(open.either <= 0.1 * open.frames);
    }

    void lipsFollowTheLips()
    {
        // Issue 28, "lips follow the lips". Trained with the landmarks aligner, the model calibrates the actress's
        // inner-lip opening (at rest: the neutral range; open: the widest frame of the laugh's mouth-open gesture)
        // and analysis reads lips-apart and jaw-drop from it (core/analyze/OpeningFusion.h); the appearance alone
        // followed the opening with r 0.11 and never read the jaw. The test is the frames no range covers (0-228,
        // the crying with hands over the face; 283-414, the laugh going on): there the levels must follow the
        // opening the landmarks measure. This is partly circular — the levels are read from that opening — so what
        // it checks is the calibration and the fusion: the levels are the opening, gated at rest (0 within 3 noise
        // spreads of it) and clipped at the trained full opening (the crying opens the mouth wider than the laugh
        // it was trained from), whatever the region's appearance classifier says. Measured r 0.93 on the held-out
        // frames; the threshold is the goal figure, 0.7, which leaves room for that clipping on another
        // clip and fails when the levels do not come from the opening (0.11 before).
        const QString video = pexelsClip();
        if (!QFile::exists(video))
            QSKIP(qPrintable("the real clip " + video + " is absent (../shared is not part of a user's clone)"));
        const PexelsTraining& t = closingEyes();
        QVERIFY2(t.code == 0, t.err.constData());
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QJsonObject opening = t.report["mouth_opening"].toObject();
        QStringList calibrated;
        for (const auto& m : opening["muscles"].toArray()) {
            calibrated << m.toObject()["muscle"].toString();
            QCOMPARE(m.toObject()["clip"].toString(), QString("mouth-open"));
            QVERIFY(m.toObject()["full"].toDouble() > opening["rest"].toDouble() + 3 * opening["noise"].toDouble());
        }
        qInfo("mouth opening calibrated: %s", QJsonDocument(opening).toJson(QJsonDocument::Compact).constData());
        QCOMPARE(calibrated, (QStringList{"lips-apart-left", "lips-apart-right", "jaw-drop"}));

        using coart::test::runCoart;
        const auto analyze = runCoart({"analyze", t.project, video, "--actor", "wolf", "--out", dir.filePath("c.csv"),
                                       "--opening", dir.filePath("o.csv")});
        QVERIFY2(analyze.code == 0, analyze.err.constData());
        const coart::test::CsvTable o = coart::test::readCsvTable(dir.filePath("o.csv"));
        const coart::test::CsvTable curves = coart::test::readCsvTable(dir.filePath("c.csv"));
        QCOMPARE(o.rows.size(), 472);
        QCOMPARE(curves.rows.size(), 472);
        struct Agreement {
            std::vector<double> opening, lips, jaw, smile;
        };
        Agreement all, heldOut;
        int jawFires = 0;
        for (int f = 0; f < 472; ++f) {
            if (o.rows[f][o.column["opening"]].isEmpty())
                continue; // no landmarks on this frame
            const bool covered = (f >= 229 && f <= 282) || f >= 415;
            for (Agreement* a : {&all, covered ? nullptr : &heldOut}) {
                if (!a)
                    continue;
                a->opening.push_back(o.value(f, "opening"));
                a->lips.push_back((o.value(f, "lips-apart-left") + o.value(f, "lips-apart-right")) / 2);
                a->jaw.push_back(o.value(f, "jaw-drop"));
                a->smile.push_back(std::max(curves.value(f, "zygomaticus-major-left"),
                                            curves.value(f, "zygomaticus-major-right")));
            }
            jawFires += !covered && o.value(f, "jaw-drop") > 0;
        }
        using coart::pearsonR;
        qInfo("lips against the opening: all %zu frames lips-apart r %.2f, jaw-drop r %.2f; held out %zu frames "
              "lips-apart r %.2f, jaw-drop r %.2f, jaw-drop above 0 on %d", all.opening.size(),
              pearsonR(all.lips, all.opening), pearsonR(all.jaw, all.opening), heldOut.opening.size(),
              pearsonR(heldOut.lips, heldOut.opening), pearsonR(heldOut.jaw, heldOut.opening), jawFires);
        QVERIFY(heldOut.opening.size() >= 350);
        QVERIFY(pearsonR(all.lips, all.opening) >= 0.7);
        QVERIFY(pearsonR(heldOut.lips, heldOut.opening) >= 0.7);
        QVERIFY(pearsonR(heldOut.jaw, heldOut.opening) >= 0.7);
        QVERIFY(jawFires > 0);
        // At rest the lips are closed: on the neutral range (229-240), right after the crying's wide-open mouth
        // closes (frame 227, opening 0.28 → 0.10), every frame reads lips-apart 0 — the opening stays inside the
        // rest's noise band, and the measured muscles carry no smoothing lag (measured 12 of 12).
        int closedAtRest = 0;
        for (int f = 229; f <= 240; ++f)
            closedAtRest += o.value(f, "lips-apart-left") == 0 && o.value(f, "lips-apart-right") == 0;
        QVERIFY2(closedAtRest >= 11, qPrintable(QString::number(closedAtRest)));
    }
};

QTEST_GUILESS_MAIN(TestRealClip)
#include "test_realclip.moc"
