#pragma once
// ContactSheet — one picture of what every muscle does to one identity: each of the 16 muscles at levels 0,
// 0.5 and 1, cropped to the face and labelled, for the README and for checking the renderer by eye.
#include <opencv2/core.hpp>

namespace coart {

/// BGR sheet of the identity: 4 x 4 blocks (one per muscle, DESIGN.md order), each three labelled faces.
cv::Mat3b renderContactSheet(int identity);

} // namespace coart
