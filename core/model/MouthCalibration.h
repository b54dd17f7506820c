#pragma once
// MouthCalibration — the actor's own mouth opening, measured on the 68 landmarks (core/face/MouthOpening.h) and
// calibrated in training (core/train/OpeningCalibration.h): the inner-lip opening at rest (the neutral clip) and,
// per muscle that opens the mouth (lips apart, jaw drop), the opening at that muscle's full actuation (the widest
// frame of its trained gesture). Analysis then reads those muscles' levels from the opening of each frame
// (core/analyze/OpeningFusion.h), beyond the paper's appearance-only levels: a direct observation of the lips,
// which the landmarks aligner gives on every frame. The other gestures move the inner lips too (a smile stretches
// them apart, a snarl lifts the upper one): per such muscle, the opening at its full actuation, so that the part of
// a frame's opening the appearance's active muscles explain is not read as the lips parting. Empty for the markers aligner and for models trained before
// it existed, which keep the paper's appearance-only levels.
#include <limits>
#include <string>
#include <vector>

namespace coart {

struct MouthCalibration {
    /// A muscle of the template (lips-apart-*, jaw-drop) and the opening at its full actuation.
    struct Muscle {
        int muscle = -1;
        double full = 0;
    };
    double rest = std::numeric_limits<double>::quiet_NaN(); ///< median opening of the neutral clip
    double noise = 0;            ///< robust spread of the opening over the neutral clip (1.4826 MAD, floored)
    std::vector<Muscle> muscles; ///< the calibrated muscles; empty: no calibration
    /// Other muscles whose gesture opens the inner lips past the rest's noise band, each with that opening (`full`:
    /// the widest frame of its trained gesture, the muscle at level 1).
    std::vector<Muscle> explained;

    bool calibrated() const { return !muscles.empty(); }
    /// The opening the other muscles at `levels` (one per template muscle) explain: the rest, or for each explaining
    /// muscle rest + level · (its full − rest), the largest.
    double explainedOpening(const std::vector<double>& levels) const;
    /// The calibrated entry of `muscle`, or null.
    const Muscle* find(int muscle) const;
    /// Whether the opening drives every one of `muscles` (an entry's: a lips-apart, the jaw, speech); false for none.
    bool drivesAll(const std::vector<int>& muscles) const;
    /// The level of `m` at `opening` beyond `base` (the rest, or explainedOpening): 0 inside the noise band above
    /// the base (up to base + kRestBand·noise), else (opening − base) / (m.full − rest) clamped to 1. NaN when
    /// `opening` is not finite (no landmarks on that frame).
    double level(const Muscle& m, double opening, double base) const;
};

/// How many noise spreads above the rest opening the lips count as apart: the neutral clip's own frames stay
/// below it (a Gaussian's 3σ, and real lips at rest move less than that between frames).
inline constexpr double kRestBand = 3.0;

/// Throws coart::Error naming what is wrong (`who` begins the message): a rest or noise that is not finite or
/// negative, a muscle index outside `muscleCount`, a muscle twice (in either list), a full opening not above the
/// rest band.
void validateMouthCalibration(const MouthCalibration& c, int muscleCount, const std::string& who);

} // namespace coart
