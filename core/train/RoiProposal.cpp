#include "core/train/RoiProposal.h"

#include "core/Error.h"
#include "core/model/RegionMask.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <map>

namespace coart {

namespace {

void requireFrame(const cv::Mat& f, cv::Size size, const char* what)
{
    if (f.size() != size || f.type() != CV_32FC1)
        throw Error(std::string("region proposal: ") + what + " frames must be " + std::to_string(size.width) + "x" +
                    std::to_string(size.height) + " single-channel float canonical frames");
}

cv::Mat1b removeSmall(const cv::Mat1b& mask, int minArea)
{
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    cv::Mat1b out(mask.size(), uchar(0));
    for (int c = 1; c < n; ++c)
        if (stats.at<int>(c, cv::CC_STAT_AREA) >= minArea)
            out.setTo(255, labels == c);
    return out;
}

} // namespace

RoiProposal proposeRegions(const FaceTemplate& t, const std::vector<cv::Mat>& neutral,
                           const std::vector<GesturePeak>& gestures, const RoiProposalOptions& o)
{
    const cv::Size size = t.canonicalSize;
    if (neutral.size() < 2)
        throw Error("region proposal: needs at least 2 neutral frames");
    cv::Mat1f mean(size, 0.f), sq(size, 0.f);
    for (const auto& f : neutral) {
        requireFrame(f, size, "neutral");
        mean += f;
        sq += f.mul(f);
    }
    mean /= double(neutral.size());
    cv::Mat1f var = sq / double(neutral.size()) - mean.mul(mean);
    cv::Mat1f sigma;
    cv::sqrt(cv::max(var, 0.0), sigma);
    // A floor on the deviation so perfectly still pixels don't turn every tiny change into a large z-score.
    const double floor = std::max(1e-6, cv::mean(sigma)[0] * 0.5);
    sigma = cv::max(sigma, floor);

    RoiProposal p;
    p.muscleRois.assign(t.muscles.size(), cv::Mat1b());
    for (const auto& g : gestures) {
        if (g.frames.empty())
            continue;
        cv::Mat1f peak(size, 0.f);
        for (const auto& f : g.frames) {
            requireFrame(f, size, "peak");
            peak += f;
        }
        peak /= double(g.frames.size());
        // z-score of the difference of two means (N peak frames, N0 neutral frames), then a blur to favour
        // contiguous change over speckle.
        const double spread = std::sqrt(1.0 / double(g.frames.size()) + 1.0 / double(neutral.size()));
        cv::Mat1f z = cv::abs(peak - mean) / (sigma * spread);
        cv::GaussianBlur(z, z, cv::Size(0, 0), o.blurSigma);
        const cv::Mat1b moved = removeSmall(z > o.thresholdSigmas, o.minArea);
        // Attribute each moved pixel to the nearest template region among the gesture's muscles (so a forehead
        // raise splits into left, centre and right), up to the attribution margin.
        std::vector<cv::Mat1f> distance;
        for (int m : g.muscles) {
            if (m < 0 || static_cast<std::size_t>(m) >= t.muscles.size())
                throw Error("region proposal: unknown muscle index " + std::to_string(m));
            const int r = t.regionOfMuscle(m);
            cv::Mat1f d(size, std::numeric_limits<float>::max());
            if (r >= 0) {
                const cv::Mat1b outside = regionMask(t.regions[static_cast<std::size_t>(r)], size) == 0;
                cv::distanceTransform(outside, d, cv::DIST_L2, 3);
            }
            distance.push_back(d);
        }
        for (std::size_t i = 0; i < g.muscles.size(); ++i) {
            cv::Mat1b roi = moved & (distance[i] <= o.attributionMargin);
            for (std::size_t k2 = 0; k2 < g.muscles.size(); ++k2)
                if (k2 != i)
                    roi &= distance[i] <= distance[k2];
            auto& dst = p.muscleRois[static_cast<std::size_t>(g.muscles[i])];
            dst = dst.empty() ? roi : (dst | roi);
        }
    }

    // Intersections: label each pixel by the set of muscles influencing it; collect contiguous components.
    std::map<std::vector<int>, cv::Mat1b> bySet;
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            std::vector<int> set;
            for (std::size_t m = 0; m < p.muscleRois.size(); ++m)
                if (!p.muscleRois[m].empty() && p.muscleRois[m](y, x))
                    set.push_back(static_cast<int>(m));
            if (set.empty())
                continue;
            auto [it, inserted] = bySet.try_emplace(set, cv::Mat1b(size, uchar(0)));
            it->second(y, x) = 255;
        }
    for (const auto& [set, mask] : bySet) {
        cv::Mat labels, stats, centroids;
        const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
        for (int c = 1; c < n; ++c) {
            const int area = stats.at<int>(c, cv::CC_STAT_AREA);
            if (area >= o.minArea)
                p.components.push_back({set, labels == c, area});
        }
    }

    // Proposed regions: the union of the region's muscle ROIs, closed and filled; else the template mask.
    for (const auto& region : t.regions) {
        const cv::Mat1b templ = regionMask(region, size);
        cv::Mat1b proposal(size, uchar(0));
        for (int m : region.muscles)
            if (!p.muscleRois[static_cast<std::size_t>(m)].empty())
                proposal |= p.muscleRois[static_cast<std::size_t>(m)];
        cv::morphologyEx(proposal, proposal, cv::MORPH_CLOSE,
                         cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(proposal.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
        proposal.setTo(0);
        cv::drawContours(proposal, contours, -1, cv::Scalar(255), cv::FILLED);
        if (cv::countNonZero(proposal) < o.minArea)
            proposal = templ.clone();
        const double inter = cv::countNonZero(proposal & templ), uni = cv::countNonZero(proposal | templ);
        p.overlapWithTemplate.push_back(uni > 0 ? inter / uni : 0.0);
        p.regionMasks.push_back(proposal);
    }
    return p;
}

FaceTemplate applyProposal(const FaceTemplate& t, const RoiProposal& proposal)
{
    if (proposal.regionMasks.size() != t.regions.size())
        throw Error("region proposal does not match the template's regions");
    FaceTemplate out = t;
    for (std::size_t j = 0; j < out.regions.size(); ++j)
        out.regions[j].mask = proposal.regionMasks[j].clone();
    validateTemplate(out);
    return out;
}

} // namespace coart
