#include "core/analyze/CurvePlot.h"

#include "core/Error.h"

#include <opencv2/imgproc.hpp>

namespace coart {

cv::Mat plotCurves(const FaceTemplate& t, const std::vector<std::vector<double>>& predicted,
                   const std::vector<std::vector<double>>& truth, const std::vector<int>& muscles, int width)
{
    if (predicted.empty() || predicted.size() != truth.size())
        throw Error("curve plot: predicted and true curves need the same, non-zero number of frames");
    constexpr int kLane = 70, kLabel = 200, kMargin = 8;
    cv::Mat img(kMargin + static_cast<int>(muscles.size()) * kLane, width, CV_8UC3, cv::Scalar(255, 255, 255));
    const int plotWidth = width - kLabel - kMargin;
    const double dx = plotWidth / double(std::max<std::size_t>(1, predicted.size() - 1));
    for (std::size_t lane = 0; lane < muscles.size(); ++lane) {
        const auto m = static_cast<std::size_t>(muscles[lane]);
        if (m >= t.muscles.size())
            throw Error("curve plot: unknown muscle " + std::to_string(m));
        const int top = kMargin + static_cast<int>(lane) * kLane, bottom = top + kLane - 12;
        cv::line(img, {kLabel, bottom}, {width - kMargin, bottom}, cv::Scalar(200, 200, 200));
        cv::putText(img, t.muscles[m].name, {6, top + kLane / 2}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(40, 40, 40),
                    1, cv::LINE_AA);
        auto y = [&](double v) { return bottom - static_cast<int>(v * (kLane - 20)); };
        for (std::size_t f = 1; f < predicted.size(); ++f) {
            const int x0 = kLabel + static_cast<int>((f - 1) * dx), x1 = kLabel + static_cast<int>(f * dx);
            cv::line(img, {x0, y(truth[f - 1][m])}, {x1, y(truth[f][m])}, cv::Scalar(150, 150, 150), 2, cv::LINE_AA);
            cv::line(img, {x0, y(predicted[f - 1][m])}, {x1, y(predicted[f][m])}, cv::Scalar(200, 90, 20), 1,
                     cv::LINE_AA);
        }
    }
    return img;
}

} // namespace coart
