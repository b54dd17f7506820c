#pragma once
// NeutralFace — paints one identity's relaxed face (head, hair, ears, neck, skin texture, eyes, brows, nose,
// lips) with a baked key light, once per renderer. The muscle effects then deform this picture.
#include "core/synth/FaceGeometry.h"
#include "core/synth/SynthIdentity.h"

#include <opencv2/core.hpp>

namespace coart {

/// The raster the head is painted on: the canonical frame plus a margin for hair, ears and neck, at `k` raster
/// pixels per canonical pixel. Raster pixel q shows canonical point q / k + origin.
struct SynthRaster {
    int k = 2;
    cv::Point2d origin{-24, -64}; ///< canonical coordinates of raster pixel (0, 0)
    cv::Size size;                ///< whole raster
    cv::Rect face;                ///< the canonical frame [0,160)x[0,200) inside the raster
    cv::Point2d toCanonical(double qx, double qy) const { return {qx / k + origin.x, qy / k + origin.y}; }
};

/// Raster with `k` pixels per canonical pixel covering canonical x in [-24, 184), y in [-64, 264).
SynthRaster makeSynthRaster(int k);

/// BGRA float image (colour 0..1, alpha = head coverage) of the identity at neutral on `raster`.
cv::Mat4f paintNeutralFace(const SynthIdentity& identity, const FaceGeometry& geometry, const SynthRaster& raster);

/// Smooth value noise in [-1, 1] of the given size with features about `scale` pixels wide.
cv::Mat1f smoothNoise(cv::Size size, double scale, std::uint64_t seed);

} // namespace coart
