#include "core/synth/NeutralFace.h"

#include "core/synth/SynthRandom.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace coart {

namespace {

double smoothstep(double e0, double e1, double x)
{
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

double gauss2(double dx, double dy, double sx, double sy) { return std::exp(-0.5 * (dx * dx / (sx * sx) + dy * dy / (sy * sy))); }

cv::Vec3d mix(const cv::Vec3d& a, const cv::Vec3d& b, double t) { return a * (1 - t) + b * t; }

// Distance (pixels, signed: + below) from a point to a brow centre line, and the position s along it.
void browCoordinates(const BrowShape& b, cv::Point2d p, double& across, double& s)
{
    s = std::clamp((p.x - b.inner.x) / (b.outer.x - b.inner.x), -0.2, 1.2);
    across = p.y - b.at(std::clamp(s, 0.0, 1.0)).y;
}

} // namespace

SynthRaster makeSynthRaster(int k)
{
    SynthRaster r;
    r.k = k;
    r.origin = {-24, -64};
    r.size = {208 * k, 328 * k};
    r.face = cv::Rect(24 * k, 64 * k, 160 * k, 200 * k);
    return r;
}

cv::Mat1f smoothNoise(cv::Size size, double scale, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    // Coarse lattice of uniform values, upsampled with cubic interpolation: cheap and deterministic.
    const int cw = std::max(2, static_cast<int>(std::ceil(size.width / scale)) + 3);
    const int ch = std::max(2, static_cast<int>(std::ceil(size.height / scale)) + 3);
    cv::Mat1f coarse(ch, cw);
    for (int i = 0; i < cw * ch; ++i)
        coarse(i) = static_cast<float>(2 * synthrandom::uniform(rng) - 1);
    cv::Mat1f fine;
    cv::resize(coarse, fine, cv::Size(cvRound(cw * scale), cvRound(ch * scale)), 0, 0, cv::INTER_CUBIC);
    return fine(cv::Rect(0, 0, size.width, size.height)).clone();
}

cv::Mat4f paintNeutralFace(const SynthIdentity& id, const FaceGeometry& g, const SynthRaster& r)
{
    const double k = r.k;
    const cv::Mat1f blotch = smoothNoise(r.size, 9 * k, synthrandom::mix(id.textureSeed, 1));
    const cv::Mat1f pores = smoothNoise(r.size, 0.8 * k, synthrandom::mix(id.textureSeed, 2));
    const cv::Mat1f strands = smoothNoise(r.size, 1.2 * k, synthrandom::mix(id.textureSeed, 3));
    const cv::Mat1f hairFlow = smoothNoise(r.size, 14 * k, synthrandom::mix(id.textureSeed, 4));
    const double cx = g.frame.width / 2.0;
    const cv::Vec3d lightDir = cv::normalize(cv::Vec3d(0.55 * id.lightSide, -0.45, 1.0));
    const cv::Vec3d sclera(0.86, 0.89, 0.93);
    cv::Mat4f out(r.size, cv::Vec4f(0, 0, 0, 0));

    for (int qy = 0; qy < r.size.height; ++qy)
        for (int qx = 0; qx < r.size.width; ++qx) {
            const cv::Point2d p = r.toCanonical(qx, qy);
            const double x = p.x, y = p.y;
            const double hw = g.headHalfWidthAt(y);
            const double ax = std::abs(x - cx);
            const float nb = blotch(qy, qx), np = pores(qy, qx);

            // Coverage of head (face + skull), ears and neck, anti-aliased over a raster pixel.
            const double aa = 1.0 / k;
            const double headCover = hw > 0 ? smoothstep(-aa, aa, hw - ax) : 0.0;
            const double earCx = g.headHalfWidth * 0.97;
            const double earD = gauss2(ax - earCx, y - 88, 6.5, 17);
            const double earCover = smoothstep(0.45, 0.55, earD);
            const double neckW = 28 + 6 * smoothstep(240, 180, y);
            const double neckCover = y > 150 ? smoothstep(-aa, aa, neckW - ax) : 0.0;
            // Hair: above a hairline that drops towards the temples, and a little volume above the skull.
            const double rx = ax / g.headHalfWidth;
            const double hairline = g.hairlineY + 40 * std::pow(rx, 3) + 3 * hairFlow(qy, qx);
            const double hairVolume = smoothstep(-aa, aa, (g.headHalfWidth + 7) * std::sqrt(std::max(0.0, 1 - std::pow((std::min(y, 75.0) - 75) / 131.0, 2))) - ax);
            const double hairCover = (y < hairline ? 1.0 : smoothstep(hairline + 1.5, hairline, y)) * std::max(hairVolume * (y < 70 ? 1.0 : 0.0), headCover) * smoothstep(64, 44, y);
            const double alpha = std::clamp(std::max({headCover, earCover, neckCover, hairCover}), 0.0, 1.0);
            if (alpha <= 0) // background is drawn per image, not on the head raster
                continue;

            // Skin: tone, blotches, pores, ellipsoid shading under the baked key light.
            cv::Vec3d skin = id.skin * (1 + id.textureAmplitude * (0.9 * nb + 0.5 * np));
            const double nx = (x - cx) / (g.headHalfWidth * 1.08), ny = (y - 85) / 150.0;
            const double nz = std::sqrt(std::max(0.02, 1 - nx * nx - ny * ny));
            const double lambert = std::max(0.0, nx * lightDir[0] + ny * lightDir[1] + nz * lightDir[2]);
            double shade = 0.58 + 0.47 * lambert;
            if (y > 150 && headCover < 0.5)
                shade *= 0.72 - 0.12 * smoothstep(150, 200, y); // neck in the jaw's shadow
            if (earCover > 0 && headCover < 0.5)
                shade *= 0.85 - 0.15 * gauss2(ax - earCx, y - 88, 3, 10);

            // Features, from large to small.
            // Eye sockets and the brow ridge.
            for (const auto& e : g.eye) {
                shade *= 1 - 0.10 * gauss2(x - e.centre.x, y - e.centre.y + 2, 16, 8);
            }
            // Nose: side shadows on the side away from the light, highlight on the bridge and tip.
            {
                const double bridge = smoothstep(70, 85, y) * smoothstep(g.noseTip.y + 2, g.noseTip.y - 8, y);
                const double off = x - cx;
                shade *= 1 - 0.16 * bridge * gauss2(std::abs(off) - 6.5, 0, 2.6, 1) * (1 + 0.5 * id.lightSide * (off < 0 ? 1 : -1));
                shade *= 1 + 0.08 * bridge * gauss2(off - 1.5 * id.lightSide, 0, 2.0, 1);
                shade *= 1 + 0.10 * gauss2(off, y - (g.noseTip.y - 4), 3.2, 2.6);
                shade *= 1 - 0.20 * gauss2(off, y - (g.noseTip.y + 4), 7, 1.8); // under the tip
                for (double s : {-1.0, 1.0}) {
                    const double alaX = cx + s * g.noseHalfWidth, alaY = g.noseTip.y - 2;
                    const double ring = std::hypot((x - alaX) / 5.0, (y - alaY) / 4.6);
                    shade *= 1 - 0.13 * std::exp(-std::pow((ring - 1) / 0.25, 2)) * smoothstep(alaY - 5, alaY + 2, y);
                    const double nost = std::hypot((x - (cx + s * 0.5 * g.noseHalfWidth)) / 3.0, (y - (g.noseTip.y + 1.5)) / 1.6);
                    shade *= 1 - 0.65 * smoothstep(1.2, 0.6, nost);
                }
            }
            // Philtrum and the faint neutral nasolabial folds.
            {
                const double py = smoothstep(g.noseTip.y + 3, g.noseTip.y + 7, y) * smoothstep(g.mouthCentre.y - 2, g.mouthCentre.y - 6, y);
                shade *= 1 - 0.07 * py * (gauss2(x - cx - 3, 0, 1.0, 1) + gauss2(x - cx + 3, 0, 1.0, 1));
                shade *= 1 + 0.05 * py * gauss2(x - cx, 0, 1.8, 1); // the lit groove between the ridges
                for (double s : {-1.0, 1.0}) {
                    const cv::Point2d a(cx + s * (g.noseHalfWidth + 2), g.noseTip.y + 2);
                    const cv::Point2d b(cx + s * (g.mouthHalfWidth + 4), g.mouthCentre.y + 8);
                    const double t = std::clamp((y - a.y) / (b.y - a.y), 0.0, 1.0);
                    const double lx = a.x + (b.x - a.x) * t + s * 3.0 * std::sin(3.14159 * t);
                    if (y > a.y && y < b.y)
                        shade *= 1 - 0.06 * id.wrinkleDepth * gauss2(x - lx, 0, 1.4, 1) * std::sin(3.14159 * t);
                }
            }
            // Chin boss highlight and the shadow under the lower lip.
            shade *= 1 + 0.06 * gauss2(x - cx, y - (g.chin.y - 14), 12, 7);
            shade *= 1 - 0.10 * gauss2(x - cx, y - (g.mouthCentre.y + g.lowerLip + 5), 10, 2.5);
            // Jaw line shadow below the chin.
            if (y > g.chin.y - 4 && headCover < 1)
                shade *= 0.8;

            cv::Vec3d colour = skin * shade;

            // Cheeks a little warmer.
            for (double s : {-1.0, 1.0})
                colour = mix(colour, colour.mul(cv::Vec3d(0.94, 0.95, 1.05)), gauss2(x - cx - s * 34, y - 118, 12, 10));

            // Lips.
            {
                const double t = (x - g.mouthCentre.x) / g.mouthHalfWidth;
                if (std::abs(t) < 1.08) {
                    const double tc = std::min(1.0, std::abs(t));
                    const double bow = 1 - 0.35 * gauss2(t, 0, 0.13, 1) + 0.12 * gauss2(std::abs(t) - 0.3, 0, 0.15, 1);
                    const double top = g.mouthCentre.y - g.upperLip * bow * std::pow(1 - tc * tc, 0.55);
                    const double line = g.mouthCentre.y + 0.6 * (1 - tc * tc);
                    const double bottom = g.mouthCentre.y + g.lowerLip * std::pow(1 - tc * tc, 0.6);
                    const double inLip = smoothstep(top - 0.6, top + 0.6, y) * smoothstep(bottom + 0.6, bottom - 0.6, y);
                    if (inLip > 0) {
                        const bool upper = y < line;
                        cv::Vec3d lip = id.lips * (1 + 0.5 * id.textureAmplitude * np);
                        lip *= upper ? 0.80 : 1.0 + 0.12 * gauss2(0, y - (line + 0.45 * (bottom - line)), 1, 1.6);
                        colour = mix(colour, lip * (0.6 + 0.45 * lambert), inLip);
                    }
                    // The dark line between the lips, deepest in the middle, and shadowed corners.
                    colour *= 1 - 0.75 * gauss2(0, y - line, 1, 0.55 + 0.25 * (1 - tc)) * smoothstep(1.08, 0.85, std::abs(t));
                }
                for (double s : {-1.0, 1.0})
                    colour *= 1 - 0.25 * gauss2(x - (g.mouthCentre.x + s * g.mouthHalfWidth), y - g.mouthCentre.y, 1.8, 1.4);
            }

            // Eyes: lid skin and crease, sclera with lid shadow, iris, pupil, highlight, lashes.
            for (const auto& e : g.eye) {
                const double t = e.t(x);
                if (std::abs(t) > 1.6 || std::abs(y - e.centre.y) > 14)
                    continue;
                const double tc = std::min(1.0, std::abs(t));
                const double top = e.top(x), bot = e.bottom(x);
                const double crease = e.centre.y - (e.upper + e.lidBand) * std::pow(1 - tc * tc, 0.5) - 0.5;
                colour *= 1 - 0.18 * gauss2(0, y - crease, 1, 0.9) * smoothstep(1.1, 0.7, std::abs(t)); // lid crease
                colour *= 1 + 0.05 * smoothstep(crease, top, y) * (y < top ? 1 : 0);                     // lit lid skin
                const double open = smoothstep(top - 0.5, top + 0.5, y) * smoothstep(bot + 0.5, bot - 0.5, y) * (std::abs(t) < 1 ? 1 : 0);
                if (open > 0) {
                    const double r = std::hypot(x - e.centre.x, y - e.centre.y);
                    const double irisR = 5.3 * e.upper / 6.2;
                    cv::Vec3d eye = sclera * (0.82 + 0.18 * smoothstep(1.0, 0.4, std::abs(t)));
                    if (r < irisR + 0.5) {
                        const double f = smoothstep(irisR + 0.5, irisR - 0.5, r);
                        cv::Vec3d iris = id.iris * (1 + 0.35 * strands(qy, qx)) * (0.7 + 0.3 * r / irisR);
                        iris *= 1 - 0.5 * gauss2(r - irisR, 0, 0.8, 1); // limbal ring
                        iris = mix(iris, cv::Vec3d(0.03, 0.03, 0.03), smoothstep(2.4, 1.8, r));
                        eye = mix(eye, iris, f);
                    }
                    eye = mix(eye, cv::Vec3d(1, 1, 1), 0.9 * gauss2(x - e.centre.x + 1.6, y - e.centre.y + 1.8, 0.8, 0.8));
                    eye *= 0.62 + 0.38 * smoothstep(top, top + 3.0, y); // the upper lid's shadow
                    colour = mix(colour, eye, open);
                }
                // Upper lash line sits on the lid's edge (just above the opening), thickest at the outer half.
                const double lash = gauss2(0, y - (top - 0.5), 1, 0.8 + 0.5 * smoothstep(-0.2, 1, t * e.side)) * smoothstep(1.15, 0.8, std::abs(t));
                colour = mix(colour, id.hair * 0.5, std::min(1.0, 1.1 * lash));
                colour *= 1 - 0.22 * gauss2(0, y - (bot + 0.6), 1, 0.6) * smoothstep(1.0, 0.6, std::abs(t)); // lower lid
            }

            // Brows: tapered hairy bands.
            for (const auto& b : g.brow) {
                double across = 0, s = 0;
                browCoordinates(b, p, across, s);
                if (s <= -0.15 || s >= 1.15)
                    continue;
                const double half = 0.5 * b.thickness * (1.0 - 0.55 * std::clamp(s, 0.0, 1.0));
                const double ends = smoothstep(-0.12, 0.05, s) * smoothstep(1.12, 0.9, s);
                const double cover = smoothstep(half + 0.7, half - 0.7, std::abs(across)) * ends * (0.72 + 0.28 * strands(qy, qx));
                colour = mix(colour, id.hair * 0.9 + skin * 0.1, std::clamp(cover, 0.0, 1.0));
            }

            // Hair over everything above the hairline.
            if (hairCover > 0) {
                const cv::Vec3d hair = id.hair * (0.75 + 0.35 * strands(qy, qx) + 0.2 * hairFlow(qy, qx)) * (0.7 + 0.4 * lambert);
                colour = mix(colour, hair, std::clamp(hairCover, 0.0, 1.0));
            }

            out(qy, qx) = cv::Vec4f(static_cast<float>(colour[0]), static_cast<float>(colour[1]), static_cast<float>(colour[2]),
                                    static_cast<float>(alpha));
        }
    return out;
}

} // namespace coart
