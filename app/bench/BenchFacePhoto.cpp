#include "BenchFacePhoto.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>

namespace coart::bench {

cv::Mat vgaFace()
{
    const cv::Size vga{640, 480};
    const cv::Mat photo = cv::imread(kFacePhoto, cv::IMREAD_GRAYSCALE);
    if (photo.empty())
        return {};
    const double s = std::min(double(vga.width) / photo.cols, double(vga.height) / photo.rows);
    cv::Mat scaled;
    cv::resize(photo, scaled, {}, s, s, cv::INTER_LINEAR);
    cv::Mat frame(vga, CV_8UC1, cv::Scalar(128));
    scaled.copyTo(frame(cv::Rect((vga.width - scaled.cols) / 2, (vga.height - scaled.rows) / 2, scaled.cols,
                                 scaled.rows)));
    return frame;
}

std::vector<cv::Mat> movingHead(const cv::Mat& frame, int count)
{
    std::vector<cv::Mat> out;
    const cv::Point2f centre(frame.cols / 2.f, frame.rows / 2.f);
    for (int i = 0; i < count; ++i) {
        const double t = 2 * CV_PI * i / count;
        cv::Mat m = cv::getRotationMatrix2D(centre, 1.5 * std::sin(t), 1 + 0.02 * std::sin(2 * t));
        m.at<double>(0, 2) += 3 * std::cos(t);
        m.at<double>(1, 2) += 3 * std::sin(3 * t);
        cv::Mat moved;
        cv::warpAffine(frame, moved, m, frame.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        out.push_back(moved);
    }
    return out;
}

bool needFace(benchmark::State& state, const cv::Mat& frame)
{
    if (!frame.empty())
        return true;
    state.SkipWithError((std::string(kFacePhoto) + " not found (Debian package libdlib19.1)").c_str());
    return false;
}

} // namespace coart::bench
