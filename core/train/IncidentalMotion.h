#pragma once
// IncidentalMotion — the frames of a clip in which one region moves on its own although the clip does not train
// that region: a blink in a smile clip, a word in a brow clip, a blink or a glance in the neutral clip (issue 28).
// Real actors do this in every clip. Training uses each clip's frames of a region it does not train as that
// region at rest (its neutral mean, its neutral gate, its noise whitening: SignatureBasis.h); a blink among them
// makes the blink part of "rest", so the whitening shrinks the blink's direction and the gate rises above it, and
// the eyes never blink again. Each region therefore looks for its own motion in every clip first and keeps it out
// of the rest.
#include "core/model/FrameRange.h"

#include <Eigen/Core>

#include <vector>

namespace coart {

struct IncidentalOptions {
    /// A frame moves when its distance from the clip's median sample exceeds the median distance by this many
    /// robust deviations (1.4826 MAD) of the clip's distances, and of the reference's (the neutral clip's) …
    double sigmas = 6.0;
    /// … and the frames this close to a moving frame go with it (a blink's first and last frames are small).
    int margin = 2;
    /// The clip's rest is first measured on this share of its frames, those nearest the neutral face.
    double restShare = 0.3;
};

/// The robust spread of a clip's distances from its own median sample: what a region at rest does over a clip
/// (noise, residual drift). `samples`: d x T, T >= 1.
struct RestSpread {
    double median = 0;    ///< median ‖x_t − m‖, m the per-pixel median of the clip
    double deviation = 0; ///< 1.4826 · median |‖x_t − m‖ − median|
};
RestSpread restSpread(const Eigen::MatrixXd& samples);

/// Per column of `samples` (d x T, one region over one clip in clip order): true where the region moves on its
/// own. `reference`: the spread of a clip known to be at rest in that region (restSpread of the neutral clip), so
/// a clip with nothing incidental — whose own spread is only noise — does not flag its noise. `neutralMean`: the
/// region's neutral face, whose nearest frames in the clip stand for the clip's rest; null for the neutral clip
/// itself (all its frames). Empty input gives an empty result.
std::vector<bool> findIncidentalMotion(const Eigen::MatrixXd& samples, const RestSpread& reference,
                                       const Eigen::VectorXd* neutralMean, const IncidentalOptions& options = {});

/// The runs of true in `flags` as inclusive frame ranges, in order.
std::vector<FrameRange> flaggedRuns(const std::vector<bool>& flags);

} // namespace coart
