#include "core/train/ActorTrainer.h"

#include "core/Error.h"
#include "core/face/FaceAligner.h"
#include "core/model/RegionClassifier.h"
#include "core/model/RegionMask.h"
#include "core/model/RegionSampler.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace coart {

namespace {

using nlohmann::json;

// Region samples of the usable frames of a clip: d x T', and the clip frame index of each column.
struct ClipSamples {
    Eigen::MatrixXd X;
    std::vector<int> frameIndex;
};

ClipSamples sampleClip(const TrainingClip& clip, const RegionSampler& sampler)
{
    ClipSamples s;
    for (std::size_t t = 0; t < clip.frames.size(); ++t)
        if (clip.found.empty() || clip.found[t])
            s.frameIndex.push_back(static_cast<int>(t));
    s.X.resize(sampler.dimension(), static_cast<Eigen::Index>(s.frameIndex.size()));
    for (std::size_t i = 0; i < s.frameIndex.size(); ++i) {
        try {
            sampler.sample(clip.frames[static_cast<std::size_t>(s.frameIndex[i])], s.X.col(static_cast<Eigen::Index>(i)));
        } catch (const Error& e) {
            throw Error("clip \"" + clip.name + "\", frame " + std::to_string(s.frameIndex[i]) + ": " + e.what());
        }
    }
    return s;
}

// The region samples of every clip `take` accepts, side by side (d x total frames with a face).
template <typename Predicate>
Eigen::MatrixXd sampleClips(const std::vector<TrainingClip>& clips, const RegionSampler& sampler, Predicate take)
{
    std::vector<Eigen::MatrixXd> parts;
    Eigen::Index total = 0;
    for (const auto& c : clips)
        if (take(c)) {
            parts.push_back(sampleClip(c, sampler).X);
            total += parts.back().cols();
        }
    Eigen::MatrixXd out(sampler.dimension(), total);
    total = 0;
    for (const auto& p : parts) {
        out.middleCols(total, p.cols()) = p;
        total += p.cols();
    }
    return out;
}

std::vector<int> intersect(const std::vector<int>& a, const std::vector<int>& b)
{
    std::vector<int> out;
    for (int m : a)
        if (std::find(b.begin(), b.end(), m) != b.end())
            out.push_back(m);
    return out;
}

// Cross-validation over the frames of the bounded gestures: fold f holds out one contiguous block of each entry's
// states, [f·n/F, (f+1)·n/F). A gesture is a smooth ramp, so holding out every F-th state instead would leave both
// neighbours of each held-out state in training and flatter the figure.
json crossValidate(const RegionTrainingSet& set, const BasisOptions& basis, int folds)
{
    std::map<std::string, std::pair<int, int>> right; // entry → (right muscle, tried)
    std::map<std::string, double> levelError;
    int tried = 0, correct = 0;
    double error = 0;
    for (int f = 0; f < folds; ++f) {
        RegionTrainingSet train = set;
        struct HeldOut {
            std::size_t entry;
            Eigen::VectorXd x;
            double level;
        };
        std::vector<HeldOut> held;
        for (std::size_t e = 0; e < set.entries.size(); ++e) {
            const auto& src = set.entries[e];
            const Eigen::Index n = src.samples.cols();
            std::vector<Eigen::Index> keep;
            for (Eigen::Index t = 0; t < n; ++t) {
                const double level = src.levels.size() ? src.levels[t] : (t + 1.0) / double(n);
                if (n >= 3 && t * folds / n == f)
                    held.push_back({e, src.samples.col(t), level});
                else
                    keep.push_back(t);
            }
            auto& dst = train.entries[e];
            dst.samples.resize(src.samples.rows(), static_cast<Eigen::Index>(keep.size()));
            dst.levels.resize(static_cast<Eigen::Index>(keep.size()));
            for (std::size_t i = 0; i < keep.size(); ++i) {
                dst.samples.col(static_cast<Eigen::Index>(i)) = src.samples.col(keep[i]);
                dst.levels[static_cast<Eigen::Index>(i)] =
                    src.levels.size() ? src.levels[keep[i]] : (keep[i] + 1.0) / double(n);
            }
        }
        if (held.empty())
            continue;
        const RegionModel model = trainRegion(train, basis);
        for (const auto& h : held) {
            const RegionState s = classifyRegion(model, h.x);
            const auto& name = set.entries[h.entry].name;
            const bool ok = s.entry >= 0 && model.entries[static_cast<std::size_t>(s.entry)].muscles ==
                                                set.entries[h.entry].muscles;
            const double err = std::abs((ok ? s.level : 0.0) - h.level);
            right[name].first += ok;
            right[name].second += 1;
            levelError[name] += err;
            correct += ok;
            error += err;
            ++tried;
        }
    }
    json j;
    j["held_out"] = tried;
    j["accuracy"] = tried ? double(correct) / tried : 0.0;
    j["actuation_mae"] = tried ? error / tried : 0.0;
    json per = json::object();
    for (const auto& [name, counts] : right)
        per[name] = {{"accuracy", double(counts.first) / counts.second},
                     {"actuation_mae", levelError[name] / counts.second},
                     {"held_out", counts.second}};
    j["per_entry"] = per;
    return j;
}

} // namespace

// §3: difference images of each gesture's peak frames against neutral. The peak frames of a clip are the frame
// farthest from the neutral mean and its neighbours (whole-frame energy, independent of any region mask).
RoiProposal proposeRegionsFromClips(const FaceTemplate& t, const std::vector<TrainingClip>& clips, const RoiProposalOptions& o)
{
    std::vector<cv::Mat> neutral;
    for (const auto& c : clips)
        if (c.gesture == "neutral")
            for (std::size_t f = 0; f < c.frames.size(); ++f)
                if (c.found.empty() || c.found[f])
                    neutral.push_back(c.frames[f]);
    if (neutral.size() < 2)
        throw Error("region proposal: the neutral clip needs at least 2 frames with a face");
    cv::Mat1f mean(t.canonicalSize, 0.f);
    for (const auto& f : neutral) {
        if (f.size() != t.canonicalSize || f.type() != CV_32FC1)
            throw Error("region proposal: neutral frames must be canonical single-channel float frames");
        mean += f;
    }
    mean /= double(neutral.size());
    std::vector<GesturePeak> peaks;
    for (const auto& c : clips) {
        if (c.gesture == "neutral")
            continue;
        int best = -1;
        double bestEnergy = -1;
        for (std::size_t f = 0; f < c.frames.size(); ++f) {
            if (!c.found.empty() && !c.found[f])
                continue;
            if (c.frames[f].size() != t.canonicalSize || c.frames[f].type() != CV_32FC1)
                throw Error("clip \"" + c.name + "\", frame " + std::to_string(f) +
                            ": not a canonical single-channel float frame");
            const double e = cv::norm(c.frames[f], mean, cv::NORM_L2);
            if (e > bestEnergy) {
                bestEnergy = e;
                best = static_cast<int>(f);
            }
        }
        GesturePeak g;
        g.muscles = c.muscles;
        for (int f = std::max(0, best - 1); f <= std::min<int>(static_cast<int>(c.frames.size()) - 1, best + 1); ++f)
            if (c.found.empty() || c.found[static_cast<std::size_t>(f)])
                g.frames.push_back(c.frames[static_cast<std::size_t>(f)]);
        peaks.push_back(std::move(g));
    }
    return proposeRegions(t, neutral, peaks, o);
}

ActorModel trainActor(const std::string& actor, const FaceTemplate& projectTemplate,
                      const std::vector<TrainingClip>& clips, const ActorTrainingOptions& o,
                      const TrainingProgress& progress)
{
    validateTemplate(projectTemplate);
    auto report = [&](double fraction, const std::string& stage) {
        if (progress && !progress(fraction, stage))
            throw Error("training cancelled");
    };
    if (clips.empty())
        throw Error("actor \"" + actor + "\": the session has no clips");
    bool anyNeutral = false;
    for (const auto& c : clips) {
        if (c.frames.empty())
            throw Error("clip \"" + c.name + "\": no frames");
        if (!c.found.empty() && c.found.size() != c.frames.size())
            throw Error("clip \"" + c.name + "\": found flags do not match the frames");
        if (!c.found.empty() && std::none_of(c.found.begin(), c.found.end(), [](bool b) { return b; }))
            throw Error("clip \"" + c.name + "\": the face was not found in any frame");
        anyNeutral = anyNeutral || c.gesture == "neutral";
        for (int m : c.muscles)
            if (m < 0 || static_cast<std::size_t>(m) >= projectTemplate.muscles.size())
                throw Error("clip \"" + c.name + "\": unknown muscle index " + std::to_string(m));
        if (c.gesture != "neutral" && c.muscles.empty())
            throw Error("clip \"" + c.name + "\": gesture \"" + c.gesture + "\" actuates no muscles");
    }
    if (!anyNeutral)
        throw Error("actor \"" + actor + "\": the session has no neutral clip");
    if (std::all_of(clips.begin(), clips.end(), [](const TrainingClip& c) { return c.gesture == "neutral"; }))
        throw Error("actor \"" + actor + "\": the session has no gesture clip (record at least one gesture)");

    ActorModel model;
    json proposalReport = json::array();
    if (o.proposeRegions || o.useProposedRegions) {
        report(0.0, "proposing regions");
        const RoiProposal proposal = proposeRegionsFromClips(projectTemplate, clips, o.roi);
        model.proposedTemplate = applyProposal(projectTemplate, proposal);
        for (std::size_t j = 0; j < projectTemplate.regions.size(); ++j)
            proposalReport.push_back({{"region", projectTemplate.regions[j].name},
                                      {"area", cv::countNonZero(proposal.regionMasks[j])},
                                      {"overlap_with_template", proposal.overlapWithTemplate[j]}});
    }
    const FaceTemplate& t = o.useProposedRegions ? model.proposedTemplate : projectTemplate;
    model.actor = actor;
    model.faceTemplate = t;
    model.normalisation = o.normalisation;
    model.normalisation.canonicalSize = t.canonicalSize;
    model.basis = o.basis.kind;
    model.trainingParameters = {{"basis", basisKindName(o.basis.kind)},
                                {"variance_to_keep", o.basis.varianceToKeep},
                                {"max_components", o.basis.maxComponents},
                                {"gate_sigmas", o.basis.gateSigmas},
                                {"ica_contrast", icaContrastName(o.basis.ica.contrast)},
                                {"ica_orthogonalization", o.basis.ica.orthogonalization ==
                                                                  IcaOrthogonalization::Symmetric
                                                              ? "symmetric"
                                                              : "deflation"},
                                {"ica_tolerance", o.basis.ica.tolerance},
                                {"ica_seed", o.basis.ica.seed},
                                {"onset_sigmas", o.bounded.onsetSigmas},
                                {"peak_fraction", o.bounded.peakFraction},
                                {"aligner", o.normalisation.aligner},
                                {"lighting", o.normalisation.lighting},
                                {"marker_transform", o.normalisation.markerTransform},
                                {"transform_smoothing", transformSmoothingName(o.normalisation.smoothTransform)},
                                {"whiten_noise", o.basis.whitenNoise},
                                {"whitening_shrinkage", o.basis.whiteningShrinkage},
                                {"canonical_size", {t.canonicalSize.width, t.canonicalSize.height}},
                                {"use_proposed_regions", o.useProposedRegions}};
    json regionsReport = json::array();
    json untrainedRegions = json::array();

    const double regionShare = 1.0 / double(t.regions.size());
    for (std::size_t j = 0; j < t.regions.size(); ++j) {
        const Region& region = t.regions[j];
        report(j * regionShare, "region " + region.name);
        const RegionSampler sampler(region.name, regionMask(region, t.canonicalSize));

        RegionTrainingSet set;
        set.region = region.name;
        set.neutral = sampleClips(clips, sampler, [](const TrainingClip& c) { return c.gesture == "neutral"; });
        const NeutralEnergy neutral = neutralEnergy(set.neutral);

        json entriesReport = json::array();
        for (const auto& c : clips) {
            if (c.gesture == "neutral")
                continue;
            const std::vector<int> muscles = intersect(c.muscles, region.muscles);
            if (muscles.empty())
                continue;
            const ClipSamples s = sampleClip(c, sampler);
            const std::string who = "clip \"" + c.name + "\", region \"" + region.name + "\"";
            FrameRange range;
            bool automatic = !c.range.has_value();
            if (c.range) {
                range = *c.range;
                if (!range.valid() || range.last >= static_cast<int>(c.frames.size()))
                    throw Error(who + ": bounded range [" + std::to_string(range.first) + ", " +
                                std::to_string(range.last) + "] is outside the clip's " +
                                std::to_string(c.frames.size()) + " frames");
            } else {
                const BoundedGestureResult b = findBoundedGesture(s.X, neutral, who, o.bounded);
                range = {s.frameIndex[static_cast<std::size_t>(b.range.first)],
                         s.frameIndex[static_cast<std::size_t>(b.range.last)]};
            }
            std::vector<Eigen::Index> cols;
            for (std::size_t i = 0; i < s.frameIndex.size(); ++i)
                if (s.frameIndex[i] >= range.first && s.frameIndex[i] <= range.last)
                    cols.push_back(static_cast<Eigen::Index>(i));
            if (cols.empty())
                throw Error(who + ": no usable frames in the bounded range");
            RegionTrainingSet::Entry entry;
            entry.muscles = muscles;
            // A single muscle keeps its name; several muscles of one region together form a pseudo-muscle (§5.1.1)
            // named after the co-articulation gesture.
            entry.name = muscles.size() == 1 ? t.muscles[static_cast<std::size_t>(muscles[0])].name : c.gesture;
            entry.samples.resize(sampler.dimension(), static_cast<Eigen::Index>(cols.size()));
            for (std::size_t i = 0; i < cols.size(); ++i)
                entry.samples.col(static_cast<Eigen::Index>(i)) = s.X.col(cols[i]);
            set.entries.push_back(std::move(entry));
            entriesReport.push_back({{"entry", set.entries.back().name},
                                     {"clip", c.name},
                                     {"muscles", muscles},
                                     {"range", {range.first, range.last}},
                                     {"automatic", automatic},
                                     {"states", static_cast<int>(cols.size())}});
        }
        if (set.entries.empty()) {
            // A session that records only some gestures (e.g. neutral + smile) trains the regions it actuates; this
            // one keeps its neutral mean, no basis and no entries, so analysis reports it neutral (untrained).
            RegionModel untrained;
            untrained.region = region.name;
            untrained.basis = o.basis.kind;
            untrained.neutralMean = neutral.mean;
            untrained.B.resize(sampler.dimension(), 0);
            untrained.M.resize(0, sampler.dimension());
            untrained.gram.resize(0, 0);
            model.regions.push_back(std::move(untrained));
            json missing = json::array();
            for (int m : region.muscles)
                missing.push_back(t.muscles[static_cast<std::size_t>(m)].name);
            untrainedRegions.push_back(region.name);
            regionsReport.push_back({{"region", region.name},
                                     {"untrained", true},
                                     {"missing_muscles", missing},
                                     {"basis", basisKindName(o.basis.kind)},
                                     {"samples", set.neutral.cols()},
                                     {"pixels", sampler.dimension()},
                                     {"components", 0},
                                     {"entries", json::array()}});
            continue;
        }
        if (o.restFromOtherGestures)
            set.rest = sampleClips(clips, sampler, [&](const TrainingClip& c) {
                return c.gesture != "neutral" && intersect(c.muscles, region.muscles).empty();
            });

        RegionTrainingReport rep;
        model.regions.push_back(trainRegion(set, o.basis, &rep));
        // How far each entry's strongest training frame reaches past the neutral gate (the gate statistic over
        // the threshold). At or below 1 the gate holds even the frames it was trained on, so analysis can never
        // report that muscle: on real footage, a blink beside a neutral clip in which the actor moves (the eyes
        // looking around) does this. The report says so instead of leaving a muscle silently dead.
        const RegionModel& trained = model.regions.back();
        for (std::size_t e = 0; e < set.entries.size(); ++e) {
            const Eigen::MatrixXd c = trained.M * (set.entries[e].samples.colwise() - trained.neutralMean);
            double peak = 0;
            for (Eigen::Index t = 0; t < c.cols(); ++t)
                peak = std::max(peak, gateStatistic(trained, c.col(t)));
            entriesReport[e]["peak_over_gate"] = trained.gate.threshold > 0 ? peak / trained.gate.threshold : 1e9;
        }
        json r = {{"region", region.name},
                  {"basis", basisKindName(rep.basis)},
                  {"samples", rep.samples},
                  {"pixels", rep.dimension},
                  {"components", rep.components},
                  {"rank", rep.rank},
                  {"explained", rep.explained},
                  {"ica_iterations", rep.icaIterations},
                  {"ica_attempts", rep.icaAttempts},
                  {"gate_threshold", rep.gateThreshold},
                  {"entries", entriesReport}};
        if (o.crossValidationFolds >= 2) {
            report((j + 0.5) * regionShare, "cross-validating " + region.name);
            r["cross_validation"] = crossValidate(set, o.basis, o.crossValidationFolds);
            if (o.compareBases) {
                BasisOptions other = o.basis;
                other.kind = o.basis.kind == BasisKind::Ica ? BasisKind::Pca : BasisKind::Ica;
                r["cross_validation_" + std::string(basisKindName(other.kind))] =
                    crossValidate(set, other, o.crossValidationFolds);
            }
        }
        regionsReport.push_back(r);
    }

    // Summary over regions, weighted by held-out samples.
    json summary;
    for (const char* key : {"cross_validation", "cross_validation_ica", "cross_validation_pca"}) {
        double n = 0, acc = 0, mae = 0;
        for (const auto& r : regionsReport)
            if (r.contains(key)) {
                const double h = r[key]["held_out"].get<double>();
                n += h;
                acc += h * r[key]["accuracy"].get<double>();
                mae += h * r[key]["actuation_mae"].get<double>();
            }
        if (n > 0)
            summary[key] = {{"held_out", n}, {"accuracy", acc / n}, {"actuation_mae", mae / n}};
    }
    model.report = {{"actor", actor},
                    {"regions", regionsReport},
                    {"summary", summary},
                    {"proposed_regions", proposalReport},
                    {"untrained_regions", untrainedRegions},
                    {"trained_on", o.useProposedRegions ? "proposed regions" : "template regions"}};
    report(1.0, "done");
    return model;
}

} // namespace coart
