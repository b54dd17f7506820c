#pragma once
// Bounded gestures (paper §5): a training clip is used "from the first non-neutral frame indicating gesture motion
// to the first frame of maximum actuation". This finds that range automatically from the difference energy of a
// region's samples against the neutral model, robustly to sensor noise and to holds and releases after the peak:
// the peak is where the motion stops at a high energy (the start of the actor's hold), or failing a hold the first
// frame of maximum energy; the onset is where the energy last rose out of the neutral noise before the peak.
#include "core/model/FrameRange.h"

#include <Eigen/Core>

#include <string>

namespace coart {


/// The neutral model the energy is measured against: the neutral mean of the region and the spread of the
/// neutral clip's own energies.
struct NeutralEnergy {
    Eigen::VectorXd mean;   ///< d, neutral mean sample
    double energyMean = 0;  ///< mean ‖x_t − r‖ over the neutral clip, r the mean of its first kLeadFrames frames
    double energyStd = 0;   ///< its standard deviation
    double motionMean = 0;  ///< mean ‖x_{t+1} − x_t‖ between consecutive neutral frames (noise and jitter)
    double motionStd = 0;   ///< its standard deviation
};

/// `neutral`: d x n neutral samples in clip order (n >= 3). Throws coart::Error when there are fewer than 2 or they are not finite.
NeutralEnergy neutralEnergy(const Eigen::MatrixXd& neutral);

/// Energies are measured against the mean of a clip's first frames (the actor at rest before the gesture), so
/// lighting and pose that differ between clips do not count as motion.
inline constexpr int kLeadFrames = 3;

struct BoundedGestureOptions {
    double onsetSigmas = 4.0;    ///< a frame is non-neutral when its energy exceeds mean + onsetSigmas * std …
    double onsetFraction = 0.08; ///< … and this fraction of the clip's energy range above the neutral level
    double peakFraction = 0.99;  ///< the peak is the first frame within this fraction of the maximum energy …
    double peakSigmas = 3.0;     ///< … or within this many neutral energy deviations of it, whichever is looser
    int smoothing = 1;           ///< half-width of the moving median applied to the energy curve (0: none)
    double motionSigmas = 3.0;   ///< a frame is still when its motion is below neutral motion + this many std …
    int stillFrames = 2;         ///< … for this many consecutive steps: the start of the hold is the peak
};

struct BoundedGestureResult {
    FrameRange range;       ///< [first non-neutral frame, first frame of maximum actuation]
    Eigen::VectorXd energy; ///< per frame ‖x_t − clip start‖ (after smoothing)
    double threshold = 0;   ///< the onset threshold used
};

/// `clip`: d x T samples of one region over a gesture clip. Throws coart::Error naming `who` when the clip is
/// empty, has a different length of sample than the neutral model, or shows no motion above the neutral noise.
BoundedGestureResult findBoundedGesture(const Eigen::MatrixXd& clip, const NeutralEnergy& neutral,
                                        const std::string& who, const BoundedGestureOptions& options = {});

} // namespace coart
