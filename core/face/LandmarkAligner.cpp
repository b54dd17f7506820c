#include "core/face/LandmarkAligner.h"

#include "core/face/Transform2D.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace coart {
namespace {

// The appearance check compares the canonical crop at this size: coarse enough that expressions and small
// residual misalignments keep the correlation high, fine enough that a different object does not.
const cv::Size kAppearanceSize{20, 25};

// Detector SVM margin → confidence: dlib's threshold (0) maps to 0.5, a clear frontal face (≥ 1) to 1.
double confidenceOfScore(double score) { return std::clamp(0.5 + 0.5 * score, 0.0, 1.0); }

cv::Rect2d boundsOf(const std::vector<cv::Point2f>& p)
{
    float x0 = p[0].x, x1 = p[0].x, y0 = p[0].y, y1 = p[0].y;
    for (const auto& q : p) {
        x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
        y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
    }
    return {x0, y0, std::max(1.f, x1 - x0), std::max(1.f, y1 - y0)};
}

// The canonical crop reduced to kAppearanceSize, zero-mean and unit-norm (empty for a flat crop), so that the
// dot product of two is their normalised cross-correlation.
cv::Mat appearanceVector(const cv::Mat& canonical)
{
    cv::Mat small;
    cv::resize(canonical, small, kAppearanceSize, 0, 0, cv::INTER_AREA);
    small.convertTo(small, CV_32F);
    small -= cv::mean(small);
    const double norm = cv::norm(small);
    return norm > 1e-6 ? cv::Mat(small / norm) : cv::Mat();
}

double overlap(const cv::Rect2d& a, const cv::Rect2d& b)
{
    const double inter = (a & b).area();
    return inter / std::max(1e-9, a.area() + b.area() - inter);
}

} // namespace

const std::vector<StablePoint>& stableLandmarks()
{
    // The nose bridge (27 between the eyes … 30 at the top of the nose tip) sits on the midline. Its heights are
    // the mean positions of those points over the 43 annotated faces of dlib's example data once their eye
    // corners are mapped onto the canonical ones (27 just above the eye line, then steps of ≈6 % of the height),
    // so the nose agrees with the eyes instead of pulling the fit.
    static const std::vector<StablePoint> points = [] {
        std::vector<StablePoint> p = {{36, canonical::kEyeLeftOuter},
                                      {39, canonical::kEyeLeftInner},
                                      {42, canonical::kEyeRightInner},
                                      {45, canonical::kEyeRightOuter}};
        const double eyeLine = canonical::kEyeLeftOuter.y;
        for (int i = 0; i < 4; ++i)
            p.push_back({27 + i, {canonical::kNoseBridge.x, eyeLine - 0.02 + 0.063 * i}});
        return p;
    }();
    return points;
}

LandmarkAligner::LandmarkAligner(AlignerOptions options)
    : FaceAligner(std::move(options)),
      landmarker_(options_.modelPath),
      filter_(options_.smoothing, false, options_.canonicalSize)
{
}

void LandmarkAligner::reset()
{
    tracking_ = false;
    previous_.clear();
    filter_.reset();
    sinceVerified_ = 0;
    forgetRegistration();
}

LandmarkAligner::Fit LandmarkAligner::fitIn(const cv::Mat& grey, const cv::Rect2d& box) const
{
    Fit fit;
    fit.points = landmarker_.fit(grey, box, options_.fitResolution);
    std::vector<cv::Point2d> src, dst;
    for (const auto& s : stableLandmarks()) {
        src.emplace_back(fit.points[static_cast<std::size_t>(s.landmark)]);
        dst.push_back(canonical::toPixels(s.canonical, options_.canonicalSize));
    }
    fit.transform = fitSimilarity(src, dst);
    return fit;
}

cv::Rect2d LandmarkAligner::predictedBox(const std::vector<cv::Point2f>& points) const
{
    const cv::Rect2d b = boundsOf(points);
    const cv::Vec4d& r = boxFromLandmarks_;
    return {b.x + r[0] * b.width, b.y + r[1] * b.height, r[2] * b.width, r[3] * b.height};
}

std::optional<LandmarkAligner::Fit> LandmarkAligner::detectAndFit(const cv::Mat& grey, double& score)
{
    ++detections_;
    const double scale = options_.detectWidth > 0 ? std::clamp(options_.detectWidth / grey.cols, 0.25, 2.0) : 1.0;
    const auto found = landmarker_.detect(grey, scale);
    if (found.empty())
        return std::nullopt;
    // The largest face: the performer is the one nearest the camera.
    const auto best = std::max_element(found.begin(), found.end(),
                                       [](const auto& a, const auto& b) { return a.box.area() < b.box.area(); });
    score = best->score;
    Fit fit = fitIn(grey, best->box);
    const cv::Rect2d b = boundsOf(fit.points);
    boxFromLandmarks_ = {(best->box.x - b.x) / b.width, (best->box.y - b.y) / b.height, best->box.width / b.width,
                         best->box.height / b.height};
    return fit;
}

bool LandmarkAligner::plausible(const Fit& fit, cv::Size frame) const
{
    const cv::Rect2d now = boundsOf(fit.points), before = boundsOf(previous_);
    const double inside = (now & cv::Rect2d(0, 0, frame.width, frame.height)).area() / now.area();
    const double growth = now.width / before.width;
    const double roll = std::abs(rotationOf(fit.transform) - rotationOf(lastGood_));
    return inside > 0.6 && growth > 0.75 && growth < 1.33 && overlap(now, before) > 0.4 && roll < 0.35;
}

bool LandmarkAligner::verifiedByDetector(const cv::Mat& grey, const Fit& fit, double& score)
{
    // Detect in a window of twice the face's size, resampled so the face is ≈100 px (dlib's sweet spot).
    const cv::Rect2d box = predictedBox(fit.points);
    const cv::Rect window = cv::Rect(cv::Rect2d(box.x - box.width / 2, box.y - box.height / 2, 2 * box.width,
                                                2 * box.height)) &
                            cv::Rect(0, 0, grey.cols, grey.rows);
    if (window.width < 16 || window.height < 16)
        return false;
    const double scale = std::clamp(100.0 / box.width, 0.25, 2.0);
    for (const auto& d : landmarker_.detect(grey(window), scale)) {
        const cv::Rect2d inFrame(d.box.x + window.x, d.box.y + window.y, d.box.width, d.box.height);
        if (overlap(inFrame, box) > 0.3) {
            score = d.score;
            return true;
        }
    }
    return false;
}

double LandmarkAligner::appearance(const cv::Mat& canonical) const
{
    if (reference_.empty())
        return 1;
    const cv::Mat v = appearanceVector(canonical);
    return v.empty() ? 0 : reference_.dot(v);
}

void LandmarkAligner::rememberAppearance(const cv::Mat& canonical) { reference_ = appearanceVector(canonical); }

AlignedFace LandmarkAligner::align(const cv::Mat& frame)
{
    const cv::Mat grey = toGrey(frame);
    AlignedFace face;
    face.transform = lastGood_;
    const double dt = 1.0 / options_.fps;

    std::optional<Fit> fit;
    bool fresh = false;    // detected in the whole frame this time
    bool verified = false; // confirmed by the detector this time: the appearance reference is refreshed
    double score = 0;
    if (tracking_) {
        fit = fitIn(grey, predictedBox(previous_));
        bool ok = plausible(*fit, grey.size());
        if (ok && options_.verifyEvery > 0 && ++sinceVerified_ >= options_.verifyEvery) {
            sinceVerified_ = 0;
            ok = verified = verifiedByDetector(grey, *fit, score);
            if (ok)
                detectorConfidence_ = confidenceOfScore(score);
        }
        if (!ok)
            fit.reset();
    }
    if (!fit) {
        fit = detectAndFit(grey, score);
        fresh = fit.has_value();
        if (fresh) {
            detectorConfidence_ = confidenceOfScore(score);
            sinceVerified_ = 0;
        }
    }
    if (!fit) {
        reset();
        return face; // lost: no face in this frame
    }

    face.transform = smoothsTransform() ? filter_.filter(fit->transform, fresh && !tracking_ ? 0 : dt) : fit->transform;
    warp(grey, face);
    double similarity = appearance(face.canonical);
    if (!fresh && similarity < options_.minAppearance) {
        // The crop no longer looks like the face we locked on: confirm with the detector before trusting it.
        if (verifiedByDetector(grey, *fit, score)) {
            detectorConfidence_ = confidenceOfScore(score);
            verified = true;
        } else if (auto again = detectAndFit(grey, score)) {
            fresh = true;
            fit = std::move(again);
            detectorConfidence_ = confidenceOfScore(score);
            filter_.reset();
            face.transform = smoothsTransform() ? filter_.filter(fit->transform, 0) : fit->transform;
            warp(grey, face);
        } else {
            reset();
            face = AlignedFace{};
            face.transform = lastGood_;
            return face;
        }
    }
    if (fresh || verified) {
        rememberAppearance(face.canonical);
        similarity = 1;
    }

    tracking_ = true;
    previous_ = fit->points;
    lastGood_ = face.transform;
    face.found = true;
    face.lost = false;
    face.points = std::move(fit->points);
    face.confidence = detectorConfidence_ * std::clamp(similarity, 0.0, 1.0);
    return face;
}

} // namespace coart
