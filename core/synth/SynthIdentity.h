#pragma once
// SynthIdentity — the person the synthetic actor plays: face shape, feature positions and sizes, colours, skin
// texture and wrinkle depth, all drawn from one identity number so `--identity N` is always the same face.
//
// Offsets are small (a few % of the canonical frame) so that at neutral every identity's features sit near the
// canonical anchors of core/model/CanonicalFace.h, which the aligners and the default template masks assume.
#include <opencv2/core.hpp>

#include <cstdint>

namespace coart {

struct SynthIdentity {
    int id = 0;
    std::uint64_t textureSeed = 0; ///< seed of the skin/hair/background noise fields

    // Geometry, in normalised canonical units (x of width, y of height), as offsets from the anchors.
    double faceWidth = 1.0;        ///< head half-width factor (1 = 0.47 of the frame width)
    double jawTaper = 0.5;         ///< 0 = square jaw, 1 = narrow pointed chin
    double hairline = 0.02;        ///< y of the hairline at the centre
    double eyeDx = 0, eyeDy = 0;   ///< eyes moved outwards (+) / down (+)
    double eyeSize = 1.0;          ///< eye opening scale
    double browDy = 0;             ///< brows moved down (+)
    double browThickness = 1.0;
    double browArch = 1.0;
    double noseLength = 0;         ///< nose tip moved down (+)
    double noseWidth = 1.0;
    double mouthDy = 0;            ///< mouth moved down (+)
    double mouthWidth = 1.0;       ///< mouth half-width scale
    double lipFullness = 1.0;

    // Appearance (BGR, 0..1).
    cv::Vec3d skin, hair, iris, lips, background;
    double textureAmplitude = 0.04; ///< pore/blotch contrast
    double wrinkleDepth = 1.0;      ///< scales every crease the muscles produce
    double lightSide = 0.3;         ///< baked key-light direction, -1 = from the left .. 1 = from the right
};

/// The identity numbered `id` (any integer). Deterministic on every platform.
SynthIdentity makeIdentity(int id);

} // namespace coart
