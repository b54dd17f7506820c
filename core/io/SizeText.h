#pragma once
// SizeText — "WIDTHxHEIGHT" as every size option and field takes it (`--size` of synth and render, `--canvas`,
// the studio's canvas prompt): one parser, so that one spelling is accepted or refused everywhere alike.
#include <opencv2/core/types.hpp>

#include <string>

namespace coart {

/// Parses "640x480" (also "640X480" and "640 x 480"); each side in [minSide, maxSide]. Throws coart::Error
/// "`what` \"text\": expected WIDTHxHEIGHT, e.g. 512x512 (each side minSide to maxSide pixels)".
cv::Size parseSizeText(const std::string& text, const std::string& what, int minSide = 1, int maxSide = 8192);

} // namespace coart
