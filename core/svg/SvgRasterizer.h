#pragma once
// SvgRasterizer — SVG art to pixels through QtSvg (QSvgRenderer painting into a QImage), for characters whose
// art is SVG. Lives in the ui layer because QtSvg is Qt; core takes it as a coart::SvgRasteriser callback.
#include "core/render/CharacterFolder.h"

#include <opencv2/core.hpp>

#include <string>

namespace coart::ui {

/// Renders the SVG document `svg` scaled to exactly `size` (its viewBox fills the image) on transparent pixels.
/// Returns CV_8UC4, BGRA with straight (non-premultiplied) alpha; an empty Mat when `svg` is not a valid SVG.
/// Needs no QGuiApplication (text in SVGs is rendered with Qt's fallback font handling).
cv::Mat rasterizeSvg(const std::string& svg, cv::Size size);

/// The size the SVG document `svg` declares (its width and height, else its viewBox's), rounded to pixels; empty
/// when `svg` is not a valid SVG or declares none. A new character drawn as SVG gets its canvas from it.
cv::Size svgDeclaredSize(const std::string& svg);

/// rasterizeSvg as the callback core's loaders take.
SvgRasteriser svgRasterizer();

} // namespace coart::ui
