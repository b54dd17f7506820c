#pragma once
// FramingHints — what the training wizard's camera test tells an actor about the picture (issue 15): whether the
// face is found, and if the picture is too dark, the face too far away or the head turned. Plain rules on the
// frame and the aligner's points, so they read the same for a camera, a stream or a file.
#include "core/face/FaceAligner.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace coart {

struct FramingOptions {
    double minBrightness = 60;  ///< mean grey level (0..255) below which the picture is too dark
    double minFaceHeight = 0.25; ///< the face's height (landmarks' extent) as a fraction of the frame's
    double maxTurn = 0.22;      ///< the nose tip's offset from the eyes' midpoint, as a fraction of their distance
};

/// One line per problem, empty when the picture is good. `face` is the aligner's result for `frame` (8-bit BGR
/// or grey); the face-size and turn rules need the 68 landmarks (AlignedFace::points of size 68).
std::vector<std::string> framingHints(const cv::Mat& frame, const AlignedFace& face, const FramingOptions& o = {});

} // namespace coart
