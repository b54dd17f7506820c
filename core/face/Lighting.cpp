#include "core/face/Lighting.h"

#include "core/Error.h"
#include "core/io/EnumNames.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace coart {

namespace {
constexpr EnumNames<Lighting, 4> kNames{
    {{Lighting::Laplacian, "laplacian"}, {Lighting::LoG, "log"}, {Lighting::DoG, "dog"}, {Lighting::None, "none"}}};
} // namespace

std::vector<std::string> lightingNames()
{
    std::vector<std::string> out;
    for (const auto& n : kNames)
        out.emplace_back(n.name);
    return out;
}

Lighting parseLighting(const std::string& name) { return enumFromName(kNames, name, "lighting"); }

std::string lightingName(Lighting l) { return enumName(kNames, l); }

cv::Mat normaliseLighting(const cv::Mat& grey, Lighting method)
{
    if (grey.empty() || grey.type() != CV_8UC1)
        throw Error("normaliseLighting: expects a non-empty 8-bit grey canonical image (CV_8UC1)");
    cv::Mat f;
    grey.convertTo(f, CV_32F, 1.0 / 255);
    if (method == Lighting::None)
        return f;
    cv::Mat out;
    switch (method) {
    case Lighting::Laplacian:
        cv::Laplacian(f, out, CV_32F, 1, 1.0, 0, cv::BORDER_REPLICATE);
        break;
    case Lighting::LoG: {
        cv::Mat blurred;
        cv::GaussianBlur(f, blurred, {0, 0}, 1.0, 1.0, cv::BORDER_REPLICATE);
        cv::Laplacian(blurred, out, CV_32F, 1, 1.0, 0, cv::BORDER_REPLICATE);
        break;
    }
    case Lighting::DoG: {
        cv::Mat fine, coarse;
        cv::GaussianBlur(f, fine, {0, 0}, 1.0, 1.0, cv::BORDER_REPLICATE);
        cv::GaussianBlur(f, coarse, {0, 0}, 2.0, 2.0, cv::BORDER_REPLICATE);
        out = coarse - fine; // sign as the Laplacian's: positive in dark creases
        break;
    }
    case Lighting::None:
        break;
    }
    const double rms = std::sqrt(cv::mean(out.mul(out))[0]);
    if (rms > 1e-6)
        out *= 1.0 / rms;
    else
        out.setTo(0);
    return out;
}

} // namespace coart
