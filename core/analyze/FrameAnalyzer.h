#pragma once
// FrameAnalyzer — one normalised canonical frame → the actor's muscle vector and per-region states (paper §4:
// "CR's are analyzed in a new image and a CR state vector is extracted"). Stateless per frame; temporal smoothing
// and hold-on-loss are TemporalFilter's job.
#include "core/analyze/CoarticulationSeparation.h"
#include "core/model/ActorModel.h"
#include "core/model/RegionClassifier.h"
#include "core/model/RegionSampler.h"

#include <opencv2/core.hpp>

#include <string>
#include <utility>
#include <vector>

namespace coart {

enum class SeparationMode {
    Single,   ///< the paper's rule: one active muscle per region (§5.1.1)
    Separate, ///< co-articulation separation: up to two muscles per region (CoarticulationSeparation.h)
};
const char* separationModeName(SeparationMode mode);          ///< "single" / "separate"
SeparationMode separationModeFromName(const std::string& name); ///< throws coart::Error otherwise

struct FrameAnalysis {
    std::vector<double> levels;       ///< one actuation level in [0,1] per template muscle
    std::vector<RegionState> regions; ///< per template region: strongest entry, state, score, confidence
    bool found = true;                ///< the aligner found the face (false: a held or empty result)
};

/// Beyond the paper: the gate a region is read with when a gesture partner is active (a fraction of its τ).
/// A training gesture's muscles act together — a blink closes both lids — yet each region's neutral gate is its
/// own, so a bilateral action whose one side barely misses its gate reads one-sided: the laugh's quick blink in
/// the Pexels clip (issue 16) passed one eye's gate and reached 0.88 of the other's. A neutral region whose best
/// entry shares a template gesture with a muscle another region reports active is read again with this gate.
/// 0.8: that actress's eyes at rest sit at 0.45–0.7 τ, and rest frames of the synthetic actor lower still.
constexpr double kPartnerGate = 0.8;

class FrameAnalyzer {
public:
    /// Validates every region model against its mask; throws coart::Error naming the region when they disagree.
    explicit FrameAnalyzer(ActorModel model, SeparationMode mode = SeparationMode::Single,
                           LevelRule level = LevelRule::Nearest);

    /// `normalised`: the lighting-normalised canonical frame (CV_32FC1 of the model's canonical size).
    FrameAnalysis analyze(const cv::Mat& normalised) const;
    /// All muscles relaxed, every region neutral: the state before the first frame.
    FrameAnalysis neutral() const;

    const ActorModel& model() const { return model_; }
    SeparationMode mode() const { return mode_; }
    LevelRule levelRule() const { return level_; }

private:
    /// The partner pass (kPartnerGate) over the regions left neutral above the lowered gate (their samples):
    /// each whose entry, read at that gate, has a muscle that shares a gesture with a muscle another region
    /// reports active.
    void readPartners(const std::vector<std::pair<std::size_t, Eigen::VectorXd>>& nearGate, FrameAnalysis& a) const;

    ActorModel model_;
    std::vector<RegionSampler> samplers_;
    std::vector<std::vector<bool>> partners_; ///< [m][n]: muscles m and n share a training gesture (m ≠ n)
    SeparationMode mode_;
    LevelRule level_;
};

} // namespace coart
