#pragma once
// Region masks in the canonical face frame: rasterising a template polygon, and the run-length code the template
// JSON uses for painted or proposed masks.
#include "core/model/FaceTemplate.h"

#include <opencv2/core.hpp>

#include <vector>

namespace coart {

/// The mask of `region` at `size`: its explicit mask (resized with nearest neighbour when the size differs) or
/// its polygon filled. 8-bit, 255 inside, 0 outside. Throws coart::Error when the result is empty.
cv::Mat1b regionMask(const Region& region, cv::Size size);

/// Run lengths of a binary mask in row-major order, starting with a run of zeros (which may be 0 long).
std::vector<int> encodeMaskRuns(const cv::Mat1b& mask);

/// Inverse of encodeMaskRuns; throws coart::Error when the runs do not add up to width*height.
cv::Mat1b decodeMaskRuns(const std::vector<int>& runs, cv::Size size);

} // namespace coart
