#pragma once
// ContactSheet — one picture of what every muscle does to one identity: each of the template's muscles at levels 0,
// 0.5 and 1, cropped to the face and labelled, for the README and for checking the renderer by eye.
#include <opencv2/core.hpp>

namespace coart {

/// BGR sheet of the identity: four blocks a row (one per muscle, DESIGN.md order), each three labelled faces.
cv::Mat3b renderContactSheet(int identity);

} // namespace coart
