#include "tests/support/ToyFace.h"

#include "core/model/RegionMask.h"

#include <opencv2/imgproc.hpp>

namespace coart::test {

ToyFace::ToyFace(const FaceTemplate& t, std::uint64_t seed) : template_(t)
{
    base_ = cv::Mat1f(t.canonicalSize, 0.5f);
    for (std::size_t j = 0; j < t.regions.size(); ++j) {
        const cv::Mat1b mask = regionMask(t.regions[j], t.canonicalSize);
        const cv::Rect box = cv::boundingRect(mask);
        boxes_.push_back(box);
        masks_.push_back(mask(box).clone());
        regions_.emplace_back(box.size(), static_cast<int>(t.regions[j].muscles.size()), seed * 31 + j);
    }
}

cv::Mat1f ToyFace::render(const std::vector<double>& levels, double noise, std::mt19937_64& rng) const
{
    cv::Mat1f frame = base_.clone();
    for (std::size_t j = 0; j < regions_.size(); ++j) {
        std::vector<double> local;
        for (int m : template_.regions[j].muscles)
            local.push_back(levels[static_cast<std::size_t>(m)]);
        const cv::Mat1f patch = regions_[j].render(local, 0.0, rng);
        patch.copyTo(frame(boxes_[j]), masks_[j]);
    }
    if (noise > 0) {
        cv::Mat1f n(frame.size());
        cv::RNG local(rng()); // seeded from rng, so frames are reproducible
        local.fill(n, cv::RNG::NORMAL, 0.0, noise);
        frame += n;
    }
    return frame;
}

TrainingClip ToyFace::clip(const std::string& name, const std::string& gesture, const std::vector<int>& muscles,
                           int lead, int rise, int hold, int release, double noise, std::mt19937_64& rng,
                           std::vector<std::vector<double>>* truth) const
{
    TrainingClip c;
    c.name = name;
    c.gesture = gesture;
    c.muscles = muscles;
    const int total = lead + rise + hold + release;
    for (int f = 0; f < total; ++f) {
        double v = 0;
        if (f >= lead && f < lead + rise) {
            const double s = (f - lead + 1.0) / rise;
            v = s * s * (3 - 2 * s);
        } else if (f >= lead + rise && f < lead + rise + hold) {
            v = 1;
        } else if (f >= lead + rise + hold) {
            const double s = 1.0 - (f - lead - rise - hold + 1.0) / (release + 1.0);
            v = s * s * (3 - 2 * s);
        }
        std::vector<double> levels(template_.muscles.size(), 0.0);
        for (int m : muscles)
            levels[static_cast<std::size_t>(m)] = v;
        c.frames.push_back(render(levels, noise, rng));
        if (truth)
            truth->push_back(levels);
    }
    return c;
}

std::vector<TrainingClip> ToyFace::session(double noise, std::mt19937_64& rng) const
{
    std::vector<TrainingClip> clips;
    clips.push_back(clip("neutral", "neutral", {}, 30, 0, 0, 0, noise, rng));
    for (const auto& g : template_.gestures)
        clips.push_back(clip(g.name, g.name, g.muscles, 4, 14, 4, 4, noise, rng));
    return clips;
}

} // namespace coart::test
