#include "core/synth/FaceRenderer.h"

#include "core/Error.h"
#include "core/model/CanonicalFace.h"
#include "core/synth/PoseTransform.h"
#include "core/synth/SynthRandom.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace coart {

namespace {

constexpr int kNoiseTableBits = 18;

cv::Size checkedSize(cv::Size s)
{
    if (s.width <= 0 || s.height <= 0 || s.width > 4096 || s.height > 4096)
        throw Error("synth: image size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                    " is invalid (each side must be 1..4096)");
    return s;
}

// Raster pixels per canonical pixel: about 1.5x the image's own scale, so remap and warp stay sharp.
int rasterScale(cv::Size image)
{
    const double s = kSynthFaceHeightShare * image.height / canonical::kHeight;
    return std::clamp(static_cast<int>(std::ceil(1.5 * s)), 1, 4);
}

cv::Mat3f paintBackground(const SynthIdentity& id, cv::Size size)
{
    const cv::Mat1f noise = smoothNoise(size, std::max(8.0, size.height / 6.0), synthrandom::mix(id.textureSeed, 7));
    cv::Mat3f bg(size);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const double v = 0.85 + 0.25 * (1.0 - static_cast<double>(y) / size.height) + 0.04 * noise(y, x);
            const double vignette = 1 - 0.25 * std::pow(std::abs(2.0 * x / size.width - 1), 2);
            const cv::Vec3d c = id.background * (v * vignette);
            bg(y, x) = cv::Vec3f(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
        }
    return bg;
}

} // namespace

FaceRenderer::FaceRenderer(const SynthIdentity& identity, cv::Size image, bool colour)
    : identity_(identity), geometry_(faceGeometry(identity)), size_(checkedSize(image)), colour_(colour),
      raster_(makeSynthRaster(rasterScale(image))), neutral_(paintNeutralFace(identity_, geometry_, raster_)),
      background_(paintBackground(identity_, size_)), effects_(identity_, geometry_, raster_.k)
{
    std::mt19937_64 rng(synthrandom::mix(identity.textureSeed, 11));
    noiseTable_.resize(std::size_t(1) << kNoiseTableBits);
    for (float& n : noiseTable_)
        n = static_cast<float>(synthrandom::normal(rng));
}

cv::Matx23d FaceRenderer::transform(const HeadPose& pose) const { return canonicalToImage(pose, size_); }

cv::Mat FaceRenderer::render(const SynthFrame& f) const
{
    if (!(f.light.gain > 0))
        throw Error("synth: lighting gain must be positive");
    if (!(f.noise >= 0))
        throw Error("synth: noise must be zero or positive");
    const cv::Matx23d a = transform(f.pose); // validates the scale

    std::lock_guard lock(scratchMutex_);
    Scratch& w = scratch_;
    // 1. Muscles: displacement and shading on the canonical part of the raster. The buffers are neutral / zero
    // except in the boxes the previous frame touched; restore those first.
    const cv::Size frame = effects_.frameSize();
    if (w.face.empty()) {
        w.disp = cv::Mat2f(frame, cv::Vec2f(0, 0));
        w.shade = cv::Mat1f(frame, 0.0f);
        w.map = cv::Mat2f(frame);
        w.face = neutral_(raster_.face).clone();
    }
    for (const cv::Rect& box : w.dirty) {
        w.disp(box).setTo(cv::Scalar::all(0));
        w.shade(box).setTo(cv::Scalar::all(0));
        neutral_(raster_.face)(box).copyTo(w.face(box));
    }
    w.dirty = effects_.apply(f.levels, w.disp, w.shade, f.gaze);
    for (const cv::Rect& box : w.dirty)
        for (int y = box.y; y < box.y + box.height; ++y)
            for (int x = box.x; x < box.x + box.width; ++x)
                w.map(y, x) = cv::Vec2f(static_cast<float>(x + raster_.face.x), static_cast<float>(y + raster_.face.y)) - w.disp(y, x);
    for (const cv::Rect& box : w.dirty) {
        cv::Mat4f part = w.face(box);
        cv::remap(neutral_, part, w.map(box), cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    }
    // Shading once per pixel, over the union of the boxes (they may overlap).
    if (!w.dirty.empty()) {
        cv::Rect all = w.dirty.front();
        for (const cv::Rect& box : w.dirty)
            all |= box;
        for (int y = all.y; y < all.y + all.height; ++y)
            for (int x = all.x; x < all.x + all.width; ++x)
                if (const float s = w.shade(y, x); s != 0.0f) {
                    cv::Vec4f& c = w.face(y, x);
                    const float m = std::max(0.0f, 1.0f + s);
                    c[0] *= m;
                    c[1] *= m;
                    c[2] *= m;
                }
    }

    // 2. Place the head: raster pixel q is canonical point q / k + origin, so image = A (q / k + origin).
    const double k = raster_.k;
    auto rasterToImage = [&](cv::Point2d offset) {
        const cv::Point2d o = raster_.origin + offset * (1.0 / k);
        return cv::Matx23d(a(0, 0) / k, a(0, 1) / k, a(0, 0) * o.x + a(0, 1) * o.y + a(0, 2), a(1, 0) / k, a(1, 1) / k,
                           a(1, 0) * o.x + a(1, 1) * o.y + a(1, 2));
    };
    cv::Mat4f& head = w.head;
    cv::warpAffine(neutral_, head, rasterToImage({0, 0}), size_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
    // The canonical part always goes through the same second warp, so a neutral frame and a frame with muscles
    // differ only where the muscles act.
    cv::warpAffine(w.face, head, rasterToImage({static_cast<double>(raster_.face.x), static_cast<double>(raster_.face.y)}), size_,
                   cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);

    // 3. Composite over the wall, scene lighting, markers, noise, quantise.
    w.lit.create(size_);
    cv::Mat3f& lit = w.lit;
    const double iw = size_.width, ih = size_.height;
    for (int y = 0; y < size_.height; ++y)
        for (int x = 0; x < size_.width; ++x) {
            const cv::Vec4f& c = head(y, x);
            const float al = std::clamp(c[3], 0.0f, 1.0f);
            const cv::Vec3f bg = background_(y, x);
            const float light = static_cast<float>(f.light.gain * (1 + f.light.gradientX * (x / iw - 0.5) + f.light.gradientY * (y / ih - 0.5)));
            lit(y, x) = cv::Vec3f(bg[0] + (c[0] - bg[0]) * al, bg[1] + (c[1] - bg[1]) * al, bg[2] + (c[2] - bg[2]) * al) * light;
        }
    if (f.markers) {
        // Bright LEDs in dark round mounts, drawn with exact sub-pixel coverage so their centroids are the
        // transformed canonical::kMarkers.
        cv::Point2d at[4];
        markerPositions(f.pose, size_, at);
        const double s = std::sqrt(std::abs(a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0)));
        const double led = std::max(1.6, 2.2 * s), mount = led + std::max(1.2, 1.6 * s);
        for (const cv::Point2d& p : at) {
            const int x0 = std::max(0, cvFloor(p.x - mount - 2)), x1 = std::min(size_.width - 1, cvCeil(p.x + mount + 2));
            const int y0 = std::max(0, cvFloor(p.y - mount - 2)), y1 = std::min(size_.height - 1, cvCeil(p.y + mount + 2));
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) {
                    const double r = std::hypot(x - p.x, y - p.y);
                    const float ring = static_cast<float>(std::clamp(mount + 0.5 - r, 0.0, 1.0));
                    const float core = static_cast<float>(std::clamp(led + 0.5 - r, 0.0, 1.0));
                    cv::Vec3f& c = lit(y, x);
                    c = c * (1 - ring) + cv::Vec3f(0.08f, 0.08f, 0.08f) * ring;
                    c = c * (1 - core) + cv::Vec3f(1.0f, 1.0f, 1.0f) * core;
                }
        }
    }
    std::mt19937_64 rng(f.noiseSeed);
    const std::size_t mask = noiseTable_.size() - 1;
    std::size_t index = rng() & mask;
    const std::size_t stride = (rng() & mask) | 1; // odd: walks the whole table before repeating
    const float sigma = static_cast<float>(f.noise);
    auto noisy = [&](float v) {
        const float n = sigma > 0 ? sigma * noiseTable_[index] : 0.0f;
        index = (index + stride) & mask;
        return cv::saturate_cast<uchar>(v * 255.0f + n);
    };
    if (colour_) {
        cv::Mat3b out(size_);
        for (int y = 0; y < size_.height; ++y)
            for (int x = 0; x < size_.width; ++x) {
                const cv::Vec3f& c = lit(y, x);
                out(y, x) = cv::Vec3b(noisy(c[0]), noisy(c[1]), noisy(c[2]));
            }
        return out;
    }
    cv::Mat1b out(size_);
    for (int y = 0; y < size_.height; ++y)
        for (int x = 0; x < size_.width; ++x) {
            const cv::Vec3f& c = lit(y, x);
            out(y, x) = noisy(0.114f * c[0] + 0.587f * c[1] + 0.299f * c[2]);
        }
    return out;
}

} // namespace coart
