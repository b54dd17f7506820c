#include "core/face/MarkerAligner.h"

#include "core/Error.h"
#include "core/face/Transform2D.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace coart {
namespace {

// At most this many blobs (the most contrasted) are tried as markers: C(8,4) x 4 orders = 280 small fits.
constexpr std::size_t kMaxCandidates = 8;
// A set of four blobs is the head frame when its RMS residual is below this fraction of the canonical width.
constexpr double kMaxResidual = 0.05;

struct Pose {
    cv::Matx23d transform;
    std::array<cv::Point2d, 4> ordered;
    double residual = 1e300; // canonical pixels
};

// Of the four cyclic orders of four blobs sorted by angle around their centre, the one that best fits the
// canonical layout (the layout is a trapezoid, wider at the top, so only one order fits well; a mirrored
// order cannot occur because the transform has no reflection).
Pose bestOrder(std::array<cv::Point2d, 4> p, bool affine, const std::vector<cv::Point2d>& canon)
{
    const cv::Point2d c = (p[0] + p[1] + p[2] + p[3]) / 4.0;
    std::sort(p.begin(), p.end(), [&](const cv::Point2d& a, const cv::Point2d& b) {
        return std::atan2(a.y - c.y, a.x - c.x) < std::atan2(b.y - c.y, b.x - c.x);
    });
    Pose best;
    for (int shift = 0; shift < 4; ++shift) {
        std::vector<cv::Point2d> src(4);
        for (int i = 0; i < 4; ++i)
            src[static_cast<std::size_t>(i)] = p[static_cast<std::size_t>((i + shift) % 4)];
        try {
            const cv::Matx23d t = affine ? fitAffine(src, canon) : fitSimilarity(src, canon);
            const double r = rmsResidual(t, src, canon);
            // Upright within ±60° of roll: a head frame is not worn upside down.
            if (r < best.residual && std::abs(rotationOf(t)) < 1.05) {
                best.transform = t;
                best.residual = r;
                std::copy(src.begin(), src.end(), best.ordered.begin());
            }
        } catch (const Error&) {
            // degenerate (coincident or collinear) blobs: not a head frame
        }
    }
    return best;
}

} // namespace

std::vector<MarkerBlob> findMarkerBlobs(const cv::Mat& grey, int threshold)
{
    if (grey.empty() || grey.type() != CV_8UC1)
        throw Error("findMarkerBlobs: expects a non-empty 8-bit grey image (CV_8UC1)");
    if (threshold < 1 || threshold > 255)
        throw Error("marker threshold " + std::to_string(threshold) + ": must be in 1..255");
    cv::Mat mask, labels, stats, centroids;
    cv::threshold(grey, mask, threshold - 1, 255, cv::THRESH_BINARY);
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    const double maxArea = 0.01 * grey.total();
    std::vector<MarkerBlob> blobs;
    for (int i = 1; i < n; ++i) {
        const int area = stats.at<int>(i, cv::CC_STAT_AREA);
        const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                           stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
        if (area < 3 || area > maxArea || area < 0.4 * box.area())
            continue;
        // Intensity-weighted centroid: a blurred disc's edge pixels count by how far they rise above threshold.
        double sw = 0, sx = 0, sy = 0;
        for (int y = box.y; y < box.y + box.height; ++y)
            for (int x = box.x; x < box.x + box.width; ++x)
                if (labels.at<int>(y, x) == i) {
                    const double w = grey.at<uchar>(y, x) - threshold + 1.0;
                    sw += w, sx += w * x, sy += w * y;
                }
        // Contrast against a ring around the blob: a marker is a small disc much brighter than what surrounds it,
        // while pale skin or a highlight that passes the threshold is about as bright as its neighbourhood.
        const int pad = std::max(3, std::max(box.width, box.height));
        const cv::Rect ring = cv::Rect(box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad) &
                              cv::Rect(0, 0, grey.cols, grey.rows);
        double inside = 0, outside = 0;
        int outsideCount = 0;
        for (int y = ring.y; y < ring.y + ring.height; ++y)
            for (int x = ring.x; x < ring.x + ring.width; ++x) {
                const double v = grey.at<uchar>(y, x);
                if (labels.at<int>(y, x) == i)
                    inside += v;
                else if (labels.at<int>(y, x) == 0)
                    outside += v, ++outsideCount;
            }
        const double contrast = inside / area - (outsideCount ? outside / outsideCount : 0.0);
        blobs.push_back({{sx / sw, sy / sw}, static_cast<double>(area), contrast});
    }
    // Most marker-like first: the strongest contrast, so large bright skin areas cannot crowd the markers out of
    // the candidates the aligner tries.
    std::sort(blobs.begin(), blobs.end(), [](const auto& a, const auto& b) { return a.contrast > b.contrast; });
    return blobs;
}

MarkerAligner::MarkerAligner(AlignerOptions options)
    : FaceAligner(std::move(options)),
      affine_(options_.markerTransform == "affine"),
      filter_(options_.smoothing, affine_, options_.canonicalSize)
{
    if (options_.markerTransform != "similarity" && options_.markerTransform != "affine")
        throw Error("marker transform \"" + options_.markerTransform + "\": unknown; use similarity or affine");
    if (options_.markerThreshold < 1 || options_.markerThreshold > 255)
        throw Error("marker threshold " + std::to_string(options_.markerThreshold) + ": must be in 1..255");
}

void MarkerAligner::reset()
{
    haveGood_ = false;
    held_ = 0;
    filter_.reset();
    forgetRegistration();
}

AlignedFace MarkerAligner::align(const cv::Mat& frame)
{
    const cv::Mat grey = toGrey(frame);
    AlignedFace face;
    face.transform = lastGood_;

    std::vector<cv::Point2d> canon;
    for (const auto& m : canonical::kMarkers)
        canon.push_back(canonical::toPixels(m, options_.canonicalSize));
    std::vector<MarkerBlob> blobs = findMarkerBlobs(grey, options_.markerThreshold);
    if (blobs.size() > kMaxCandidates)
        blobs.resize(kMaxCandidates);

    Pose best;
    const std::size_t n = blobs.size();
    for (std::size_t a = 0; n >= 4 && a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b)
            for (std::size_t c = b + 1; c < n; ++c)
                for (std::size_t d = c + 1; d < n; ++d) {
                    Pose pose = bestOrder({blobs[a].centre, blobs[b].centre, blobs[c].centre, blobs[d].centre},
                                          affine_, canon);
                    if (pose.residual < best.residual)
                        best = pose;
                }
    const double tolerance = kMaxResidual * options_.canonicalSize.width;

    if (best.residual < tolerance) {
        const double dt = haveGood_ ? 1.0 / options_.fps : 0;
        face.transform = smoothsTransform() ? filter_.filter(best.transform, dt) : best.transform;
        face.found = true;
        face.lost = false;
        face.confidence = 1.0 - best.residual / tolerance;
        for (const auto& p : best.ordered)
            face.points.emplace_back(p);
        haveGood_ = true;
        held_ = 0;
        lastGood_ = face.transform;
        lastConfidence_ = face.confidence;
    } else if (haveGood_ && held_ < options_.holdFrames) {
        // Hold the last pose (a marker hidden for a moment); confidence fades with each held frame.
        ++held_;
        face.lost = false;
        face.confidence = lastConfidence_ * (1.0 - static_cast<double>(held_) / (options_.holdFrames + 1));
    } else {
        reset();
        return face;
    }
    warp(grey, face);
    return face;
}

} // namespace coart
