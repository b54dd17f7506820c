#pragma once
// SmoothMotion — natural-looking drift of head pose and scene lighting over time (sums of slow sinusoids with
// seeded frequencies and phases), used as jitter in training sessions and as head motion in performances.
#include "core/model/HeadPose.h"
#include "core/synth/FaceRenderer.h"

#include <array>
#include <cstdint>

namespace coart {

/// Peak deviations of each quantity from its rest value.
struct MotionAmplitude {
    double dx = 4, dy = 3, roll = 2, scale = 0.02, yaw = 4, pitch = 3; ///< pixels, degrees, relative
    double gain = 0.05, gradient = 0.08;                                ///< relative brightness
};

class SmoothMotion {
public:
    SmoothMotion(std::uint64_t seed, const MotionAmplitude& amplitude);
    HeadPose pose(double seconds) const;
    SynthLighting light(double seconds) const;

private:
    double channel(int c, double t) const; // in [-1, 1]
    static constexpr int kChannels = 9, kWaves = 3;
    MotionAmplitude a_;
    std::array<std::array<double, 3 * kWaves>, kChannels> waves_{}; // (frequency, phase, weight) per wave
};

} // namespace coart
