#pragma once
// MouthShape — the nine mouth drawings of the Preston Blair / Hanna-Barbera set as Rhubarb Lip Sync names them
// (its README, "Mouth shapes"): Ⓐ closed (M, B, P), Ⓑ teeth together, slightly open (most consonants, EE),
// Ⓒ open (EH, AE), Ⓓ wide open (AA), Ⓔ slightly rounded (AO, ER), Ⓕ puckered (UW, OW, W), Ⓖ teeth on the
// lower lip (F, V), Ⓗ tongue up (long L), Ⓧ rest (silence). A–F are the basic set every character has; G, H, X
// are optional and fall back to B, C, A as Rhubarb documents.
#include <array>
#include <string>
#include <string_view>

namespace coart {

enum class MouthShape { A, B, C, D, E, F, G, H, X };

inline constexpr std::array<MouthShape, 9> kMouthShapes{MouthShape::A, MouthShape::B, MouthShape::C,
                                                        MouthShape::D, MouthShape::E, MouthShape::F,
                                                        MouthShape::G, MouthShape::H, MouthShape::X};

/// The shape's letter, 'A'..'H' or 'X'.
char shapeLetter(MouthShape s);
/// The shape of a letter (upper case); throws coart::Error for any other character.
MouthShape shapeFromLetter(char letter);

/// How open the mouth is in each drawing, 0 (closed, rest) .. 1 (Ⓓ): X/A 0, B 0.25, C 0.6, D 1, E 0.5, F 0.3,
/// G 0.2, H 0.45 — the table issue 25 measures cue openness against the video's lips with.
double shapeOpenness(MouthShape s);

/// The shapes a character has drawn (Rhubarb's `--extendedShapes`), and what a missing one becomes.
class MouthShapeSet {
public:
    /// All nine.
    MouthShapeSet() = default;
    /// From letters such as "ABCDEFGHX" or "ABCDEF" (any order). Throws coart::Error when a letter is not a shape
    /// or one of the basic A–F is missing.
    explicit MouthShapeSet(std::string_view letters);

    bool has(MouthShape s) const { return has_[static_cast<size_t>(s)]; }
    /// `s` if drawn, else its fallback: G → B, H → C, X → A.
    MouthShape map(MouthShape s) const;
    std::string letters() const;

private:
    std::array<bool, 9> has_{true, true, true, true, true, true, true, true, true};
};

} // namespace coart
