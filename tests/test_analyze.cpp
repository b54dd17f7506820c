// core/analyze: the region classifier (eqs 2–4), the neutral gate and pseudo-muscles, on generated regions.
#include "core/Error.h"
#include "core/analyze/Curves.h"
#include "core/analyze/FrameAnalyzer.h"
#include "core/analyze/OpeningFusion.h"
#include "core/model/RegionClassifier.h"
#include "core/render/CurvesCsv.h"
#include "core/synth/ToyRegion.h"
#include "core/toy/ToyEvaluation.h"
#include "core/toy/ToyFixtures.h"
#include "core/train/SignatureBasis.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <limits>

using namespace coart;

class TestAnalyze : public QObject {
    Q_OBJECT
private slots:
    void classifiesTrainingAndHeldOutSamples_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("muscles");
        QTest::newRow("ica, 1 muscle") << int(BasisKind::Ica) << 1;
        QTest::newRow("ica, 3 muscles") << int(BasisKind::Ica) << 3;
        QTest::newRow("pca, 3 muscles") << int(BasisKind::Pca) << 3;
        QTest::newRow("ica, 4 muscles") << int(BasisKind::Ica) << 4;
    }
    void classifiesTrainingAndHeldOutSamples()
    {
        QFETCH(int, kind);
        QFETCH(int, muscles);
        ToyEvaluationOptions o;
        o.muscles = muscles;
        o.basis.kind = BasisKind(kind);
        const ToyEvaluationResult r = evaluateToyClassifier(o);
        qInfo("k=%d, training exact %d/%d, held-out muscle %d/%d, state±1 %d/%d, neutral %d/%d, level MAE %.3f",
              r.report.components, r.trainingExact, r.trainingSamples, r.heldOutMuscleRight, r.heldOutActive,
              r.heldOutStateWithin1, r.heldOutActive, r.heldOutNeutralRight, r.heldOutNeutral, r.meanLevelError);
        // Every training sample is its own best signature (σ·Φ(n) = 1 for itself).
        QCOMPARE(r.trainingExact, r.trainingSamples);
        QVERIFY(r.heldOutMuscleRight >= 0.97 * r.heldOutActive);
        QVERIFY(r.heldOutStateWithin1 >= 0.90 * r.heldOutActive);
        // A 3σ gate lets through the odd neutral frame whose noise is unusually large.
        QVERIFY(r.heldOutNeutralRight >= 0.95 * r.heldOutNeutral);
        QVERIFY(r.meanLevelError < 0.1);
    }

    void neutralGate()
    {
        const ToyRegion region({20, 20}, 2, 11);
        std::mt19937_64 rng(1);
        RegionTrainingSet set = trainingSet(region, rng);
        const RegionModel gated = trainRegion(set);
        BasisOptions open;
        open.gateSigmas = -1e9; // threshold far below zero: the gate never closes
        RegionModel ungated = trainRegion(set, open);
        ungated.gate.threshold = -1e300;
        int gatedNeutral = 0, ungatedNeutral = 0;
        for (int i = 0; i < 50; ++i) {
            const Eigen::VectorXd x = region.sample({0, 0}, 0.01, rng);
            const RegionState g = classifyRegion(gated, x);
            gatedNeutral += g.neutral();
            QVERIFY(g.confidence >= 0 && g.confidence <= 1);
            ungatedNeutral += classifyRegion(ungated, x).neutral();
        }
        QVERIFY2(gatedNeutral >= 48, qPrintable(QString::number(gatedNeutral)));
        // Without the gate, a neutral frame's tiny ĉ points somewhere arbitrary and is read as a muscle state.
        QCOMPARE(ungatedNeutral, 0);
        // A clear actuation passes the gate.
        const RegionState s = classifyRegion(gated, region.sample({0, 0.8}, 0.01, rng));
        QCOMPARE(s.entry, 1);
        QVERIFY(s.level > 0.6 && s.level < 1.0);
        QVERIFY(s.confidence > 0.3);
    }

    void pseudoMuscle()
    {
        // A co-articulation gesture (both muscles together, like the paper's "sad") trained as a third entry.
        const ToyRegion region({20, 20}, 2, 17);
        std::mt19937_64 rng(3);
        RegionTrainingSet set = trainingSet(region, rng);
        Eigen::MatrixXd both(region.dimension(), 12);
        for (int t = 0; t < 12; ++t) {
            const double v = (t + 1) / 12.0;
            both.col(t) = region.sample({v, v}, 0.01, rng);
        }
        set.entries.push_back({"sad", {0, 1}, both, {}});
        const RegionModel model = trainRegion(set);
        const RegionState s = classifyRegion(model, region.sample({0.75, 0.75}, 0.01, rng));
        QCOMPARE(model.entries[static_cast<std::size_t>(s.entry)].name, std::string("sad"));
        QVERIFY(std::abs(s.level - 0.75) <= 1.5 / 12);
        std::vector<double> levels(4, 0.9);
        applyRegionState(model, s, levels);
        QCOMPARE(levels[0], s.level);
        QCOMPARE(levels[1], s.level);
        QCOMPARE(levels[2], 0.9); // muscles outside the region are untouched
        // A pure muscle still wins over the pseudo-muscle when only it acts.
        const RegionState p = classifyRegion(model, region.sample({0.0, 0.8}, 0.01, rng));
        QCOMPARE(p.entry, 1);
        applyRegionState(model, p, levels);
        QCOMPARE(levels[0], 0.0);
        QCOMPARE(levels[1], p.level);
        applyRegionState(model, RegionState{}, levels);
        QCOMPARE(levels[1], 0.0);
    }

    void levelRuleReadsTheMagnitude()
    {
        // Muscles whose appearance change grows linearly with the level (base + v P): ĉ points the same way at
        // every level, so the cosine rule (eqs 3–4) picks among near-equal states by noise; the nearest-state
        // rule reads how far ĉ reaches.
        std::mt19937_64 rng(4);
        std::normal_distribution<double> gauss(0, 1);
        const int d = 200, states = 12;
        auto random = [&](double sd) {
            Eigen::VectorXd v(d);
            for (int i = 0; i < d; ++i)
                v[i] = sd * gauss(rng);
            return v;
        };
        const Eigen::VectorXd base = random(1.0), p = random(0.2), q = random(0.2);
        const double noise = 0.02;
        RegionTrainingSet set;
        set.region = "linear";
        set.neutral.resize(d, 20);
        for (int t = 0; t < 20; ++t)
            set.neutral.col(t) = base + random(noise);
        for (const auto& [name, pattern] : {std::pair{"p", p}, std::pair{"q", q}}) {
            RegionTrainingSet::Entry e{name, {name == std::string("p") ? 0 : 1}, Eigen::MatrixXd(d, states), {}};
            for (int t = 0; t < states; ++t)
                e.samples.col(t) = base + (t + 1.0) / states * pattern + random(noise);
            set.entries.push_back(e);
        }
        const RegionModel model = trainRegion(set);
        std::uniform_real_distribution<double> level(0.25, 1.0);
        double nearestError = 0, cosineError = 0;
        const int n = 80;
        for (int i = 0; i < n; ++i) {
            const double v = level(rng);
            const Eigen::VectorXd x = base + v * q + random(noise);
            const RegionState near = classifyRegion(model, x), cos = classifyRegion(model, x, LevelRule::Cosine);
            QCOMPARE(near.entry, 1);
            QCOMPARE(cos.entry, 1); // the rule changes the level, never the muscle
            QCOMPARE(near.score, cos.score);
            nearestError += std::abs(near.level - v) / n;
            cosineError += std::abs(cos.level - v) / n;
        }
        qInfo("held-out level error: nearest state %.3f, cosine %.3f", nearestError, cosineError);
        QVERIFY(nearestError < 0.06); // half a state's step is 0.042
        QVERIFY(nearestError < 0.5 * cosineError);
        // A model without signature norms (stored before they were) reads levels by the cosine rule.
        RegionModel old = model;
        for (auto& e : old.entries)
            e.norms.resize(0);
        const Eigen::VectorXd x = base + 0.6 * q + random(noise);
        QCOMPARE(classifyRegion(old, x).state, classifyRegion(model, x, LevelRule::Cosine).state);
        QCOMPARE(levelRuleFromName(levelRuleName(LevelRule::Cosine)), LevelRule::Cosine);
        QVERIFY_THROWS_EXCEPTION(Error, levelRuleFromName("median"));
    }

    void badSamples()
    {
        const ToyRegion region({16, 16}, 1, 5);
        std::mt19937_64 rng(1);
        const RegionModel model = trainRegion(trainingSet(region, rng, 1));
        QVERIFY_THROWS_EXCEPTION(Error, classifyRegion(model, Eigen::VectorXd::Zero(10)));
        Eigen::VectorXd x = region.sample({0.5}, 0.0, rng);
        x[4] = std::numeric_limits<double>::quiet_NaN();
        QVERIFY_THROWS_EXCEPTION(Error, classifyRegion(model, x));
        RegionModel broken = model;
        broken.M.resize(2, 3);
        QVERIFY_THROWS_EXCEPTION(Error, validateRegionModel(broken));
        broken = model;
        broken.entries[0].phi *= 2;
        QVERIFY_THROWS_EXCEPTION(Error, validateRegionModel(broken));
    }

    void gesturePartnersLowerTheGate()
    {
        // Two toy regions side by side, one muscle each: the two lids of a "blink" gesture. The right region's
        // sample is its own full actuation scaled towards neutral so that its gate statistic is a chosen fraction
        // of its gate τ (the statistic is linear in x − μ). Alone it is neutral; with the left lid active it is
        // read at kPartnerGate τ (FrameAnalyzer.h) — only when the two muscles share a gesture, and only above it.
        const cv::Size half(20, 20), size(40, 20);
        const ToyRegion left(half, 1, 21), right(half, 1, 22);
        std::mt19937_64 rng(7);
        const auto analyzer = [&](std::vector<Gesture> gestures) {
            ActorModel m;
            m.actor = "toy";
            FaceTemplate& t = m.faceTemplate;
            t.canonicalSize = size;
            t.muscles = {{"lid-left", "blink"}, {"lid-right", "blink"}};
            t.gestures = std::move(gestures);
            for (int side = 0; side < 2; ++side) {
                Region r{side ? "eye-right" : "eye-left", {side}, {}, cv::Mat1b(size, uchar(0))};
                r.mask(cv::Rect(side * half.width, 0, half.width, half.height)).setTo(255);
                t.regions.push_back(r);
                std::mt19937_64 trainRng(11 + side);
                RegionTrainingSet set = makeToyTrainingSet(side ? right : left, 30, 12, 0.01, trainRng, 1);
                set.region = r.name;
                set.entries[0].name = t.muscles[static_cast<std::size_t>(side)].name;
                set.entries[0].muscles = {side};
                m.regions.push_back(trainRegion(set));
            }
            return FrameAnalyzer(m);
        };
        const FrameAnalyzer together = analyzer({{"blink", "", {0, 1}}});
        const FrameAnalyzer apart = analyzer({{"wink-left", "", {0}}, {"wink-right", "", {1}}});
        const RegionModel& rightModel = together.model().regions[1];
        const double tau = rightModel.gate.threshold;
        QVERIFY(tau > 0);
        const Eigen::VectorXd closed = right.sample({1.0}, 0.0, rng);
        const double full = classifyRegion(rightModel, closed).energy;
        QVERIFY(full > 2 * tau);
        const auto rightAt = [&](double fraction) -> Eigen::VectorXd {
            return rightModel.neutralMean + fraction * tau / full * (closed - rightModel.neutralMean);
        };
        const auto frame = [&](const Eigen::VectorXd& l, const Eigen::VectorXd& r) {
            cv::Mat1f f(size, 0.0f);
            for (int y = 0; y < half.height; ++y)
                for (int x = 0; x < half.width; ++x) {
                    f(y, x) = static_cast<float>(l[y * half.width + x]);
                    f(y, half.width + x) = static_cast<float>(r[y * half.width + x]);
                }
            return f;
        };
        const Eigen::VectorXd leftClosed = left.sample({1.0}, 0.0, rng), leftOpen = left.sample({0.0}, 0.0, rng);
        const double between = 0.5 * (kPartnerGate + 1.0); // 0.9 τ
        QVERIFY(classifyRegion(rightModel, rightAt(between)).neutral()); // below its own gate

        const FrameAnalysis both = together.analyze(frame(leftClosed, rightAt(between)));
        QVERIFY(!both.regions[0].neutral());
        QVERIFY2(!both.regions[1].neutral(), "the partner of an active lid is read at the lowered gate");
        QVERIFY(both.levels[1] > 0);
        QVERIFY(std::abs(both.regions[1].energy - between * tau) < 1e-3 * tau); // the frame is float
        // No active partner, a partner in another gesture, or a statistic under the lowered gate: neutral.
        QVERIFY(together.analyze(frame(leftOpen, rightAt(between))).regions[1].neutral());
        QVERIFY(apart.analyze(frame(leftClosed, rightAt(between))).regions[1].neutral());
        const FrameAnalysis under = together.analyze(frame(leftClosed, rightAt(0.5 * (kPartnerGate + 0.5))));
        QVERIFY(under.regions[1].neutral());
        QCOMPARE(under.levels[1], 0.0);
    }

    void curvesRoundTrip()
    {
        const FaceTemplate t = defaultTemplate();
        std::vector<CurveFrame> frames;
        for (int f = 0; f < 3; ++f) {
            CurveFrame c;
            c.frame = f;
            c.time = f / 30.0;
            c.analysis.levels.assign(t.muscles.size(), 0.0);
            c.analysis.levels[9] = 0.25 * (f + 1);
            c.analysis.regions.assign(t.regions.size(), RegionState{});
            c.analysis.regions[6].entry = 0;
            c.analysis.regions[6].state = f;
            c.analysis.regions[6].confidence = 0.5;
            c.analysis.found = f != 1;
            frames.push_back(c);
        }
        const std::vector<std::vector<std::string>> entries(t.regions.size(), std::vector<std::string>{"first"});
        QTemporaryDir dir;
        const std::string csv = dir.filePath("c.csv").toStdString();
        writeCurvesFile(csv, t, entries, frames);
        const MuscleCurves table = readCurvesCsv(csv, t);
        QCOMPARE(table.levels.size(), std::size_t(3));
        QCOMPARE(table.levels[2][9], 0.75);
        QVERIFY(std::abs(table.times[1] - 1 / 30.0) < 1e-4);
        const std::string text = curvesToCsv(t, entries, frames);
        QVERIFY(text.find("mouth-left.entry,mouth-left.state,mouth-left.confidence") != std::string::npos);
        QVERIFY(text.find(",first,2,0.50000") != std::string::npos);
        const nlohmann::json j = curvesToJson(t, entries, frames);
        QCOMPARE(j["frames"][1]["found"].get<bool>(), false);
        QCOMPARE(j["frames"][0]["regions"][0]["entry"].get<std::string>(), std::string("neutral"));
        QVERIFY_THROWS_EXCEPTION(Error, writeCurvesFile(dir.filePath("c.txt").toStdString(), t, entries, frames));

    }

private:
    static RegionTrainingSet trainingSet(const ToyRegion& region, std::mt19937_64& rng, int muscles = 2)
    {
        return makeToyTrainingSet(region, 30, 12, 0.01, rng, muscles);
    }

    void theOpeningDrivesTheLipsAndTheAppearanceTheRest()
    {
        // core/analyze/OpeningFusion.h's rules on a toy model of the default template (one entry per muscle).
        ActorModel m = testing::toyActorModel("ann");
        const FaceTemplate& t = m.faceTemplate;
        const int lipsL = t.muscleIndex("lips-apart-left"), lipsR = t.muscleIndex("lips-apart-right"),
                  jaw = t.muscleIndex("jaw-drop"), smile = t.muscleIndex("zygomaticus-major-left");
        const auto left = static_cast<std::size_t>(t.regionIndex("mouth-left")),
                   chin = static_cast<std::size_t>(t.regionIndex("chin"));
        const auto entryOf = [&](std::size_t region, int muscle) {
            const auto& entries = m.regions[region].entries;
            for (std::size_t e = 0; e < entries.size(); ++e)
                if (entries[e].muscles == std::vector<int>{muscle})
                    return static_cast<int>(e);
            return -1;
        };
        const auto at = [](const FrameAnalysis& a, int muscle) { return a.levels[static_cast<std::size_t>(muscle)]; };
        const FrameAnalysis rest = FrameAnalyzer(m).neutral();

        // Without a calibration (markers, older models) nothing changes, whatever the opening.
        FrameAnalysis a = rest;
        followMouthOpening(m, 0.3, a);
        QCOMPARE(a.levels, rest.levels);

        m.mouthCalibration = {0.05, 0.01, {{lipsL, 0.25}, {lipsR, 0.25}, {jaw, 0.45}}, {{smile, 0.15}}};
        const FrameAnalyzer analyzer(m); // accepts it
        // No landmarks on the frame: unchanged. Inside the rest's band (0.05 + 3 · 0.01): closed.
        for (double opening : {std::numeric_limits<double>::quiet_NaN(), 0.075}) {
            a = rest;
            followMouthOpening(m, opening, a);
            QCOMPARE(a.levels, rest.levels);
            QVERIFY(a.regions[left].neutral() && a.regions[chin].neutral());
        }
        // Past it: the opening's share from rest to full, and the neutral regions show the muscle's own entry.
        a = rest;
        followMouthOpening(m, 0.15, a);
        QCOMPARE(at(a, lipsL), 0.5);
        QCOMPARE(at(a, lipsR), 0.5);
        QCOMPARE(at(a, jaw), 0.25);
        QCOMPARE(a.regions[left].entry, entryOf(left, lipsL));
        QCOMPARE(a.regions[left].level, 0.5);
        QCOMPARE(a.regions[chin].entry, entryOf(chin, jaw));
        a = rest;
        followMouthOpening(m, 0.9, a);
        QCOMPARE(at(a, lipsL), 1.0);
        // The appearance's smile stays. At full it stretches the inner lips to 0.15 (its trained gesture): that much
        // is the smile's, and the jaw stays shut in the chin; beyond it the lips open beside the smile (a laugh).
        a = rest;
        a.regions[left] = RegionState{entryOf(left, smile), 2, 1.0, 0.9, 0.8, 5.0};
        a.levels[static_cast<std::size_t>(smile)] = 1.0;
        followMouthOpening(m, 0.15, a);
        QCOMPARE(a.regions[left].entry, entryOf(left, smile));
        QCOMPARE(at(a, smile), 1.0);
        QCOMPARE(at(a, lipsL), 0.0);
        QCOMPARE(at(a, jaw), 0.0);
        QVERIFY(a.regions[chin].neutral());
        followMouthOpening(m, 0.25, a);
        QCOMPARE(at(a, smile), 1.0);
        QCOMPARE(at(a, lipsL), 0.5); // (0.25 − 0.15) / (0.25 − 0.05)
        QCOMPARE(a.regions[left].entry, entryOf(left, smile));
        // A half smile explains half of it.
        a.levels[static_cast<std::size_t>(smile)] = 0.5;
        followMouthOpening(m, 0.2, a);
        QCOMPARE(at(a, lipsL), 0.5); // (0.2 − 0.1) / 0.2
        // The appearance's jaw with the lips measured closed: the region is neutral.
        a = rest;
        a.regions[chin] = RegionState{entryOf(chin, jaw), 4, 0.8, 0.9, 0.8, 5.0};
        a.levels[static_cast<std::size_t>(jaw)] = 0.8;
        followMouthOpening(m, 0.06, a);
        QVERIFY(a.regions[chin].neutral());
        QCOMPARE(at(a, jaw), 0.0);
        // A calibration of a muscle the template does not have is refused with the actor's name.
        m.mouthCalibration.muscles.push_back({99, 0.3});
        bool refused = false;
        try {
            FrameAnalyzer bad(m);
        } catch (const Error& e) {
            refused = std::string(e.what()).find("actor \"ann\"") != std::string::npos &&
                      std::string(e.what()).find("unknown muscle 99") != std::string::npos;
        }
        QVERIFY(refused);
    }
};

QTEST_APPLESS_MAIN(TestAnalyze)
#include "test_analyze.moc"
