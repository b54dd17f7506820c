#include "core/train/IncidentalMotion.h"

#include <algorithm>
#include <cmath>

namespace coart {

namespace {

constexpr double kMadToSigma = 1.4826; // a normal distribution's σ per median absolute deviation

double median(std::vector<double> v)
{
    if (v.empty())
        return 0;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

// ‖x_t − m‖ per column, m the per-pixel median over the columns `use` marks (all when empty): a reference the
// few moving frames cannot drag, as a mean would.
std::vector<double> distances(const Eigen::MatrixXd& samples, const std::vector<bool>& use)
{
    Eigen::VectorXd m(samples.rows());
    std::vector<double> row;
    for (Eigen::Index i = 0; i < samples.rows(); ++i) {
        row.clear();
        for (Eigen::Index t = 0; t < samples.cols(); ++t)
            if (use.empty() || use[static_cast<std::size_t>(t)])
                row.push_back(samples(i, t));
        m[i] = median(row);
    }
    std::vector<double> d(static_cast<std::size_t>(samples.cols()));
    for (Eigen::Index t = 0; t < samples.cols(); ++t)
        d[static_cast<std::size_t>(t)] = (samples.col(t) - m).norm();
    return d;
}

RestSpread spreadOf(const std::vector<double>& d, const std::vector<bool>& use)
{
    std::vector<double> kept;
    for (std::size_t t = 0; t < d.size(); ++t)
        if (use.empty() || use[t])
            kept.push_back(d[t]);
    RestSpread s;
    s.median = median(kept);
    for (double& v : kept)
        v = std::abs(v - s.median);
    s.deviation = kMadToSigma * median(kept);
    return s;
}

} // namespace

RestSpread restSpread(const Eigen::MatrixXd& samples) { return spreadOf(distances(samples, {}), {}); }

std::vector<bool> findIncidentalMotion(const Eigen::MatrixXd& samples, const RestSpread& reference,
                                       const Eigen::VectorXd* neutralMean, const IncidentalOptions& o)
{
    const std::size_t T = static_cast<std::size_t>(samples.cols());
    std::vector<bool> flags(T, false);
    if (T == 0)
        return flags;
    // The clip's own rest: its frames nearest the neutral face (all of them for the neutral clip itself). Not its
    // median frame: a word or a glance may take more than half of a short clip.
    std::vector<bool> still(T, true);
    if (neutralMean && T >= 5) {
        std::vector<double> near(T);
        for (std::size_t t = 0; t < T; ++t)
            near[t] = (samples.col(static_cast<Eigen::Index>(t)) - *neutralMean).norm();
        std::vector<double> sorted = near;
        const auto cut = sorted.begin() + static_cast<std::ptrdiff_t>(o.restShare * double(T));
        std::nth_element(sorted.begin(), cut, sorted.end());
        for (std::size_t t = 0; t < T; ++t)
            still[t] = near[t] <= *cut;
    }
    // Twice: the second pass measures the clip's rest without the frames the first found moving, so a clip with
    // several blinks does not hide them in its own spread.
    for (int pass = 0; pass < 2; ++pass) {
        const std::vector<double> d = distances(samples, still);
        const RestSpread own = spreadOf(d, still);
        const double threshold = own.median + o.sigmas * std::max(own.deviation, reference.deviation);
        std::vector<bool> moving(T, false);
        for (std::size_t t = 0; t < T; ++t)
            if (d[t] > threshold)
                for (std::size_t s = t >= static_cast<std::size_t>(o.margin) ? t - static_cast<std::size_t>(o.margin) : 0;
                     s <= std::min(T - 1, t + static_cast<std::size_t>(o.margin)); ++s)
                    moving[s] = true;
        flags = moving;
        if (std::count(moving.begin(), moving.end(), false) < 3)
            break; // too little left at rest to measure it again
        for (std::size_t t = 0; t < T; ++t)
            still[t] = !moving[t];
    }
    return flags;
}

std::vector<FrameRange> flaggedRuns(const std::vector<bool>& flags)
{
    std::vector<FrameRange> runs;
    for (std::size_t t = 0; t < flags.size(); ++t) {
        if (!flags[t])
            continue;
        if (!runs.empty() && runs.back().last + 1 == static_cast<int>(t))
            runs.back().last = static_cast<int>(t);
        else
            runs.push_back({static_cast<int>(t), static_cast<int>(t)});
    }
    return runs;
}

} // namespace coart
