#include "core/train/ActorTrainer.h"

#include "core/Error.h"
#include "core/face/FaceAligner.h"
#include "core/model/RegionClassifier.h"
#include "core/model/RegionMask.h"
#include "core/model/RegionSampler.h"
#include "core/model/SpeechGesture.h"
#include "core/train/CrossValidation.h"
#include "core/train/IncidentalMotion.h"
#include "core/train/OpeningCalibration.h"
#include "core/train/SpeechSamples.h"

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

// The columns of `s` that `flags` leaves unmarked (all of them when fewer than `least` would be left).
Eigen::MatrixXd unflagged(const ClipSamples& s, const std::vector<bool>& flags, Eigen::Index least)
{
    const auto kept = static_cast<Eigen::Index>(std::count(flags.begin(), flags.end(), false));
    if (kept < least)
        return s.X;
    Eigen::MatrixXd out(s.X.rows(), kept);
    Eigen::Index col = 0;
    for (std::size_t t = 0; t < flags.size(); ++t)
        if (!flags[t])
            out.col(col++) = s.X.col(static_cast<Eigen::Index>(t));
    return out;
}

Eigen::MatrixXd sideBySide(const std::vector<Eigen::MatrixXd>& parts, Eigen::Index rows)
{
    Eigen::Index total = 0;
    for (const auto& p : parts)
        total += p.cols();
    Eigen::MatrixXd out(rows, total);
    total = 0;
    for (const auto& p : parts) {
        out.middleCols(total, p.cols()) = p;
        total += p.cols();
    }
    return out;
}

void appendColumns(Eigen::MatrixXd& m, const std::vector<Eigen::VectorXd>& cols)
{
    if (cols.empty())
        return;
    const Eigen::Index n = m.cols();
    m.conservativeResize(cols.front().size(), n + static_cast<Eigen::Index>(cols.size()));
    for (std::size_t i = 0; i < cols.size(); ++i)
        m.col(n + static_cast<Eigen::Index>(i)) = cols[i];
}

// A frame in which a region moved on its own, held back from its rest until the region's own signatures have
// looked at it (resolveIncidental).
struct HeldBack {
    Eigen::VectorXd x;
    bool neutral;       // from the neutral clip (else from another gesture's clip)
    std::size_t report; // its run's entry in the report's "incidental_motion"
    bool lipsApart;     // the landmarks measure the lips apart on this frame (a region of the lips or the jaw only)
};

// What resolveIncidental's report says a frame was read as when the landmarks measured the lips apart on it.
constexpr const char* kLipsApartReading = "the lips apart (landmarks)";

// A region's samples at rest from the clips `take` accepts (the neutral clip, or the gestures that do not train
// the region), without the frames in which the region moves on its own (IncidentalMotion.h): those are held back
// in `held`, and each run of them is reported with the clip's frame numbers.
// `lips`: the lips' rest opening for a region of the lips or the jaw (null for the others, or without landmarks).
template <typename Predicate>
Eigen::MatrixXd restSamples(const std::vector<TrainingClip>& clips, const RegionSampler& sampler, Predicate take,
                            const NeutralEnergy* neutral, const RestSpread* reference, const std::string& region,
                            const OpeningRest* lips, json& incidental, std::vector<HeldBack>& held)
{
    std::vector<Eigen::MatrixXd> parts;
    for (const auto& c : clips) {
        if (!take(c))
            continue;
        const ClipSamples s = sampleClip(c, sampler);
        const std::vector<bool> flags =
            findIncidentalMotion(s.X, reference ? *reference : restSpread(s.X), neutral ? &neutral->mean : nullptr);
        // A neutral clip keeps at least kLeadFrames + 1 frames for its energy model (BoundedGesture.h).
        const Eigen::MatrixXd kept = unflagged(s, flags, kLeadFrames + 1);
        parts.push_back(kept);
        if (kept.cols() == s.X.cols())
            continue;
        std::vector<Eigen::VectorXd> sustained;
        for (const FrameRange& r : flaggedRuns(flags)) {
            incidental.push_back({{"clip", c.name},
                                  {"gesture", c.gesture},
                                  {"region", region},
                                  {"frames", {s.frameIndex[static_cast<std::size_t>(r.first)], s.frameIndex[static_cast<std::size_t>(r.last)]}},
                                  {"from", c.gesture == "neutral" ? "neutral samples" : "rest samples"}});
            const auto lipsApart = [&](int t) {
                return lips && clipOpening(c, static_cast<std::size_t>(s.frameIndex[static_cast<std::size_t>(t)])) >
                                   lips->closed();
            };
            // Incidental motion comes and goes within the clip (a blink, a word). Motion that lasts to the end of
            // another gesture's clip is that gesture's share of the region (a laugh narrowing the eyes), what its
            // rest samples are for: it stays — but for the words said during it, which the landmarks measure.
            if (c.gesture != "neutral" && r.last + 1 == static_cast<int>(s.X.cols())) {
                int words = 0;
                for (int t = r.first; t <= r.last; ++t) {
                    if (lipsApart(t)) {
                        held.push_back({s.X.col(t), false, incidental.size() - 1, true});
                        ++words;
                    } else {
                        sustained.push_back(s.X.col(t));
                    }
                }
                if (words > 0) {
                    // resolveIncidental reports the run, its words read as the lips apart, the rest of it kept
                    incidental.back()["sustained"] = r.last - r.first + 1 - words;
                    continue;
                }
                incidental.back()["count"] = 0;
                incidental.back()["returned"] = r.last - r.first + 1;
                incidental.back()["action"] = "kept in the region's rest samples: it lasts to the clip's end (the "
                                              "clip's gesture reaching into the region)";
                continue;
            }
            for (int t = r.first; t <= r.last; ++t)
                held.push_back({s.X.col(t), c.gesture == "neutral", incidental.size() - 1, lipsApart(t)});
        }
        appendColumns(parts.back(), sustained);
    }
    return sideBySide(parts, sampler.dimension());
}

// Beyond the paper: what a region moves on its own is not all its own muscles. A blink or a word is (the region's
// signatures match it), and must stay out of its rest; a glance is not (no signature matches it well), and is
// what the rest is for — the nuisance the gate and the whitening must hold. A first model trained without the
// held-back frames reads each: those it reports clearly as one of its entries — a cosine (eq. 4) of at least
// kOwnMotionScore and a gate statistic of at least kOwnMotionGates times its gate — stay out; the others go back
// to the rest they came from. Clearly, because what the region does only faintly at rest (a laugh narrowing the
// eyes a little, on the Pexels clip) is better held by the gate than reported (test_realclip's open eyes).
// In a region of the lips or the jaw, a frame on which the landmarks measure the lips apart (past the neutral
// clip's rest band, OpeningCalibration.h) is a word whatever the first model reads: it stays out too. The first
// model cannot be trusted with words: on a natural session, markerless, its mouth regions' gate already sat over
// the words of the other clips (the registration's shift in the snarl clip, docs/natural-footage.md), so they read
// as "not the region's own motion", went back into the rest, and raised the gate and the whitening over every mouth
// muscle — the frown and the pinch stayed below it (0.63–0.74 of the gate, identity 3). Inside a run that lasts
// to the clip's end as well: the snarl clip's words, and the frames in which its lifted lip parts the lips, are
// not what the mouth looks like at rest (a held-out snarl still reads no mouth muscle).
// Each run's report says which.
constexpr double kOwnMotionScore = 0.6, kOwnMotionGates = 2.0;

void resolveIncidental(RegionTrainingSet& set, const std::vector<HeldBack>& held, const BasisOptions& basis,
                       json& incidental)
{
    if (held.empty())
        return;
    const RegionModel first = trainRegion(set, basis);
    std::vector<Eigen::VectorXd> neutralBack, restBack;
    std::map<std::size_t, std::map<std::string, int>> own; // report entry → the entries its frames were read as
    std::map<std::size_t, int> back;
    for (const HeldBack& h : held) {
        if (h.lipsApart) {
            ++own[h.report][kLipsApartReading];
            continue;
        }
        const RegionState st = classifyRegion(first, h.x);
        if (!st.neutral() && st.score >= kOwnMotionScore && st.energy >= kOwnMotionGates * first.gate.threshold) {
            ++own[h.report][first.entries[static_cast<std::size_t>(st.entry)].name];
        } else {
            ++back[h.report];
            (h.neutral ? neutralBack : restBack).push_back(h.x);
        }
    }
    appendColumns(set.neutral, neutralBack);
    appendColumns(set.rest, restBack);
    for (std::size_t i = 0; i < incidental.size(); ++i) {
        json& r = incidental[i];
        if (r.contains("action"))
            continue;
        int ownFrames = 0;
        json readAs = json::object();
        for (const auto& [entry, n] : own[i]) {
            readAs[entry] = n;
            ownFrames += n;
        }
        r["count"] = ownFrames;
        r["returned"] = back[i] + r.value("sustained", 0);
        r.erase("sustained");
        r["read_as"] = readAs;
        r["action"] = ownFrames > 0 ? "left out of the region's " + r["from"].get<std::string>() +
                                          " (gate, noise whitening" + (r["from"] == "neutral samples" ? ", mean)" : ")")
                                    : "kept in the region's " + r["from"].get<std::string>() +
                                          ": not the region's own motion (a glance, a neighbour)";
    }
}

std::vector<int> intersect(const std::vector<int>& a, const std::vector<int>& b)
{
    std::vector<int> out;
    for (int m : a)
        if (std::find(b.begin(), b.end(), m) != b.end())
            out.push_back(m);
    return out;
}

// The speech pseudo-muscle of a region (SpeechSamples.h): an entry "speech" from each speech clip, driving the
// clip's muscles in the region, its levels against the widest opening the region's jaw entries were trained on.
void addSpeechEntries(const std::vector<const TrainingClip*>& speech, const RegionSampler& sampler, const Region& region,
                      const NeutralEnergy& neutral, RegionTrainingSet& set, json& entriesReport)
{
    if (speech.empty())
        return;
    double widest = 0;
    for (const auto& e : set.entries) {
        const std::vector<int> jaw = intersect(e.muscles, speech.front()->muscles);
        if (jaw.size() == e.muscles.size())
            widest = std::max(widest, differenceEnergy(e.samples, neutral.mean, neutral).maxCoeff());
    }
    for (const TrainingClip* c : speech) {
        const ClipSamples s = sampleClip(*c, sampler);
        const SpeechSamples sp =
            speechSamples(s.X, neutral, widest, "clip \"" + c->name + "\", region \"" + region.name + "\"");
        RegionTrainingSet::Entry entry;
        entry.name = kSpeechGesture;
        entry.muscles = intersect(c->muscles, region.muscles);
        entry.samples = sp.samples;
        entry.levels = sp.levels;
        set.entries.push_back(std::move(entry));
        const auto [first, last] = std::minmax_element(sp.frames.begin(), sp.frames.end());
        entriesReport.push_back({{"entry", kSpeechGesture},
                                 {"clip", c->name},
                                 {"muscles", set.entries.back().muscles},
                                 {"range", {s.frameIndex[static_cast<std::size_t>(*first)], s.frameIndex[static_cast<std::size_t>(*last)]}},
                                 {"automatic", true},
                                 {"states", static_cast<int>(sp.frames.size())},
                                 {"levels_against", widest > 0 ? "the widest trained opening" : "the clip's widest frame"}});
    }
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
        if (!c.mouthOpening.empty() && c.mouthOpening.size() != c.frames.size())
            throw Error("clip \"" + c.name + "\": mouth openings do not match the frames");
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
    json incidental = json::array(); // frames in which a region moved on its own in a clip that does not train it
    std::vector<TrainedFrames> trainedFrames; // what each entry was trained on, for the mouth's calibration

    const OpeningRest lipsAtRest = openingAtRest(clips); // the lips at rest, from the neutral clip's landmarks
    const double regionShare = 1.0 / double(t.regions.size());
    for (std::size_t j = 0; j < t.regions.size(); ++j) {
        const Region& region = t.regions[j];
        report(j * regionShare, "region " + region.name);
        const RegionSampler sampler(region.name, regionMask(region, t.canonicalSize));

        RegionTrainingSet set;
        set.region = region.name;
        // Issue 28: the region at rest is what its neutral and rest samples show only when it is at rest. A blink
        // in the neutral clip or in another gesture's clip would otherwise become part of the eyes' "rest": the
        // noise whitening would shrink the blink's direction and the gate would rise over it (the gate statistic's
        // spread over rest), and a clip of another gesture would silence the eyes. Each region therefore holds
        // back the frames in which it moves on its own (a blink, a word, a glance), found against the clip's own
        // rest (IncidentalMotion.h; the neutral clip's spread, measured without them, keeps a still clip's noise
        // from counting as motion in the others), and leaves out those its own signatures recognise
        // (resolveIncidental).
        std::vector<HeldBack> held;
        const std::size_t firstIncidental = incidental.size();
        bool lipsRegion = false; // a region of the lips or the jaw: the landmarks measure its own motion
        for (int m : region.muscles)
            lipsRegion = lipsRegion || opensTheMouth(t, m);
        const OpeningRest* lips = lipsRegion && lipsAtRest.measured() ? &lipsAtRest : nullptr;
        set.neutral = restSamples(clips, sampler, [](const TrainingClip& c) { return c.gesture == "neutral"; }, nullptr,
                                  nullptr, region.name, lips, incidental, held);
        const NeutralEnergy neutral = neutralEnergy(set.neutral);
        const RestSpread neutralSpread = restSpread(set.neutral);

        json entriesReport = json::array();
        std::vector<const TrainingClip*> speech; // trained after the gestures, against their widest opening
        for (const auto& c : clips) {
            if (c.gesture == "neutral")
                continue;
            const std::vector<int> muscles = intersect(c.muscles, region.muscles);
            if (muscles.empty())
                continue;
            const auto clipIndex = static_cast<std::size_t>(&c - clips.data());
            if (c.gesture == kSpeechGesture) {
                speech.push_back(&c);
                trainedFrames.push_back({clipIndex, {0, static_cast<int>(c.frames.size()) - 1}, muscles});
                continue;
            }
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
            trainedFrames.push_back({clipIndex, range, muscles});
            entriesReport.push_back({{"entry", set.entries.back().name},
                                     {"clip", c.name},
                                     {"muscles", muscles},
                                     {"range", {range.first, range.last}},
                                     {"automatic", automatic},
                                     {"states", static_cast<int>(cols.size())}});
        }
        addSpeechEntries(speech, sampler, region, neutral, set, entriesReport);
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
            for (std::size_t i = firstIncidental; i < incidental.size(); ++i) // no signatures to read them with
                incidental[i]["action"] = "left out of the region's neutral mean (the region is untrained)";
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
            set.rest = restSamples(
                clips, sampler,
                [&](const TrainingClip& c) { return c.gesture != "neutral" && intersect(c.muscles, region.muscles).empty(); },
                &neutral, &neutralSpread, region.name, lips, incidental, held);
        resolveIncidental(set, held, o.basis, incidental);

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

    // The lips measured on the landmarks (issue 28), calibrated on the frames the mouth's entries were trained on.
    const OpeningCalibrationResult opening = calibrateOpening(t, clips, trainedFrames);
    model.mouthCalibration = opening.calibration;

    // Summary over regions, each figure weighted by the frames it counts.
    json summary = json::object();
    for (const char* key : {"cross_validation", "cross_validation_ica", "cross_validation_pca"})
        if (json cv = summariseCrossValidation(regionsReport, key); !cv.is_null())
            summary[key] = cv;
    model.report = {{"actor", actor},
                    {"regions", regionsReport},
                    {"summary", summary},
                    {"proposed_regions", proposalReport},
                    {"untrained_regions", untrainedRegions},
                    {"incidental_motion", incidental},
                    {"mouth_opening", opening.report},
                    {"trained_on", o.useProposedRegions ? "proposed regions" : "template regions"}};
    report(1.0, "done");
    return model;
}

} // namespace coart
