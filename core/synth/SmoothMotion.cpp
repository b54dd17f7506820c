#include "core/synth/SmoothMotion.h"

#include "core/synth/SynthRandom.h"

#include <cmath>
#include <numbers>

namespace coart {

SmoothMotion::SmoothMotion(std::uint64_t seed, const MotionAmplitude& amplitude) : a_(amplitude)
{
    std::mt19937_64 rng(synthrandom::mix(seed, 0x30710));
    for (auto& ch : waves_) {
        double total = 0;
        for (int w = 0; w < kWaves; ++w) {
            ch[3 * w] = synthrandom::uniform(rng, 0.05, 0.45) * (w + 1);       // Hz: slow drift plus sway
            ch[3 * w + 1] = synthrandom::uniform(rng, 0, 2 * std::numbers::pi);
            ch[3 * w + 2] = synthrandom::uniform(rng, 0.3, 1.0) / (w + 1);
            total += ch[3 * w + 2];
        }
        for (int w = 0; w < kWaves; ++w)
            ch[3 * w + 2] /= total; // so |channel| <= 1
    }
}

double SmoothMotion::channel(int c, double t) const
{
    double v = 0;
    const auto& ch = waves_[static_cast<std::size_t>(c)];
    for (int w = 0; w < kWaves; ++w)
        v += ch[3 * w + 2] * std::sin(2 * std::numbers::pi * ch[3 * w] * t + ch[3 * w + 1]);
    return v;
}

HeadPose SmoothMotion::pose(double t) const
{
    return {a_.dx * channel(0, t),   a_.dy * channel(1, t),  a_.roll * channel(2, t),
            1 + a_.scale * channel(3, t), a_.yaw * channel(4, t), a_.pitch * channel(5, t)};
}

SynthLighting SmoothMotion::light(double t) const
{
    return {1 + a_.gain * channel(6, t), a_.gradient * channel(7, t), a_.gradient * channel(8, t)};
}

} // namespace coart
