#include "core/train/BoundedGesture.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace coart {

namespace {

Eigen::VectorXd energies(const Eigen::MatrixXd& samples, const Eigen::VectorXd& mean)
{
    return (samples.colwise() - mean).colwise().norm().transpose();
}

Eigen::VectorXd movingMedian(const Eigen::VectorXd& v, int halfWidth)
{
    if (halfWidth <= 0)
        return v;
    Eigen::VectorXd out(v.size());
    std::vector<double> window;
    for (Eigen::Index t = 0; t < v.size(); ++t) {
        window.clear();
        for (Eigen::Index s = std::max<Eigen::Index>(0, t - halfWidth);
             s <= std::min<Eigen::Index>(v.size() - 1, t + halfWidth); ++s)
            window.push_back(v[s]);
        std::nth_element(window.begin(), window.begin() + window.size() / 2, window.end());
        out[t] = window[window.size() / 2];
    }
    return out;
}

} // namespace

NeutralEnergy neutralEnergy(const Eigen::MatrixXd& neutral)
{
    if (neutral.cols() < 3)
        throw Error("neutral clip: needs at least 3 frames");
    if (!neutral.allFinite())
        throw Error("neutral clip: samples contain NaN or Inf");
    NeutralEnergy n;
    n.mean = neutral.rowwise().mean();
    const Eigen::VectorXd e = energies(neutral, neutral.leftCols(std::min<Eigen::Index>(kLeadFrames, neutral.cols()))
                                                    .rowwise()
                                                    .mean());
    n.energyMean = e.mean();
    n.energyStd = std::sqrt((e.array() - n.energyMean).square().sum() / double(e.size() - 1));
    const Eigen::VectorXd motion =
        (neutral.rightCols(neutral.cols() - 1) - neutral.leftCols(neutral.cols() - 1)).colwise().norm().transpose();
    n.motionMean = motion.mean();
    n.motionStd = std::sqrt((motion.array() - n.motionMean).square().sum() / double(std::max<Eigen::Index>(1, motion.size() - 1)));
    return n;
}

BoundedGestureResult findBoundedGesture(const Eigen::MatrixXd& clip, const NeutralEnergy& neutral,
                                        const std::string& who, const BoundedGestureOptions& o)
{
    if (clip.cols() == 0)
        throw Error(who + ": the clip has no frames");
    if (clip.rows() != neutral.mean.size())
        throw Error(who + ": samples have " + std::to_string(clip.rows()) + " pixels, the neutral model " +
                    std::to_string(neutral.mean.size()));
    if (!clip.allFinite())
        throw Error(who + ": samples contain NaN or Inf");

    BoundedGestureResult r;
    const Eigen::VectorXd start = clip.leftCols(std::min<Eigen::Index>(kLeadFrames, clip.cols())).rowwise().mean();
    r.energy = movingMedian(energies(clip, start), o.smoothing);
    const double maxEnergy = r.energy.maxCoeff();
    const double noiseLevel = neutral.energyMean + o.onsetSigmas * neutral.energyStd;
    r.threshold = std::max(noiseLevel, neutral.energyMean + o.onsetFraction * (maxEnergy - neutral.energyMean));
    if (!(maxEnergy > noiseLevel))
        throw Error(who + ": no motion above the neutral noise (peak difference energy " + std::to_string(maxEnergy) +
                    ", neutral " + std::to_string(neutral.energyMean) + " ± " + std::to_string(neutral.energyStd) +
                    ")");

    // Where the gesture starts moving: the first of two consecutive frames above the threshold.
    const int T = static_cast<int>(clip.cols());
    int rise = 0;
    while (rise < T && !(r.energy[rise] > r.threshold && (rise + 1 >= T || r.energy[rise + 1] > r.threshold)))
        ++rise;
    // The peak: the first frame after the rise from which the samples stay still (the actor's hold) …
    const double stillLevel = neutral.motionMean + o.motionSigmas * neutral.motionStd;
    auto motion = [&](int t) { return (clip.col(t + 1) - clip.col(t)).norm(); };
    int peak = -1;
    for (int t = rise; t + o.stillFrames < T && peak < 0; ++t) {
        bool still = r.energy[t] > r.threshold;
        for (int s = 0; still && s < o.stillFrames; ++s)
            still = motion(t + s) <= stillLevel;
        if (still)
            peak = t;
    }
    // … or, without a hold, the first frame that reaches the maximum energy (within noise).
    const double peakLevel = std::min(maxEnergy - (1.0 - o.peakFraction) * (maxEnergy - neutral.energyMean),
                                      maxEnergy - o.peakSigmas * neutral.energyStd);
    if (peak < 0) {
        peak = 0;
        while (r.energy[peak] < peakLevel)
            ++peak;
    }
    // The onset: walking back from the peak, the last frame still above the threshold, so a noise blip early in
    // the clip does not start the gesture.
    int first = peak;
    while (first > 0 && r.energy[first - 1] > r.threshold)
        --first;
    r.range = {first, peak};
    return r;
}

} // namespace coart
