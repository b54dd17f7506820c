// core/train + core/analyze at the actor level: bounded gestures, training a whole session, frame analysis,
// co-articulation separation and the evaluation metrics — on the canonical-frame ToyFace.
#include "core/Error.h"
#include "core/analyze/Evaluation.h"
#include "core/analyze/FrameAnalyzer.h"
#include "core/model/RegionMask.h"
#include "core/train/ActorTrainer.h"
#include "core/analyze/TemporalFilter.h"
#include "core/train/BoundedGesture.h"
#include "core/train/GestureCheck.h"
#include "core/train/RoiProposal.h"
#include "core/train/SessionLoader.h"
#include "core/synth/SessionGenerator.h"

#include <opencv2/imgproc.hpp>
#include "tests/support/ToyFace.h"

#include <QTemporaryDir>
#include <QtTest>

#include <set>

using namespace coart;
using coart::test::ToyFace;

namespace {

// Random multi-region performance frames: each region independently neutral or one of its muscles active.
struct Performance {
    std::vector<cv::Mat> frames;
    std::vector<std::vector<double>> truth;
};
Performance performance(const ToyFace& face, int frames, double noise, std::mt19937_64& rng, bool coarticulate = false)
{
    const FaceTemplate& t = face.faceTemplate();
    Performance p;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int f = 0; f < frames; ++f) {
        std::vector<double> levels(t.muscles.size(), 0.0);
        for (const auto& r : t.regions) {
            if (u(rng) < 0.3)
                continue; // neutral region
            const std::size_t pick = static_cast<std::size_t>(u(rng) * r.muscles.size()) % r.muscles.size();
            levels[static_cast<std::size_t>(r.muscles[pick])] = 0.25 + 0.75 * u(rng);
            if (coarticulate && r.muscles.size() > 1) {
                const std::size_t other = (pick + 1) % r.muscles.size();
                levels[static_cast<std::size_t>(r.muscles[other])] = 0.4 + 0.6 * u(rng);
            }
        }
        p.frames.push_back(face.render(levels, noise, rng));
        p.truth.push_back(levels);
    }
    return p;
}

std::vector<std::vector<double>> analyse(const FrameAnalyzer& a, const std::vector<cv::Mat>& frames)
{
    std::vector<std::vector<double>> out;
    for (const auto& f : frames)
        out.push_back(a.analyze(f).levels);
    return out;
}

} // namespace

class TestActor : public QObject {
    Q_OBJECT
private slots:
    void boundedGestureFindsOnsetAndPeak()
    {
        const ToyFace face(defaultTemplate(), 3);
        std::mt19937_64 rng(1);
        const auto& t = face.faceTemplate();
        const TrainingClip neutral = face.clip("neutral", "neutral", {}, 25, 0, 0, 0, 0.01, rng);
        // Smile: 6 neutral frames, 15 rising, a 6-frame hold and a release, so the peak is not the last frame.
        const TrainingClip smile = face.clip("smile", "smile", {9, 10}, 6, 15, 6, 6, 0.01, rng);
        const RegionSampler sampler("mouth-left", regionMask(t.regions[6], t.canonicalSize));
        auto samples = [&](const TrainingClip& c) {
            Eigen::MatrixXd X(sampler.dimension(), static_cast<Eigen::Index>(c.frames.size()));
            for (std::size_t f = 0; f < c.frames.size(); ++f)
                X.col(static_cast<Eigen::Index>(f)) = sampler.sample(c.frames[f]);
            return X;
        };
        const NeutralEnergy n = neutralEnergy(samples(neutral));
        const BoundedGestureResult b = findBoundedGesture(samples(smile), n, "smile");
        qInfo("bounded range [%d, %d], truth [6, 20]", b.range.first, b.range.last);
        QVERIFY(std::abs(b.range.first - 6) <= 2);
        QVERIFY(std::abs(b.range.last - 20) <= 1);
        // A clip with no motion in the region is an error naming it.
        try {
            findBoundedGesture(samples(neutral), n, "clip \"still\"");
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY2(QString(e.what()).contains("clip \"still\": no motion"), e.what());
        }
    }

    void boundedGesturesMatchTheSyntheticTruth()
    {
        // `coart synth session --identity 3 --seed 1 --markers` (pose, light and noise jitter on), aligned by the
        // markers, every range detected (the manifest's true ranges ignored) and compared with the truth.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        SessionOptions so;
        so.identity = 3;
        so.seed = 1;
        so.markers = true;
        const SessionManifest manifest = generateSession(so, dir.path().toStdString());
        SessionLoadOptions lo;
        lo.aligner = "markers";
        lo.useManifestBounded = false;
        const FaceTemplate t = defaultTemplate();
        const std::vector<TrainingClip> clips = loadSession(manifest, t, lo);
        // Registering onto the neutral face (landmarks' default) without keeping that face for the model is refused.
        SessionLoadOptions registered = lo;
        registered.aligner = "landmarks";
        QVERIFY(refineByDefault("landmarks") && !refineByDefault("markers"));
        QVERIFY_THROWS_EXCEPTION(Error, loadSession(manifest, t, registered));
        QVERIFY(!normalisationOf(registered).smoothTransform); // a registered transform is not filtered
        ActorTrainingOptions o;
        o.crossValidationFolds = 0;
        o.proposeRegions = false;
        const ActorModel model = trainActor("synth-3", t, clips, o);
        std::map<std::string, FrameRange> truth;
        for (const auto& c : manifest.clips)
            if (c.bounded)
                truth[c.name] = *c.bounded;
        int worstFirst = 0, worstLast = 0, sumFirst = 0, sumLast = 0, n = 0;
        QString table;
        for (const auto& r : model.report["regions"])
            for (const auto& e : r["entries"]) {
                QVERIFY(e["automatic"].get<bool>());
                const std::string clip = e["clip"].get<std::string>();
                QVERIFY(truth.count(clip));
                const int dFirst = e["range"][0].get<int>() - truth[clip].first;
                const int dLast = e["range"][1].get<int>() - truth[clip].last;
                table += QString(" %1/%2 %3%4 %5%6").arg(QString::fromStdString(clip), r["region"].get<std::string>().c_str())
                             .arg(dFirst >= 0 ? "+" : "").arg(dFirst).arg(dLast >= 0 ? "+" : "").arg(dLast);
                sumFirst += std::abs(dFirst);
                sumLast += std::abs(dLast);
                worstFirst = std::max(worstFirst, std::abs(dFirst));
                worstLast = std::max(worstLast, std::abs(dLast));
                ++n;
            }
        qInfo("detected - true bounded range (onset, peak) per gesture/region:%s", qPrintable(table));
        qInfo("onset error mean %.2f, worst %d frames; peak error mean %.2f, worst %d frames; %d ranges",
              double(sumFirst) / n, worstFirst, double(sumLast) / n, worstLast, n);
        QCOMPARE(n, 19); // every muscle's region: the two-region gestures twice, mouth-open three times
        // Regression bounds just above today's figures (onset mean 2.5, worst 7; peak mean 3.2, worst 7). Frames
        // cannot be exact: the synthetic ease-in-out is within 4 % of rest 3 frames after the true onset and within
        // 3 % of the peak 3 frames before it, and a squint's appearance saturates before its level does.
        QVERIFY(double(sumFirst) / n <= 3.0 && worstFirst <= 8);
        QVERIFY(double(sumLast) / n <= 4.0 && worstLast <= 8);
    }

    // The wizard's check of a recorded gesture (core/train/GestureCheck.h) on the synthetic actor: a correct
    // gesture never warns, on several identities and seeds, markers and landmarks-free; the snarl in particular
    // (issue 27: "moved the mouth-right more than the nose" on a correct snarl). A wrong gesture still warns.
    void gestureChecksPassCorrectGesturesAndCatchWrongOnes_data()
    {
        QTest::addColumn<int>("identity");
        QTest::addColumn<int>("seed");
        QTest::addColumn<bool>("markers");
        QTest::newRow("identity 3, seed 1") << 3 << 1 << true;
        QTest::newRow("identity 1, seed 2") << 1 << 2 << true;
        QTest::newRow("identity 5, seed 3") << 5 << 3 << true;
        QTest::newRow("identity 3, seed 1, landmarks") << 3 << 1 << false;
        QTest::newRow("identity 5, seed 3, landmarks") << 5 << 3 << false;
    }
    void gestureChecksPassCorrectGesturesAndCatchWrongOnes()
    {
        QFETCH(int, identity);
        QFETCH(int, seed);
        QFETCH(bool, markers);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        SessionOptions so;
        so.identity = identity;
        so.seed = std::uint64_t(seed);
        so.markers = markers;
        so.fps = 15; // the wizard test's footage
        const SessionManifest manifest = generateSession(so, dir.path().toStdString());
        SessionLoadOptions lo;
        lo.aligner = markers ? "markers" : "landmarks"; // the wizard's two aligners
        const FaceTemplate t = defaultTemplate();
        cv::Mat reference; // the neutral face the landmarks register onto, as the wizard keeps it
        const std::vector<TrainingClip> clips = loadSession(manifest, t, lo, nullptr, {}, &reference);
        const auto clipOf = [&](const std::string& gesture) -> const TrainingClip& {
            return *std::find_if(clips.begin(), clips.end(), [&](const TrainingClip& c) { return c.gesture == gesture; });
        };
        const TrainingClip& neutral = clipOf("neutral");
        const auto describe = [&](const GestureCheckResult& r) {
            QString s;
            for (std::size_t j = 0; j < r.motion.size(); ++j)
                s += QString(" %1 %2").arg(QString::fromStdString(t.regions[j].name)).arg(r.motion[j], 0, 'f', 1);
            return s;
        };
        int checked = 0;
        for (const TrainingClip& c : clips) {
            if (c.gesture == "neutral" || c.muscles.empty())
                continue;
            const GestureCheckResult r = checkGesture(t, neutral, c, c.gesture);
            qInfo("%s:%s", c.gesture.c_str(), qPrintable(describe(r)));
            QVERIFY2(r.ok(), qPrintable(QString::fromStdString(c.gesture + ": " + r.warning) + describe(r)));
            ++checked;
        }
        QVERIFY(checked >= 9);
        // Wrong gestures: a smile recorded for the snarl, a chin crinkle for the forehead raise (both barely move
        // the expected region), a blink for the smile (which moves the mouth a little, the eyes 14-19 times more).
        for (const auto& [recorded, asked] : std::vector<std::pair<std::string, std::string>>{
                 {"smile", "snarl"}, {"chin-crinkle", "forehead-raise"}, {"eye-blink", "smile"}}) {
            TrainingClip wrong = clipOf(recorded);
            wrong.gesture = asked;
            wrong.muscles = clipOf(asked).muscles;
            const GestureCheckResult r = checkGesture(t, neutral, wrong, asked);
            qInfo("%s recorded as the %s:%s", recorded.c_str(), asked.c_str(), qPrintable(describe(r)));
            QVERIFY2(r.wrongRegions || r.weak, qPrintable(QString::fromStdString(recorded + " as " + asked) + describe(r)));
            QVERIFY(!r.ok());
        }
    }

    void trainAndAnalyseASession_data()
    {
        QTest::addColumn<int>("kind");
        QTest::newRow("ica") << int(BasisKind::Ica);
        QTest::newRow("pca") << int(BasisKind::Pca);
    }
    void trainAndAnalyseASession()
    {
        QFETCH(int, kind);
        const ToyFace face(defaultTemplate(), 5);
        std::mt19937_64 rng(2);
        ActorTrainingOptions o;
        o.basis.kind = BasisKind(kind);
        o.crossValidationFolds = 4;
        int calls = 0;
        const ActorModel model = trainActor("toy", face.faceTemplate(), face.session(0.01, rng), o,
                                            [&](double f, const std::string&) {
                                                ++calls;
                                                return f >= 0 && f <= 1;
                                            });
        QVERIFY(calls >= 9);
        QCOMPARE(model.regions.size(), std::size_t(9));
        QCOMPARE(model.report["regions"].size(), std::size_t(9));
        const double cvAccuracy = model.report["summary"]["cross_validation"]["accuracy"].get<double>();
        qInfo("cross-validated accuracy %.3f, actuation MAE %.3f", cvAccuracy,
              model.report["summary"]["cross_validation"]["actuation_mae"].get<double>());
        // Each fold holds out every 4th frame of every gesture and of the neutral clip, scored as `coart eval` scores
        // a performance (core/train/CrossValidation.h). The held-out performance below is what it predicts.
        QVERIFY(cvAccuracy > 0.88);
        QVERIFY(model.report["summary"]["cross_validation"]["actuation_mae"].get<double>() < 0.2);
        // Every bounded range found lies inside the true rise [4, 17] of its clip.
        for (const auto& r : model.report["regions"])
            for (const auto& e : r["entries"]) {
                QVERIFY(e["range"][0].get<int>() >= 3 && e["range"][1].get<int>() <= 18);
                QVERIFY2(e["range"][1].get<int>() >= 15, e.dump().c_str());
            }

        const FrameAnalyzer analyzer(model);
        const Performance p = performance(face, 60, 0.01, rng);
        const EvaluationMetrics m = evaluateCurves(face.faceTemplate(), analyse(analyzer, p.frames), p.truth);
        qInfo("held-out performance: MAE %.3f, active muscle %.3f, neutral %.3f", m.actuationMae,
              m.activeMuscleAccuracy, m.neutralAccuracy);
        QVERIFY(m.activeMuscleAccuracy >= 0.9);
        QVERIFY(m.neutralAccuracy >= 0.95);
        QVERIFY(m.actuationMae <= 0.08);
        QVERIFY(std::abs(cvAccuracy - m.activeMuscleAccuracy) <= 0.08);
        QVERIFY(model.report["summary"]["cross_validation"]["neutral_accuracy"].get<double>() >= 0.95);
    }

    void separationBeatsTheSingleRuleOnCoarticulation()
    {
        const ToyFace face(defaultTemplate(), 8);
        std::mt19937_64 rng(4);
        ActorTrainingOptions o;
        o.crossValidationFolds = 0;
        const ActorModel model = trainActor("toy", face.faceTemplate(), face.session(0.01, rng), o);
        const Performance p = performance(face, 60, 0.01, rng, true);
        const FrameAnalyzer single(model, SeparationMode::Single), separate(model, SeparationMode::Separate);
        const EvaluationMetrics ms = evaluateCurves(face.faceTemplate(), analyse(single, p.frames), p.truth);
        const EvaluationMetrics mp = evaluateCurves(face.faceTemplate(), analyse(separate, p.frames), p.truth);
        qInfo("co-articulated frames: MAE single %.3f, separate %.3f", ms.actuationMae, mp.actuationMae);
        QVERIFY(mp.actuationMae < 0.8 * ms.actuationMae);
        // On pure actuations separation does not invent a second muscle.
        const Performance pure = performance(face, 40, 0.01, rng, false);
        const EvaluationMetrics pp = evaluateCurves(face.faceTemplate(), analyse(separate, pure.frames), pure.truth);
        const EvaluationMetrics ps = evaluateCurves(face.faceTemplate(), analyse(single, pure.frames), pure.truth);
        qInfo("pure frames: MAE single %.3f, separate %.3f", ps.actuationMae, pp.actuationMae);
        QVERIFY(pp.actuationMae <= ps.actuationMae + 0.02);
    }

    void trainingErrorsNameTheClip()
    {
        const ToyFace face(defaultTemplate(), 5);
        std::mt19937_64 rng(2);
        const std::vector<TrainingClip> good = face.session(0.01, rng);
        auto expectError = [&](std::vector<TrainingClip> clips, const char* fragment) {
            try {
                trainActor("toy", face.faceTemplate(), clips);
                QFAIL(qPrintable(QString("no error for ") + fragment));
            } catch (const Error& e) {
                QVERIFY2(QString(e.what()).contains(fragment), e.what());
            }
        };
        expectError({}, "no clips");
        expectError({good.begin() + 1, good.end()}, "no neutral clip");
        auto clips = good;
        clips[3].frames[2] = cv::Mat1f(10, 10, 0.f);
        expectError(clips, "clip \"eye-blink\", frame 2");
        expectError({good.front()}, "no gesture clip");
        clips = good;
        clips[4].frames.assign(clips[4].frames.size(), clips[0].frames[0]); // smile without motion
        expectError(clips, "clip \"smile\", region \"mouth-left\": no motion");
        clips = good;
        clips[2].found.assign(clips[2].frames.size(), false);
        expectError(clips, "clip \"eye-squint\": the face was not found");
    }

    void aPartialSessionLeavesTheOtherRegionsUntrained()
    {
        const ToyFace face(defaultTemplate(), 5);
        std::mt19937_64 rng(2);
        auto clips = face.session(0.01, rng);
        QCOMPARE(QString::fromStdString(clips[9].gesture), QString("snarl"));
        clips.erase(clips.begin() + 9); // no snarl: no clip actuates the nose region's levator
        ActorTrainingOptions o;
        o.crossValidationFolds = 0;
        const ActorModel model = trainActor("toy", face.faceTemplate(), clips, o);
        const auto& t = face.faceTemplate();
        QCOMPARE(model.regions.size(), t.regions.size());
        for (std::size_t j = 0; j < t.regions.size(); ++j)
            QCOMPARE(model.regions[j].trained(), t.regions[j].name != "nose");
        QCOMPARE(model.report["untrained_regions"], nlohmann::json::array({"nose"}));
        QCOMPARE(model.report["regions"][5]["missing_muscles"], nlohmann::json::array({"levator-labii-superioris"}));
        validateRegionModel(model.regions[5]); // a valid (untrained) region model

        // A snarl with a smile: the nose stays neutral (confidence 0: nothing measured), the smile is found.
        const FrameAnalyzer analyzer(model);
        std::vector<double> levels(t.muscles.size(), 0.0);
        levels[8] = 1.0;
        levels[9] = levels[10] = 0.8;
        const FrameAnalysis a = analyzer.analyze(face.render(levels, 0.01, rng));
        QVERIFY(a.regions[5].neutral());
        QCOMPARE(a.regions[5].confidence, 0.0);
        QCOMPARE(a.levels[8], 0.0);
        QVERIFY2(a.levels[9] > 0.4 && a.levels[10] > 0.4, qPrintable(QString::number(a.levels[9])));
        // A damaged untrained region (entries without a basis) is refused.
        RegionModel broken = model.regions[5];
        broken.entries = model.regions[6].entries;
        QVERIFY_THROWS_EXCEPTION(Error, validateRegionModel(broken));
    }

    void cancellation()
    {
        const ToyFace face(defaultTemplate(), 5);
        std::mt19937_64 rng(2);
        try {
            trainActor("toy", face.faceTemplate(), face.session(0.01, rng), {},
                       [](double f, const std::string&) { return f < 0.3; });
            QFAIL("not cancelled");
        } catch (const Error& e) {
            QCOMPARE(QString(e.what()), QString("training cancelled"));
        }
    }

    void regionProposalFindsTheRegionsOfInfluence()
    {
        const ToyFace face(defaultTemplate(), 6);
        const FaceTemplate& t = face.faceTemplate();
        std::mt19937_64 rng(7);
        const std::vector<TrainingClip> clips = face.session(0.01, rng);
        std::vector<cv::Mat> neutral = clips[0].frames;
        std::vector<GesturePeak> peaks;
        for (std::size_t c = 1; c < clips.size(); ++c)
            peaks.push_back({clips[c].muscles, {clips[c].frames.begin() + 16, clips[c].frames.begin() + 19}});
        const RoiProposal p = proposeRegions(t, neutral, peaks);
        const std::vector<double> relaxed(t.muscles.size(), 0.0);
        const cv::Mat1f rest = face.render(relaxed, 0.0, rng);
        for (int m = 0; m < static_cast<int>(t.muscles.size()); ++m) {
            // The true region of influence: where the noiseless face changes at full actuation.
            std::vector<double> levels = relaxed;
            levels[static_cast<std::size_t>(m)] = 1.0;
            const cv::Mat1b truth = cv::abs(face.render(levels, 0.0, rng) - rest) > 0.05;
            const cv::Mat1b& roi = p.muscleRois[static_cast<std::size_t>(m)];
            QVERIFY(!roi.empty());
            // Recall: the proposal covers the skin that moved. Precision: what it adds lies next to that skin
            // (the difference image is blurred, so the proposal is a little generous by design).
            cv::Mat1b near;
            cv::dilate(truth, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, {9, 9}));
            const double recall = double(cv::countNonZero(roi & truth)) / cv::countNonZero(truth);
            const double precision = double(cv::countNonZero(roi & near)) / cv::countNonZero(roi);
            qInfo("muscle %2d: recall %.2f, precision (4 px) %.2f", m, recall, precision);
            QVERIFY2(recall > 0.8 && precision > 0.8, qPrintable(QString("muscle %1").arg(m)));
        }
        // Proposals lie within their template regions (plus the attribution margin) and the contiguous
        // components cover every muscle.
        for (std::size_t j = 0; j < t.regions.size(); ++j) {
            cv::Mat1b near;
            cv::dilate(regionMask(t.regions[j], t.canonicalSize), near,
                       cv::getStructuringElement(cv::MORPH_ELLIPSE, {17, 17}));
            const cv::Mat1b& proposed = p.regionMasks[j];
            QVERIFY2(cv::countNonZero(proposed & near) >= 0.95 * cv::countNonZero(proposed), t.regions[j].name.c_str());
            QVERIFY(p.overlapWithTemplate[j] > 0.0);
        }
        std::set<int> covered;
        for (const auto& c : p.components)
            covered.insert(c.muscles.begin(), c.muscles.end());
        QCOMPARE(covered.size(), t.muscles.size());

        // Training on the proposed regions works end to end.
        ActorTrainingOptions o;
        o.useProposedRegions = true;
        o.crossValidationFolds = 0;
        const ActorModel model = trainActor("toy", t, clips, o);
        QCOMPARE(cv::countNonZero(model.faceTemplate.regions[6].mask != model.proposedTemplate.regions[6].mask), 0);
        const FrameAnalyzer analyzer(model);
        std::vector<double> smile = relaxed;
        smile[9] = 0.9;
        const FrameAnalysis a = analyzer.analyze(face.render(smile, 0.01, rng));
        QVERIFY(a.levels[9] > 0.7);
        QCOMPARE(a.levels[11], 0.0);
    }

    void temporalFilter()
    {
        const FaceTemplate t = defaultTemplate();
        TemporalFilter filter(t);
        auto frame = [&](int muscle, double level) {
            FrameAnalysis a;
            a.levels.assign(t.muscles.size(), 0.0);
            a.regions.assign(t.regions.size(), RegionState{});
            if (muscle >= 0) {
                a.levels[static_cast<std::size_t>(muscle)] = level;
                a.regions[static_cast<std::size_t>(t.regionOfMuscle(muscle))].entry = 0;
            }
            return a;
        };
        // Mouth (alpha 0.5, 2 frames to switch): a one-frame glitch of another muscle is ignored.
        for (int i = 0; i < 10; ++i)
            filter.update(frame(9, 0.8));
        QVERIFY(std::abs(filter.update(frame(9, 0.8)).levels[9] - 0.8) < 1e-3);
        FrameAnalysis g = filter.update(frame(13, 0.8));
        QCOMPARE(g.levels[13], 0.0);
        QVERIFY(g.levels[9] > 0.79); // held while the switch is pending
        filter.update(frame(9, 0.8));
        // A persistent change switches after two frames and rises smoothly.
        filter.update(frame(13, 0.8));
        FrameAnalysis s = filter.update(frame(13, 0.8));
        QVERIFY(s.levels[13] > 0.3 && s.levels[13] < 0.8);
        QVERIFY(s.levels[9] < 0.5);
        // The old muscle fades out and reaches exactly 0 (an exponential fade alone never would).
        double faded = s.levels[9];
        for (int i = 0; i < 30 && faded > 0; ++i) {
            const double next = filter.update(frame(13, 0.8)).levels[9];
            QVERIFY(next < faded);
            faded = next;
        }
        QCOMPARE(faded, 0.0);
        // Eyes follow at once (a blink must not be smoothed away).
        const FrameAnalysis blink = filter.update(frame(6, 1.0));
        QCOMPARE(blink.levels[6], 1.0);
        // Smoothing reduces jitter of a steady actuation.
        TemporalFilter steady(t);
        std::mt19937_64 rng(3);
        std::normal_distribution<double> n(0.0, 0.05);
        double rawVar = 0, outVar = 0;
        for (int i = 0; i < 200; ++i) {
            const double raw = 0.6 + n(rng);
            const double out = steady.update(frame(0, raw)).levels[0];
            if (i >= 20) {
                rawVar += (raw - 0.6) * (raw - 0.6);
                outVar += (out - 0.6) * (out - 0.6);
            }
        }
        QVERIFY(outVar < 0.6 * rawVar);
        // Lost tracking: hold the last pose for holdFrames frames, then relax towards neutral; recover after.
        TemporalFilterOptions o;
        o.holdFrames = 5;
        TemporalFilter lostFilter(t, o);
        for (int i = 0; i < 5; ++i)
            lostFilter.update(frame(15, 0.7));
        const double held = lostFilter.update(frame(15, 0.7)).levels[15];
        for (int i = 0; i < 5; ++i) {
            const FrameAnalysis l = lostFilter.lost();
            QVERIFY(!l.found);
            QCOMPARE(l.levels[15], held);
        }
        QVERIFY(lostFilter.lost().levels[15] < held);
        QVERIFY(lostFilter.update(frame(15, 0.7)).found);
    }

    void evaluationMetrics()
    {
        FaceTemplate t = defaultTemplate();
        const std::size_t muscles = t.muscles.size();
        std::vector<std::vector<double>> truth(2, std::vector<double>(muscles, 0.0)), pred = truth;
        truth[0][9] = 0.8;  // mouth-left: zygomaticus active
        pred[0][9] = 0.6;   // right muscle, off by 0.2
        truth[1][4] = 0.5;  // eye-left: squint …
        pred[1][6] = 0.5;   // … read as a blink: wrong muscle
        pred[1][15] = 0.3;  // chin falsely active
        const EvaluationMetrics m = evaluateCurves(t, pred, truth);
        QCOMPARE(m.frames, 2);
        QVERIFY(std::abs(m.actuationMae - (0.2 + 0.5 + 0.5 + 0.3) / (2.0 * double(muscles))) < 1e-12);
        QCOMPARE(m.activeMuscleAccuracy, 0.5);            // 1 of 2 active pairs
        QVERIFY(std::abs(m.neutralAccuracy - 15.0 / 16.0) < 1e-12); // 16 neutral pairs (9 regions x 2 frames less
                                                                     // the 2 active), chin at frame 1 wrong
        QVERIFY(std::abs(m.perMuscleMae[9] - 0.1) < 1e-12);
        const auto j = evaluationToJson(t, m);
        QCOMPARE(j["per_region"]["chin"]["neutral_accuracy"].get<double>(), 0.5);
        QVERIFY_THROWS_EXCEPTION(Error, evaluateCurves(t, pred, {truth[0]}));
        QCOMPARE(m.coarticulated.pairs, 0); // one active muscle per region: nothing co-articulated

        // Co-articulation: zygomaticus and buccinator of mouth-left together (frame 0), found both; then only
        // the zygomaticus found (frame 1); a third frame with a single active muscle does not count.
        std::vector<std::vector<double>> coTruth(3, std::vector<double>(muscles, 0.0)), coPred = coTruth;
        coTruth[0][9] = 0.8, coTruth[0][11] = 0.4;
        coPred[0][9] = 0.7, coPred[0][11] = 0.4;
        coTruth[1][9] = 0.6, coTruth[1][11] = 0.3;
        coPred[1][9] = 0.6;
        coTruth[2][9] = 0.9;
        const EvaluationMetrics c = evaluateCurves(t, coPred, coTruth);
        QCOMPARE(c.coarticulated.pairs, 2);
        QCOMPARE(c.coarticulated.bothFound, 1);
        const double regionMuscles = double(t.regions[6].muscles.size());
        QCOMPARE(t.regions[6].name, std::string("mouth-left"));
        QVERIFY(std::abs(c.coarticulated.mae - (0.1 / regionMuscles + 0.3 / regionMuscles) / 2) < 1e-12);
        QCOMPARE(evaluationToJson(t, c)["coarticulated"]["both_found"].get<double>(), 0.5);
    }
};

QTEST_APPLESS_MAIN(TestActor)
#include "test_actor.moc"
