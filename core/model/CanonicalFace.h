#pragma once
// The canonical face frame: the fixed-size, pose-normalised image in which region masks are defined and every
// region sample is taken (paper §4: "the image subsequently warped to a canonical pose").
//
// Coordinates here are normalised: x in [0,1] from the image's left edge, y in [0,1] from the top of the forehead
// to the bottom of the chin. "Left" and "right" in muscle and region names mean the image's left and right side
// of this frame (the viewer's left), so a region called eye-left is on the left of every picture the studio shows.
//
// These positions are shared by the synthetic actor (which draws its features there at neutral), the aligners
// (which map landmarks or markers onto them) and the default template (whose masks surround them).
#include <opencv2/core.hpp>

namespace coart::canonical {

/// Default canonical frame size in pixels (width x height).
inline constexpr int kWidth = 160;
inline constexpr int kHeight = 200;

inline cv::Point2d toPixels(cv::Point2d normalised, cv::Size frame)
{
    return {normalised.x * frame.width, normalised.y * frame.height};
}

// Feature anchors (normalised).
inline const cv::Point2d kEyeLeft{0.31, 0.37};
inline const cv::Point2d kEyeRight{0.69, 0.37};
inline const cv::Point2d kEyeLeftOuter{0.20, 0.37};
inline const cv::Point2d kEyeLeftInner{0.42, 0.37};
inline const cv::Point2d kEyeRightInner{0.58, 0.37};
inline const cv::Point2d kEyeRightOuter{0.80, 0.37};
inline const double kBrowY = 0.27;
inline const cv::Point2d kNoseBridge{0.50, 0.38};
inline const cv::Point2d kNoseTip{0.50, 0.58};
inline const cv::Point2d kMouthCentre{0.50, 0.76};
inline const cv::Point2d kMouthLeft{0.37, 0.76};
inline const cv::Point2d kMouthRight{0.63, 0.76};
inline const cv::Point2d kChin{0.50, 0.97};

/// The paper's head frame (§4): four bright markers on an empty glasses frame — two at the temples and two
/// under the lower rims — in the order top-left, top-right, bottom-right, bottom-left.
inline const cv::Point2d kMarkers[4] = {{0.03, 0.30}, {0.97, 0.30}, {0.80, 0.50}, {0.20, 0.50}};

} // namespace coart::canonical
