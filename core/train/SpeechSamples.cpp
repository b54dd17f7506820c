#include "core/train/SpeechSamples.h"

#include "core/Error.h"

#include <algorithm>

namespace coart {

SpeechSamples speechSamples(const Eigen::MatrixXd& clip, const NeutralEnergy& neutral, double widest,
                            const std::string& who)
{
    if (clip.cols() == 0)
        throw Error(who + ": the speech clip has no frames");
    const Eigen::VectorXd e = differenceEnergy(clip, neutral.mean, neutral);
    // The clip's own closed mouth: its lowest energies (between words, or on m/b/p), so that pose and lighting that
    // differ from the neutral clip's do not read as an opening.
    std::vector<double> sorted(e.data(), e.data() + e.size());
    std::sort(sorted.begin(), sorted.end());
    const double closed = sorted[sorted.size() / 10];
    const double open = sorted.back();
    // A frame speaks when it stands out of the neutral noise (the bounded gestures' onset, BoundedGesture.h) and
    // out of the smallest tenth of the clip's range.
    const double threshold = closed + std::max(BoundedGestureOptions{}.onsetSigmas * neutral.energyStd, 0.1 * (open - closed));
    const double full = widest > closed ? widest - closed : open - closed;
    std::vector<int> frames;
    for (Eigen::Index t = 0; t < e.size(); ++t)
        if (e[t] > threshold)
            frames.push_back(static_cast<int>(t));
    if (frames.size() < 2 || !(full > 0))
        throw Error(who + ": no speech above the region's neutral noise (" + std::to_string(frames.size()) + " frames)");
    std::stable_sort(frames.begin(), frames.end(), [&](int a, int b) { return e[a] < e[b]; });
    SpeechSamples s;
    s.frames = frames;
    s.samples.resize(clip.rows(), static_cast<Eigen::Index>(frames.size()));
    s.levels.resize(static_cast<Eigen::Index>(frames.size()));
    for (std::size_t i = 0; i < frames.size(); ++i) {
        s.samples.col(static_cast<Eigen::Index>(i)) = clip.col(frames[i]);
        s.levels[static_cast<Eigen::Index>(i)] = std::clamp((e[frames[i]] - closed) / full, 0.02, 1.0);
    }
    return s;
}

} // namespace coart
