#include "core/synth/SynthIdentity.h"

#include "core/synth/SynthRandom.h"

#include <algorithm>

namespace coart {

SynthIdentity makeIdentity(int id)
{
    using synthrandom::uniform;
    std::mt19937_64 rng(synthrandom::mix(0xC0A27ull, static_cast<std::uint64_t>(static_cast<std::int64_t>(id))));
    SynthIdentity p;
    p.id = id;
    p.textureSeed = rng();
    p.faceWidth = uniform(rng, 0.93, 1.05);
    p.jawTaper = uniform(rng, 0.25, 0.8);
    p.hairline = uniform(rng, -0.01, 0.05);
    p.eyeDx = uniform(rng, -0.012, 0.012);
    p.eyeDy = uniform(rng, -0.012, 0.012);
    p.eyeSize = uniform(rng, 0.88, 1.12);
    p.browDy = uniform(rng, -0.01, 0.008);
    p.browThickness = uniform(rng, 0.75, 1.3);
    p.browArch = uniform(rng, 0.6, 1.4);
    p.noseLength = uniform(rng, -0.015, 0.015);
    p.noseWidth = uniform(rng, 0.85, 1.15);
    p.mouthDy = uniform(rng, -0.012, 0.012);
    p.mouthWidth = uniform(rng, 0.9, 1.1);
    p.lipFullness = uniform(rng, 0.8, 1.25);

    // Skin tones from light to dark along a natural hue line, with a little warmth variation.
    const double tone = uniform(rng);
    const double warm = uniform(rng, -0.04, 0.04);
    const cv::Vec3d light(0.70, 0.80, 0.93), dark(0.22, 0.33, 0.48); // BGR
    p.skin = light * (1 - tone) + dark * tone + cv::Vec3d(-warm, 0, warm);
    const double hairTone = uniform(rng);
    p.hair = cv::Vec3d(0.05, 0.07, 0.09) * (1 - hairTone) + cv::Vec3d(0.20, 0.33, 0.50) * hairTone * 0.8;
    const double irisTone = uniform(rng);
    p.iris = irisTone < 0.5 ? cv::Vec3d(0.10, 0.20, 0.32) : cv::Vec3d(0.55, 0.42, 0.25) * (0.6 + 0.4 * irisTone);
    p.lips = cv::Vec3d(p.skin[0] * 0.62, p.skin[1] * 0.55, std::min(1.0, p.skin[2] * 0.92));
    const double bg = uniform(rng);
    p.background = cv::Vec3d(0.36 + 0.15 * bg, 0.34 + 0.05 * bg, 0.30 - 0.05 * bg);
    p.textureAmplitude = uniform(rng, 0.025, 0.06);
    p.wrinkleDepth = uniform(rng, 0.75, 1.3);
    p.lightSide = uniform(rng, -0.6, 0.6);
    return p;
}

} // namespace coart
