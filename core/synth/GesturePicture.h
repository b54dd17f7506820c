#pragma once
// GesturePicture — the reference picture the training wizard shows beside each gesture's instruction (issue 15):
// the synthetic actor's face at the gesture's peak. The template is read by muscle name, so a template with other
// gestures still gets pictures for the muscles the synthetic actor knows (the others stay at rest).
#include "core/model/FaceTemplate.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace coart {

/// The synthetic actor (identity `identity`) at rest but for the template muscles `muscles` at `level`, frontal,
/// without noise: CV_8UC3 of `size`. Throws coart::Error for a muscle index outside the template.
cv::Mat gesturePicture(const FaceTemplate& t, const std::vector<int>& muscles, cv::Size size = {240, 300},
                       double level = 1.0, int identity = 0);

} // namespace coart
