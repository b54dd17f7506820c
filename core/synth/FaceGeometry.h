#pragma once
// FaceGeometry — where one identity's features are at neutral, in pixel coordinates of the default canonical
// frame (160x200, core/model/CanonicalFace.h). Shared by the neutral painter (NeutralFace) and the muscle
// effects (MuscleEffects), so that a muscle moves exactly the feature that was drawn.
#include "core/synth/SynthIdentity.h"

#include <opencv2/core.hpp>

namespace coart {

/// An almond-shaped eye opening: upper and lower lid curves meeting at the corners.
struct EyeShape {
    cv::Point2d centre;
    double halfWidth = 0; ///< corner to centre, pixels
    double upper = 0;     ///< height of the upper lid curve above the centre line
    double lower = 0;     ///< depth of the lower lid curve below it
    double lidBand = 0;   ///< height of the visible upper-lid skin between lid crease and lash line
    double side = -1;     ///< -1 = image left eye, +1 = image right eye (direction of the outer corner)

    /// Position along the eye, -1..1 from the image-left corner; |t| >= 1 outside the opening.
    double t(double x) const { return (x - centre.x) / halfWidth; }
    double top(double x) const;    ///< upper lid (lash line) y at x, valid for |t(x)| < 1
    double bottom(double x) const; ///< lower lid y at x
    double outerX() const { return centre.x + side * halfWidth; }
};

struct BrowShape {
    cv::Point2d inner, outer; ///< ends of the brow centre line
    double arch = 0;          ///< rise of the arch above the chord, pixels
    double thickness = 0;     ///< at the inner end; tapers outwards
    /// Centre line point at s in [0,1] (0 = inner end).
    cv::Point2d at(double s) const;
};

struct FaceGeometry {
    cv::Size frame{160, 200};
    double headHalfWidth = 75; ///< at the cheekbones
    double jawTaper = 0.5;
    double hairlineY = 4;
    EyeShape eye[2];           ///< [0] image left, [1] image right
    BrowShape brow[2];
    cv::Point2d noseTip;       ///< bottom of the nose tip
    double noseHalfWidth = 10; ///< centre to ala
    cv::Point2d mouthCentre;
    double mouthHalfWidth = 21;
    double upperLip = 5, lowerLip = 7;
    cv::Point2d chin;

    /// Half-width of the head outline at height y (0 above the crown and below the chin).
    double headHalfWidthAt(double y) const;
};

FaceGeometry faceGeometry(const SynthIdentity& identity);

} // namespace coart
