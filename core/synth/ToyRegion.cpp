#include "core/synth/ToyRegion.h"

#include "core/Error.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace coart {

ToyRegion::ToyRegion(cv::Size size, int muscles, std::uint64_t seed) : size_(size)
{
    if (muscles < 1 || size.width < 8 || size.height < 8)
        throw Error("toy region: needs at least one muscle and 8x8 pixels");
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    // A smooth skin-like base: blurred noise around mid-grey.
    base_.create(size);
    cv::Mat1f noise(size);
    for (int i = 0; i < noise.rows * noise.cols; ++i)
        noise(i) = static_cast<float>(u(rng));
    cv::GaussianBlur(noise, base_, cv::Size(0, 0), std::max(1.0, size.width / 10.0));
    base_ = 0.5f + (base_ - 0.5f) * 4.0f;
    const double w = size.width, h = size.height;
    for (int m = 0; m < muscles; ++m) {
        Crease c;
        c.start = {w * (0.3 + 0.4 * u(rng)), h * (0.3 + 0.4 * u(rng))}; // central, so creases stay in oval masks
        const double dir = 2 * 3.14159265358979323846 * u(rng);
        c.travel = {0.2 * w * std::cos(dir), 0.2 * h * std::sin(dir)};
        c.angle = 3.14159265358979323846 * u(rng);
        c.length = 0.25 * w + 0.25 * w * u(rng);
        c.width = 0.04 * w + 0.04 * w * u(rng);
        c.depth = 0.5 + 0.5 * u(rng);
        creases_.push_back(c);
    }
}

cv::Mat1f ToyRegion::render(const std::vector<double>& levels, double noise, std::mt19937_64& rng) const
{
    if (levels.size() != creases_.size())
        throw Error("toy region: " + std::to_string(levels.size()) + " levels for " +
                    std::to_string(creases_.size()) + " muscles");
    cv::Mat1f img = base_.clone();
    for (std::size_t m = 0; m < creases_.size(); ++m) {
        const double v = levels[m];
        if (!(v >= 0 && v <= 1))
            throw Error("toy region: level outside [0,1]");
        if (v == 0)
            continue;
        const Crease& c = creases_[m];
        // The crease slides along its travel, lengthens and deepens as the muscle contracts.
        const cv::Point2d centre = c.start + v * c.travel;
        const double ca = std::cos(c.angle), sa = std::sin(c.angle);
        const double halfLength = 0.5 * c.length * (0.4 + 0.6 * v);
        for (int y = 0; y < img.rows; ++y)
            for (int x = 0; x < img.cols; ++x) {
                const double dx = x - centre.x, dy = y - centre.y;
                const double along = dx * ca + dy * sa, across = -dx * sa + dy * ca;
                const double fall = std::exp(-0.5 * (across * across) / (c.width * c.width)) *
                                    std::exp(-0.5 * std::pow(along / halfLength, 4.0));
                img(y, x) -= static_cast<float>(c.depth * std::sqrt(v) * fall);
            }
    }
    if (noise > 0) {
        std::normal_distribution<double> n(0.0, noise);
        for (int i = 0; i < img.rows * img.cols; ++i)
            img(i) += static_cast<float>(n(rng));
    }
    return img;
}

Eigen::VectorXd ToyRegion::sample(const std::vector<double>& levels, double noise, std::mt19937_64& rng) const
{
    const cv::Mat1f img = render(levels, noise, rng);
    Eigen::VectorXd x(dimension());
    for (int i = 0; i < dimension(); ++i)
        x[i] = img(i);
    return x;
}

Eigen::MatrixXd ToyRegion::gesture(int muscle, int frames, double noise, std::mt19937_64& rng) const
{
    if (muscle < 0 || muscle >= muscles() || frames < 1)
        throw Error("toy region: bad gesture request");
    Eigen::MatrixXd X(dimension(), frames);
    std::vector<double> levels(creases_.size(), 0.0);
    for (int t = 0; t < frames; ++t) {
        levels[static_cast<std::size_t>(muscle)] = (t + 1.0) / frames;
        X.col(t) = sample(levels, noise, rng);
    }
    return X;
}

} // namespace coart
