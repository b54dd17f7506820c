// Training from natural footage (issue 28), on the natural synthetic session (`coart synth session --natural`):
// the actor blinks, glances, breathes and talks in the clips of other gestures, as a real actor does, and a
// clip of one gesture must not take away what another clip taught. One session (markers, so the aligner is the
// truth's), trained with and without a mouth clip that carries a blink, analysed on an unseen talking
// performance of the same identity; and the same session recorded without markers, trained with the landmarks
// aligner (whose calibrated mouth opening drives the lips, core/analyze/OpeningFusion.h), analysed on the same
// performance without markers. The behaviours are asserted, never timings.
#include "core/analyze/BehaviourMetrics.h"
#include "core/analyze/StreamAnalyzer.h"
#include "core/model/FaceTemplate.h"
#include "core/model/MouthCalibration.h"
#include "core/synth/FaceRenderer.h"
#include "core/synth/PerformanceGenerator.h"
#include "core/synth/SessionGenerator.h"
#include "core/train/ActorTrainer.h"
#include "core/train/SessionLoader.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>

using namespace coart;

namespace {

constexpr int kIdentity = 6;

// The eye-left region's entry for the eyelid, or null.
const nlohmann::json* eyelidEntry(const ActorModel& m, const char* region)
{
    for (const auto& r : m.report["regions"])
        if (r["region"] == region)
            for (const auto& e : r["entries"])
                if (e["entry"].get<std::string>().rfind("eyelid", 0) == 0)
                    return &e;
    return nullptr;
}

// The mean predicted lips-apart over the frames whose true lips are closed (< 0.05), half open (< 0.25) and open.
struct LipsByTruth {
    double mean[3] = {0, 0, 0};
    int frames[3] = {0, 0, 0};
};

LipsByTruth lipsByTruth(const std::vector<std::vector<double>>& levels, const std::vector<std::vector<double>>& truth)
{
    LipsByTruth b;
    for (std::size_t f = 0; f < truth.size(); ++f) {
        const double open = (truth[f][16] + truth[f][17]) / 2;
        const int bin = open < 0.05 ? 0 : open < 0.25 ? 1 : 2;
        b.mean[bin] += (levels[f][16] + levels[f][17]) / 2;
        ++b.frames[bin];
    }
    for (int i = 0; i < 3; ++i)
        b.mean[i] /= std::max(1, b.frames[i]);
    return b;
}

double gateOf(const ActorModel& m, const char* region)
{
    const FaceTemplate& t = m.faceTemplate;
    return m.regions[static_cast<std::size_t>(t.regionIndex(region))].gate.threshold;
}

} // namespace

class TestNatural : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    std::vector<TrainingClip> clips_;
    SessionManifest manifest_;
    std::vector<SynthFrame> performance_;
    std::vector<cv::Mat> rendered_;
    std::vector<std::vector<double>> truth_;
    ActorModel all_, without_;
    std::string blinkingClip_;
    BehaviourMetrics allBehaviour_, withoutBehaviour_;
    // Markerless: the session and the performance without the head frame's markers, the landmarks aligner.
    QTemporaryDir markerlessDir_;
    std::vector<cv::Mat> markerlessRendered_;
    std::vector<std::vector<double>> markerlessTruth_, markerlessLevels_;
    ActorModel markerless_;
    BehaviourMetrics markerlessBehaviour_;

    static std::vector<std::vector<double>> analyse(const ActorModel& model, const std::vector<cv::Mat>& frames)
    {
        StreamAnalyzer a(model);
        std::vector<std::vector<double>> out;
        for (std::size_t f = 0; f < frames.size(); ++f)
            out.push_back(a.push(frames[f], double(f) / 30).analysis.levels);
        return out;
    }
    std::vector<std::vector<double>> analyse(const ActorModel& model) const { return analyse(model, rendered_); }

    static void render(const PerformanceOptions& po, std::vector<cv::Mat>& frames, std::vector<std::vector<double>>& truth)
    {
        const FaceRenderer renderer(makeIdentity(po.identity), po.size);
        for (const SynthFrame& f : planPerformance(po)) {
            frames.push_back(renderer.render(f));
            truth.emplace_back(f.levels.begin(), f.levels.end());
        }
    }

    static void logBehaviour(const char* what, const BehaviourMetrics& b)
    {
        qInfo("%s: %d blinks, both eyes on %d, any on %d, level at closure %.2f; talking %d frames, smile mean %.3f "
              "max %.2f, lips seen open on %d of %d; lips-apart r %.2f, jaw r %.2f",
              what, b.blinks.blinks, b.blinks.bothEyes, b.blinks.anyEye, b.blinks.levelAtClosure, b.talking.frames,
              b.talking.smileMean, b.talking.smileMax, b.talking.openSeen, b.talking.open, b.lipsApartR, b.jawDropR);
    }

    ActorModel train(const std::vector<TrainingClip>& clips) const
    {
        ActorTrainingOptions o;
        o.crossValidationFolds = 0;
        o.proposeRegions = false;
        o.normalisation = normalisationOf(loadOptions());
        return trainActor("natural", defaultTemplate(), clips, o);
    }

    static SessionLoadOptions loadOptions()
    {
        SessionLoadOptions lo;
        lo.aligner = "markers";
        return lo;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        SessionOptions so;
        so.identity = kIdentity;
        so.seed = 4;
        so.markers = true;
        so.natural = true;
        manifest_ = generateSession(so, dir_.path().toStdString());
        clips_ = loadSession(manifest_, defaultTemplate(), loadOptions());
        // A mouth clip whose truth holds a full blink (the "mouth-open clip whose frames contain a blink").
        for (const SessionClip& c : manifest_.clips) {
            const bool mouth = c.gesture == "smile" || c.gesture == "mouth-open" || c.gesture == "frown-mouth" ||
                               c.gesture == "cheek-pinch";
            const bool blinks = std::any_of(c.levels.begin(), c.levels.end(), [](const std::vector<double>& l) {
                return l[6] > 0.9 && l[7] > 0.9;
            });
            if (mouth && blinks && blinkingClip_.empty())
                blinkingClip_ = c.name;
        }
        QVERIFY2(!blinkingClip_.empty(), "the natural session has no mouth clip with a blink in it");
        qInfo("the mouth clip with a blink: %s", blinkingClip_.c_str());

        PerformanceOptions po;
        po.identity = kIdentity;
        po.seed = 12;
        po.seconds = 24;
        po.markers = true;
        po.talk = true;
        render(po, rendered_, truth_);

        all_ = train(clips_);
        std::vector<TrainingClip> fewer;
        for (const TrainingClip& c : clips_)
            if (c.name != blinkingClip_)
                fewer.push_back(c);
        without_ = train(fewer);
        allBehaviour_ = evaluateBehaviour(all_.faceTemplate, analyse(all_), truth_);
        withoutBehaviour_ = evaluateBehaviour(without_.faceTemplate, analyse(without_), truth_);
        logBehaviour(("without " + blinkingClip_).c_str(), withoutBehaviour_);
        logBehaviour("all clips", allBehaviour_);

        QVERIFY(markerlessDir_.isValid());
        so.markers = false;
        SessionLoadOptions lo;
        lo.aligner = "landmarks";
        cv::Mat reference;
        const std::vector<TrainingClip> markerlessClips = loadSession(
            generateSession(so, markerlessDir_.path().toStdString()), defaultTemplate(), lo, nullptr, {}, &reference);
        ActorTrainingOptions o;
        o.crossValidationFolds = 0;
        o.proposeRegions = false;
        o.normalisation = normalisationOf(lo);
        o.normalisation.reference = reference;
        markerless_ = trainActor("natural", defaultTemplate(), markerlessClips, o);
        po.markers = false;
        render(po, markerlessRendered_, markerlessTruth_);
        markerlessLevels_ = analyse(markerless_, markerlessRendered_);
        markerlessBehaviour_ = evaluateBehaviour(markerless_.faceTemplate, markerlessLevels_, markerlessTruth_);
        logBehaviour("markerless", markerlessBehaviour_);
        qInfo("markerless mouth opening: %s", markerless_.report["mouth_opening"].dump().c_str());
    }

    void aBlinkInAMouthClipDoesNotSilenceTheEyes()
    {
        // Issue 28: a mouth clip whose frames hold a blink took the blink away from the eyes (their gate rose over
        // it). With it, every blink of the performance still reaches both eyes, as without it.
        QVERIFY(allBehaviour_.blinks.full >= 3);
        for (const auto* b : {&withoutBehaviour_, &allBehaviour_}) {
            QVERIFY2(b->blinks.bothEyes >= b->blinks.blinks * 9 / 10, b == &allBehaviour_ ? "all clips" : "without");
            QVERIFY(b->blinks.levelAtClosure >= 0.5);
        }
        // The eye regions' gates do not move with a clip that does not train them …
        for (const char* region : {"eye-left", "eye-right"}) {
            QVERIFY2(gateOf(all_, region) <= 1.1 * gateOf(without_, region), region);
            const nlohmann::json* lid = eyelidEntry(all_, region);
            QVERIFY(lid);
            QVERIFY((*lid)["peak_over_gate"].get<double>() > 1.5);
        }
        // … and the report says where the eyes moved on their own, what they were read as (the blink) and what
        // training did with it.
        for (const char* region : {"eye-left", "eye-right"}) {
            int blinks = 0;
            for (const auto& i : all_.report.value("incidental_motion", nlohmann::json::array()))
                if (i["clip"] == blinkingClip_ && i["region"] == region && i["count"].get<int>() > 0) {
                    QVERIFY(i["action"].get<std::string>().rfind("left out", 0) == 0);
                    for (const auto& [entry, n] : i["read_as"].items())
                        blinks += entry.rfind("eyelid", 0) == 0 ? n.get<int>() : 0;
                }
            QVERIFY2(blinks >= 2, region);
        }
    }

    void talkingIsNotASmile()
    {
        // The performer talks (jaw and lips, syllable by syllable) without smiling: the character talks — its lips
        // part on most frames the performer's are open — and does not smile.
        QVERIFY(allBehaviour_.talking.frames >= 100);
        QVERIFY(allBehaviour_.talking.open >= 30);
        QVERIFY2(allBehaviour_.talking.openSeen >= allBehaviour_.talking.open * 6 / 10,
                 qPrintable(QString("%1 of %2").arg(allBehaviour_.talking.openSeen).arg(allBehaviour_.talking.open)));
        QVERIFY2(allBehaviour_.talking.smileMean <= 0.03, qPrintable(QString::number(allBehaviour_.talking.smileMean)));
        QVERIFY(allBehaviour_.talking.smileFrames <= allBehaviour_.talking.frames / 20);
    }

    void lipsApartRisesWithTheTruth()
    {
        // The lips' level follows the opening of the performer's mouth: it grows from closed to half open to
        // open lips (the truth's lips-apart in thirds), and goes with it frame by frame.
        const LipsByTruth b = lipsByTruth(analyse(all_), truth_);
        QVERIFY(b.frames[0] > 30 && b.frames[1] > 30 && b.frames[2] > 30);
        qInfo("lips-apart read %.3f / %.3f / %.3f on closed / half-open / open lips", b.mean[0], b.mean[1], b.mean[2]);
        QVERIFY(b.mean[0] < b.mean[1] && b.mean[1] < b.mean[2]);
        QVERIFY2(allBehaviour_.lipsApartR >= 0.5, qPrintable(QString::number(allBehaviour_.lipsApartR)));
        // The markers give no landmarks: no calibrated opening, the paper's appearance-only levels.
        QVERIFY(!all_.mouthCalibration.calibrated());
    }

    void markerlessWordsStayOutOfTheMouthsRest()
    {
        // The words a natural clip of another gesture carries (a brow raise, a blink) are the lips' own motion. The
        // mouth regions' first model, whose gate the markerless registration had already raised, read them as "not
        // the region's own motion" and they went back into the regions' rest, raising the gate and the whitening
        // over every mouth muscle. Markerless, the landmarks measure the lips apart on them: they stay out.
        int words = 0;
        for (const auto& i : markerless_.report.value("incidental_motion", nlohmann::json::array()))
            if (i["region"] == "mouth-left" || i["region"] == "mouth-right" || i["region"] == "chin")
                if (i.contains("read_as") && i["read_as"].contains("the lips apart (landmarks)")) {
                    QVERIFY(i["action"].get<std::string>().rfind("left out", 0) == 0);
                    words += i["read_as"]["the lips apart (landmarks)"].get<int>();
                }
        qInfo("markerless: %d frames of words left out of the mouth regions' rest", words);
        QVERIFY(words >= 30);
        // What that buys: the frown's and the pinch's strongest training frames reach further past their gate.
        // Measured (identity 6): the frown 0.90 / 0.89 and the pinch 0.76 / 0.76 of the mouth regions' gates with the
        // words kept, 1.25 / 1.27 and 1.14 / 1.19 without them.
        int entries = 0;
        for (const char* region : {"mouth-left", "mouth-right"})
            for (const auto& r : markerless_.report["regions"])
                if (r["region"] == region)
                    for (const auto& e : r["entries"]) {
                        const std::string entry = e["entry"].get<std::string>();
                        if (entry.rfind("depressor", 0) != 0 && entry.rfind("buccinator", 0) != 0)
                            continue;
                        const double peak = e["peak_over_gate"].get<double>();
                        qInfo("markerless %s: %s reaches %.2f of its gate", region, entry.c_str(), peak);
                        QVERIFY2(peak > 1.0, qPrintable(QString::fromStdString(entry)));
                        ++entries;
                    }
        QCOMPARE(entries, 4);
    }

    void markerlessLipsFollowTheLips()
    {
        // Markerless, the appearance alone read nothing in the mouth and the chin of a natural session (every
        // lips-apart, jaw-drop and speech entry under its gate, docs/natural-footage.md). The landmarks' inner-lip
        // opening, calibrated on the neutral clip and the mouth-open gesture, drives the lips and the jaw: they
        // rise with the truth, the character talks while the performer talks, and it does not smile.
        const MouthCalibration& c = markerless_.mouthCalibration;
        QVERIFY(c.calibrated());
        const FaceTemplate& t = markerless_.faceTemplate;
        for (const char* m : {"lips-apart-left", "lips-apart-right", "jaw-drop"})
            QVERIFY2(c.find(t.muscleIndex(m)), m);
        const LipsByTruth b = lipsByTruth(markerlessLevels_, markerlessTruth_);
        qInfo("markerless lips-apart read %.3f / %.3f / %.3f on closed / half-open / open lips", b.mean[0], b.mean[1],
              b.mean[2]);
        // Measured: 0.000 / 0.016 / 0.283; lips-apart r 0.78, jaw-drop r 0.79 (the appearance alone: never read);
        // open lips read open on 42 of 106 frames, smile while talking 0.000.
        QVERIFY(b.frames[0] > 30 && b.frames[1] > 30 && b.frames[2] > 30);
        QVERIFY(b.mean[0] < 0.05);
        QVERIFY(b.mean[0] < b.mean[1] && b.mean[1] < b.mean[2]);
        QVERIFY(b.mean[2] > 0.2);
        // 0.7: the goal figure for the lips against their opening.
        const BehaviourMetrics& m = markerlessBehaviour_;
        QVERIFY2(m.lipsApartR >= 0.7 && m.jawDropR >= 0.7,
                 qPrintable(QString("lips r %1, jaw r %2").arg(m.lipsApartR).arg(m.jawDropR)));
        // The lips just parted (true level 0.2-0.3) lie inside the rest's noise band of this actor's neutral clip,
        // which breathes and moves (noise 0.009 of an opening from rest 0.039 to full 0.153: the band is the first
        // quarter of the range), so they read closed; what opens wider reads open.
        QVERIFY2(m.talking.openSeen >= m.talking.open / 3,
                 qPrintable(QString("%1 of %2").arg(m.talking.openSeen).arg(m.talking.open)));
        QVERIFY2(m.talking.smileMean <= 0.03, qPrintable(QString::number(m.talking.smileMean)));
    }
};

QTEST_GUILESS_MAIN(TestNatural)
#include "test_natural.moc"
