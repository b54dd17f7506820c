#pragma once
// CurvePlot — a picture of predicted against true muscle curves (the demo's plot and the README's figure).
#include "core/model/FaceTemplate.h"

#include <opencv2/core.hpp>

#include <vector>

namespace coart {

/// One lane per muscle in `muscles`: the true level (grey) and the predicted level (colour) over the frames.
/// `predicted` and `truth`: per frame one level per template muscle. Returns a BGR image `width` wide.
cv::Mat plotCurves(const FaceTemplate& t, const std::vector<std::vector<double>>& predicted,
                   const std::vector<std::vector<double>>& truth, const std::vector<int>& muscles, int width = 960);

} // namespace coart
