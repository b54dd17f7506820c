#pragma once
// SpeechSamples — the training samples of the "speech" pseudo-muscle (issue 28; paper §5.1.1 pseudo-muscles):
// a clip of the actor reading a sentence aloud is not a bounded gesture — the lips open and close on every
// syllable — so instead of one range, every frame in which the region stands out of its neutral noise is a sample,
// and its level is how far it stands out, against the region's widest trained opening (the mouth-open gesture's
// peak) when there is one. Trained as an entry of its own, talking is read as talking (lips apart, jaw drop by
// its level) and never as the smile or the frown the mouth regions also hold.
#include "core/train/BoundedGesture.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace coart {

struct SpeechSamples {
    Eigen::MatrixXd samples; ///< d x n, ordered by level (closed → open)
    Eigen::VectorXd levels;  ///< n levels in (0, 1]
    std::vector<int> frames; ///< the clip column of each sample
};

/// `clip`: d x T samples of one region over a speech clip; `neutral`: the region's neutral model; `widest`: the
/// difference energy (differenceEnergy against neutral.mean) of the widest opening the region was trained on, or
/// 0 when none (levels then run up to 1 at the clip's widest frame). Throws coart::Error naming `who` when the
/// region shows no speech above its neutral noise (fewer than 2 frames).
SpeechSamples speechSamples(const Eigen::MatrixXd& clip, const NeutralEnergy& neutral, double widest,
                            const std::string& who);

} // namespace coart
