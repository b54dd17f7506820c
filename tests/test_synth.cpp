// core/synth (the synthetic actor), core/model SessionManifest and TruthCsv, core/io VideoWriter.
#include "tests/support/CoartProcess.h"
#include "core/Error.h"
#include "core/io/VideoWriter.h"
#include "core/model/CanonicalFace.h"
#include "core/model/FaceTemplate.h"
#include "core/model/RegionMask.h"
#include "core/model/SessionManifest.h"
#include "core/model/TruthCsv.h"
#include "core/synth/ContactSheet.h"
#include "core/synth/FaceRenderer.h"
#include "core/synth/NaturalMotion.h"
#include "core/synth/PerformanceGenerator.h"
#include "core/synth/PoseTransform.h"
#include "core/synth/SessionGenerator.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

using namespace coart;

namespace {

cv::Mat1f grey(const cv::Mat& bgr)
{
    cv::Mat g;
    if (bgr.channels() == 3)
        cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
    else
        g = bgr;
    cv::Mat1f f;
    g.convertTo(f, CV_32F);
    return f;
}

// Sum of squares of `d`, inside `mask` when given.
double energy(const cv::Mat1f& d, const cv::Mat1b& mask = {})
{
    const cv::Mat1f sq = d.mul(d);
    return mask.empty() ? cv::sum(sq)[0] : cv::sum(sq.clone().setTo(0, mask == 0))[0];
}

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

using Run = coart::test::CliRun;
using coart::test::runCoart;

// A session small and short enough to write quickly (180x120 at 15 fps).
SessionOptions smallSession(int identity, std::uint64_t seed)
{
    SessionOptions o;
    o.identity = identity;
    o.seed = seed;
    o.size = {180, 120};
    o.fps = 15;
    return o;
}

int countFrames(const std::string& file)
{
    cv::VideoCapture cap(file, cv::CAP_FFMPEG);
    if (!cap.isOpened())
        return -1;
    int n = 0;
    cv::Mat frame;
    while (cap.read(frame))
        ++n;
    return n;
}

} // namespace

class TestSynth : public QObject {
    Q_OBJECT
private slots:
    void sameIdentityAndSeedGiveIdenticalFrames()
    {
        const FaceRenderer a(makeIdentity(5)), b(makeIdentity(5));
        SynthFrame f;
        f.levels[9] = 0.7;
        f.levels[3] = 0.4;
        f.levels[6] = 0.9;
        f.pose = {3.5, -2, 4, 0.97, 6, -3};
        f.light = {1.05, 0.1, -0.05};
        f.noise = 3;
        f.markers = true;
        f.noiseSeed = 1234;
        const cv::Mat x = a.render(f), y = b.render(f);
        QCOMPARE(x.type(), CV_8UC3);
        QCOMPARE(x.size(), cv::Size(360, 240));
        QCOMPARE(cv::norm(x, y, cv::NORM_INF), 0.0);
        f.noiseSeed = 1235; // only the noise differs
        QVERIFY(cv::norm(x, a.render(f), cv::NORM_INF) > 0);
        // The planned session and performance are deterministic too.
        SessionOptions so;
        so.seed = 77;
        const auto p1 = planSession(so), p2 = planSession(so);
        QCOMPARE(p1.size(), p2.size());
        for (std::size_t c = 0; c < p1.size(); ++c) {
            QCOMPARE(p1[c].frames.size(), p2[c].frames.size());
            QVERIFY(p1[c].frames.back().levels == p2[c].frames.back().levels);
            QVERIFY(p1[c].frames.back().pose == p2[c].frames.back().pose);
        }
        PerformanceOptions po;
        po.seconds = 3;
        po.seed = 9;
        const auto q1 = planPerformance(po), q2 = planPerformance(po);
        QVERIFY(q1[45].levels == q2[45].levels);
        po.seed = 10;
        QVERIFY(planPerformance(po)[45].pose != q1[45].pose);
    }

    void greyFramesAreOneChannel()
    {
        const FaceRenderer r(makeIdentity(1), {200, 150}, false);
        const cv::Mat g = r.render({});
        QCOMPARE(g.type(), CV_8UC1);
        QCOMPARE(g.size(), cv::Size(200, 150));
    }

    // Every muscle changes pixels (almost) only inside its region's default mask, and visibly there.
    void eachMuscleActsOnlyInItsRegion_data()
    {
        QTest::addColumn<int>("identity");
        QTest::newRow("identity 0") << 0;
        QTest::newRow("identity 7") << 7;
    }
    void eachMuscleActsOnlyInItsRegion()
    {
        QFETCH(int, identity);
        const FaceTemplate t = defaultTemplate();
        const FaceRenderer r(makeIdentity(identity));
        const cv::Mat1f neutral = grey(r.render({}));
        const cv::Matx23d a = r.transform({});
        for (int m = 0; m < kSynthMuscles; ++m) {
            const Region& region = t.regions[static_cast<std::size_t>(t.regionOfMuscle(m))];
            cv::Mat1b mask;
            cv::warpAffine(regionMask(region, t.canonicalSize), mask, cv::Mat(a), r.size(), cv::INTER_NEAREST);
            SynthFrame f;
            f.levels[static_cast<std::size_t>(m)] = 1.0;
            const cv::Mat1f d = grey(r.render(f)) - neutral;
            const double inside = energy(d, mask), total = energy(d);
            const double share = inside / total;
            // Visible: the mean absolute change inside the mask, and the number of clearly changed pixels.
            const double meanInside = cv::sum(cv::Mat1f(cv::abs(d)).setTo(0, mask == 0))[0] / cv::countNonZero(mask);
            const int changed = cv::countNonZero((cv::abs(d) > 12) & (mask > 0));
            const QByteArray what = QByteArray(t.muscles[static_cast<std::size_t>(m)].name.c_str()) + " share " +
                                    QByteArray::number(share) + " mean " + QByteArray::number(meanInside) + " changed " +
                                    QByteArray::number(changed);
            QVERIFY2(share >= 0.95, what.constData());
            QVERIFY2(changed >= 40, what.constData());
            QVERIFY2(meanInside >= 1.0, what.constData());
        }
    }

    // Not a cross-fade: the change at half contraction is not half the change at full contraction, and two
    // muscles of one region together are not the sum of each alone.
    void effectsAreNonlinear()
    {
        const FaceRenderer r(makeIdentity(3));
        const cv::Mat1f neutral = grey(r.render({}));
        auto change = [&](std::initializer_list<std::pair<int, double>> levels) {
            SynthFrame f;
            for (auto [m, v] : levels)
                f.levels[static_cast<std::size_t>(m)] = v;
            return cv::Mat1f(grey(r.render(f)) - neutral);
        };
        for (int m = 0; m < kSynthMuscles; ++m) {
            const cv::Mat1f half = change({{m, 0.5}}), full = change({{m, 1.0}});
            const double rel = cv::norm(half - 0.5 * full) / cv::norm(0.5 * full);
            QVERIFY2(rel > 0.2, QByteArray::number(m).constData());
        }
        const std::pair<int, int> shared[] = {{9, 11}, {1, 3}, {4, 6}, {9, 13}};
        for (auto [x, y] : shared) {
            const cv::Mat1f both = change({{x, 1.0}, {y, 1.0}}), sum = change({{x, 1.0}}) + change({{y, 1.0}});
            QVERIFY2(cv::norm(both - sum) / cv::norm(sum) > 0.15, (QByteArray::number(x) + "+" + QByteArray::number(y)).constData());
        }
        // Left and right are independent: the left smile leaves the image's right half as it was.
        const cv::Mat1f left = change({{9, 1.0}});
        QCOMPARE(cv::norm(left.colRange(180, 360), cv::NORM_INF), 0.0);
        QVERIFY(cv::norm(left.colRange(0, 180), cv::NORM_INF) > 30);
    }

    void identitiesDiffer()
    {
        const cv::Mat1f a = grey(FaceRenderer(makeIdentity(0)).render({})), b = grey(FaceRenderer(makeIdentity(1)).render({}));
        const cv::Rect face(100, 20, 160, 200);
        const double mad = cv::sum(cv::abs(a(face) - b(face)))[0] / face.area();
        QVERIFY2(mad > 8, QByteArray::number(mad).constData());
        // ... yet all of them keep their features near the canonical anchors (a few % of the frame).
        for (int id = 0; id < 30; ++id) {
            const FaceGeometry g = faceGeometry(makeIdentity(id));
            const cv::Point2d eye = canonical::toPixels(canonical::kEyeLeft, g.frame);
            const cv::Point2d mouth = canonical::toPixels(canonical::kMouthCentre, g.frame);
            QVERIFY(cv::norm(g.eye[0].centre - eye) < 0.03 * g.frame.height);
            QVERIFY(cv::norm(g.mouthCentre - mouth) < 0.03 * g.frame.height);
            QVERIFY(std::abs(g.brow[0].at(0.5).y - canonical::kBrowY * g.frame.height) < 0.04 * g.frame.height);
        }
    }

    void markersAreWhereThePoseSays_data()
    {
        QTest::addColumn<double>("dx");
        QTest::addColumn<double>("roll");
        QTest::addColumn<double>("yaw");
        QTest::newRow("rest") << 0.0 << 0.0 << 0.0;
        QTest::newRow("moved") << 9.3 << 6.5 << 9.0;
        QTest::newRow("other way") << -11.7 << -4.0 << -7.0;
    }
    void markersAreWhereThePoseSays()
    {
        QFETCH(double, dx);
        QFETCH(double, roll);
        QFETCH(double, yaw);
        const FaceRenderer r(makeIdentity(2));
        SynthFrame f;
        f.pose = {dx, -3.2, roll, 0.95, yaw, 4};
        const cv::Mat1f plain = grey(r.render(f));
        f.markers = true;
        const cv::Mat1f marked = grey(r.render(f));
        // The LEDs are the bright blobs the markers add: exactly four.
        const cv::Mat1b bright = (marked - plain) > 40;
        cv::Mat labels, stats, centroids;
        QCOMPARE(cv::connectedComponentsWithStats(bright, labels, stats, centroids) - 1, 4);
        cv::Point2d expected[4];
        markerPositions(f.pose, r.size(), expected);
        for (int i = 0; i < 4; ++i) {
            // Nearest blob, brightness-weighted centroid of the marked frame within it.
            double best = 1e9;
            for (int c = 1; c <= 4; ++c)
                best = std::min(best, cv::norm(cv::Point2d(centroids.at<double>(c, 0), centroids.at<double>(c, 1)) - expected[i]));
            QVERIFY2(best < 0.35, QByteArray::number(best).constData());
            // The transform itself maps the canonical marker to that point.
            const cv::Point2d p = applyAffine(r.transform(f.pose), canonical::toPixels(canonical::kMarkers[i], {160, 200}));
            QVERIFY(cv::norm(p - expected[i]) < 1e-9);
        }
    }

    void poseTransformPlacesTheFace()
    {
        const cv::Matx23d a = canonicalToImage({}, {360, 240});
        // Centred, and the canonical height covers kSynthFaceHeightShare of the image.
        const cv::Point2d top = applyAffine(a, {80, 0}), bottom = applyAffine(a, {80, 200});
        QCOMPARE(top.x, 180.0);
        QVERIFY(std::abs((bottom.y - top.y) - kSynthFaceHeightShare * 240) < 1e-9);
        const cv::Matx23d b = canonicalToImage({0, 0, 90, 1, 0, 0}, {360, 240});
        const cv::Point2d right = applyAffine(b, {160, 100}); // +x turns to +y (clockwise on screen)
        QVERIFY(std::abs(right.x - 180) < 1e-9 && right.y > 120);
    }

    void badArgumentsGiveClearErrors()
    {
        QVERIFY(errorOf([] { FaceRenderer(makeIdentity(0), {0, 240}); }).contains("0x240"));
        const FaceRenderer r(makeIdentity(0), {120, 80});
        SynthFrame f;
        f.levels[10] = 1.5;
        const QString level = errorOf([&] { r.render(f); });
        QVERIFY2(level.contains("zygomaticus-major-right") && level.contains("outside [0,1]"), qPrintable(level));
        f.levels[10] = -0.1;
        QVERIFY(!errorOf([&] { r.render(f); }).isEmpty());
        f.levels[10] = 0;
        f.pose.scale = 0;
        QVERIFY(errorOf([&] { r.render(f); }).contains("scale"));
        const QString video = errorOf([] { VideoWriter("/nonexistent-dir/x.mkv", {64, 64}, 30); });
        QVERIFY2(video.contains("/nonexistent-dir/x.mkv"), qPrintable(video));
        QVERIFY(errorOf([] { VideoWriter("/tmp/x.gif", {64, 64}, 30); }).contains("extension"));
        SessionOptions so;
        so.size = {0, 240};
        QVERIFY(errorOf([&] { planSession(so); }).contains("--size"));
        PerformanceOptions po;
        po.seconds = 0;
        QVERIFY(errorOf([&] { planPerformance(po); }).contains("--seconds"));

        // The command line reports each in one line and exits 1.
        QTemporaryDir dir;
        const Run zero = runCoart({"synth", "session", "--identity", "1", "--seed", "2", "--out", dir.filePath("s"), "--size", "0x240"});
        QCOMPARE(zero.code, 1);
        QVERIFY2(zero.err.startsWith("coart synth session: --size"), zero.err.constData());
        QCOMPARE(zero.err.count('\n'), 1);
        const Run shape = runCoart({"synth", "performance", "--identity", "1", "--seed", "2", "--out", dir.filePath("p"), "--size", "big"});
        QCOMPARE(shape.code, 1);
        QVERIFY(shape.err.contains("WIDTHxHEIGHT"));
        const Run sheet = runCoart({"synth", "sheet", "--identity", "1", "--out", "/nonexistent-dir/sheet.png"});
        QCOMPARE(sheet.code, 1);
        QVERIFY2(sheet.err.contains("/nonexistent-dir/sheet.png"), sheet.err.constData());
        const Run unwritable = runCoart({"synth", "session", "--identity", "1", "--seed", "2", "--out", "/proc/coart-cannot-write"});
        QCOMPARE(unwritable.code, 1);
        QVERIFY(unwritable.err.contains("/proc/coart-cannot-write"));
    }

    void sessionWritesVideosAndAManifestThatRoundTrips()
    {
        QTemporaryDir dir;
        SessionOptions o = smallSession(4, 21);
        o.markers = true;
        o.coarticulation = true;
        const SessionManifest written = generateSession(o, dir.path().toStdString());
        const SessionManifest m = loadSessionManifest(dir.filePath("manifest.json").toStdString());
        QCOMPARE(m.clips.size(), std::size_t(1 + 10 + 4)); // neutral, the template's gestures, co-articulation
        QCOMPARE(m.muscles.size(), std::size_t(19));
        QCOMPARE(m.identity, 4);
        QVERIFY(m.markers);
        QCOMPARE(m.clips[0].gesture, std::string("neutral"));
        const int sad = m.clipIndex("sad");
        QVERIFY(sad > 0);
        QCOMPARE(m.clips[static_cast<std::size_t>(sad)].muscles, (std::vector<std::string>{"frontalis-centre", "corrugator-supercilii"}));
        const FaceRenderer renderer(makeIdentity(4), o.size);
        const auto plan = planSession(o);
        for (std::size_t c = 0; c < m.clips.size(); ++c) {
            const SessionClip& clip = m.clips[c];
            QCOMPARE(clip.name, written.clips[c].name);
            QCOMPARE(clip.frames, static_cast<int>(plan[c].frames.size()));
            QCOMPARE(countFrames(m.clipPath(clip).string()), clip.frames);
            QCOMPARE(clip.levels.size(), static_cast<std::size_t>(clip.frames));
            QCOMPARE(clip.levels, written.clips[c].levels);
            QVERIFY(clip.pose == written.clips[c].pose);
            if (clip.gesture == "neutral") {
                QVERIFY(!clip.bounded);
                continue;
            }
            // The bounded range: nothing before its first frame, the maximum first reached at its last.
            QVERIFY(clip.bounded.has_value());
            const int first = clip.bounded->first, last = clip.bounded->last;
            auto actuation = [&](int f) {
                double a = 0;
                for (const auto& name : clip.muscles)
                    a += clip.levels[static_cast<std::size_t>(f)][static_cast<std::size_t>(std::find(m.muscles.begin(), m.muscles.end(), name) - m.muscles.begin())];
                return a;
            };
            QVERIFY(first > 0 && actuation(first - 1) == 0 && actuation(first) > 0);
            for (int f = 0; f < clip.frames; ++f)
                QVERIFY(actuation(f) <= actuation(last) + 1e-12);
            for (int f = 0; f < last; ++f)
                QVERIFY(actuation(f) < actuation(last));
        }
        // FFV1 is lossless: the first frame of the smile clip reads back exactly as rendered.
        const int smile = m.clipIndex("smile");
        cv::VideoCapture cap(m.clipPath(m.clips[static_cast<std::size_t>(smile)]).string(), cv::CAP_FFMPEG);
        cv::Mat back;
        QVERIFY(cap.read(back));
        QCOMPARE(cv::norm(back, renderer.render(plan[static_cast<std::size_t>(smile)].frames[0]), cv::NORM_INF), 0.0);
        // Writing the manifest again gives the same text.
        QCOMPARE(writeSessionManifest(m), writeSessionManifest(written));
    }

    void manifestReaderNamesTheProblem()
    {
        SessionManifest m;
        m.actor = "a";
        m.muscles = {"m0", "m1"};
        SessionClip c;
        c.name = "smile";
        c.gesture = "smile";
        c.muscles = {"m1"};
        c.file = "smile.mkv";
        c.frames = 2;
        c.size = {10, 10};
        c.bounded = FrameRange{0, 1};
        c.levels = {{0, 0}, {0, 1}};
        m.clips.push_back(c);
        const std::string good = writeSessionManifest(m);
        QCOMPARE(readSessionManifest(good, "s.json").clips[0].levels, c.levels);
        auto bad = [&](auto edit) {
            nlohmann::json j = nlohmann::json::parse(good);
            edit(j);
            return errorOf([&] { readSessionManifest(j.dump(), "s.json"); });
        };
        QString e = bad([](nlohmann::json& j) { j["format"] = "other"; });
        QVERIFY2(e.startsWith("s.json: not a CoArt session manifest"), qPrintable(e));
        e = bad([](nlohmann::json& j) { j["clips"][0]["truth"]["levels"][1][1] = 1.5; });
        QVERIFY2(e.contains("clip \"smile\"") && e.contains("outside [0,1]"), qPrintable(e));
        e = bad([](nlohmann::json& j) { j["clips"][0]["frames"] = 3; });
        QVERIFY2(e.contains("levels for 2 frames"), qPrintable(e));
        e = bad([](nlohmann::json& j) { j["clips"][0]["bounded"] = {1, 5}; });
        QVERIFY2(e.contains("bounded range"), qPrintable(e));
        e = bad([](nlohmann::json& j) { j["clips"][0]["muscles"] = {"nope"}; });
        QVERIFY2(e.contains("unknown muscle \"nope\""), qPrintable(e));
        e = bad([](nlohmann::json& j) { j["clips"][0]["file"] = "../x.mkv"; });
        QVERIFY2(e.contains("inside the session folder"), qPrintable(e));
        e = bad([](nlohmann::json& j) { j["clips"][0].erase("fps"); });
        QVERIFY2(e.contains("missing \"fps\""), qPrintable(e));
        e = bad([](nlohmann::json& j) { j["version"] = 9; });
        QVERIFY2(e.contains("version"), qPrintable(e));
        QVERIFY(errorOf([] { readSessionManifest("{", "s.json"); }).contains("not valid JSON"));
        QVERIFY(errorOf([] { loadSessionManifest("/nonexistent/manifest.json"); }).contains("/nonexistent/manifest.json"));
    }

    void performanceTruthRoundTrips()
    {
        QTemporaryDir dir;
        PerformanceOptions o;
        o.identity = 2;
        o.seed = 5;
        o.seconds = 2;
        o.size = {120, 96};
        const TruthTable truth = generatePerformance(o, dir.path().toStdString());
        QCOMPARE(truth.rows.size(), std::size_t(60));
        QCOMPARE(countFrames(dir.filePath("performance.mkv").toStdString()), 60);
        const TruthTable back = loadTruthCsv(dir.filePath("truth.csv").toStdString());
        QCOMPARE(back.muscles, truth.muscles);
        QCOMPARE(back.rows.size(), truth.rows.size());
        for (std::size_t f = 0; f < truth.rows.size(); ++f) {
            QCOMPARE(back.rows[f].frame, static_cast<int>(f));
            for (std::size_t m = 0; m < 16; ++m)
                QVERIFY(std::abs(back.rows[f].levels[m] - truth.rows[f].levels[m]) < 1e-5);
            QVERIFY(std::abs(back.rows[f].pose.roll - truth.rows[f].pose.roll) < 1e-4);
        }
        // A longer performance is lively: several regions at once, and blinks.
        o.seconds = 20;
        const auto frames = planPerformance(o);
        int multi = 0, blinks = 0;
        for (const auto& f : frames) {
            int active = 0;
            for (int m : {0, 3, 4, 8, 9, 10, 13, 15})
                active += f.levels[static_cast<std::size_t>(m)] > 0.1;
            multi += active >= 2;
            blinks += f.levels[6] > 0.9;
        }
        QVERIFY(multi > 60);
        QVERIFY(blinks >= 2);
    }

    void performerBlinksLikeAPerson()
    {
        // A minute of performance: every blink closes both lids together in 100–150 ms (3–5 frames at 30 fps, the
        // lid's first movement to its most-closed frame), a fifth of them only half way; winks are rare.
        PerformanceOptions o;
        o.identity = 2;
        o.seed = 9;
        o.seconds = 60;
        const auto frames = planPerformance(o);
        int blinks = 0, both = 0, half = 0;
        double closingSum = 0;
        for (std::size_t f = 1; f < frames.size(); ++f) {
            const auto lid = [&](std::size_t i, int m) { return frames[i].levels[static_cast<std::size_t>(m)]; };
            if (!(std::max(lid(f, 6), lid(f, 7)) > 0 && std::max(lid(f - 1, 6), lid(f - 1, 7)) == 0))
                continue; // not the first frame of a lid movement
            std::size_t peak = f, end = f;
            while (end < frames.size() && std::max(lid(end, 6), lid(end, 7)) > 0) {
                if (std::max(lid(end, 6), lid(end, 7)) > std::max(lid(peak, 6), lid(peak, 7)))
                    peak = end;
                ++end;
            }
            ++blinks;
            const bool together = std::abs(lid(peak, 6) - lid(peak, 7)) < 1e-9;
            both += together;
            const double depth = std::max(lid(peak, 6), lid(peak, 7));
            half += depth < 0.75;
            // From the last open frame to the most-closed one: the 100–150 ms closure (plus up to a frame shut)
            // quantised to whole frames, so 2–6 frames.
            const double closing = static_cast<double>(peak - f + 1) / o.fps;
            closingSum += closing;
            QVERIFY2(closing >= 0.06 && closing <= 0.21, qPrintable(QString("blink at frame %1 closes in %2 s")
                                                                       .arg(f).arg(closing)));
            QVERIFY(depth < 0.75 || depth > 0.8); // a full blink's most-closed frame is within a frame of shut
        }
        qInfo("60 s performance: %d blinks, %d on both lids, %d half blinks, closing in %.3f s on average", blinks,
              both, half, closingSum / std::max(1, blinks));
        QVERIFY(closingSum / std::max(1, blinks) >= 0.1 && closingSum / std::max(1, blinks) <= 0.18);
        QVERIFY(blinks >= 10 && blinks <= 30);
        QVERIFY(both >= blinks * 8 / 10);
        QVERIFY(half >= 1 && half <= blinks / 2);
    }

    void naturalSessionCarriesIncidentalMotionWithTruth()
    {
        // `coart synth session --natural` (issue 28): the same gestures as the clean session of that seed, with the
        // actor blinking, glancing, breathing and talking around them, and the truth saying so.
        SessionOptions clean;
        clean.identity = 3;
        clean.seed = 5;
        SessionOptions natural = clean;
        natural.natural = true;
        const auto c = planSession(clean), n = planSession(natural);
        QCOMPARE(n.size(), c.size() + 1); // and the speech clip
        QCOMPARE(n.back().gesture.name, std::string("speech"));
        QCOMPARE(n.back().gesture.muscles, (std::vector<int>{16, 17, 18}));
        const FaceTemplate t = defaultTemplate();
        auto inRegions = [&](const std::vector<int>& muscles, std::initializer_list<const char*> names) {
            for (const char* name : names)
                for (int m : t.regions[static_cast<std::size_t>(t.regionIndex(name))].muscles)
                    if (std::find(muscles.begin(), muscles.end(), m) != muscles.end())
                        return true;
            return false;
        };
        int blinks = 0, half = 0, talkingClips = 0, frames = 0, glancing = 0;
        for (std::size_t k = 0; k + 1 < n.size(); ++k) {
            const PlannedClip& a = c[k];
            const PlannedClip& b = n[k];
            QCOMPARE(b.gesture.name, a.gesture.name);
            frames += static_cast<int>(b.frames.size());
            // The gesture itself is the clean one, later by the time between gestures.
            const int shift = b.bounded.first - a.bounded.first;
            QVERIFY(a.gesture.muscles.empty() || shift > 0);
            QCOMPARE(b.bounded.last - b.bounded.first, a.bounded.last - a.bounded.first);
            for (int f = a.bounded.first; f <= a.bounded.last && !a.gesture.muscles.empty(); ++f)
                for (int m : a.gesture.muscles)
                    QCOMPARE(b.frames[static_cast<std::size_t>(f + shift)].levels[static_cast<std::size_t>(m)],
                             a.frames[static_cast<std::size_t>(f)].levels[static_cast<std::size_t>(m)]);
            const bool eyes = inRegions(a.gesture.muscles, {"eye-left", "eye-right"});
            const bool mouth = inRegions(a.gesture.muscles, {"mouth-left", "mouth-right", "chin"});
            bool talks = false;
            for (std::size_t f = 0; f < b.frames.size(); ++f) {
                const SynthFrame& s = b.frames[f];
                const bool closing = s.levels[6] > 0 && (f == 0 || b.frames[f - 1].levels[6] == 0);
                if (closing && !eyes) {
                    ++blinks;
                    double depth = 0;
                    for (std::size_t g = f; g < b.frames.size() && b.frames[g].levels[6] > 0; ++g)
                        depth = std::max(depth, b.frames[g].levels[6]);
                    half += depth < 0.75;
                }
                if (eyes) // no blink or glance while the eyes train: the lids are the gesture's alone
                    QVERIFY(s.gaze == cv::Point2d(0, 0));
                glancing += s.gaze != cv::Point2d(0, 0);
                const bool jawGesture = std::find(a.gesture.muscles.begin(), a.gesture.muscles.end(), 18) != a.gesture.muscles.end();
                talks = talks || (!jawGesture && (s.levels[16] > 0 || s.levels[18] > 0));
                // Breathing: the pose is the clean session's drift plus a breath (under a pixel, under 0.5 %).
                if (f < a.frames.size() && a.gesture.muscles.empty()) {
                    QVERIFY(std::abs(s.pose.dy - a.frames[f].pose.dy) < 1.0);
                    QVERIFY(std::abs(s.pose.scale / a.frames[f].pose.scale - 1) < 0.005);
                }
            }
            QVERIFY2(!(talks && (mouth || a.gesture.muscles.empty())), a.gesture.name.c_str());
            talkingClips += talks;
            if (a.gesture.muscles.empty()) {
                QCOMPARE(b.frames.size(), std::size_t(90)); // a 3 s neutral clip
                QVERIFY(std::any_of(b.frames.begin(), b.frames.end(), [](const SynthFrame& s) { return s.levels[6] > 0.9; }));
            }
        }
        // Human rates: 15–20 blinks a minute at rest (here 10–30), some of them half; glances; a few words in some
        // of the five clips that leave the mouth and the chin alone.
        const double minutes = frames / clean.fps / 60;
        qInfo("natural session: %d blinks (%d half) in %.2f min, %d talking clips, %d frames glancing", blinks, half,
              minutes, talkingClips, glancing);
        QVERIFY(blinks / minutes >= 10 && blinks / minutes <= 30);
        // Over ten minutes the rate holds and about one blink in five is a half blink.
        const NaturalMotion tenMinutes(77, 600, 30, NaturalOptions{});
        std::size_t halves = 0;
        for (const Blink& b : tenMinutes.blinks())
            halves += b.depth < 0.75;
        const double perMinute = double(tenMinutes.blinks().size()) / 10;
        QVERIFY(perMinute >= 12 && perMinute <= 30);
        QVERIFY(halves >= tenMinutes.blinks().size() / 10 && halves <= tenMinutes.blinks().size() * 35 / 100);
        QVERIFY(glancing > frames / 10);
        QVERIFY(talkingClips >= 1);
        // The speech clip: a sentence, the lips and the jaw opening and closing on its syllables.
        int openings = 0;
        for (std::size_t f = 1; f < n.back().frames.size(); ++f)
            openings += n.back().frames[f].levels[18] > 0.15 && n.back().frames[f - 1].levels[18] <= 0.15;
        QVERIFY(openings >= 8);
        // Deterministic in the seed.
        const auto again = planSession(natural);
        for (std::size_t k = 0; k < n.size(); ++k)
            for (std::size_t f = 0; f < n[k].frames.size(); ++f) {
                QVERIFY(again[k].frames[f].levels == n[k].frames[f].levels);
                QVERIFY(again[k].frames[f].gaze == n[k].frames[f].gaze);
                QVERIFY(again[k].frames[f].pose == n[k].frames[f].pose);
            }
    }

    void glancesMoveOnlyTheEyes()
    {
        // A glance slides the iris inside the eye opening: the picture changes inside the eye regions only.
        const FaceTemplate t = defaultTemplate();
        const FaceRenderer r(makeIdentity(3));
        const cv::Mat1f ahead = grey(r.render({}));
        SynthFrame f;
        f.gaze = {2.5, 0};
        const cv::Mat1f d = grey(r.render(f)) - ahead;
        cv::Mat1b eyes = cv::Mat1b::zeros(r.size());
        for (const char* name : {"eye-left", "eye-right"}) {
            cv::Mat1b mask;
            cv::warpAffine(regionMask(t.regions[static_cast<std::size_t>(t.regionIndex(name))], t.canonicalSize), mask,
                           cv::Mat(r.transform({})), r.size(), cv::INTER_NEAREST);
            eyes |= mask;
        }
        QVERIFY(energy(d, eyes) >= 0.99 * energy(d));
        QVERIFY(cv::countNonZero((cv::abs(d) > 12) & (eyes > 0)) >= 20);
    }

    void naturalSessionManifestHasTheTruth()
    {
        QTemporaryDir dir;
        SessionOptions o = smallSession(2, 3);
        o.natural = true;
        const SessionManifest written = generateSession(o, dir.path().toStdString());
        const SessionManifest m = loadSessionManifest(dir.filePath("manifest.json").toStdString());
        QVERIFY(m.natural);
        const SessionClip& speech = m.clips.back();
        QCOMPARE(speech.gesture, std::string("speech"));
        QCOMPARE(speech.muscles, (std::vector<std::string>{"lips-apart-left", "lips-apart-right", "jaw-drop"}));
        QVERIFY(!speech.bounded); // speech is no bounded gesture
        for (std::size_t k = 0; k < m.clips.size(); ++k) {
            QCOMPARE(m.clips[k].gaze.size(), static_cast<std::size_t>(m.clips[k].frames));
            QVERIFY(m.clips[k].gaze == written.clips[k].gaze);
            QCOMPARE(countFrames(m.clipPath(m.clips[k]).string()), m.clips[k].frames);
        }
        QCOMPARE(writeSessionManifest(m), writeSessionManifest(written));
    }

    void commandLineWritesPerformanceAndSheet()
    {
        QTemporaryDir dir;
        const Run perf = runCoart({"synth", "performance", "--identity", "6", "--seed", "1", "--seconds", "1", "--size", "120x96",
                                   "--grey", "--markers", "--out", dir.filePath("p")});
        QCOMPARE(perf.code, 0);
        QCOMPARE(countFrames(dir.filePath("p/performance.mkv").toStdString()), 30);
        cv::VideoCapture cap(dir.filePath("p/performance.mkv").toStdString(), cv::CAP_FFMPEG);
        QCOMPARE(cvRound(cap.get(cv::CAP_PROP_FRAME_WIDTH)), 120);
        QCOMPARE(cvRound(cap.get(cv::CAP_PROP_FRAME_HEIGHT)), 96);
        QCOMPARE(loadTruthCsv(dir.filePath("p/truth.csv").toStdString()).rows.size(), std::size_t(30));
        const Run sheet = runCoart({"synth", "sheet", "--identity", "6", "--out", dir.filePath("sheet.png")});
        QCOMPARE(sheet.code, 0);
        // The file is the sheet itself, pixel for pixel: 19 muscles at 0, 0.5 and 1 (2248x1364 measured), and not blank.
        const cv::Mat written = cv::imread(dir.filePath("sheet.png").toStdString(), cv::IMREAD_COLOR);
        const cv::Mat3b expected = renderContactSheet(6);
        QCOMPARE(written.cols, 2248);
        QCOMPARE(written.rows, 1364); // five rows of four muscles
        QCOMPARE(cv::norm(written, expected, cv::NORM_INF), 0.0);
        cv::Scalar mean, stddev;
        cv::meanStdDev(written, mean, stddev);
        qInfo("contact sheet: blue channel mean %.1f, standard deviation %.1f", mean[0], stddev[0]);
        QVERIFY(stddev[0] > 30); // faces and labels on the background (measured 44), not one colour
    }

    void truthReaderNamesTheLine()
    {
        TruthTable t;
        t.muscles = {"a", "b"};
        t.rows.push_back({0, 0.0, {0.1, 0.2}, {}});
        t.rows.push_back({1, 0.033, {0.3, 1.0}, {1, 2, 3, 1.1, 4, 5}});
        const std::string text = writeTruthCsv(t);
        const TruthTable back = readTruthCsv(text, "t.csv");
        QCOMPARE(back.rows[1].levels, (std::vector<double>{0.3, 1.0}));
        QCOMPARE(back.rows[1].pose.scale, 1.1);
        std::string badLevel = text;
        badLevel.replace(badLevel.find("0.3,1"), 5, "0.3,7");
        QString e = errorOf([&] { readTruthCsv(badLevel, "t.csv"); });
        QVERIFY2(e.startsWith("t.csv: line 3, column b") && e.contains("outside [0,1]"), qPrintable(e));
        e = errorOf([] { readTruthCsv("frame,time,a,dx,dy,roll,scale,yaw,pitch\n0,0,x,0,0,0,1,0,0\n", "t.csv"); });
        QVERIFY2(e.contains("line 2, column a") && e.contains("not a number"), qPrintable(e));
        e = errorOf([] { readTruthCsv("time,frame\n", "t.csv"); });
        QVERIFY2(e.contains("line 1"), qPrintable(e));
    }
};

QTEST_GUILESS_MAIN(TestSynth)
#include "test_synth.moc"
