#pragma once
// PhoneShapes — which mouth drawing shows a phoneme (ARPAbet), after Rhubarb Lip Sync's rules and the Preston Blair
// chart: M B P Ⓐ; F V Ⓖ; L Ⓗ; W and the rounded vowels UW UH OW Ⓕ; AO ER Ⓔ; AA Ⓓ; EH AE AH Ⓒ; the other
// consonants and IY IH Ⓑ. A diphthong moves between two drawings (AY: Ⓓ then Ⓑ; OW: Ⓔ then Ⓕ).
#include "core/lipsync/MouthShape.h"

#include <optional>
#include <string_view>
#include <utility>

namespace coart {

/// The drawing at the start of `phone` and, for a diphthong, the one it moves to. Silence, noise and anything not
/// ARPAbet ("SIL", "+NSN+", "+SPN+", ...) is Ⓧ. Lexical stress digits ("AA1") are ignored.
std::pair<MouthShape, std::optional<MouthShape>> shapesOfPhone(std::string_view phone);

/// True for "SIL" and the recognisers' noise fillers: no sound of speech.
bool isSilencePhone(std::string_view phone);

} // namespace coart
