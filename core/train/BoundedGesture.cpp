#include "core/train/BoundedGesture.h"

#include "core/Error.h"
#include "core/train/Pca.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace coart {

namespace {

// The part of differences (d x n) outside the neutral drift directions U: (I − U Uᵀ) D.
Eigen::MatrixXd withoutDrift(const Eigen::MatrixXd& differences, const Eigen::MatrixXd& U)
{
    if (U.cols() == 0)
        return differences;
    return differences - U * (U.transpose() * differences);
}

Eigen::VectorXd energies(const Eigen::MatrixXd& samples, const Eigen::VectorXd& reference, const Eigen::MatrixXd& U)
{
    return withoutDrift(samples.colwise() - reference, U).colwise().norm().transpose();
}

// ‖P(x_{t+w} − x_t)‖ for t = 0 .. n−1−w (empty when n <= w): how far the samples move over w frames. Over a few
// frames a slow movement stands out of the sensor noise, which a single step does not average down.
Eigen::VectorXd motions(const Eigen::MatrixXd& samples, const Eigen::MatrixXd& U, int w)
{
    const Eigen::Index n = samples.cols() - w;
    if (n <= 0)
        return {};
    return withoutDrift(samples.rightCols(n) - samples.leftCols(n), U).colwise().norm().transpose();
}

double sampleStd(const Eigen::VectorXd& v, double mean)
{
    return std::sqrt((v.array() - mean).square().sum() / double(std::max<Eigen::Index>(1, v.size() - 1)));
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

NeutralEnergy neutralEnergy(const Eigen::MatrixXd& neutral, const NeutralDriftOptions& o)
{
    if (neutral.cols() < 3)
        throw Error("neutral clip: needs at least 3 frames");
    if (!neutral.allFinite())
        throw Error("neutral clip: samples contain NaN or Inf");
    NeutralEnergy n;
    n.mean = neutral.rowwise().mean();
    // The drift directions: principal components of the neutral clip well above its noise floor. Sensor noise
    // spreads evenly over all directions, so the median variance estimates it; pose and light drift concentrate
    // in a few. Capped so a short neutral clip cannot explain away everything.
    n.nuisance.resize(neutral.rows(), 0);
    try {
        const PcaResult p = pca(neutral);
        const Eigen::Index all = p.variances.size();
        std::vector<double> v(p.variances.data(), p.variances.data() + all);
        std::nth_element(v.begin(), v.begin() + all / 2, v.end());
        const double floor = v[static_cast<std::size_t>(all / 2)];
        const Eigen::Index cap = static_cast<Eigen::Index>(o.maxDriftFraction * double(neutral.cols()));
        Eigen::Index k = 0;
        while (k < std::min(cap, all) && p.variances[k] > o.driftFactor * floor)
            ++k;
        n.nuisance = p.components.leftCols(k);
    } catch (const Error&) {
        // Identical neutral frames (no variation at all): nothing to project out.
    }
    const Eigen::VectorXd e = energies(
        neutral, neutral.leftCols(std::min<Eigen::Index>(kLeadFrames, neutral.cols())).rowwise().mean(), n.nuisance);
    n.energyMean = e.mean();
    n.energyStd = sampleStd(e, n.energyMean);
    const Eigen::VectorXd motion = motions(neutral, n.nuisance, kMotionWindow);
    n.motionMean = motion.mean();
    n.motionStd = sampleStd(motion, n.motionMean);
    return n;
}

Eigen::VectorXd differenceEnergy(const Eigen::MatrixXd& samples, const Eigen::VectorXd& reference,
                                 const NeutralEnergy& neutral)
{
    return energies(samples, reference, neutral.nuisance);
}

BoundedGestureResult findBoundedGesture(const Eigen::MatrixXd& clip, const NeutralEnergy& neutral,
                                        const std::string& who, const BoundedGestureOptions& o)
{
    if (clip.cols() == 0)
        throw Error(who + ": the clip has no frames");
    if (clip.rows() != neutral.mean.size() || (neutral.nuisance.cols() && neutral.nuisance.rows() != clip.rows()))
        throw Error(who + ": samples have " + std::to_string(clip.rows()) + " pixels, the neutral model " +
                    std::to_string(neutral.mean.size()));
    if (!clip.allFinite())
        throw Error(who + ": samples contain NaN or Inf");

    BoundedGestureResult r;
    const Eigen::VectorXd start = clip.leftCols(std::min<Eigen::Index>(kLeadFrames, clip.cols())).rowwise().mean();
    r.energy = movingMedian(energies(clip, start, neutral.nuisance), o.smoothing);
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
    // The peak (the first frame of maximum actuation): first where the energy reaches the level the clip holds —
    // the median energy of the frames near the maximum, so drift or a noisy frame in the hold that lifts the
    // maximum does not push the peak late — within noise or a small fraction of the range …
    std::vector<double> top;
    for (int t = 0; t < T; ++t)
        if (r.energy[t] >= neutral.energyMean + o.plateauFraction * (maxEnergy - neutral.energyMean))
            top.push_back(r.energy[t]);
    std::nth_element(top.begin(), top.begin() + static_cast<std::ptrdiff_t>(top.size() / 2), top.end());
    const double plateau = top[top.size() / 2];
    const double reach = plateau - std::max(o.peakSigmas * neutral.energyStd,
                                            (1.0 - o.peakFraction) * (plateau - neutral.energyMean));
    int reached = std::min(rise, T - 1);
    while (reached + 1 < T && r.energy[reached] < reach)
        ++reached;
    // … then, as energy need not grow monotonically with actuation (a closing eyelid first covers the bright
    // iris, then shows the darker lid), where the motion has died down: the first frame from which it stays, for
    // stillFrames steps, at the neutral level or below a fraction of the rise's fastest motion (the actor's hold),
    // looking no further than the energy stays in the upper half.
    const Eigen::VectorXd motion = motions(clip, neutral.nuisance, kMotionWindow);
    const int M = static_cast<int>(motion.size());
    double fastest = 0;
    for (int t = rise; t < std::min(reached, M); ++t)
        fastest = std::max(fastest, motion[t]);
    const double stillLevel =
        std::max(neutral.motionMean + o.motionSigmas * neutral.motionStd, o.stillFraction * fastest);
    const double upperHalf = neutral.energyMean + 0.5 * (plateau - neutral.energyMean);
    int peak = reached;
    for (int t = reached; t + o.stillFrames <= M && r.energy[t] >= upperHalf; ++t) {
        bool still = true;
        for (int s = 0; still && s < o.stillFrames; ++s)
            still = motion[t + s] <= stillLevel;
        if (still) {
            peak = t;
            break;
        }
    }
    // The onset: walking back from the peak, the last frame still above the threshold, so a noise blip early in
    // the clip does not start the gesture; then on down the rise while the energy still falls and stays above
    // the neutral level, since an ease-in starts well below any threshold.
    int first = peak;
    while (first > 0 && r.energy[first - 1] > r.threshold)
        --first;
    const double base = neutral.energyMean + o.baseSigmas * neutral.energyStd;
    while (first > 0 && r.energy[first - 1] > base && r.energy[first - 1] < r.energy[first])
        --first;
    r.range = {first, peak};
    return r;
}

} // namespace coart
