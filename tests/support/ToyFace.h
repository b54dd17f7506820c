#pragma once
// ToyFace — a canonical-frame test actor: one ToyRegion per template region, pasted under the region's mask on a
// textured background. It exercises training and analysis of whole frames without alignment (the synthetic actor
// of core/synth covers rendering and pose).
#include "core/model/FaceTemplate.h"
#include "core/synth/ToyRegion.h"
#include "core/train/ActorTrainer.h"

#include <opencv2/core.hpp>

#include <random>
#include <vector>

namespace coart::test {

class ToyFace {
public:
    ToyFace(const FaceTemplate& t, std::uint64_t seed);

    /// A canonical CV_32FC1 frame for the template's muscle levels (one per muscle).
    cv::Mat1f render(const std::vector<double>& levels, double noise, std::mt19937_64& rng) const;

    /// A gesture clip: `lead` neutral frames, `rise` frames easing to the peak (smoothstep), `hold` frames at the
    /// peak, `release` frames back. Truth per frame in `truth` (if given). The true bounded range is
    /// [lead, lead + rise − 1].
    TrainingClip clip(const std::string& name, const std::string& gesture, const std::vector<int>& muscles, int lead,
                      int rise, int hold, int release, double noise, std::mt19937_64& rng,
                      std::vector<std::vector<double>>* truth = nullptr) const;

    /// A standard session: a neutral clip and one clip per template gesture.
    std::vector<TrainingClip> session(double noise, std::mt19937_64& rng) const;

    const FaceTemplate& faceTemplate() const { return template_; }

private:
    FaceTemplate template_;
    cv::Mat1f base_;
    std::vector<ToyRegion> regions_;
    std::vector<cv::Rect> boxes_;
    std::vector<cv::Mat1b> masks_;
};

} // namespace coart::test
