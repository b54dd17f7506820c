#include "core/face/NeutralReference.h"

#include "core/Error.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>

namespace coart {

namespace {

constexpr double kBlurSigma = 1.0; // gradients on a slightly smoothed image: robust to sensor noise
constexpr int kLevels = 3;         // 160x200, 80x100, 40x50 for the default canonical frame
constexpr int kMaxIterations = 20; // per level; a converging frame needs 2–5 (lastIterations())
constexpr double kConverged = 0.01; // px of this level: an update that moves no canonical corner further stops it
/// A correction that moves a canonical corner further than this fraction of the width is a failure, not a
/// refinement: a tracked webcam face's landmark pose is off by 1–2 px, a small blurred face's (dlib's example photos
/// upscaled 5x) by up to 25 px at the corners, which the registration still corrects to 0.1 px.
constexpr double kMaxCorrection = 0.25;
/// Below this correlation with the reference over the mask the registered face is not the neutral face's rigid part
/// (a hand over it, the head turned away): the landmark pose is kept. Registered real and synthetic faces correlate
/// at 0.8–0.99 (the README's "Speed").
constexpr double kMinCorrelation = 0.5;

/// `image` as float, blurred, into `f` (its buffer reused when it has the size already).
void smoothFloat(const cv::Mat& image, cv::Mat& f)
{
    image.convertTo(f, CV_32F);
    cv::GaussianBlur(f, f, {0, 0}, kBlurSigma);
}

cv::Mat smoothedFloat(const cv::Mat& image)
{
    cv::Mat f;
    smoothFloat(image, f);
    return f;
}

using Affine = cv::Matx23d;

cv::Matx33d homogeneous(const Affine& a) { return {a(0, 0), a(0, 1), a(0, 2), a(1, 0), a(1, 1), a(1, 2), 0, 0, 1}; }
Affine affine(const cv::Matx33d& m) { return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2)}; }

/// The affine warp with the given translation scaled (a warp in canonical pixels seen at a pyramid level, and back).
Affine scaledTranslation(Affine a, double s)
{
    a(0, 2) *= s;
    a(1, 2) *= s;
    return a;
}

/// How far `a` moves the farthest corner of a `size` image (in its pixels).
double cornerMotion(const Affine& a, cv::Size size)
{
    double worst = 0;
    for (const cv::Point2d c : {cv::Point2d(0, 0), cv::Point2d(size.width, 0), cv::Point2d(0, size.height),
                                cv::Point2d(size.width, size.height)}) {
        const double dx = a(0, 0) * c.x + a(0, 1) * c.y + a(0, 2) - c.x;
        const double dy = a(1, 0) * c.x + a(1, 1) * c.y + a(1, 2) - c.y;
        worst = std::max(worst, std::hypot(dx, dy));
    }
    return worst;
}

/// Bilinear sample of a CV_32F image, the border replicated.
inline float sample(const cv::Mat& image, float x, float y)
{
    x = std::clamp(x, 0.f, static_cast<float>(image.cols - 1));
    y = std::clamp(y, 0.f, static_cast<float>(image.rows - 1));
    const int x0 = std::min(static_cast<int>(x), image.cols - 2), y0 = std::min(static_cast<int>(y), image.rows - 2);
    const float fx = x - x0, fy = y - y0;
    const float* r0 = image.ptr<float>(y0) + x0;
    const float* r1 = image.ptr<float>(y0 + 1) + x0;
    return (r0[0] * (1 - fx) + r0[1] * fx) * (1 - fy) + (r1[0] * (1 - fx) + r1[1] * fx) * fy;
}

/// What maps samples of mean `sum / n` and mean square `sum2 / n` to zero mean and unit variance: x ↦ (x − mean)·scale.
/// False when they are flat.
bool standardisation(double sum, double sum2, std::size_t count, float& mean, float& scale)
{
    const double n = static_cast<double>(count), m = sum / n, var = sum2 / n - m * m;
    if (!(var > 1e-6))
        return false;
    mean = static_cast<float>(m);
    scale = static_cast<float>(1 / std::sqrt(var));
    return true;
}

} // namespace

cv::Mat referenceMask(cv::Size canonical)
{
    const int w = canonical.width, h = canonical.height;
    cv::Mat mask(h, w, CV_8U, cv::Scalar(0));
    cv::rectangle(mask, cv::Rect(w / 10, h / 20, w * 8 / 10, h * 9 / 10), cv::Scalar(255), cv::FILLED);
    const int eyeTop = static_cast<int>(0.31 * h), eyeBottom = static_cast<int>(0.48 * h);
    cv::rectangle(mask, cv::Rect(0, eyeTop, w, eyeBottom - eyeTop), cv::Scalar(0), cv::FILLED);
    const int lower = static_cast<int>(0.64 * h);
    cv::rectangle(mask, cv::Rect(0, lower, w, h - lower), cv::Scalar(0), cv::FILLED);
    return mask;
}

NeutralReference::NeutralReference(const cv::Mat& reference, RegistrationMethod method)
    : method_(method), smoothed_(smoothedFloat(reference)), mask_(referenceMask(reference.size()))
{
    // The steepest-descent images and Hessian of every level (Baker & Matthews 2004, eqs 35–37 of §3.2): with
    // W(x; p) = [(1+p1) x + p3 y + p5, p2 x + (1+p4) y + p6], ∂W/∂p = [x 0 y 0 1 0; 0 x 0 y 0 1].
    cv::Mat image = smoothed_, mask = mask_;
    double scale = 1;
    for (int l = 0; l < kLevels; ++l) {
        if (l > 0) {
            cv::Mat down;
            cv::pyrDown(image, down);
            cv::Mat maskDown;
            cv::resize(mask_, maskDown, down.size(), 0, 0, cv::INTER_AREA);
            image = down;
            mask = maskDown;
            scale *= 0.5;
        }
        cv::Mat gx, gy;
        cv::Sobel(image, gx, CV_32F, 1, 0, 3, 1.0 / 8);
        cv::Sobel(image, gy, CV_32F, 0, 1, 3, 1.0 / 8);
        Level level;
        level.scale = scale;
        std::vector<float> gradX, gradY;
        for (int y = 1; y < image.rows - 1; ++y)
            for (int x = 1; x < image.cols - 1; ++x)
                if (mask.at<uchar>(y, x) == 255) { // wholly inside the mask at this level
                    level.points.emplace_back(static_cast<float>(x), static_cast<float>(y));
                    level.values.push_back(image.at<float>(y, x));
                    gradX.push_back(gx.at<float>(y, x));
                    gradY.push_back(gy.at<float>(y, x));
                }
        if (level.points.size() < 64)
            break; // too coarse to register anything
        // The template normalised as every frame's samples are: its gradient scales by the same factor.
        double sum = 0, sum2 = 0;
        for (float v : level.values)
            sum += v, sum2 += double(v) * v;
        const double n = static_cast<double>(level.values.size()), mean = sum / n;
        const double sd = std::sqrt(std::max(1e-12, sum2 / n - mean * mean));
        cv::Matx66d hessian = cv::Matx66d::zeros();
        level.steepest.reserve(level.points.size());
        for (std::size_t i = 0; i < level.points.size(); ++i) {
            level.values[i] = static_cast<float>((level.values[i] - mean) / sd);
            const double tx = gradX[i] / sd, ty = gradY[i] / sd, x = level.points[i].x, y = level.points[i].y;
            const std::array<double, 6> s{tx * x, ty * x, tx * y, ty * y, tx, ty};
            std::array<float, 6> row{};
            for (int a = 0; a < 6; ++a) {
                row[static_cast<std::size_t>(a)] = static_cast<float>(s[static_cast<std::size_t>(a)]);
                for (int b = 0; b < 6; ++b)
                    hessian(a, b) += s[static_cast<std::size_t>(a)] * s[static_cast<std::size_t>(b)];
            }
            level.steepest.push_back(row);
        }
        if (cv::invert(hessian, level.inverseHessian, cv::DECOMP_CHOLESKY) == 0)
            break; // a flat reference: nothing to register at this level or coarser
        levels_.push_back(std::move(level));
    }
}

cv::Matx23d NeutralReference::registerFrame(const cv::Mat& grey, const cv::Matx23d& imageToCanonical)
{
    cv::warpAffine(grey, canonical_, cv::Mat(imageToCanonical), smoothed_.size(), cv::INTER_LINEAR,
                   cv::BORDER_REPLICATE);
    // W maps reference pixels into the current canonical image: current(W x) ≈ reference(x).
    const Affine W = method_ == RegistrationMethod::Ecc ? registerEcc(canonical_) : registerLucasKanade(canonical_);
    // Refined image→canonical = W⁻¹ ∘ imageToCanonical.
    return affine(homogeneous(W).inv() * homogeneous(imageToCanonical));
}

cv::Matx23d NeutralReference::registerEcc(const cv::Mat& canonical) const
{
    cv::Mat W = cv::Mat::eye(2, 3, CV_32F);
    try {
        cv::findTransformECC(smoothed_, smoothedFloat(canonical), W, cv::MOTION_AFFINE,
                             cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-5), mask_, 1);
    } catch (const cv::Exception&) {
        return Affine::eye(); // did not converge: keep the landmark pose
    }
    Affine out;
    cv::Mat(W).convertTo(cv::Mat(2, 3, CV_64F, out.val), CV_64F);
    return out;
}

cv::Matx23d NeutralReference::registerLucasKanade(const cv::Mat& canonical)
{
    iterations_ = 0;
    if (levels_.empty())
        return Affine::eye();
    // The pyramid's and the samples' buffers are the previous frame's: every frame has the same sizes.
    pyramid_.resize(levels_.size());
    smoothFloat(canonical, pyramid_[0]);
    for (std::size_t l = 1; l < levels_.size(); ++l)
        cv::pyrDown(pyramid_[l - 1], pyramid_[l]);
    Affine W = warm_ ? previous_ : Affine::eye();
    std::vector<float>& warped = warped_;
    double correlation = 0;
    bool ok = true;
    for (int l = static_cast<int>(levels_.size()) - 1; l >= 0 && ok; --l) {
        const Level& level = levels_[static_cast<std::size_t>(l)];
        const cv::Mat& image = pyramid_[static_cast<std::size_t>(l)];
        Affine w = scaledTranslation(W, level.scale);
        warped.resize(level.points.size());
        for (int it = 0; it < kMaxIterations; ++it) {
            ++iterations_;
            const float a = static_cast<float>(w(0, 0)), b = static_cast<float>(w(0, 1)), c = static_cast<float>(w(0, 2));
            const float d = static_cast<float>(w(1, 0)), e = static_cast<float>(w(1, 1)), f = static_cast<float>(w(1, 2));
            // I(W(x; p)) at the reference's pixels, with the sums that standardise the samples.
            double sum = 0, sum2 = 0;
            for (std::size_t i = 0; i < level.points.size(); ++i) {
                const cv::Point2f& x = level.points[i];
                const float v = sample(image, a * x.x + b * x.y + c, d * x.x + e * x.y + f);
                warped[i] = v;
                sum += v, sum2 += double(v) * v;
            }
            float mean = 0, scale = 1;
            if (!standardisation(sum, sum2, warped.size(), mean, scale)) {
                ok = false;
                break;
            }
            // Δp = H⁻¹ Σ SDᵀ [I(W(x; p)) − T(x)] (Baker & Matthews eq. 36), then W ← W ∘ W(Δp)⁻¹; the samples
            // standardised in the same pass.
            cv::Vec6d sd = cv::Vec6d::all(0);
            double dot = 0;
            for (std::size_t i = 0; i < level.points.size(); ++i) {
                const float v = (warped[i] - mean) * scale;
                const float err = v - level.values[i];
                dot += v * level.values[i];
                const std::array<float, 6>& s = level.steepest[i];
                for (int k = 0; k < 6; ++k)
                    sd[k] += s[static_cast<std::size_t>(k)] * err;
            }
            correlation = dot / static_cast<double>(level.points.size());
            const cv::Vec6d dp = level.inverseHessian * sd;
            const Affine step(1 + dp[0], dp[2], dp[4], dp[1], 1 + dp[3], dp[5]);
            w = affine(homogeneous(w) * homogeneous(step).inv());
            if (!std::isfinite(w(0, 0) + w(0, 1) + w(0, 2) + w(1, 0) + w(1, 1) + w(1, 2))) {
                ok = false;
                break;
            }
            if (cornerMotion(step, image.size()) < kConverged)
                break;
        }
        W = scaledTranslation(w, 1 / level.scale);
    }
    // correlation is that of the finest level's last sampling, one (converged) step before the final W.
    if (!ok || correlation < kMinCorrelation || cornerMotion(W, smoothed_.size()) > kMaxCorrection * smoothed_.cols) {
        warm_ = false;
        return Affine::eye();
    }
    warm_ = true;
    previous_ = W;
    return W;
}

cv::Mat meanCanonical(const std::vector<cv::Mat>& frames)
{
    cv::Mat sum;
    int n = 0;
    for (const cv::Mat& f : frames) {
        if (f.empty())
            continue;
        if (!sum.empty() && f.size() != sum.size())
            throw Error("neutral reference: canonical frames of different sizes");
        cv::Mat g;
        f.convertTo(g, CV_64F);
        if (sum.empty())
            sum = g;
        else
            sum += g;
        ++n;
    }
    if (n == 0)
        throw Error("neutral reference: no aligned neutral frame to build it from");
    cv::Mat mean;
    sum.convertTo(mean, CV_8U, 1.0 / n);
    return mean;
}

} // namespace coart
