#pragma once
// RegionSampler — turns the masked pixels of a canonical face image into the column vector x of paper §5
// ("transformed by horizontal scan to a column vector").
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace coart {

class RegionSampler {
public:
    RegionSampler() = default;
    /// `mask`: 8-bit, non-zero inside. Throws coart::Error when it is empty.
    RegionSampler(const std::string& regionName, const cv::Mat1b& mask);

    int dimension() const { return static_cast<int>(offsets_.size()); }
    cv::Size frameSize() const { return size_; }
    const std::string& regionName() const { return name_; }

    /// `image`: the canonical frame, CV_32FC1 or CV_8UC1 of frameSize(). Writes dimension() values.
    /// Throws coart::Error on a wrong size or type, or a non-finite pixel inside the mask.
    void sample(const cv::Mat& image, Eigen::Ref<Eigen::VectorXd> out) const;
    Eigen::VectorXd sample(const cv::Mat& image) const;

private:
    std::string name_;
    cv::Size size_;
    std::vector<int> offsets_; // row-major pixel offsets of the mask, in scan order
};

} // namespace coart
