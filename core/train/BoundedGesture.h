#pragma once
// Bounded gestures (paper §5): a training clip is used "from the first non-neutral frame indicating gesture motion
// to the first frame of maximum actuation". This finds that range automatically from the difference energy of a
// region's samples against the neutral model, robustly to sensor noise, to the pose and light drift of an actor at
// rest (the neutral clip's principal variation is projected out of every difference) and to holds and releases
// after the peak: the peak is where the energy has reached the level the clip holds and the motion over a few
// frames has died down (the start of the actor's hold); the onset is where the energy last rose out of the
// neutral noise before the peak, walked down the ease-in to the neutral level.
#include "core/model/FrameRange.h"

#include <Eigen/Core>

#include <string>

namespace coart {


/// The neutral model the energy is measured against: the neutral mean of the region, the neutral clip's principal
/// variation (the actor at rest still drifts in pose and light, which the aligner and the lighting normalisation
/// do not remove entirely) and the spread of the neutral clip's own energies once that variation is projected out.
struct NeutralEnergy {
    Eigen::VectorXd mean;   ///< d, neutral mean sample
    /// d x k orthonormal: the directions in which the neutral clip varies well above its noise floor (pose and
    /// light drift). Every difference is measured in their orthogonal complement, so drift does not count as motion.
    Eigen::MatrixXd nuisance;
    double energyMean = 0;  ///< mean ‖x_t − r‖ over the neutral clip, r the mean of its first kLeadFrames frames
    double energyStd = 0;   ///< its standard deviation
    double motionMean = 0;  ///< mean ‖x_{t+w} − x_t‖ (w = kMotionWindow) over the neutral clip (noise and jitter)
    double motionStd = 0;   ///< its standard deviation
};

struct NeutralDriftOptions {
    /// A principal direction of the neutral clip is drift when its variance exceeds this multiple of the median
    /// variance of all its directions (the noise floor: with d >> n most directions hold only sensor noise) …
    double driftFactor = 4.0;
    double maxDriftFraction = 0.25; ///< … keeping at most this fraction of the neutral frames as directions
};

/// `neutral`: d x n neutral samples in clip order (n >= 3). Throws coart::Error when there are fewer than 3 or
/// they are not finite.
NeutralEnergy neutralEnergy(const Eigen::MatrixXd& neutral, const NeutralDriftOptions& options = {});

/// ‖P(x_t − reference)‖ per column of `samples` (d x T), P projecting out the neutral drift directions: how far
/// each sample stands from `reference` in what the neutral clip does not explain.
Eigen::VectorXd differenceEnergy(const Eigen::MatrixXd& samples, const Eigen::VectorXd& reference,
                                 const NeutralEnergy& neutral);

/// Energies are measured against the mean of a clip's first frames (the actor at rest before the gesture), so
/// lighting and pose that differ between clips do not count as motion.
inline constexpr int kLeadFrames = 3;
/// Motion is measured over this many frames (‖x_{t+w} − x_t‖).
inline constexpr int kMotionWindow = 3;

struct BoundedGestureOptions {
    double onsetSigmas = 4.0;    ///< a frame is non-neutral when its energy exceeds mean + onsetSigmas * std …
    double onsetFraction = 0.08; ///< … and this fraction of the clip's energy range above the neutral level
    double plateauFraction = 0.8; ///< frames above this fraction of the energy range make up the held plateau …
    double peakFraction = 0.97;  ///< … the energy first reaches the peak within this fraction of the plateau …
    double peakSigmas = 3.0;     ///< … or within this many neutral energy deviations of it, whichever is looser
    int smoothing = 1;           ///< half-width of the moving median applied to the energy curve (0: none)
    double baseSigmas = 1.0;     ///< the onset walks back from the threshold while the energy is above mean + this
    double motionSigmas = 3.0;   ///< a frame is still when its motion is below neutral motion + this many std …
    double stillFraction = 0.25; ///< … or below this fraction of the fastest motion of the rise …
    int stillFrames = 2;         ///< … for this many consecutive steps: the start of the hold is the peak
};

struct BoundedGestureResult {
    FrameRange range;       ///< [first non-neutral frame, first frame of maximum actuation]
    Eigen::VectorXd energy; ///< per frame ‖P(x_t − clip start)‖, P projecting out the neutral drift (smoothed)
    double threshold = 0;   ///< the onset threshold used
};

/// `clip`: d x T samples of one region over a gesture clip. Throws coart::Error naming `who` when the clip is
/// empty, has a different length of sample than the neutral model, or shows no motion above the neutral noise.
BoundedGestureResult findBoundedGesture(const Eigen::MatrixXd& clip, const NeutralEnergy& neutral,
                                        const std::string& who, const BoundedGestureOptions& options = {});

} // namespace coart
