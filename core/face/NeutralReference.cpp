#include "core/face/NeutralReference.h"

#include "core/Error.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace coart {

namespace {

constexpr double kBlurSigma = 1.0; // ECC's gradients on a slightly smoothed image: robust to sensor noise

cv::Mat smoothedFloat(const cv::Mat& image)
{
    cv::Mat f;
    image.convertTo(f, CV_32F);
    cv::GaussianBlur(f, f, {0, 0}, kBlurSigma);
    return f;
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

NeutralReference::NeutralReference(const cv::Mat& reference)
    : smoothed_(smoothedFloat(reference)), mask_(referenceMask(reference.size()))
{
}

cv::Matx23d NeutralReference::registerFrame(const cv::Mat& grey, const cv::Matx23d& imageToCanonical) const
{
    cv::Mat canonical;
    cv::warpAffine(grey, canonical, cv::Mat(imageToCanonical), smoothed_.size(), cv::INTER_LINEAR,
                   cv::BORDER_REPLICATE);
    // W maps reference pixels into the current canonical image: current(W x) ≈ reference(x).
    cv::Mat W = cv::Mat::eye(2, 3, CV_32F);
    try {
        cv::findTransformECC(smoothed_, smoothedFloat(canonical), W, cv::MOTION_AFFINE,
                             cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-5), mask_, 1);
    } catch (const cv::Exception&) {
        return imageToCanonical; // did not converge: keep the landmark pose
    }
    cv::Mat inverse;
    cv::invertAffineTransform(W, inverse);
    // Refined image→canonical = W⁻¹ ∘ imageToCanonical.
    const cv::Matx33d a(imageToCanonical(0, 0), imageToCanonical(0, 1), imageToCanonical(0, 2), imageToCanonical(1, 0),
                        imageToCanonical(1, 1), imageToCanonical(1, 2), 0, 0, 1);
    const cv::Matx33d b(inverse.at<float>(0, 0), inverse.at<float>(0, 1), inverse.at<float>(0, 2),
                        inverse.at<float>(1, 0), inverse.at<float>(1, 1), inverse.at<float>(1, 2), 0, 0, 1);
    const cv::Matx33d c = b * a;
    return {c(0, 0), c(0, 1), c(0, 2), c(1, 0), c(1, 1), c(1, 2)};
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
