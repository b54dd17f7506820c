#include "core/synth/ContactSheet.h"

#include "core/model/FaceTemplate.h"
#include "core/synth/FaceRenderer.h"

#include <opencv2/imgproc.hpp>

#include <cstdio>

namespace coart {

cv::Mat3b renderContactSheet(int identity)
{
    const FaceTemplate t = defaultTemplate();
    const FaceRenderer renderer(makeIdentity(identity), {360, 240}, true);
    // The canonical frame sits centred at this size; crop a little wider than it.
    const cv::Rect crop(360 / 2 - 92, 0, 184, 240);
    constexpr double kLevels[3] = {0.0, 0.5, 1.0};
    constexpr int kLabel = 16, kBlockGap = 10, kPerRow = 4;
    const cv::Size cell(crop.width, crop.height + kLabel);
    const int blockW = 3 * cell.width + kBlockGap;
    const int rows = (kSynthMuscles + kPerRow - 1) / kPerRow;
    cv::Mat3b sheet(rows * (cell.height + kLabel) + 4, kPerRow * blockW, cv::Vec3b(40, 40, 40));
    for (int m = 0; m < kSynthMuscles; ++m) {
        const int bx = (m % kPerRow) * blockW, by = (m / kPerRow) * (cell.height + kLabel);
        cv::putText(sheet, std::to_string(m) + " " + t.muscles[static_cast<std::size_t>(m)].name, {bx + 4, by + 13},
                    cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
        for (int l = 0; l < 3; ++l) {
            SynthFrame f;
            f.levels[static_cast<std::size_t>(m)] = kLevels[l];
            const cv::Mat face = renderer.render(f);
            const cv::Point at(bx + l * cell.width, by + kLabel);
            face(crop).copyTo(sheet(cv::Rect(at, crop.size())));
            char label[16];
            std::snprintf(label, sizeof label, "%.1f", kLevels[l]);
            cv::putText(sheet, label, {at.x + 4, at.y + crop.height - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255),
                        1, cv::LINE_AA);
        }
    }
    return sheet;
}

} // namespace coart
