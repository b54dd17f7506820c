// core/face and core/io: lighting normalisation, transform fitting, the One Euro filter, the landmark aligner on
// real faces (Debian's dlib examples, the shared real clip when present), the marker aligner on drawn frames,
// frame sources, the align job and `coart align`.
#include "core/Error.h"
#include "core/face/AlignJob.h"
#include "core/face/FaceAligner.h"
#include "core/face/FaceLandmarker.h"
#include "core/face/LandmarkAligner.h"
#include "core/face/Lighting.h"
#include "core/face/MarkerAligner.h"
#include "core/face/NeutralReference.h"
#include "core/face/OneEuroFilter.h"
#include "core/face/Transform2D.h"
#include "core/io/DataPaths.h"
#include "core/io/FrameSource.h"
#include "core/synth/PerformanceGenerator.h"
#include "core/synth/SynthIdentity.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <limits>
#include <random>

using namespace coart;

namespace {

const QString kDlibFaces = "/usr/share/doc/libdlib19.1/examples/faces";
const cv::Size kCanonical{canonical::kWidth, canonical::kHeight};

// Runs `f`, which must throw coart::Error whose message contains `part`.
template <class F>
bool throwsErrorWith(F f, const std::string& part)
{
    try {
        f();
    } catch (const Error& e) {
        if (std::string(e.what()).find(part) != std::string::npos)
            return true;
        qWarning("error message \"%s\" lacks \"%s\"", e.what(), part.c_str());
        return false;
    }
    qWarning("no coart::Error thrown (expected one about \"%s\")", part.c_str());
    return false;
}

// One annotated face of dlib's example data: its box and 68 landmarks.
struct AnnotatedFace {
    cv::Rect2d box;
    std::vector<cv::Point2d> parts;
};
struct AnnotatedImage {
    QString file;
    std::vector<AnnotatedFace> faces;
};

std::vector<AnnotatedImage> readDlibAnnotations(const QString& xmlPath)
{
    QFile f(xmlPath);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QXmlStreamReader xml(&f);
    std::vector<AnnotatedImage> images;
    while (!xml.atEnd()) {
        if (!xml.readNextStartElement())
            continue;
        const auto a = xml.attributes();
        if (xml.name() == u"image")
            images.push_back({a.value("file").toString(), {}});
        else if (xml.name() == u"box" && !images.empty())
            images.back().faces.push_back({cv::Rect2d(a.value("left").toDouble(), a.value("top").toDouble(),
                                                      a.value("width").toDouble(), a.value("height").toDouble()),
                                           {}});
        else if (xml.name() == u"part" && !images.empty() && !images.back().faces.empty())
            images.back().faces.back().parts.emplace_back(a.value("x").toDouble(), a.value("y").toDouble());
    }
    return images;
}

double iou(const cv::Rect2d& a, const cv::Rect2d& b)
{
    const double inter = (a & b).area();
    return inter / (a.area() + b.area() - inter);
}

// A photo scaled to fit `size` and centred on grey, as a webcam frame would hold it.
cv::Mat letterbox(const cv::Mat& photo, cv::Size size)
{
    const double s = std::min(double(size.width) / photo.cols, double(size.height) / photo.rows);
    cv::Mat scaled, frame(size, photo.type(), cv::Scalar::all(128));
    cv::resize(photo, scaled, {}, s, s, cv::INTER_LINEAR);
    scaled.copyTo(frame(cv::Rect((size.width - scaled.cols) / 2, (size.height - scaled.rows) / 2, scaled.cols,
                                 scaled.rows)));
    return frame;
}

cv::Matx23d similarity(double scale, double degrees, double tx, double ty)
{
    const double a = degrees * std::numbers::pi / 180;
    return {scale * std::cos(a), -scale * std::sin(a), tx, scale * std::sin(a), scale * std::cos(a), ty};
}

// A 640x480 frame of the paper's head frame: a smooth textured background (kept below the marker threshold),
// four bright discs at canonical::kMarkers mapped by `canonicalToImage`, sensor noise. `hide` ≥ 0 leaves that
// marker out.
cv::Mat markerFrame(const cv::Matx23d& canonicalToImage, std::mt19937& rng, int hide = -1)
{
    cv::theRNG().state = rng(); // cv::randn draws from OpenCV's generator: seed it from the test's
    cv::Mat texture(480, 640, CV_32F);
    cv::randn(texture, 0, 1);
    cv::GaussianBlur(texture, texture, {0, 0}, 6);
    cv::normalize(texture, texture, 40, 170, cv::NORM_MINMAX);
    cv::Mat frame;
    texture.convertTo(frame, CV_8U);
    const double radius = 3.5 * scaleOf(canonicalToImage);
    for (int i = 0; i < 4; ++i)
        if (i != hide) {
            const cv::Point2d c = apply(canonicalToImage, canonical::toPixels(canonical::kMarkers[i], kCanonical));
            cv::circle(frame, cv::Point(cvRound(c.x * 16), cvRound(c.y * 16)), cvRound(radius * 16), cv::Scalar(250),
                       -1, cv::LINE_AA, 4);
        }
    cv::Mat noise(frame.size(), CV_16S);
    cv::randn(noise, 0, 4);
    cv::Mat noisy;
    frame.convertTo(noisy, CV_16S);
    noisy += noise;
    noisy.convertTo(frame, CV_8U);
    return frame;
}

// Largest image distance between the canonical frame's corners mapped by two image→canonical transforms.
double cornerError(const cv::Matx23d& a, const cv::Matx23d& b)
{
    const cv::Matx23d ia = invert(a), ib = invert(b);
    double worst = 0;
    for (const cv::Point2d c : {cv::Point2d(0, 0), cv::Point2d(kCanonical.width, 0),
                                cv::Point2d(kCanonical.width, kCanonical.height), cv::Point2d(0, kCanonical.height)})
        worst = std::max(worst, cv::norm(apply(ia, c) - apply(ib, c)));
    return worst;
}

// a ∘ b: b applied first.
cv::Matx23d compose(const cv::Matx23d& a, const cv::Matx23d& b)
{
    const cv::Matx33d ha(a(0, 0), a(0, 1), a(0, 2), a(1, 0), a(1, 1), a(1, 2), 0, 0, 1);
    const cv::Matx33d hb(b(0, 0), b(0, 1), b(0, 2), b(1, 0), b(1, 1), b(1, 2), 0, 0, 1);
    const cv::Matx33d c = ha * hb;
    return {c(0, 0), c(0, 1), c(0, 2), c(1, 0), c(1, 1), c(1, 2)};
}

double degrees(double radians) { return radians * 180 / std::numbers::pi; }

// The worst corner error (canonical-frame corners, image px) of a fresh marker aligner's pose for one frame whose
// canonical→image truth is `truth`; infinite when the markers are not found.
double markerPoseError(const cv::Mat& frame, const cv::Matx23d& truth)
{
    MarkerAligner aligner;
    const AlignedFace face = aligner.align(frame);
    return face.found ? cornerError(face.transform, invert(truth)) : std::numeric_limits<double>::infinity();
}

// Frame-to-frame jitter of a sequence of image→canonical transforms: RMS second difference of the canonical
// corners' image positions (a steady motion has none; noise has plenty), in image pixels.
double jitter(const std::vector<cv::Matx23d>& ts)
{
    double sum = 0;
    int n = 0;
    for (std::size_t t = 1; t + 1 < ts.size(); ++t) {
        const cv::Matx23d a = invert(ts[t - 1]), b = invert(ts[t]), c = invert(ts[t + 1]);
        for (const cv::Point2d p : {cv::Point2d(0, 0), cv::Point2d(kCanonical.width, 0),
                                    cv::Point2d(kCanonical.width, kCanonical.height), cv::Point2d(0, kCanonical.height)}) {
            const cv::Point2d d = apply(a, p) - 2 * apply(b, p) + apply(c, p);
            sum += d.dot(d);
            ++n;
        }
    }
    return n ? std::sqrt(sum / n) : 0;
}

QString sharedClip()
{
    return qEnvironmentVariable("COART_SOURCE_DIR") + "/../shared/data/real/single_face.mp4";
}

/// `coart align PHOTO --out OUT` in `env` (the cache tests' own cache folder): its align.csv, or why there is none.
QByteArray alignedCsv(const QProcessEnvironment& env, const QString& photo, const QString& out)
{
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(qEnvironmentVariable("COART_BIN_DIR") + "/coart", {"align", photo, "--out", out});
    if (!p.waitForFinished(120000) || p.exitCode() != 0)
        return QByteArray("failed: ") + p.readAllStandardError();
    QFile csv(out + "/align.csv");
    return csv.open(QIODevice::ReadOnly) ? csv.readAll() : QByteArray("no align.csv");
}

} // namespace

class TestFace : public QObject {
    Q_OBJECT
private slots:
    // ---- lighting ---------------------------------------------------------------------------------------
    void lightingNamesRoundTrip()
    {
        for (const auto& n : lightingNames())
            QCOMPARE(lightingName(parseLighting(n)), n);
        QVERIFY(throwsErrorWith([] { parseLighting("Laplacian"); }, "\"Laplacian\": unknown"));
    }

    void lightingIsGainInvariant_data()
    {
        QTest::addColumn<QString>("method");
        for (const auto& n : {"laplacian", "log", "dog"})
            QTest::newRow(n) << QString(n);
    }
    void lightingIsGainInvariant()
    {
        QFETCH(QString, method);
        const Lighting l = parseLighting(method.toStdString());
        cv::Mat1b face(kCanonical);
        cv::randu(face, 20, 120);
        cv::GaussianBlur(face, face, {0, 0}, 1.5);
        cv::Mat1b brighter;
        face.convertTo(brighter, CV_8U, 2.0); // twice the light
        const cv::Mat a = normaliseLighting(face, l), b = normaliseLighting(brighter, l);
        QCOMPARE(a.type(), CV_32FC1);
        QCOMPARE(a.size(), kCanonical);
        // Equal up to 8-bit rounding of the brighter image.
        QVERIFY2(cv::norm(a, b, cv::NORM_L2) / cv::norm(a) < 0.03, method.toUtf8());
        // A linear shading across the face (light from one side) is removed: away from the borders the result is
        // the one without it, up to the global gain.
        cv::Mat1b half = face / 2, shaded(kCanonical);
        for (int x = 0; x < shaded.cols; ++x)
            shaded.col(x) = half.col(x) + x; // ≤ 60 + 159: no saturation
        const cv::Rect inner(8, 8, kCanonical.width - 16, kCanonical.height - 16);
        cv::Mat c = normaliseLighting(shaded, l)(inner), d = normaliseLighting(half, l)(inner);
        c = c / cv::norm(c);
        d = d / cv::norm(d);
        QVERIFY2(cv::norm(c, d) < 0.05, method.toUtf8());
        // …whereas the intensities themselves are changed by it.
        const cv::Mat e = normaliseLighting(shaded, Lighting::None)(inner), g = normaliseLighting(half, Lighting::None)(inner);
        QVERIFY(cv::norm(e, g) / cv::norm(g) > 0.5);
    }

    void lightingNoneIsIntensity()
    {
        cv::Mat1b face(kCanonical, 51);
        const cv::Mat out = normaliseLighting(face, Lighting::None);
        QCOMPARE(out.at<float>(10, 10), 0.2f);
        QVERIFY(throwsErrorWith([] { normaliseLighting(cv::Mat(), Lighting::Laplacian); }, "CV_8UC1"));
    }

    // ---- transforms and smoothing -----------------------------------------------------------------------
    void similarityAndAffineFits()
    {
        std::mt19937 rng(3);
        std::normal_distribution<double> noise(0, 0.2);
        const cv::Matx23d s = similarity(2.5, 12, 40, -7), a(1.9, 0.4, 12, -0.3, 2.2, 30);
        std::vector<cv::Point2d> src, ds, da;
        for (int i = 0; i < 12; ++i) {
            src.emplace_back(10 * (i % 4), 15 * (i / 4) + i);
            ds.push_back(apply(s, src.back()) + cv::Point2d(noise(rng), noise(rng)));
            da.push_back(apply(a, src.back()) + cv::Point2d(noise(rng), noise(rng)));
        }
        const cv::Matx23d fs = fitSimilarity(src, ds), fa = fitAffine(src, da);
        QVERIFY(std::abs(scaleOf(fs) - 2.5) < 0.01);
        QVERIFY(std::abs(degrees(rotationOf(fs)) - 12) < 0.2);
        QVERIFY(cv::norm(apply(fs, {20, 20}) - apply(s, {20, 20})) < 0.3);
        QVERIFY(cv::norm(apply(fa, {20, 20}) - apply(a, {20, 20})) < 0.3);
        QVERIFY(cv::norm(apply(invert(fa), apply(fa, {5, 9})) - cv::Point2d(5, 9)) < 1e-9);
        QVERIFY(throwsErrorWith([] { fitSimilarity({{1, 1}, {1, 1}}, {{0, 0}, {2, 2}}); }, "coincide"));
        QVERIFY(throwsErrorWith([] { fitAffine({{0, 0}, {1, 1}, {2, 2}}, {{0, 0}, {1, 0}, {2, 2}}); }, "collinear"));
        QVERIFY(throwsErrorWith([] { fitSimilarity({{0, 0}}, {{0, 0}, {1, 1}}); }, "1 source points but 2"));
    }

    void oneEuroSmoothsStillAndFollowsMotion()
    {
        std::mt19937 rng(1);
        std::normal_distribution<double> noise(0, 0.5);
        OneEuroFilter still, moving;
        double rawVar = 0, outVar = 0, lag = 0;
        for (int t = 0; t < 300; ++t) {
            const double x = noise(rng), y = still.filter(x, 1 / 30.0);
            if (t > 30)
                rawVar += x * x, outVar += y * y;
            // A fast move (200 px/s) is followed within a couple of pixels.
            const double truth = 200.0 * t / 30.0, z = moving.filter(truth + noise(rng), 1 / 30.0);
            if (t > 30)
                lag = std::max(lag, std::abs(z - truth));
        }
        qInfo("One Euro: still noise RMS %.3f → %.3f px; max lag on a 200 px/s move %.2f px", std::sqrt(rawVar / 269),
              std::sqrt(outVar / 269), lag);
        QVERIFY(outVar < 0.25 * rawVar);
        QVERIFY(lag < 0.5 * 200 / 30.0); // within half a frame of the motion
    }

    // ---- landmark aligner on real faces -----------------------------------------------------------------
    void landmarksOnDlibFaces()
    {
        const auto images = readDlibAnnotations(kDlibFaces + "/testing_with_face_landmarks.xml");
        if (images.empty())
            QSKIP(qPrintable(kDlibFaces + "/testing_with_face_landmarks.xml not found (Debian package libdlib19.1)"));
        FaceLandmarker landmarker;
        double errorSum = 0, subpixelErrorSum = 0; // native fit; fitted resampled for sub-pixel points
        int faces = 0, matched = 0;
        for (const auto& image : images) {
            const cv::Mat grey = cv::imread((kDlibFaces + "/" + image.file).toStdString(), cv::IMREAD_GRAYSCALE);
            QVERIFY2(!grey.empty(), qPrintable(image.file));
            // The faces are 37–109 px: detect at twice the size (dlib finds faces from ≈80 px).
            const auto detections = landmarker.detect(grey, 2.0);
            for (const auto& face : image.faces) {
                ++faces;
                const auto d = std::max_element(detections.begin(), detections.end(), [&](const auto& a, const auto& b) {
                    return iou(a.box, face.box) < iou(b.box, face.box);
                });
                if (d == detections.end() || iou(d->box, face.box) < 0.4)
                    continue;
                ++matched;
                const auto fitted = landmarker.fit(grey, d->box), fine = landmarker.fit(grey, d->box, 320);
                QCOMPARE(fitted.size(), std::size_t(68));
                const double interOcular = cv::norm(face.parts[36] - face.parts[45]);
                double e = 0, f = 0;
                for (std::size_t i = 0; i < 68; ++i) {
                    e += cv::norm(cv::Point2d(fitted[i]) - face.parts[i]);
                    f += cv::norm(cv::Point2d(fine[i]) - face.parts[i]);
                }
                errorSum += e / 68 / interOcular;
                subpixelErrorSum += f / 68 / interOcular;
            }
        }
        const double meanError = errorSum / std::max(1, matched), subpixel = subpixelErrorSum / std::max(1, matched);
        qInfo("dlib example faces: %d of %d annotated faces detected; mean landmark error %.2f %% of the "
              "inter-ocular distance (%.2f %% fitted 2x upsampled for half-pixel points)",
              matched, faces, 100 * meanError, 100 * subpixel);
        QVERIFY(matched >= faces * 3 / 4);
        QVERIFY(meanError < 0.05);
        QVERIFY(subpixel < 0.05);
    }

    void landmarkAlignerPutsEyesOnTheCanonicalFrame()
    {
        const cv::Mat photo = cv::imread((kDlibFaces + "/2008_002506.jpg").toStdString(), cv::IMREAD_COLOR);
        if (photo.empty())
            QSKIP(qPrintable(kDlibFaces + "/2008_002506.jpg not found (Debian package libdlib19.1)"));
        const cv::Mat frame = letterbox(photo, {640, 480});
        AlignerOptions o;
        o.smooth = false;
        auto aligner = createAligner("landmarks", o);
        const AlignedFace face = aligner->align(frame);
        QVERIFY(face.found && !face.lost);
        QCOMPARE(face.points.size(), std::size_t(68));
        QCOMPARE(face.canonical.type(), CV_8UC1);
        QCOMPARE(face.canonical.size(), kCanonical);
        QCOMPARE(face.normalised.type(), CV_32FC1);
        QVERIFY(face.confidence > 0.5 && face.confidence <= 1);
        // The eyes land on the template's eyes. Within 8 px (5 % of the width), not exactly: the similarity is a
        // compromise between eight points, and a real face's proportions differ from the template's (this one's
        // inner eye corners are further apart than kEyeLeftInner/kEyeRightInner).
        for (const auto& [first, at] : {std::pair{36, canonical::kEyeLeft}, std::pair{42, canonical::kEyeRight}}) {
            cv::Point2d centre;
            for (int i = first; i < first + 6; ++i)
                centre += apply(face.transform, cv::Point2d(face.points[static_cast<std::size_t>(i)])) / 6.0;
            const cv::Point2d expected = canonical::toPixels(at, kCanonical);
            qInfo("eye centre in the canonical frame (%.1f, %.1f), template (%.1f, %.1f)", centre.x, centre.y,
                  expected.x, expected.y);
            QVERIFY(cv::norm(centre - expected) < 8);
        }
        // Tracking: the next frames are fitted in the predicted box, without another full detection.
        auto* landmarks = dynamic_cast<LandmarkAligner*>(aligner.get());
        QVERIFY(landmarks);
        for (int i = 0; i < 5; ++i)
            QVERIFY(aligner->align(frame).found);
        QCOMPARE(landmarks->detections(), 1);
    }

    void realClipIsFoundAndSteady()
    {
        const QString clip = sharedClip();
        if (!QFile::exists(clip))
            QSKIP(qPrintable(clip + " not found (the shared data folder is only in the development checkout)"));
        std::vector<double> results; // jitter raw, smoothed
        for (const bool smooth : {false, true}) {
            auto source = openFrameSource(clip.toStdString());
            AlignerOptions o;
            o.smooth = smooth;
            o.fps = source->fps();
            LandmarkAligner aligner(o);
            std::vector<cv::Matx23d> transforms;
            cv::Mat frame;
            int frames = 0, found = 0;
            while (source->read(frame)) {
                const AlignedFace face = aligner.align(frame);
                ++frames;
                found += face.found;
                transforms.push_back(face.transform);
            }
            double scale = 0;
            for (const auto& t : transforms)
                scale += 1 / scaleOf(t) / static_cast<double>(transforms.size());
            qInfo("%s: %d/%d frames found, %d full detections, transform jitter %.3f image px = %.3f canonical px "
                  "(%s)",
                  qPrintable(clip), found, frames, aligner.detections(), jitter(transforms),
                  jitter(transforms) / scale, smooth ? "One Euro" : "raw");
            results.push_back(jitter(transforms));
            QCOMPARE(found, frames);
            QVERIFY(frames >= 70);
        }
        QVERIFY(results[1] < 0.5 * results[0]);
        QVERIFY(results[1] < 1.0);
    }

    void frameWithoutFaceIsLost()
    {
        cv::Mat noise(480, 640, CV_8UC1);
        cv::randu(noise, 0, 255);
        auto aligner = createAligner("landmarks");
        for (int i = 0; i < 3; ++i) {
            const AlignedFace face = aligner->align(noise);
            QVERIFY(face.lost && !face.found);
            QVERIFY(face.canonical.empty() && face.normalised.empty());
            QCOMPARE(face.confidence, 0.0);
        }
        const cv::Mat photo = cv::imread((kDlibFaces + "/2008_002506.jpg").toStdString(), cv::IMREAD_GRAYSCALE);
        if (photo.empty())
            QSKIP(qPrintable(kDlibFaces + "/2008_002506.jpg not found (Debian package libdlib19.1): the recovery after a "
                                          "lost face is not tested"));
        // Face → no face → face: lost in between, recovered by itself.
        const cv::Mat frame = letterbox(photo, {640, 480});
        QVERIFY(aligner->align(frame).found);
        QVERIFY(aligner->align(frame).found);
        const cv::Mat grey(480, 640, CV_8UC1, cv::Scalar(128));
        QVERIFY(aligner->align(grey).lost);
        QVERIFY(aligner->align(noise).lost);
        QVERIFY(aligner->align(frame).found);
    }

    void badInputIsAClearError()
    {
        auto aligner = createAligner("markers");
        QVERIFY(throwsErrorWith([&] { aligner->align(cv::Mat()); }, "empty"));
        QVERIFY(throwsErrorWith([&] { aligner->align(cv::Mat(1, 1, CV_8UC1, cv::Scalar(0))); }, "1x1"));
        QVERIFY(throwsErrorWith([&] { aligner->align(cv::Mat(64, 64, CV_8UC4, cv::Scalar::all(0))); }, "4 channels"));
        QVERIFY(throwsErrorWith([&] { aligner->align(cv::Mat(64, 64, CV_16UC1, cv::Scalar(0))); }, "16-bit"));
        QVERIFY(throwsErrorWith([] { createAligner("optical-flow"); }, "\"optical-flow\": unknown"));
        AlignerOptions o;
        o.markerTransform = "projective";
        QVERIFY(throwsErrorWith([&] { createAligner("markers", o); }, "projective"));
    }

    void missingModelNamesThePath()
    {
        AlignerOptions o;
        o.modelPath = "/nonexistent/sp68.dat";
        QVERIFY(throwsErrorWith([&] { createAligner("landmarks", o); }, "/nonexistent/sp68.dat: file not found"));
        qputenv("COART_DLIB_MODEL", "/nonexistent/from-env.dat");
        QCOMPARE(defaultDlibModelPath(), std::string("/nonexistent/from-env.dat"));
        QVERIFY(throwsErrorWith([] { createAligner("landmarks"); }, "/nonexistent/from-env.dat"));
        qunsetenv("COART_DLIB_MODEL");
        // A file that is not a dlib model.
        QTemporaryDir dir;
        const std::string junk = dir.filePath("junk.dat").toStdString();
        cv::imwrite(dir.filePath("junk.png").toStdString(), cv::Mat(8, 8, CV_8UC1, cv::Scalar(1)));
        std::filesystem::rename(dir.filePath("junk.png").toStdString(), junk);
        o.modelPath = junk;
        QVERIFY(throwsErrorWith([&] { createAligner("landmarks", o); }, junk + ": not a dlib shape predictor"));
    }

    // The data a program ships with is found from the executable (this test's, in build/tests, reads
    // build/share/coart-studio, which the configure step links to the source tree), not the working folder.
    void dataIsFoundFromTheExecutableNotTheWorkingFolder()
    {
        const std::filesystem::path exe = std::filesystem::canonical("/proc/self/exe");
        QCOMPARE(executableDir(), exe.parent_path());
        QCOMPARE(dataDir(), exe.parent_path().parent_path() / "share" / "coart-studio");
        const std::filesystem::path before = std::filesystem::current_path();
        QTemporaryDir elsewhere;
        std::filesystem::current_path(elsewhere.path().toStdString());
        const bool found = std::filesystem::is_regular_file(bundledCharacterDir("pip") / "manifest.json");
        std::filesystem::current_path(before);
        QVERIFY2(found, (bundledCharacterDir("pip") / "manifest.json").string().c_str());
        QVERIFY(bundledCharacterDir("pip").is_absolute());
        // Without COART_DLIB_MODEL and with no share/dlib beside us, the configured libdlib-data path.
        qunsetenv("COART_DLIB_MODEL");
        QCOMPARE(dlibModelPath(), std::string(COART_DLIB_MODEL_PATH));
        QCOMPARE(defaultDlibModelPath(), dlibModelPath());
    }

    // ---- marker aligner ---------------------------------------------------------------------------------
    void markersRecoverThePose_data()
    {
        QTest::addColumn<QString>("model");
        QTest::addColumn<double>("scale");
        QTest::addColumn<double>("roll");
        QTest::addColumn<double>("shear"); // an affine truth (foreshortening); only the affine model can follow
        QTest::newRow("similarity upright") << "similarity" << 2.0 << 0.0 << 0.0;
        QTest::newRow("similarity rolled") << "similarity" << 2.6 << 17.0 << 0.0;
        QTest::newRow("similarity small") << "similarity" << 1.2 << -25.0 << 0.0;
        QTest::newRow("affine rolled") << "affine" << 2.2 << 9.0 << 0.0;
        QTest::newRow("affine foreshortened") << "affine" << 2.4 << -6.0 << 0.12;
    }
    void markersRecoverThePose()
    {
        QFETCH(QString, model);
        QFETCH(double, scale);
        QFETCH(double, roll);
        QFETCH(double, shear);
        std::mt19937 rng(7);
        cv::Matx23d truth = similarity(scale, roll, 140, 90);
        truth(0, 0) *= 1 - shear; // the head turned: the frame narrower than it is tall
        truth(0, 1) += shear * scale * 0.5;
        AlignerOptions o;
        o.markerTransform = model.toStdString();
        auto aligner = createAligner("markers", o);
        const AlignedFace face = aligner->align(markerFrame(truth, rng));
        QVERIFY(face.found && !face.lost);
        QCOMPARE(face.points.size(), std::size_t(4));
        const cv::Matx23d truthToCanonical = invert(truth);
        const double px = cornerError(face.transform, truthToCanonical);
        const double deg = std::abs(degrees(rotationOf(face.transform) - rotationOf(truthToCanonical)));
        qInfo("%s: corner error %.3f px, roll error %.3f°", QTest::currentDataTag(), px, deg);
        QVERIFY(px < 1.0);
        QVERIFY(deg < 0.5);
        // Markers come back in canonical order: the first is the top-left one.
        const cv::Point2d tl = apply(truth, canonical::toPixels(canonical::kMarkers[0], kCanonical));
        QVERIFY(cv::norm(cv::Point2d(face.points[0]) - tl) < 1.0);
        QCOMPARE(face.canonical.size(), kCanonical);
    }

    void markersHoldThenLose()
    {
        std::mt19937 rng(9);
        const cv::Matx23d truth = similarity(2.0, 4, 150, 100);
        AlignerOptions o;
        o.holdFrames = 3;
        MarkerAligner aligner(o);
        const AlignedFace first = aligner.align(markerFrame(truth, rng));
        QVERIFY(first.found);
        double previous = first.confidence;
        for (int i = 0; i < 3; ++i) { // a marker hidden: the pose is held, confidence fades
            const AlignedFace held = aligner.align(markerFrame(truth, rng, i % 4));
            QVERIFY(!held.found && !held.lost);
            QVERIFY(held.confidence < previous);
            QVERIFY(cornerError(held.transform, first.transform) < 1e-9);
            QCOMPARE(held.canonical.size(), kCanonical);
            previous = held.confidence;
        }
        const AlignedFace lost = aligner.align(markerFrame(truth, rng, 2));
        QVERIFY(lost.lost && !lost.found && lost.canonical.empty());
        // Recovers by itself when the markers return.
        QVERIFY(aligner.align(markerFrame(truth, rng)).found);
        // No markers at all from the start: lost, not a crash.
        MarkerAligner fresh(o);
        cv::Mat dark(480, 640, CV_8UC1, cv::Scalar(60));
        QVERIFY(fresh.align(dark).lost);
    }

    void markersIgnoreAStrayHighlight()
    {
        std::mt19937 rng(5);
        const cv::Matx23d truth = similarity(2.0, -8, 160, 110);
        cv::Mat frame = markerFrame(truth, rng);
        cv::circle(frame, {600, 440}, 6, cv::Scalar(255), -1); // a reflection far from the head frame
        cv::circle(frame, {40, 30}, 5, cv::Scalar(255), -1);
        QVERIFY(markerPoseError(frame, truth) < 1.0);
    }

    void markersFollowAMovingHeadWithoutLag()
    {
        // A head sliding 8 px a frame (240 px/s at 30 fps). The markers' transform is not filtered by default, so
        // every frame is registered where the head is; a One Euro filter would lag behind it by pixels, which the
        // region classifiers read as motion of the face (smoothsByDefault()).
        QVERIFY(!smoothsByDefault("markers"));
        QVERIFY(smoothsByDefault("landmarks"));
        QVERIFY(throwsErrorWith([] { smoothsByDefault("optical-flow"); }, "optical-flow"));
        auto worstError = [](std::optional<bool> smooth) {
            std::mt19937 rng(21);
            AlignerOptions o;
            o.smooth = smooth;
            MarkerAligner aligner(o);
            double worst = 0;
            for (int f = 0; f < 12; ++f) {
                const cv::Matx23d truth = similarity(2.0, 3, 120 + 8.0 * f, 100);
                const AlignedFace face = aligner.align(markerFrame(truth, rng));
                if (!face.found)
                    return 1e9;
                worst = std::max(worst, cornerError(face.transform, invert(truth)));
            }
            return worst;
        };
        const double unfiltered = worstError(std::nullopt), filtered = worstError(true);
        qInfo("moving head: worst corner error %.3f px by default, %.3f px One Euro filtered", unfiltered, filtered);
        QVERIFY(unfiltered < 1.0); // the bound of a still head (markersRecoverThePose)
        QVERIFY(filtered > 2.0);
        // The names the CLI and the project file use.
        QCOMPARE(parseTransformSmoothing("none"), std::optional<bool>(false));
        QCOMPARE(parseTransformSmoothing("one-euro"), std::optional<bool>(true));
        QVERIFY(!parseTransformSmoothing("").has_value());
        QVERIFY(throwsErrorWith([] { parseTransformSmoothing("kalman"); }, "kalman"));
        QCOMPARE(std::string(transformSmoothingName(false)), std::string("none"));
    }

    void neutralReferenceRemovesLandmarkJitter()
    {
        // The synthetic actor, whose true pose is known: dlib's points wander by about a pixel from frame to frame
        // and with the expressions; registering onto the mean neutral face takes that out (NeutralReference.h).
        PerformanceOptions po;
        po.identity = 3;
        po.seed = 5;
        po.seconds = 2;
        po.markers = true;
        const std::vector<SynthFrame> frames = planPerformance(po);
        const FaceRenderer renderer(makeIdentity(3), po.size, true);
        AlignerOptions o;
        o.smooth = false;
        // The reference: 12 frames with every muscle relaxed, in the performance's own head poses.
        std::vector<cv::Mat> neutral;
        {
            LandmarkAligner plain(o);
            for (int f = 0; f < 12; ++f) {
                SynthFrame still = frames[static_cast<std::size_t>(f * 5)];
                still.levels = {};
                neutral.push_back(plain.align(renderer.render(still)).canonical);
            }
        }
        const cv::Mat reference = meanCanonical(neutral);
        QCOMPARE(reference.size(), kCanonical);
        // Varying error: the canonical corners' error against the truth, less its mean over the clip (a constant
        // offset is the same in training and analysis, so it does not matter).
        auto varyingError = [&](const cv::Mat& ref) {
            AlignerOptions ao = o;
            ao.reference = ref;
            LandmarkAligner aligner(ao);
            std::vector<std::array<double, 8>> errors;
            for (const SynthFrame& f : frames) {
                const AlignedFace face = aligner.align(renderer.render(f));
                if (!face.found)
                    continue;
                const cv::Matx23d truth = renderer.transform(f.pose); // canonical → image
                std::array<double, 8> e{};
                int k = 0;
                for (const cv::Point2d c : {cv::Point2d(0, 0), cv::Point2d(kCanonical.width, 0),
                                            cv::Point2d(kCanonical.width, kCanonical.height),
                                            cv::Point2d(0, kCanonical.height)}) {
                    const cv::Point2d back = apply(face.transform, apply(truth, c));
                    e[k++] = back.x - c.x;
                    e[k++] = back.y - c.y;
                }
                errors.push_back(e);
            }
            if (errors.size() != frames.size())
                return std::numeric_limits<double>::infinity();
            std::array<double, 8> mean{};
            for (const auto& e : errors)
                for (int i = 0; i < 8; ++i)
                    mean[static_cast<std::size_t>(i)] += e[static_cast<std::size_t>(i)] / errors.size();
            double sum = 0;
            for (const auto& e : errors)
                for (int i = 0; i < 8; ++i)
                    sum += std::pow(e[static_cast<std::size_t>(i)] - mean[static_cast<std::size_t>(i)], 2) / 4;
            return std::sqrt(sum / errors.size());
        };
        const double plain = varyingError(cv::Mat()), refined = varyingError(reference);
        qInfo("landmarks on the synthetic actor: varying corner error %.3f px plain, %.3f px registered onto the "
              "neutral face", plain, refined);
        QVERIFY(refined < 0.5);
        QVERIFY(refined < 0.5 * plain);
        // A reference of the wrong size or type is refused when the aligner is made.
        AlignerOptions bad = o;
        bad.reference = cv::Mat(10, 10, CV_8UC1, cv::Scalar(0));
        QVERIFY(throwsErrorWith([&] { LandmarkAligner a(bad); }, "reference"));
        QVERIFY(throwsErrorWith([] { meanCanonical({}); }, "no aligned neutral frame"));
    }

    void neutralReferenceRegistersRealFaces()
    {
        // Real faces (dlib's example photos), each the size a webcam sees (≈180 px wide in 640x480), with synthetic
        // head motion added by warping the frame: the truth for the moved frame is the still frame's pose composed
        // with the warp, and the still frame's canonical face is the reference. The landmark pose of each moved frame
        // (its own dlib fit) starts the registration, which must bring the corners close to the truth.
        const QDir folder(kDlibFaces);
        const QStringList photos = folder.entryList({"*.jpg"}, QDir::Files, QDir::Name);
        if (photos.isEmpty())
            QSKIP(qPrintable(kDlibFaces + " not found (Debian package libdlib19.1)"));
        FaceLandmarker landmarker;
        AlignerOptions o;
        o.smooth = false;
        LandmarkAligner aligner(o);
        double landmarkSum = 0, eccSum = 0, lkSum = 0, lkWorst = 0;
        int faces = 0, cases = 0;
        for (const QString& name : photos) {
            const cv::Mat photo = cv::imread(folder.filePath(name).toStdString(), cv::IMREAD_GRAYSCALE);
            QVERIFY2(!photo.empty(), qPrintable(name));
            const auto found = landmarker.detect(photo, 2.0);
            if (found.empty())
                continue; // dogs.jpg
            const cv::Rect2d box = std::max_element(found.begin(), found.end(), [](const auto& a, const auto& b) {
                                       return a.box.area() < b.box.area();
                                   })->box;
            // The face scaled to 180 px and centred in a 640x480 frame.
            const double s = 180 / box.width;
            const cv::Matx23d place(s, 0, 320 - s * (box.x + box.width / 2), 0, s, 240 - s * (box.y + box.height / 2));
            cv::Mat frame;
            cv::warpAffine(photo, frame, cv::Mat(place), {640, 480}, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
            aligner.reset(); // each frame detected afresh (one aligner: its detector takes 0.2 s to make)
            const AlignedFace base = aligner.align(frame);
            if (!base.found)
                continue;
            ++faces;
            NeutralReference lk(base.canonical), ecc(base.canonical, RegistrationMethod::Ecc);
            for (int m = 0; m < 6; ++m) {
                // ±3° roll, ±4 % scale, up to 6 px of translation.
                const cv::Matx23d move = similarity(1 + 0.04 * std::sin(m * 1.3), 3 * std::cos(m * 2.1),
                                                    6 * std::sin(m * 0.9), 4 * std::cos(m * 1.7));
                const cv::Point2d c(320, 240);
                cv::Matx23d about = move; // about the frame's centre
                const cv::Point2d t = c - cv::Point2d(move(0, 0) * c.x + move(0, 1) * c.y, move(1, 0) * c.x + move(1, 1) * c.y);
                about(0, 2) += t.x, about(1, 2) += t.y;
                cv::Mat moved;
                cv::warpAffine(frame, moved, cv::Mat(about), frame.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
                const cv::Matx23d truth = compose(base.transform, invert(about)); // moved image → canonical
                aligner.reset();
                const AlignedFace seen = aligner.align(moved);
                if (!seen.found)
                    continue;
                ++cases;
                lk.reset(); // each moved frame on its own: no warm start from an unrelated motion
                const double el = cornerError(seen.transform, truth);
                const double ee = cornerError(ecc.registerFrame(moved, seen.transform), truth);
                const double ek = cornerError(lk.registerFrame(moved, seen.transform), truth);
                landmarkSum += el, eccSum += ee, lkSum += ek;
                lkWorst = std::max(lkWorst, ek);
            }
        }
        QVERIFY2(faces >= 8, "dlib's example photos: fewer than 8 faces aligned");
        const double n = std::max(1, cases);
        qInfo("registration onto the neutral face, %d real faces x 6 synthetic head motions (%d cases): mean corner "
              "error %.3f px landmarks alone, %.3f px ECC, %.3f px inverse-compositional LK (worst %.3f px)",
              faces, cases, landmarkSum / n, eccSum / n, lkSum / n, lkWorst);
        // Measured: 11 faces, 66 cases; 5.18 px landmarks alone, 0.68 px ECC, 0.047 px Lucas–Kanade (worst 0.115):
        // the landmark poses of the small faces upscaled are off by up to 25 px, and both registrations recover.
        QVERIFY(cases >= 6 * faces - 2);
        QVERIFY(lkSum / n < 0.15);
        QVERIFY(lkSum / n < eccSum / n); // at least as accurate as the ECC it replaced
        QVERIFY(lkWorst < 0.4);
        // A face covered by a hand-sized patch of other texture: the registration finds nothing like the reference
        // there, gives up and keeps the landmark pose, instead of sliding off somewhere.
        const cv::Mat frame = letterbox(cv::imread(folder.filePath("2008_002506.jpg").toStdString(),
                                                   cv::IMREAD_GRAYSCALE), {640, 480});
        aligner.reset();
        const AlignedFace base = aligner.align(frame);
        QVERIFY(base.found);
        cv::Mat covered = frame.clone(), hand(frame.size(), CV_32F);
        cv::theRNG().state = 11;
        cv::randn(hand, 0, 1);
        cv::GaussianBlur(hand, hand, {0, 0}, 5);
        cv::normalize(hand, hand, 60, 200, cv::NORM_MINMAX);
        std::vector<cv::Point2f> canonicalFrame; // the whole canonical face, forehead included, in the image
        for (const cv::Point2d c : {cv::Point2d(0, 0), cv::Point2d(kCanonical.width, 0),
                                    cv::Point2d(kCanonical.width, kCanonical.height), cv::Point2d(0, kCanonical.height)})
            canonicalFrame.emplace_back(apply(invert(base.transform), c));
        const cv::Rect faceBox = cv::boundingRect(canonicalFrame) & cv::Rect(0, 0, frame.cols, frame.rows);
        hand(faceBox).convertTo(covered(faceBox), CV_8U);
        NeutralReference reference(base.canonical);
        const cv::Matx23d kept = reference.registerFrame(covered, base.transform);
        QCOMPARE(cornerError(kept, base.transform), 0.0);
    }

    void markersStandOutOfPaleSkin()
    {
        // Pale skin passes the brightness threshold in large patches (forehead, nose, cheeks) that are bigger than
        // any marker; ranked by size they crowded the markers out of the candidates (identity 7 of the synthetic
        // actor lost 2 of 3 frames). Ranked by contrast against their surroundings, the markers come first.
        std::mt19937 rng(3);
        const cv::Matx23d truth = similarity(2.0, 5, 150, 100);
        cv::Mat frame = markerFrame(truth, rng);
        const cv::Mat markersOnly = frame.clone();
        // Pale skin just under the threshold over the whole frame, with ten highlights above it, each larger than
        // a marker; the markers themselves (and a ring around them) are left as they were.
        cv::Mat skin(frame.size(), CV_8UC1, cv::Scalar(192));
        for (int i = 0; i < 10; ++i)
            cv::ellipse(skin, cv::Point(40 + 62 * i, i % 2 ? 250 : 420), cv::Size(24, 15), 0, 0, 360, cv::Scalar(214), -1);
        cv::Mat keep(frame.size(), CV_8UC1, cv::Scalar(0));
        for (const auto& m : canonical::kMarkers)
            cv::circle(keep, cv::Point(apply(truth, canonical::toPixels(m, kCanonical))), 14, cv::Scalar(255), -1);
        skin.copyTo(frame, 255 - keep);
        const std::vector<MarkerBlob> blobs = findMarkerBlobs(frame, 200);
        QVERIFY(blobs.size() >= 14);
        const std::vector<MarkerBlob> markers = findMarkerBlobs(markersOnly, 200);
        QCOMPARE(markers.size(), std::size_t(4));
        for (std::size_t i = 0; i < 4; ++i) { // the four most contrasted blobs are the markers
            bool isMarker = false;
            for (const auto& m : markers)
                isMarker = isMarker || cv::norm(blobs[i].centre - m.centre) < 0.5;
            QVERIFY2(isMarker, qPrintable(QString("blob %1 at %2,%3 is not a marker")
                                              .arg(i).arg(blobs[i].centre.x).arg(blobs[i].centre.y)));
        }
        QVERIFY(markerPoseError(frame, truth) < 1.0);
    }

    // ---- frame sources ----------------------------------------------------------------------------------
    void frameSources()
    {
        QTemporaryDir dir;
        const std::string root = dir.path().toStdString();
        std::filesystem::create_directory(root + "/images");
        for (int i : {2, 0, 1})
            cv::imwrite(root + "/images/f" + std::to_string(i) + ".png", cv::Mat(20, 30, CV_8UC1, cv::Scalar(10 * i)));
        {
            std::ofstream(root + "/images/notes.txt") << "not an image";
        }
        auto folder = openFrameSource(root + "/images");
        QCOMPARE(folder->frameCount(), 3);
        cv::Mat f;
        for (int i = 0; i < 3; ++i) { // in name order, as 8-bit BGR
            QVERIFY(folder->read(f));
            QCOMPARE(f.type(), CV_8UC3);
            QCOMPARE(int(f.at<cv::Vec3b>(0, 0)[0]), 10 * i);
        }
        QVERIFY(!folder->read(f));

        auto single = openFrameSource(root + "/images/f1.png");
        QCOMPARE(single->frameCount(), 1);
        QVERIFY(single->read(f) && !single->read(f));

        const std::string video = root + "/clip.avi";
        {
            cv::VideoWriter w(video, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 25, {64, 48});
            QVERIFY(w.isOpened());
            for (int i = 0; i < 7; ++i)
                w.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(30 * i)));
        }
        auto clip = openFrameSource(video);
        QCOMPARE(clip->fps(), 25.0);
        QCOMPARE(clip->frameCount(), 7);
        int n = 0;
        while (clip->read(f))
            ++n;
        QCOMPARE(n, 7);

        std::filesystem::create_directory(root + "/empty");
        QVERIFY(throwsErrorWith([&] { openFrameSource(root + "/missing.mp4"); }, root + "/missing.mp4: no such file"));
        QVERIFY(throwsErrorWith([&] { openFrameSource(root + "/empty"); }, root + "/empty: the folder has no images"));
        QVERIFY(throwsErrorWith([&] { openFrameSource(root + "/images/notes.txt"); }, "notes.txt: neither an image"));
    }

    // ---- align job and command line ---------------------------------------------------------------------
    void alignJobWritesFramesAndCsv()
    {
        QTemporaryDir dir;
        const std::string in = dir.filePath("in").toStdString(), out = dir.filePath("out").toStdString();
        std::filesystem::create_directory(in);
        std::mt19937 rng(2);
        const cv::Matx23d truth = similarity(2.0, 3, 150, 100);
        for (int i = 0; i < 6; ++i)
            cv::imwrite(in + "/frame" + std::to_string(i) + ".png", markerFrame(truth, rng, i >= 2 ? 0 : -1));
        auto source = openFrameSource(in);
        auto aligner = createAligner("markers");
        const AlignJobResult r = alignFrames(*source, *aligner, out, true);
        QCOMPARE(r.frames, 6);
        QCOMPARE(r.found, 2);
        QCOMPARE(r.lost, 1); // frames 2–4 held, frame 5 lost
        QVERIFY(std::filesystem::exists(out + "/canonical/000004.png"));
        QVERIFY(!std::filesystem::exists(out + "/canonical/000005.png"));
        const cv::Mat png = cv::imread(out + "/canonical/000000.png", cv::IMREAD_UNCHANGED);
        QCOMPARE(png.type(), CV_8UC1);
        QCOMPARE(png.size(), kCanonical);
        QFile csv(QString::fromStdString(r.csvPath));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = csv.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 7);
        QVERIFY(lines[0].startsWith("frame,found,lost,confidence,t00"));
        QVERIFY(lines[1].startsWith("0,1,0,"));
        QVERIFY(lines[6].startsWith("5,0,1,"));
        QVERIFY(QFile::exists(QString::fromStdString(r.previewPath)));
        cv::VideoCapture preview(r.previewPath, cv::CAP_FFMPEG);
        cv::Mat f;
        QVERIFY(preview.read(f));
        QCOMPARE(f.size(), cv::Size(640, 480));
    }

    void alignCommand()
    {
        QTemporaryDir dir;
        const QString bin = qEnvironmentVariable("COART_BIN_DIR") + "/coart";
        std::mt19937 rng(4);
        const QString image = dir.filePath("markers.png");
        cv::imwrite(image.toStdString(), markerFrame(similarity(2.0, 0, 150, 100), rng));
        QProcess p;
        p.start(bin, {"align", image, "--out", dir.filePath("out"), "--aligner", "markers", "--lighting", "dog"});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        QVERIFY(p.readAllStandardOutput().contains("1 frames, 1 found, 0 lost"));
        QVERIFY(QFile::exists(dir.filePath("out/align.csv")));
        p.start(bin, {"align", dir.filePath("nothing-here.mp4"), "--out", dir.filePath("out2")});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 1);
        const QByteArray err = p.readAllStandardError();
        QVERIFY2(err.startsWith("coart align: ") && err.contains("nothing-here.mp4: no such file"), err);
        QCOMPARE(err.count('\n'), 1);
    }

    void detectorIsCachedDecoded()
    {
        // dlib's detector is decoded once and left uncompressed in the user's cache folder (FaceLandmarker.cpp):
        // later runs read it, find the same face, and a damaged cache is decoded again and replaced.
        const QString photo = kDlibFaces + "/2008_002506.jpg";
        if (!QFile::exists(photo))
            QSKIP(qPrintable(photo + " not found (Debian package libdlib19.1)"));
        QTemporaryDir dir;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("XDG_CACHE_HOME", dir.filePath("cache"));
        auto align = [&](const QString& out) { return alignedCsv(env, photo, dir.filePath(out)); };
        const QByteArray first = align("a");
        QVERIFY2(first.contains("\n0,"), first.constData());
        const QStringList cached = QDir(dir.filePath("cache/coart")).entryList({"frontal_face_detector-dlib-*.dat"});
        QCOMPARE(cached.size(), 1);
        QFile cache(dir.filePath("cache/coart/" + cached.front()));
        const qint64 size = cache.size();
        QVERIFY(size > 100000); // 155 kB measured
        QCOMPARE(align("b"), first); // read from the cache: the same face, to the digit
        QVERIFY(cache.resize(100));  // damaged
        QCOMPARE(align("c"), first);
        QCOMPARE(QFile(cache.fileName()).size(), size); // decoded again and replaced
        QCOMPARE(QDir(dir.filePath("cache/coart")).entryList({"*.part"}, QDir::Files).size(), 0); // no temporary left
    }

    void shapePredictorIsCachedFlat()
    {
        // The 99 MB predictor is parsed once and left as flat arrays in the user's cache folder (PredictorCache.h):
        // later runs read that and fit the same landmarks to the digit; a damaged cache, or one of a model that
        // changed since, is parsed again and replaced.
        const QString photo = kDlibFaces + "/2008_002506.jpg";
        if (!QFile::exists(photo))
            QSKIP(qPrintable(photo + " not found (Debian package libdlib19.1)"));
        if (!QFile::exists(QString::fromStdString(defaultDlibModelPath())))
            QSKIP("dlib's landmark model not found (Debian package libdlib-data)");
        QTemporaryDir dir;
        // A copy of the model, so that the test can change its time stamp.
        const QString model = dir.filePath("sp68.dat");
        QVERIFY(QFile::copy(QString::fromStdString(defaultDlibModelPath()), model));
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("XDG_CACHE_HOME", dir.filePath("cache"));
        env.insert("COART_DLIB_MODEL", model);
        auto align = [&](const QString& out) { return alignedCsv(env, photo, dir.filePath(out)); };
        const QByteArray first = align("a");
        QVERIFY2(first.contains("\n0,"), first.constData());
        const QStringList cached = QDir(dir.filePath("cache/coart")).entryList({"shape_predictor-*.bin"});
        QCOMPARE(cached.size(), 1);
        QFile cache(dir.filePath("cache/coart/" + cached.front()));
        const qint64 size = cache.size();
        QVERIFY2(size > 60'000'000, qPrintable(QString::number(size))); // the 68 MB of floats the 99 MB file encodes
        const QDateTime written = QFileInfo(cache.fileName()).lastModified();
        QCOMPARE(align("b"), first);
        QCOMPARE(QFileInfo(cache.fileName()).lastModified(), written); // read from the cache, not written again
        // The model changes (here only its time stamp): the cache of the old one is not used, but replaced.
        QFile m(model);
        QVERIFY(m.open(QIODevice::ReadWrite));
        QVERIFY(m.setFileTime(QDateTime::currentDateTime().addSecs(-3600), QFileDevice::FileModificationTime));
        m.close();
        QCOMPARE(align("d"), first);
        QVERIFY(QFileInfo(cache.fileName()).lastModified() > written);
        QVERIFY(cache.resize(size / 2)); // cut short
        QCOMPARE(align("c"), first);
        QCOMPARE(QFile(cache.fileName()).size(), size); // parsed again and replaced
        QCOMPARE(QDir(dir.filePath("cache/coart")).entryList({"*.part"}, QDir::Files).size(), 0);
    }
};

QTEST_GUILESS_MAIN(TestFace)
#include "test_face.moc"
