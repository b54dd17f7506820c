#include "core/lipsync/MouthShape.h"

#include "core/Error.h"

namespace coart {

char shapeLetter(MouthShape s) { return "ABCDEFGHX"[static_cast<size_t>(s)]; }

MouthShape shapeFromLetter(char letter)
{
    if (letter >= 'A' && letter <= 'H')
        return static_cast<MouthShape>(letter - 'A');
    if (letter == 'X')
        return MouthShape::X;
    throw Error(std::string("\"") + letter + "\" is not a mouth shape (A-H or X)");
}

double shapeOpenness(MouthShape s)
{
    static constexpr std::array<double, 9> open{0.0, 0.25, 0.6, 1.0, 0.5, 0.3, 0.2, 0.45, 0.0};
    return open[static_cast<size_t>(s)];
}

MouthShapeSet::MouthShapeSet(std::string_view letters)
{
    has_.fill(false);
    for (const char c : letters)
        has_[static_cast<size_t>(shapeFromLetter(c))] = true;
    for (const MouthShape s : {MouthShape::A, MouthShape::B, MouthShape::C, MouthShape::D, MouthShape::E,
                               MouthShape::F})
        if (!has(s))
            throw Error("mouth shapes \"" + std::string(letters) + "\" lack the basic shape " + shapeLetter(s) +
                        " (A-F are required; G, H, X are optional)");
}

MouthShape MouthShapeSet::map(MouthShape s) const
{
    if (has(s))
        return s;
    switch (s) {
    case MouthShape::G: return MouthShape::B;
    case MouthShape::H: return MouthShape::C;
    default: return MouthShape::A; // X, the only other optional one
    }
}

std::string MouthShapeSet::letters() const
{
    std::string out;
    for (const MouthShape s : kMouthShapes)
        if (has(s))
            out += shapeLetter(s);
    return out;
}

} // namespace coart
