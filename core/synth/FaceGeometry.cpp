#include "core/synth/FaceGeometry.h"

#include "core/model/CanonicalFace.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace coart {

double EyeShape::top(double x) const
{
    const double u = t(x);
    // The highest point of the upper lid sits a little towards the inner corner, as on real eyes.
    const double skew = 1.0 - 0.12 * u * side;
    return centre.y - upper * skew * std::pow(std::max(0.0, 1.0 - u * u), 0.7);
}

double EyeShape::bottom(double x) const
{
    const double u = t(x);
    return centre.y + lower * std::pow(std::max(0.0, 1.0 - u * u), 0.9);
}

cv::Point2d BrowShape::at(double s) const
{
    const cv::Point2d chord = inner + (outer - inner) * s;
    // Arch peaking two thirds of the way out.
    const double peak = std::sin(std::numbers::pi * std::min(1.0, s * 0.75));
    return {chord.x, chord.y - arch * peak};
}

double FaceGeometry::headHalfWidthAt(double y) const
{
    constexpr double kWidest = 80, kCrown = -48;
    const double chinY = chin.y + 2;
    if (y < kCrown || y > chinY)
        return 0;
    if (y <= kWidest) {
        const double n = (kWidest - y) / (kWidest - kCrown);
        return headHalfWidth * std::sqrt(std::max(0.0, 1 - n * n));
    }
    const double n = (y - kWidest) / (chinY - kWidest);
    // Jaw and chin: a superellipse whose exponent sets how full the jaw stays before it rounds into the chin
    // (a low exponent gives a narrow, tapered chin).
    const double e = 3.4 - 1.4 * jawTaper;
    return headHalfWidth * std::sqrt(std::max(0.0, 1 - std::pow(n, e)));
}

FaceGeometry faceGeometry(const SynthIdentity& p)
{
    FaceGeometry g;
    const double w = canonical::kWidth, h = canonical::kHeight;
    g.frame = {canonical::kWidth, canonical::kHeight};
    g.headHalfWidth = 0.47 * w * p.faceWidth;
    g.jawTaper = p.jawTaper;
    g.hairlineY = p.hairline * h;
    const cv::Point2d eyeAnchor[2] = {canonical::kEyeLeft, canonical::kEyeRight};
    for (int i = 0; i < 2; ++i) {
        const double side = i == 0 ? -1 : 1;
        EyeShape& e = g.eye[i];
        e.side = side;
        e.centre = {eyeAnchor[i].x * w + side * p.eyeDx * w, (eyeAnchor[i].y + p.eyeDy) * h};
        // Corners at kEyeLeftOuter/Inner: half the corner distance, scaled by the identity's eye size.
        e.halfWidth = 0.5 * (canonical::kEyeLeftInner.x - canonical::kEyeLeftOuter.x) * w * (0.85 + 0.15 * p.eyeSize);
        e.upper = 6.2 * p.eyeSize;
        e.lower = 4.0 * p.eyeSize;
        e.lidBand = 4.5;
        BrowShape& b = g.brow[i];
        const double browY = (canonical::kBrowY + p.browDy) * h;
        b.inner = {e.centre.x - side * 0.62 * e.halfWidth * 1.6, browY + 1.5};
        b.outer = {e.centre.x + side * 1.15 * e.halfWidth, browY + 2.0};
        b.arch = 3.2 * p.browArch;
        b.thickness = 4.0 * p.browThickness;
    }
    g.noseTip = {canonical::kNoseTip.x * w, (canonical::kNoseTip.y + p.noseLength) * h};
    g.noseHalfWidth = 10.0 * p.noseWidth;
    g.mouthCentre = {canonical::kMouthCentre.x * w, (canonical::kMouthCentre.y + p.mouthDy) * h};
    g.mouthHalfWidth = (canonical::kMouthRight.x - canonical::kMouthCentre.x) * w * p.mouthWidth;
    g.upperLip = 5.4 * p.lipFullness;
    g.lowerLip = 7.2 * p.lipFullness;
    g.chin = {canonical::kChin.x * w, canonical::kChin.y * h};
    return g;
}

} // namespace coart
