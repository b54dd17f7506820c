#include "core/render/CharacterSheet.h"

#include "core/render/Compositor.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace coart {

namespace {

constexpr int kLabelWidth = 270;
constexpr int kCellWidth = 150;
constexpr int kCellHeight = 118;
constexpr int kCaption = 18;
constexpr int kGap = 6;
constexpr int kHeaderHeight = 300;
const cv::Scalar kInk(40, 40, 40), kFaint(140, 140, 140), kWhite(255, 255, 255);

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& colour, int thickness = 1)
{
    cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

} // namespace

cv::Mat renderCharacterSheet(const Character& c, const FaceTemplate& t)
{
    const Compositor compositor(c);
    int rows = 0, maxStates = 0;
    for (const auto& r : c.regions)
        for (int n : r.states) {
            ++rows;
            maxStates = std::max(maxStates, n);
        }
    const int rowHeight = kCellHeight + kCaption + kGap;
    const int width = std::max(kLabelWidth + (maxStates + 1) * (kCellWidth + kGap) + kGap, 720);
    cv::Mat sheet(kHeaderHeight + rows * rowHeight + kGap, width, CV_8UC3, kWhite);

    // Header: the neutral face and what the sheet shows.
    const std::vector<RegionMix> neutral(c.regions.size());
    const cv::Mat face = flatten(compositor.compose(neutral, {kHeaderHeight - 30, kHeaderHeight - 30}), kWhite);
    face.copyTo(sheet(cv::Rect(kGap, 15, face.cols, face.rows)));
    text(sheet, "character \"" + c.name + "\"", {face.cols + 30, 50}, 0.9, kInk, 2);
    text(sheet, std::to_string(c.neutral.cols) + "x" + std::to_string(c.neutral.rows) + " canvas, " +
                    std::to_string(c.regions.size()) + " regions, " + std::to_string(rows) + " muscles",
         {face.cols + 30, 85}, 0.55, kInk);
    text(sheet, "feather " + std::to_string(c.featherPixels) + " px; each row: one muscle, state 0 (neutral) to n",
         {face.cols + 30, 112}, 0.5, kFaint);

    int y = kHeaderHeight;
    for (std::size_t ri = 0; ri < c.regions.size(); ++ri) {
        const CharacterRegion& r = c.regions[ri];
        // The crop around the placement with a margin, so the feathered seam is visible too.
        const int margin = 8;
        const cv::Rect crop = (r.placement + cv::Size(2 * margin, 2 * margin) - cv::Point(margin, margin)) &
                              cv::Rect({0, 0}, c.neutral.size());
        for (std::size_t mi = 0; mi < r.muscles.size(); ++mi) {
            const int m = r.muscles[mi];
            const std::string muscle = m >= 0 && static_cast<std::size_t>(m) < t.muscles.size()
                                           ? t.muscles[static_cast<std::size_t>(m)].name
                                           : "muscle " + std::to_string(m);
            text(sheet, r.name, {kGap, y + kCaption + 40}, 0.55, kInk, 2);
            text(sheet, muscle, {kGap, y + kCaption + 64}, 0.45, kInk);
            for (int k = 0; k <= r.states[mi]; ++k) {
                std::vector<RegionMix> mixes(c.regions.size());
                if (k > 0)
                    mixes[ri] = {{m, k, 1.0}};
                const cv::Mat cell = flatten(fitInto(compositor.compose(mixes)(crop), {kCellWidth, kCellHeight}), kWhite);
                const int x = kLabelWidth + k * (kCellWidth + kGap);
                text(sheet, k == 0 ? "0 neutral" : "state " + std::to_string(k), {x, y + kCaption - 5}, 0.45, kFaint);
                cell.copyTo(sheet(cv::Rect(x, y + kCaption, kCellWidth, kCellHeight)));
                cv::rectangle(sheet, cv::Rect(x, y + kCaption, kCellWidth, kCellHeight), cv::Scalar(220, 220, 220));
            }
            y += rowHeight;
        }
    }
    return sheet;
}

} // namespace coart
