#include "core/face/Transform2D.h"

#include "core/Error.h"

#include <cmath>
#include <complex>

namespace coart {
namespace {

void requireSizes(const std::vector<cv::Point2d>& src, const std::vector<cv::Point2d>& dst, std::size_t minimum,
                  const char* what)
{
    if (src.size() != dst.size())
        throw Error(std::string(what) + ": " + std::to_string(src.size()) + " source points but " +
                    std::to_string(dst.size()) + " target points");
    if (src.size() < minimum)
        throw Error(std::string(what) + ": needs at least " + std::to_string(minimum) + " points, got " +
                    std::to_string(src.size()));
}

cv::Point2d mean(const std::vector<cv::Point2d>& p)
{
    cv::Point2d m;
    for (const auto& q : p)
        m += q;
    return m / static_cast<double>(p.size());
}

} // namespace

cv::Matx23d fitSimilarity(const std::vector<cv::Point2d>& src, const std::vector<cv::Point2d>& dst)
{
    requireSizes(src, dst, 2, "fitSimilarity");
    // Treat points as complex numbers z: the best w ≈ a z + b has a = Σ conj(z̃) w̃ / Σ |z̃|² on centred points.
    const cv::Point2d ms = mean(src), md = mean(dst);
    std::complex<double> num = 0;
    double den = 0;
    for (std::size_t i = 0; i < src.size(); ++i) {
        const std::complex<double> z(src[i].x - ms.x, src[i].y - ms.y), w(dst[i].x - md.x, dst[i].y - md.y);
        num += std::conj(z) * w;
        den += std::norm(z);
    }
    if (den < 1e-12)
        throw Error("fitSimilarity: the source points coincide");
    const std::complex<double> a = num / den;
    const double c = a.real(), s = a.imag();
    return {c, -s, md.x - (c * ms.x - s * ms.y), s, c, md.y - (s * ms.x + c * ms.y)};
}

cv::Matx23d fitAffine(const std::vector<cv::Point2d>& src, const std::vector<cv::Point2d>& dst)
{
    requireSizes(src, dst, 3, "fitAffine");
    // Centred normal equations: A = (Σ w̃ z̃ᵀ)(Σ z̃ z̃ᵀ)⁻¹, t = m_dst − A m_src.
    const cv::Point2d ms = mean(src), md = mean(dst);
    cv::Matx22d zz = cv::Matx22d::zeros(), wz = cv::Matx22d::zeros();
    for (std::size_t i = 0; i < src.size(); ++i) {
        const cv::Vec2d z(src[i].x - ms.x, src[i].y - ms.y), w(dst[i].x - md.x, dst[i].y - md.y);
        zz += z * z.t();
        wz += w * z.t();
    }
    if (std::abs(cv::determinant(zz)) < 1e-9 * (1 + cv::trace(zz) * cv::trace(zz)))
        throw Error("fitAffine: the source points are collinear");
    const cv::Matx22d a = wz * zz.inv();
    const cv::Vec2d t = cv::Vec2d(md.x, md.y) - a * cv::Vec2d(ms.x, ms.y);
    return {a(0, 0), a(0, 1), t[0], a(1, 0), a(1, 1), t[1]};
}

cv::Point2d apply(const cv::Matx23d& t, cv::Point2d p)
{
    return {t(0, 0) * p.x + t(0, 1) * p.y + t(0, 2), t(1, 0) * p.x + t(1, 1) * p.y + t(1, 2)};
}

double rmsResidual(const cv::Matx23d& t, const std::vector<cv::Point2d>& src, const std::vector<cv::Point2d>& dst)
{
    requireSizes(src, dst, 1, "rmsResidual");
    double sum = 0;
    for (std::size_t i = 0; i < src.size(); ++i) {
        const cv::Point2d d = apply(t, src[i]) - dst[i];
        sum += d.dot(d);
    }
    return std::sqrt(sum / static_cast<double>(src.size()));
}

cv::Matx23d invert(const cv::Matx23d& t)
{
    const cv::Matx22d a(t(0, 0), t(0, 1), t(1, 0), t(1, 1));
    if (std::abs(cv::determinant(a)) < 1e-12)
        throw Error("invert: the transform is singular");
    const cv::Matx22d ai = a.inv();
    const cv::Vec2d ti = -(ai * cv::Vec2d(t(0, 2), t(1, 2)));
    return {ai(0, 0), ai(0, 1), ti[0], ai(1, 0), ai(1, 1), ti[1]};
}

double rotationOf(const cv::Matx23d& t) { return std::atan2(t(1, 0) - t(0, 1), t(0, 0) + t(1, 1)); }

double scaleOf(const cv::Matx23d& t) { return std::sqrt(std::abs(t(0, 0) * t(1, 1) - t(0, 1) * t(1, 0))); }

} // namespace coart
