#pragma once
// ToyRegion — a small generated co-articulation region with known muscles, for tests, benchmarks and the
// quick self-check demo. Each muscle moves and deepens a crease across a textured patch, so its appearance
// changes nonlinearly with the level (the direction of x − neutral turns as the level grows, which is what the
// signature classifier of §5.1.1 relies on), unlike a cross-fade whose direction would be constant.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <random>
#include <vector>

namespace coart {

class ToyRegion {
public:
    /// `muscles` >= 1, `size` at least 8x8. Throws coart::Error otherwise.
    ToyRegion(cv::Size size, int muscles, std::uint64_t seed);

    int muscles() const { return static_cast<int>(creases_.size()); }
    int dimension() const { return size_.area(); }
    cv::Size size() const { return size_; }

    /// The patch for the given muscle levels (each in [0,1]) plus Gaussian noise of standard deviation `noise`.
    cv::Mat1f render(const std::vector<double>& levels, double noise, std::mt19937_64& rng) const;
    /// The same, as a column vector in scan order.
    Eigen::VectorXd sample(const std::vector<double>& levels, double noise, std::mt19937_64& rng) const;
    /// A bounded gesture of muscle m: `frames` columns at levels (t + 1) / frames.
    Eigen::MatrixXd gesture(int muscle, int frames, double noise, std::mt19937_64& rng) const;

private:
    struct Crease {
        cv::Point2d start, travel; // centre at level 0 and its displacement at level 1
        double angle, length, width, depth;
    };
    cv::Size size_;
    cv::Mat1f base_;
    std::vector<Crease> creases_;
};

} // namespace coart
