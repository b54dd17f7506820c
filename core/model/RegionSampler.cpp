#include "core/model/RegionSampler.h"

#include "core/Error.h"

#include <cmath>

namespace coart {

RegionSampler::RegionSampler(const std::string& regionName, const cv::Mat1b& mask) : name_(regionName), size_(mask.size())
{
    for (int y = 0; y < mask.rows; ++y)
        for (int x = 0; x < mask.cols; ++x)
            if (mask(y, x))
                offsets_.push_back(y * mask.cols + x);
    if (offsets_.empty())
        throw Error("region \"" + name_ + "\": the mask selects no pixels");
}

void RegionSampler::sample(const cv::Mat& image, Eigen::Ref<Eigen::VectorXd> out) const
{
    if (image.size() != size_)
        throw Error("region \"" + name_ + "\": frame is " + std::to_string(image.cols) + "x" +
                    std::to_string(image.rows) + ", the canonical frame is " + std::to_string(size_.width) + "x" +
                    std::to_string(size_.height));
    if (out.size() != dimension())
        throw Error("region \"" + name_ + "\": output vector has the wrong length");
    const cv::Mat img = image.isContinuous() ? image : image.clone();
    if (img.type() == CV_32FC1) {
        const float* p = img.ptr<float>();
        for (int i = 0; i < dimension(); ++i) {
            const float v = p[offsets_[i]];
            if (!std::isfinite(v))
                throw Error("region \"" + name_ + "\": non-finite pixel in the canonical frame");
            out[i] = v;
        }
    } else if (img.type() == CV_8UC1) {
        const uchar* p = img.ptr<uchar>();
        for (int i = 0; i < dimension(); ++i)
            out[i] = p[offsets_[i]];
    } else {
        throw Error("region \"" + name_ + "\": canonical frame must be 1-channel float or 8-bit");
    }
}

Eigen::VectorXd RegionSampler::sample(const cv::Mat& image) const
{
    Eigen::VectorXd x(dimension());
    sample(image, x);
    return x;
}

} // namespace coart
