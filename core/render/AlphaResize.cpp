#include "core/render/AlphaResize.h"

#include <opencv2/imgproc.hpp>

#include <vector>

namespace coart {

cv::Mat resizeArt(const cv::Mat& image, cv::Size size)
{
    if (image.size() == size)
        return image.clone();
    const bool shrinking = size.width < image.cols || size.height < image.rows;
    const int filter = shrinking ? cv::INTER_AREA : cv::INTER_CUBIC;
    cv::Mat out;
    if (image.type() != CV_8UC4) {
        cv::resize(image, out, size, 0, 0, filter);
        return out;
    }
    // Premultiply in float (alpha in 0..1), scale, and divide back; cubic overshoot is clamped by the 8-bit
    // conversion (saturate_cast), and a pixel whose scaled alpha rounds to zero gets colour 0 — it is not seen.
    cv::Mat f;
    image.convertTo(f, CV_32FC4, 1.0 / 255.0);
    std::vector<cv::Mat> ch;
    cv::split(f, ch);
    for (int c = 0; c < 3; ++c)
        ch[c] = ch[c].mul(ch[3]);
    cv::Mat premultiplied;
    cv::merge(ch, premultiplied);
    cv::Mat scaled;
    cv::resize(premultiplied, scaled, size, 0, 0, filter);
    cv::split(scaled, ch);
    cv::Mat alpha = cv::max(cv::min(ch[3], 1.0f), 0.0f);
    const cv::Mat safe = cv::max(alpha, 1e-6f);
    const cv::Mat unseen = alpha < 0.5f / 255.0f; // alpha 0 once it is 8-bit
    for (int c = 0; c < 3; ++c) {
        cv::Mat colour;
        cv::divide(ch[c], safe, colour);
        colour = cv::min(cv::max(colour, 0.0f), 1.0f);
        colour.setTo(0.0f, unseen);
        ch[c] = colour;
    }
    ch[3] = alpha;
    cv::Mat merged;
    cv::merge(ch, merged);
    merged.convertTo(out, CV_8UC4, 255.0);
    return out;
}

} // namespace coart
