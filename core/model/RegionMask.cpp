#include "core/model/RegionMask.h"

#include "core/Error.h"

#include <opencv2/imgproc.hpp>

namespace coart {

cv::Mat1b regionMask(const Region& region, cv::Size size)
{
    cv::Mat1b mask;
    if (!region.mask.empty()) {
        if (region.mask.size() == size)
            mask = region.mask > 0;
        else
            cv::resize(region.mask > 0, mask, size, 0, 0, cv::INTER_NEAREST);
    } else {
        mask = cv::Mat1b::zeros(size);
        std::vector<cv::Point> points;
        points.reserve(region.polygon.size());
        // Fixed-point (4 fractional bits) keeps sub-pixel polygon positions when rasterising small frames.
        constexpr int kShift = 4;
        for (const auto& p : region.polygon)
            points.emplace_back(cvRound(p.x * size.width * (1 << kShift)), cvRound(p.y * size.height * (1 << kShift)));
        if (points.size() >= 3)
            cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(255), cv::LINE_8, kShift);
    }
    if (cv::countNonZero(mask) == 0)
        throw Error("region \"" + region.name + "\": mask is empty at " + std::to_string(size.width) + "x" +
                    std::to_string(size.height));
    return mask;
}

std::vector<int> encodeMaskRuns(const cv::Mat1b& mask)
{
    std::vector<int> runs;
    bool inside = false;
    int run = 0;
    for (int y = 0; y < mask.rows; ++y)
        for (int x = 0; x < mask.cols; ++x) {
            const bool v = mask(y, x) != 0;
            if (v != inside) {
                runs.push_back(run);
                run = 0;
                inside = v;
            }
            ++run;
        }
    runs.push_back(run);
    return runs;
}

cv::Mat1b decodeMaskRuns(const std::vector<int>& runs, cv::Size size)
{
    if (size.width <= 0 || size.height <= 0)
        throw Error("mask runs: bad mask size");
    const long long total = static_cast<long long>(size.width) * size.height;
    long long sum = 0;
    for (int r : runs) {
        if (r < 0)
            throw Error("mask runs: negative run length");
        sum += r;
        if (sum > total)
            break;
    }
    if (sum != total)
        throw Error("mask runs add up to " + std::to_string(sum) + " pixels, the mask has " + std::to_string(total));
    cv::Mat1b mask(size, uchar(0));
    uchar* p = mask.ptr<uchar>();
    bool inside = false;
    for (int r : runs) {
        if (inside)
            std::fill(p, p + r, uchar(255));
        p += r;
        inside = !inside;
    }
    return mask;
}

} // namespace coart
