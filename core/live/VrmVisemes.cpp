#include "core/live/VrmVisemes.h"

#include "core/analyze/VoiceMouth.h"

namespace coart {

VrmVisemeWeights vrmVisemes(MouthShape shape)
{
    // The vowel each drawing shows (docs/live-output.md): B's teeth-together spread is い (ih), C's open EH/AE is
    // え (ee), D's wide AA is あ (aa), E's slightly rounded AO/ER is お (oh), F's pucker UW/OW/W is う (ou); G (F/V,
    // the lower lip under the teeth) is a faint ih, H (L, the tongue raised behind an open mouth) half an aa.
    VrmVisemeWeights w;
    auto& v = w.vowels; // aa ih ou ee oh
    switch (shape) {
    case MouthShape::B: v[1] = 1.0; break;
    case MouthShape::C: v[3] = 1.0; break;
    case MouthShape::D: v[0] = 1.0; break;
    case MouthShape::E: v[4] = 1.0; break;
    case MouthShape::F: v[2] = 1.0; break;
    case MouthShape::G: v[1] = 0.4; break;
    case MouthShape::H: v[0] = 0.5; break;
    case MouthShape::A:
    case MouthShape::X: break;
    }
    w.jawOpen = jawDropOfOpenness(shapeOpenness(shape));
    return w;
}

} // namespace coart
