#include "core/train/GestureCheck.h"

#include "core/Error.h"
#include "core/model/RegionMask.h"
#include "core/model/RegionClassifier.h"
#include "core/model/RegionSampler.h"

#include <algorithm>
#include <cmath>

namespace coart {

namespace {

// Samples of the clip's frames with a face (d x n) and their frame numbers.
Eigen::MatrixXd samplesOf(const TrainingClip& clip, const RegionSampler& sampler, std::vector<int>& frames)
{
    frames.clear();
    for (std::size_t f = 0; f < clip.frames.size(); ++f)
        if (clip.found.empty() || clip.found[f])
            frames.push_back(static_cast<int>(f));
    Eigen::MatrixXd X(sampler.dimension(), static_cast<Eigen::Index>(frames.size()));
    for (std::size_t i = 0; i < frames.size(); ++i)
        sampler.sample(clip.frames[static_cast<std::size_t>(frames[i])], X.col(static_cast<Eigen::Index>(i)));
    return X;
}

// Per column: ‖P(x_t − mean of the first kLeadFrames columns)‖, P projecting out the neutral drift.
Eigen::VectorXd energyCurve(const Eigen::MatrixXd& X, const NeutralEnergy& n)
{
    const Eigen::Index lead = std::min<Eigen::Index>(kLeadFrames, X.cols());
    const Eigen::VectorXd start = X.leftCols(lead).rowwise().mean();
    Eigen::MatrixXd D = X.colwise() - start;
    if (n.nuisance.cols() > 0)
        D -= n.nuisance * (n.nuisance.transpose() * D);
    return D.colwise().norm().transpose();
}

std::string percent(int part, int whole)
{
    return std::to_string(whole > 0 ? static_cast<int>(std::lround(100.0 * part / whole)) : 0) + " %";
}

} // namespace

GestureCheckResult checkGesture(const FaceTemplate& t, const TrainingClip& neutral, const TrainingClip& gesture,
                                const std::string& gestureName, const GestureCheckOptions& o)
{
    GestureCheckResult r;
    r.frames = static_cast<int>(gesture.frames.size());
    r.found = gesture.found.empty() ? r.frames
                                    : static_cast<int>(std::count(gesture.found.begin(), gesture.found.end(), true));
    for (std::size_t j = 0; j < t.regions.size(); ++j)
        for (int m : gesture.muscles)
            if (std::find(t.regions[j].muscles.begin(), t.regions[j].muscles.end(), m) != t.regions[j].muscles.end()) {
                r.expectedRegions.push_back(static_cast<int>(j));
                break;
            }
    r.motion.assign(t.regions.size(), 0.0);
    r.energy.assign(gesture.frames.size(), 0.0);
    if (r.found < std::max(1.0, o.minFoundFraction * r.frames)) {
        r.faceLost = true;
        r.warning = "the face was found in only " + percent(r.found, r.frames) + " of the " + gestureName +
                    " frames — face the camera in good light and record again?";
        if (r.found < kLeadFrames + 1)
            return r;
    }
    std::vector<int> frameNumbers;
    std::vector<Eigen::VectorXd> curves(t.regions.size());
    for (std::size_t j = 0; j < t.regions.size(); ++j) {
        const RegionSampler sampler(t.regions[j].name, regionMask(t.regions[j], t.canonicalSize));
        std::vector<int> ignored;
        const NeutralEnergy n = neutralEnergy(samplesOf(neutral, sampler, ignored));
        curves[j] = energyCurve(samplesOf(gesture, sampler, frameNumbers), n);
        r.motion[j] = (curves[j].maxCoeff() - n.energyMean) / std::max(n.energyStd, 1e-9);
    }
    r.mostMoved = static_cast<int>(std::max_element(r.motion.begin(), r.motion.end()) - r.motion.begin());
    if (r.expectedRegions.empty())
        return r;
    const int best = *std::max_element(r.expectedRegions.begin(), r.expectedRegions.end(),
                                       [&](int a, int b) { return r.motion[std::size_t(a)] < r.motion[std::size_t(b)]; });
    // The review's curve and range come from the expected region that moved most.
    const Eigen::VectorXd& e = curves[std::size_t(best)];
    const double lo = e.minCoeff(), hi = e.maxCoeff();
    for (std::size_t i = 0; i < frameNumbers.size(); ++i)
        r.energy[std::size_t(frameNumbers[i])] = hi > lo ? (e[Eigen::Index(i)] - lo) / (hi - lo) : 0.0;
    const std::string expected = t.regions[std::size_t(best)].name;
    if (!r.faceLost && r.motion[std::size_t(best)] < o.minMotion) {
        r.weak = true;
        r.warning = "the " + gestureName + " barely moved the " + expected + " — record again, and make it bigger?";
        return r;
    }
    if (!r.faceLost &&
        std::find(r.expectedRegions.begin(), r.expectedRegions.end(), r.mostMoved) == r.expectedRegions.end() &&
        r.motion[std::size_t(r.mostMoved)] > o.wrongRegionRatio * r.motion[std::size_t(best)]) {
        r.wrongRegions = true;
        r.warning = "the " + gestureName + " moved the " + t.regions[std::size_t(r.mostMoved)].name + " more than the " +
                    expected + " — was it the right gesture? Record again?";
    }
    try {
        const RegionSampler sampler(expected, regionMask(t.regions[std::size_t(best)], t.canonicalSize));
        std::vector<int> ignored;
        const NeutralEnergy n = neutralEnergy(samplesOf(neutral, sampler, ignored));
        const BoundedGestureResult b = findBoundedGesture(samplesOf(gesture, sampler, frameNumbers), n,
                                                          "the " + gestureName, o.bounded);
        r.bounded = FrameRange{frameNumbers[std::size_t(b.range.first)], frameNumbers[std::size_t(b.range.last)]};
    } catch (const Error& e) {
        if (r.warning.empty()) {
            r.weak = true;
            r.warning = "the " + gestureName + ": " + e.what() + " — record again?";
        }
    }
    return r;
}

} // namespace coart

namespace coart {

std::vector<double> actuationCurve(const ActorModel& model, const TrainingClip& clip)
{
    const FaceTemplate& t = model.faceTemplate;
    std::vector<double> curve(clip.frames.size(), 0.0);
    if (clip.muscles.empty())
        return curve;
    std::vector<std::pair<std::size_t, RegionSampler>> regions;
    for (std::size_t j = 0; j < t.regions.size() && j < model.regions.size(); ++j)
        for (int m : clip.muscles)
            if (std::find(t.regions[j].muscles.begin(), t.regions[j].muscles.end(), m) != t.regions[j].muscles.end()) {
                if (model.regions[j].trained())
                    regions.emplace_back(j, RegionSampler(t.regions[j].name, regionMask(t.regions[j], t.canonicalSize)));
                break;
            }
    std::vector<double> levels(t.muscles.size());
    for (std::size_t f = 0; f < clip.frames.size(); ++f) {
        if (!clip.found.empty() && !clip.found[f])
            continue;
        std::fill(levels.begin(), levels.end(), 0.0);
        for (const auto& [j, sampler] : regions)
            applyRegionState(model.regions[j], classifyRegion(model.regions[j], sampler.sample(clip.frames[f])), levels);
        double sum = 0;
        for (int m : clip.muscles)
            sum += levels[static_cast<std::size_t>(m)];
        curve[f] = sum / double(clip.muscles.size());
    }
    return curve;
}

} // namespace coart
