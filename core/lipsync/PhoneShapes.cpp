#include "core/lipsync/PhoneShapes.h"

#include <array>
#include <string>

namespace coart {

namespace {

struct Rule {
    std::string_view phone;
    MouthShape first;
    std::optional<MouthShape> second;
};

using S = MouthShape;

// The 39 phonemes of CMU's dictionary (and PocketSphinx's en-us model).
constexpr std::array<Rule, 39> kRules{{
    {"AA", S::D, {}},   {"AE", S::C, {}},   {"AH", S::C, {}},   {"AO", S::E, {}},   {"AW", S::D, S::F},
    {"AY", S::D, S::B}, {"EH", S::C, {}},   {"ER", S::E, {}},   {"EY", S::C, S::B}, {"IH", S::B, {}},
    {"IY", S::B, {}},   {"OW", S::E, S::F}, {"OY", S::E, S::B}, {"UH", S::F, {}},   {"UW", S::F, {}},
    {"B", S::A, {}},    {"P", S::A, {}},    {"M", S::A, {}},    {"F", S::G, {}},    {"V", S::G, {}},
    {"L", S::H, {}},    {"W", S::F, {}},    {"R", S::B, {}},    {"Y", S::B, {}},    {"CH", S::B, {}},
    {"JH", S::B, {}},   {"SH", S::B, {}},   {"ZH", S::B, {}},   {"S", S::B, {}},    {"Z", S::B, {}},
    {"T", S::B, {}},    {"D", S::B, {}},    {"K", S::B, {}},    {"G", S::B, {}},    {"N", S::B, {}},
    {"NG", S::B, {}},   {"TH", S::B, {}},   {"DH", S::B, {}},   {"HH", S::C, {}},
}};

std::string_view withoutStress(std::string_view phone)
{
    while (!phone.empty() && phone.back() >= '0' && phone.back() <= '9')
        phone.remove_suffix(1);
    return phone;
}

} // namespace

std::pair<MouthShape, std::optional<MouthShape>> shapesOfPhone(std::string_view phone)
{
    const std::string_view p = withoutStress(phone);
    for (const Rule& r : kRules)
        if (r.phone == p)
            return {r.first, r.second};
    return {MouthShape::X, std::nullopt};
}

bool isSilencePhone(std::string_view phone)
{
    return shapesOfPhone(phone).first == MouthShape::X;
}

} // namespace coart
