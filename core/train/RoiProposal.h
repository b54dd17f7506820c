#pragma once
// Regions of influence (paper §3): "The initial set of muscle ROI's is extracted from difference images of the
// user performing the gestures … The intersections are calculated and contiguous regions are collected. The
// resulting regions are manually merged to produce nine CR's." Here the template plays the manual merge: the
// proposal refines each template region to where the actor's own skin actually moved.
#include "core/model/FaceTemplate.h"

#include <opencv2/core.hpp>

#include <vector>

namespace coart {

/// The peak frames of one gesture (canonical, lighting-normalised, CV_32FC1) and the muscles it actuates.
struct GesturePeak {
    std::vector<int> muscles;
    std::vector<cv::Mat> frames;
};

struct RoiProposalOptions {
    double thresholdSigmas = 4.0; ///< a pixel moved when |peak − neutral| exceeds this many neutral deviations
    double blurSigma = 1.5;       ///< smoothing of the difference image, in pixels
    int minArea = 30;             ///< components smaller than this (pixels) are noise
    int attributionMargin = 8;    ///< a muscle's ROI is its gesture's ROI near its template region (pixels)
};

/// A contiguous component of pixels influenced by exactly the same set of muscles.
struct RoiComponent {
    std::vector<int> muscles;
    cv::Mat1b mask;
    int area = 0;
};

struct RoiProposal {
    std::vector<cv::Mat1b> muscleRois;       ///< per template muscle (empty Mat when no gesture trains it)
    std::vector<RoiComponent> components;    ///< the intersections, as contiguous components
    std::vector<cv::Mat1b> regionMasks;      ///< per template region: the proposed mask
    std::vector<double> overlapWithTemplate; ///< per region: IoU of the proposal with the template mask
};

/// `neutral`: at least 2 neutral canonical frames. Throws coart::Error on frames of the wrong size or type or
/// an unknown muscle. A region no gesture moved keeps its template mask.
RoiProposal proposeRegions(const FaceTemplate& t, const std::vector<cv::Mat>& neutral,
                           const std::vector<GesturePeak>& gestures, const RoiProposalOptions& options = {});

/// The template with its region masks replaced by the proposal's.
FaceTemplate applyProposal(const FaceTemplate& t, const RoiProposal& proposal);

} // namespace coart
