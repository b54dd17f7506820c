#include "core/synth/MuscleEffects.h"

#include "core/Error.h"
#include "core/model/FaceTemplate.h"
#include "core/model/RegionMask.h"
#include "core/synth/NeutralFace.h"
#include "core/synth/SynthRandom.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace coart {

namespace {

// Indices of the default template's regions (FaceTemplate.cpp), looked up by name once.
enum RegionSlot { kForeheadLeft, kBrowCentre, kForeheadRight, kEyeLeft, kEyeRight, kNose, kMouthLeft, kMouthRight, kChin, kSlots };
const char* const kRegionNames[kSlots] = {"forehead-left", "brow-centre", "forehead-right", "eye-left", "eye-right",
                                          "nose", "mouth-left", "mouth-right", "chin"};

// The window of a region rises from 0 at kMargin canonical pixels inside its mask edge to 1 at kMargin + kRamp,
// so nothing leaks out of the mask (bilinear resampling spreads less than the margin) and no feature is torn
// where the window crosses it.
constexpr double kMargin = 2.5, kRamp = 9.0;

double ease(double v) { return v * v * (3 - 2 * v); }                         // smoothstep: slow start and end
double pw(double v, double g) { return std::pow(std::max(0.0, v), g); }
double ramp(double v, double from) { return std::clamp((v - from) / (1 - from), 0.0, 1.0); } // engages late

} // namespace

MuscleEffects::MuscleEffects(const SynthIdentity& identity, const FaceGeometry& geometry, int k)
    : k_(k), identity_(identity), g_(geometry)
{
    if (k < 1)
        throw Error("muscle effects: raster scale must be at least 1");
    const FaceTemplate t = defaultTemplate();
    if (t.muscles.size() != kSynthMuscles)
        throw Error("muscle effects: the default template has " + std::to_string(t.muscles.size()) + " muscles, the synthetic actor " +
                    std::to_string(kSynthMuscles));
    const cv::Size size = frameSize();
    for (int r = 0; r < kSlots; ++r) {
        const int index = t.regionIndex(kRegionNames[r]);
        if (index < 0)
            throw Error(std::string("muscle effects: the default template has no region \"") + kRegionNames[r] + "\"");
        cv::Mat1f distance; // raster pixels to the nearest pixel outside the mask
        cv::distanceTransform(regionMask(t.regions[static_cast<std::size_t>(index)], size), distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
        cv::Mat1f window(size);
        for (int i = 0; i < size.area(); ++i) {
            const double u = std::clamp((distance(i) / k - kMargin) / kRamp, 0.0, 1.0);
            window(i) = static_cast<float>(u * u * (3 - 2 * u));
        }
        windows_.push_back(window);
        boxes_.push_back(cv::boundingRect(window > 0));
        regionMuscles_.push_back(t.regions[static_cast<std::size_t>(index)].muscles);
    }
    for (const auto& m : t.muscles)
        muscleNames_.push_back(m.name);
    chinTexture_ = smoothNoise(size, 2.2 * k, synthrandom::mix(identity.textureSeed, 9));
}

// What the muscles of one region do at these levels: a list of pulls and creases (canonical pixels).
void MuscleEffects::regionWork(int region, const MuscleLevels& v, Work& w) const
{
    const double cx = g_.frame.width / 2.0;
    const double wd = identity_.wrinkleDepth;
    auto mirror = [&](cv::Point2d p, double side) { return cv::Point2d(cx + side * (p.x - cx), p.y); };
    switch (region) {
    case kForeheadLeft:
    case kForeheadRight: {
        // Frontalis (lateral): lifts the outer brow and the forehead skin, which folds into horizontal lines;
        // the lines appear one after another as the contraction grows (lowest first).
        const double side = region == kForeheadLeft ? 1 : -1; // mirror image-left geometry for the right
        const double f = v[region == kForeheadLeft ? 0 : 2];
        // The brows themselves lie below the forehead masks (at canonical::kBrowY); pulling them from inside
        // the window would tear them, so the lift acts on the forehead skin above them.
        const double lift = 5.5 * pw(f, 0.8);
        w.pulls.push_back({mirror({38, 34}, side), 17, 10, {0, -lift}});
        w.pulls.push_back({mirror({40, 22}, side), 18, 9, {0, -0.5 * lift}});
        for (int i = 0; i < 3; ++i) {
            const double depth = 0.30 * wd * pw(ramp(f, 0.1 + 0.15 * i), 1.3);
            const double y = 42 - 9.5 * i - 0.35 * lift;
            const cv::Point2d a = mirror({17.0 + 2 * i, y + 1}, side), b = mirror({62 - 1.5 * i, y - 1.5}, side);
            w.creases.push_back({a, b, side * 2.0, 0.8 + 0.5 * (1 - f), depth});
        }
        break;
    }
    case kBrowCentre: {
        // Frontalis (centre) lifts the inner brows and folds the central forehead; the corrugator pulls the inner
        // brows together and down and cuts vertical lines between them. Together (the "sad" brow) the inner ends
        // go up and together and the central lines bow down in the middle — not the sum of the two alone.
        const double f = v[1], c = v[3];
        for (double side : {1.0, -1.0}) {
            const cv::Point2d inner = mirror(g_.brow[0].inner, side); // near the window's edge: pulled gently
            const cv::Point2d move(side * 4.5 * pw(c, 0.9) * (1 - 0.25 * f), -6.5 * pw(f, 0.85) * (1 - 0.35 * c) + 4.0 * pw(c, 0.9) * (1 - 0.55 * f));
            w.pulls.push_back({{inner.x - side * 3, inner.y - 3}, 8, 6, move * 0.8});
            const cv::Point2d glabella1 = mirror({76.5, 46}, side), glabella2 = mirror({77.5 + 2.5 * f * c, 62}, side);
            w.creases.push_back({glabella1, glabella2, 0, 0.7, 0.42 * wd * pw(ramp(c, 0.1), 1.4)});
        }
        w.pulls.push_back({{cx, 36}, 13, 13, {0, -4.0 * pw(f, 0.9)}});
        for (int i = 0; i < 3; ++i) {
            const double depth = 0.28 * wd * pw(ramp(f, 0.12 + 0.12 * i), 1.3) * (1 - 0.3 * c);
            const double y = 42 - 9 * i - 2.5 * f;
            w.creases.push_back({{64.5 + 1.5 * i, y}, {95.5 - 1.5 * i, y}, -1.5 + 5.0 * f * c, 0.8 + 0.4 * (1 - f), depth});
        }
        break;
    }
    case kEyeLeft:
    case kEyeRight: {
        // Orbicularis oculi squeezes: the lower lid rises, the outer corner is drawn in, the cheek pushes up and
        // crow's feet fan out from the outer corner. The eyelid slides down over the eye; with a squint it meets
        // the raised lower lid sooner (handled in the lid map).
        const int e = region == kEyeLeft ? 0 : 1;
        const EyeShape& eye = g_.eye[e];
        const double s = v[e == 0 ? 4 : 5], b = v[e == 0 ? 6 : 7];
        w.eye = e;
        w.squint = s;
        w.blink = b;
        const double side = eye.side;
        w.pulls.push_back({{eye.outerX(), eye.centre.y}, 5, 4, {-side * 2.5 * ease(s), -0.6 * s}});
        w.pulls.push_back({{eye.centre.x, eye.centre.y + 13}, 12, 6, {0, -3.2 * pw(s, 0.9)}});
        w.pulls.push_back({{eye.centre.x + side * 4, eye.centre.y - 17}, 13, 4, {0, 2.2 * pw(s, 1.2)}});
        for (int i = -1; i <= 1; ++i) {
            const cv::Point2d a(eye.outerX() + side * 2.5, eye.centre.y + 2.5 * i);
            const cv::Point2d b2(eye.outerX() + side * (10 - std::abs(i)), eye.centre.y + 6.5 * i + 1);
            w.creases.push_back({a, b2, 0.8 * i, 0.65, 0.38 * wd * pw(ramp(s, 0.15 + 0.1 * std::abs(i)), 1.4)});
        }
        const double under = eye.centre.y + eye.lower + 4.5 - 2.0 * s;
        w.creases.push_back({{eye.centre.x - 0.75 * eye.halfWidth, under}, {eye.centre.x + 0.75 * eye.halfWidth, under}, 2.0, 0.8,
                             0.25 * wd * pw(ramp(s, 0.2), 1.2)});
        break;
    }
    case kNose: {
        // Levator labii superioris alaeque nasi: the alae and nostrils are drawn up, the tip lifts a little and
        // the skin of the bridge bunches into oblique "bunny lines" and a fold across the root.
        const double l = v[8];
        for (double side : {-1.0, 1.0}) {
            w.pulls.push_back({{cx + side * g_.noseHalfWidth, g_.noseTip.y - 2}, 6, 5, {side * 1.2 * l, -4.5 * pw(l, 0.9)}});
            for (int i = 0; i < 3; ++i) {
                const double depth = 0.36 * wd * pw(ramp(l, 0.1 + 0.12 * i), 1.3);
                w.creases.push_back({{cx + side * 2.5, 84.0 + 4 * i}, {cx + side * 10.5, 89.0 + 4.5 * i}, -side * 0.8, 0.65, depth});
            }
        }
        w.pulls.push_back({{cx, g_.noseTip.y - 1}, 5, 4, {0, -1.8 * l}});
        w.pulls.push_back({{cx, 90}, 8, 9, {0, -1.5 * l}});
        w.creases.push_back({{cx - 6, 81}, {cx + 6, 81}, -1, 0.7, 0.25 * wd * pw(l, 2)});
        break;
    }
    case kMouthLeft:
    case kMouthRight: {
        // One side of the mouth: zygomaticus major pulls the corner up and out, deepens the nasolabial fold and
        // lifts the cheek; the buccinator pulls the corner in and presses the lips thin (a dimple at the corner);
        // the depressor pulls the corner down with a marionette line. Their pulls interact: the buccinator
        // damps the smile's lift, zygomaticus and depressor oppose and partly cancel.
        // With the jaw (lips-apart), the lower lip slides down away from the upper one (the jaw map in render())
        // and the corner follows a little down and in; a smile still lifts the corner of an open mouth (a laugh).
        const bool left = region == kMouthLeft;
        const double side = left ? -1 : 1; // direction "out" (towards the cheek)
        const double z = v[left ? 9 : 10], bu = v[left ? 11 : 12], dp = v[left ? 13 : 14], j = v[left ? 16 : 17];
        const cv::Point2d corner(g_.mouthCentre.x + side * g_.mouthHalfWidth, g_.mouthCentre.y);
        const double mx = side * (5.5 * ease(z) * (1 - 0.35 * bu) - 4.2 * pw(bu, 1.1) * (1 - 0.3 * z) + 1.0 * dp - 1.2 * j);
        const double my = -5.5 * pw(z, 0.9) * (1 - 0.5 * bu) * (1 - 0.4 * dp) + 5.5 * pw(dp, 0.9) * (1 - 0.5 * z) + 2.5 * pw(j, 0.9);
        w.gap = j;
        w.pulls.push_back({corner, 8, 7, {0.6 * mx, 0.6 * my}});
        w.pulls.push_back({{corner.x - side * 3, corner.y}, 12, 9, {0.55 * mx, 0.55 * my}});
        w.pulls.push_back({{corner.x - side * 9, corner.y - 3.5}, 8, 3, {0, 1.3 * bu}});
        w.pulls.push_back({{corner.x - side * 9, corner.y + 4.5}, 8, 3, {0, -1.6 * bu}});
        w.pulls.push_back({{corner.x + side * 5, corner.y - 15}, 10, 7, {side * 1.0 * z, -4.0 * pw(z, 1.1)}});
        const double fold = 0.26 * wd * pw(ramp(z, 0.1), 1.3) * (1 + 0.35 * bu);
        const cv::Point2d na(g_.mouthCentre.x + side * (g_.noseHalfWidth + 3 + 1.5 * z), g_.noseTip.y + 3);
        const cv::Point2d nb(corner.x + side * (5 + 2 * z), corner.y + 9);
        w.creases.push_back({na, nb, -side * 3.5, 1.7, fold});
        w.creases.push_back({{corner.x + side * 2.5, corner.y - 4.5}, {corner.x + side * 3.2, corner.y + 4.5}, side * 0.8, 0.75,
                             0.38 * wd * pw(ramp(bu, 0.1), 1.5)});
        w.creases.push_back({{corner.x + side * 1.0, corner.y + 4}, {corner.x + side * 3.5, corner.y + 16}, side * 1.0, 0.9,
                             0.32 * wd * pw(ramp(dp, 0.1), 1.4)});
        break;
    }
    case kChin: {
        // Mentalis: the chin boss pushes up, the skin dimples ("peau d'orange") and the fold under the lip deepens.
        // The jaw's drop (AU26/27) carries the chin down and stretches the fold flat; against the mentalis the two
        // partly cancel (a pout while talking).
        const double m = v[15], j = v[18];
        // Speech opens the jaw a third of the way or less, so the drop is steep at low levels (a power under 1).
        w.pulls.push_back({{cx, g_.chin.y - 14}, 14, 8, {0, -5.5 * pw(m, 0.9) + 10.0 * pw(j, 0.8) * (1 - 0.4 * m)}});
        // AU17 is plain to see by mid intensity (FACS level C): the fold and the dimpling grow about linearly
        // from a low onset rather than appearing only near full actuation.
        w.pulls.push_back({{cx, g_.mouthCentre.y + g_.lowerLip + 8}, 12, 4, {0, -2.5 * m + 6.0 * pw(j, 0.8)}});
        w.creases.push_back({{cx - 12, g_.mouthCentre.y + g_.lowerLip + 13}, {cx + 12, g_.mouthCentre.y + g_.lowerLip + 13}, -2.0, 1.2,
                             0.7 * wd * ramp(m, 0.05) * (1 - 0.6 * j)});
        // The dropped jaw's shadow under the chin boss and the lit, stretched skin above it.
        w.creases.push_back({{cx - 16, g_.chin.y - 5}, {cx + 16, g_.chin.y - 5}, 2.5, 2.2, 0.5 * wd * pw(j, 0.9)});
        w.chinTexture = 0.2 * wd * pw(m, 1.2);
        break;
    }
    default: break;
    }
}

void MuscleEffects::render(int region, const Work& w, cv::Mat2f& disp, cv::Mat1f& shade) const
{
    const cv::Rect box = boxes_[static_cast<std::size_t>(region)];
    const double k = k_;
    cv::Mat2f d(box.size(), cv::Vec2f(0, 0));
    cv::Mat1f s(box.size(), 0.0f);
    auto clip = [&](double x0, double y0, double x1, double y1) {
        const cv::Rect r(cvFloor(x0 * k) - box.x, cvFloor(y0 * k) - box.y, cvCeil((x1 - x0) * k) + 2, cvCeil((y1 - y0) * k) + 2);
        return r & cv::Rect(0, 0, box.width, box.height);
    };
    for (const Pull& p : w.pulls) {
        if (std::abs(p.move.x) + std::abs(p.move.y) < 1e-6)
            continue;
        const cv::Rect r = clip(p.centre.x - 3 * p.rx, p.centre.y - 3 * p.ry, p.centre.x + 3 * p.rx, p.centre.y + 3 * p.ry);
        for (int y = r.y; y < r.y + r.height; ++y)
            for (int x = r.x; x < r.x + r.width; ++x) {
                const double px = (x + box.x) / k - p.centre.x, py = (y + box.y) / k - p.centre.y;
                const double f = std::exp(-0.5 * (px * px / (p.rx * p.rx) + py * py / (p.ry * p.ry)));
                d(y, x) += cv::Vec2f(static_cast<float>(p.move.x * f * k), static_cast<float>(p.move.y * f * k));
            }
    }
    for (const Crease& c : w.creases) {
        if (c.depth < 1e-6)
            continue;
        const cv::Point2d ab = c.b - c.a;
        const double len = std::hypot(ab.x, ab.y);
        const cv::Point2d u = ab / len, n(-u.y, u.x);
        const double m = std::abs(c.sag) + 4 * c.width + 1;
        const cv::Rect r = clip(std::min(c.a.x, c.b.x) - m, std::min(c.a.y, c.b.y) - m, std::max(c.a.x, c.b.x) + m, std::max(c.a.y, c.b.y) + m);
        for (int y = r.y; y < r.y + r.height; ++y)
            for (int x = r.x; x < r.x + r.width; ++x) {
                const cv::Point2d q((x + box.x) / k - c.a.x, (y + box.y) / k - c.a.y);
                const double t = (q.x * u.x + q.y * u.y) / len;
                if (t <= 0 || t >= 1)
                    continue;
                const double bow = 4 * t * (1 - t);
                const double across = q.x * n.x + q.y * n.y - c.sag * bow;
                const double taper = std::sqrt(bow);
                // A groove (dark) with the lit lip of skin on one side: the fold's cross-section.
                const double a = across / c.width;
                const double profile = -std::exp(-0.5 * a * a) + 0.45 * std::exp(-0.5 * (a + 2.2) * (a + 2.2));
                s(y, x) += static_cast<float>(c.depth * taper * profile);
            }
    }
    if (w.chinTexture > 0) {
        const cv::Point2d centre(g_.frame.width / 2.0, g_.chin.y - 13);
        for (int y = 0; y < box.height; ++y)
            for (int x = 0; x < box.width; ++x) {
                const double px = (x + box.x) / k - centre.x, py = (y + box.y) / k - centre.y;
                s(y, x) += static_cast<float>(w.chinTexture * chinTexture_(y + box.y, x + box.x) *
                                              std::exp(-0.5 * (px * px / 144 + py * py / 49)));
            }
    }
    if (w.eye >= 0 && (w.gaze.x != 0 || w.gaze.y != 0)) {
        // The gaze map: inside the eye opening the eyeball turns, so the iris and the sclera around it slide by the
        // gaze, fully at the middle of the opening and not at all at the lid lines and corners (the lids stay where
        // they are). A closing lid covers what it slides over, so the gaze fades with the closure.
        const EyeShape& e = g_.eye[w.eye];
        const double open = 1 - std::min(1.0, w.blink + 0.5 * w.squint);
        const cv::Rect r = clip(e.centre.x - e.halfWidth, e.centre.y - e.upper, e.centre.x + e.halfWidth, e.centre.y + e.lower);
        for (int x = r.x; x < r.x + r.width; ++x) {
            const double cxp = (x + box.x) / k;
            const double t = e.t(cxp);
            if (std::abs(t) >= 1)
                continue;
            const double yt = e.top(cxp), yb = e.bottom(cxp);
            for (int y = r.y; y < r.y + r.height; ++y) {
                const double v = ((y + box.y) / k - yt) / (yb - yt);
                if (v <= 0 || v >= 1)
                    continue;
                const double f = open * (1 - t * t) * std::min(1.0, 6 * v * (1 - v));
                d(y, x) += cv::Vec2f(static_cast<float>(w.gaze.x * f * k), static_cast<float>(w.gaze.y * f * k));
            }
        }
    }
    if (w.eye >= 0 && (w.squint > 0 || w.blink > 0)) {
        // The lid map (a sphincter's slide rather than a pull): the upper lid's skin between crease and lash
        // line stretches down to the current lid edge and covers the eye; below the edge the eye is unchanged.
        // The lower lid rises the same way from below. Content sampled from `src` moves by y - src.
        const EyeShape& e = g_.eye[w.eye];
        const double lower = 0.55 * ease(w.squint);
        const double close = std::min(1.0, 0.12 * w.squint + pw(w.blink, 1.1) * (1 - 0.12 * w.squint));
        const cv::Rect r = clip(e.centre.x - e.halfWidth, e.centre.y - e.upper - e.lidBand - 2, e.centre.x + e.halfWidth,
                                e.centre.y + e.lower + 7);
        for (int x = r.x; x < r.x + r.width; ++x) {
            const double cxp = (x + box.x) / k;
            const double t = e.t(cxp);
            if (std::abs(t) >= 1)
                continue;
            const double round = std::sqrt(1 - t * t);
            const double yt = e.top(cxp), yb = e.bottom(cxp);
            const double yc = yt - e.lidBand * round - 1.0, yk = yb + 5.0 * round + 0.5;
            const double le = yb - lower * (yb - yt);
            const double ue = yt + close * (le - yt);
            for (int y = r.y; y < r.y + r.height; ++y) {
                const double cy = (y + box.y) / k;
                double src = cy;
                if (cy >= yc && cy <= ue && ue > yt)
                    src = yc + (cy - yc) * (yt - yc) / (ue - yc);
                else if (cy >= le && cy <= yk && le < yb)
                    src = yk - (yk - cy) * (yk - yb) / (yk - le);
                d(y, x)[1] += static_cast<float>((cy - src) * k);
            }
        }
    }
    if (w.gap > 0) {
        // The jaw map (like the lid map, a slide rather than a pull): below the line between the lips the content
        // moves down by the opening D(x), widest at the middle of the mouth and nothing at its corners; the gap
        // that opens shows the mouth's dark inside (the line's own shadow, darkened), and the skin below the
        // lower lip is compressed back to rest within kJawReach.
        constexpr double kOpening = 9.0, kJawReach = 24.0;
        const double cxm = g_.mouthCentre.x, half = g_.mouthHalfWidth;
        const cv::Rect r = clip(cxm - half, g_.mouthCentre.y - 2, cxm + half, g_.mouthCentre.y + kOpening + kJawReach + 2);
        for (int x = r.x; x < r.x + r.width; ++x) {
            const double t = ((x + box.x) / k - cxm) / half;
            if (std::abs(t) >= 1)
                continue;
            const double line = g_.mouthCentre.y + 0.6 * (1 - t * t); // as NeutralFace draws it
            const double open = kOpening * pw(w.gap, 0.9) * std::pow(1 - t * t, 0.7);
            const double lipEnd = line + open + g_.lowerLip + 2, end = line + open + kJawReach;
            for (int y = r.y; y < r.y + r.height; ++y) {
                const double cy = (y + box.y) / k;
                if (cy < line)
                    continue;
                double src = cy;
                if (cy <= line + open) {
                    src = line;
                    const double inside = std::clamp(cy - line, 0.0, 1.0) * std::clamp(line + open - cy + 0.5, 0.0, 1.0);
                    s(y, x) += static_cast<float>(-0.7 * inside * std::min(1.0, open / 2.0));
                } else if (cy < end) {
                    const double u = std::clamp((cy - lipEnd) / (end - lipEnd), 0.0, 1.0);
                    src = cy - open * (1 - u * u * (3 - 2 * u));
                }
                d(y, x)[1] += static_cast<float>((cy - src) * k);
            }
        }
    }
    // Confine everything to the region's window, then add into the frame's fields.
    const cv::Mat1f& win = windows_[static_cast<std::size_t>(region)];
    cv::Mat2f dOut = disp(box);
    cv::Mat1f sOut = shade(box);
    for (int y = 0; y < box.height; ++y)
        for (int x = 0; x < box.width; ++x) {
            const float a = win(y + box.y, x + box.x);
            dOut(y, x) += d(y, x) * a;
            sOut(y, x) += s(y, x) * a;
        }
}

std::vector<cv::Rect> MuscleEffects::apply(const MuscleLevels& levels, cv::Mat2f& displacement, cv::Mat1f& shade,
                                           cv::Point2d gaze) const
{
    if (displacement.size() != frameSize() || shade.size() != frameSize())
        throw Error("muscle effects: field size does not match the canonical raster");
    for (int m = 0; m < kSynthMuscles; ++m)
        if (!(levels[static_cast<std::size_t>(m)] >= 0 && levels[static_cast<std::size_t>(m)] <= 1))
            throw Error("synth: level of muscle " + std::to_string(m) + " (" + muscleNames_[static_cast<std::size_t>(m)] +
                        ") is " + std::to_string(levels[static_cast<std::size_t>(m)]) + ", outside [0,1]");
    std::vector<cv::Rect> touched;
    for (int r = 0; r < kSlots; ++r) {
        bool active = false;
        for (int m : regionMuscles_[static_cast<std::size_t>(r)])
            active = active || levels[static_cast<std::size_t>(m)] > 0;
        const bool eye = r == kEyeLeft || r == kEyeRight;
        const bool looking = eye && (gaze.x != 0 || gaze.y != 0);
        if (!active && !looking)
            continue;
        Work w;
        regionWork(r, levels, w);
        if (looking) {
            w.eye = r == kEyeLeft ? 0 : 1;
            w.gaze = gaze;
        }
        render(r, w, displacement, shade);
        touched.push_back(boxes_[static_cast<std::size_t>(r)]);
    }
    return touched;
}

} // namespace coart
