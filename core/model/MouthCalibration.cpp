#include "core/model/MouthCalibration.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>

namespace coart {

const MouthCalibration::Muscle* MouthCalibration::find(int muscle) const
{
    for (const Muscle& m : muscles)
        if (m.muscle == muscle)
            return &m;
    return nullptr;
}

bool MouthCalibration::drivesAll(const std::vector<int>& ms) const
{
    return !ms.empty() && std::all_of(ms.begin(), ms.end(), [&](int m) { return find(m) != nullptr; });
}

double MouthCalibration::explainedOpening(const std::vector<double>& levels) const
{
    double base = rest;
    for (const Muscle& e : explained)
        if (e.muscle >= 0 && static_cast<std::size_t>(e.muscle) < levels.size())
            base = std::max(base, rest + std::clamp(levels[static_cast<std::size_t>(e.muscle)], 0.0, 1.0) * (e.full - rest));
    return base;
}

double MouthCalibration::level(const Muscle& m, double opening, double base) const
{
    if (!std::isfinite(opening))
        return std::numeric_limits<double>::quiet_NaN();
    // A gate, as the regions' neutral gate: inside the noise band above what is explained the lips are closed; past
    // it the level is the rest of the opening's share of the way from rest to full (a half-open mouth: a half level).
    if (opening <= base + kRestBand * noise)
        return 0.0;
    return std::clamp((opening - base) / (m.full - rest), 0.0, 1.0);
}

void validateMouthCalibration(const MouthCalibration& c, int muscleCount, const std::string& who)
{
    if (!c.calibrated())
        return;
    if (!std::isfinite(c.rest) || c.rest < 0 || !std::isfinite(c.noise) || c.noise < 0)
        throw Error(who + ": the mouth opening's rest (" + std::to_string(c.rest) + ") or noise (" +
                    std::to_string(c.noise) + ") is not a non-negative number");
    std::vector<MouthCalibration::Muscle> all = c.muscles;
    all.insert(all.end(), c.explained.begin(), c.explained.end());
    for (std::size_t i = 0; i < all.size(); ++i) {
        const MouthCalibration::Muscle& m = all[i];
        if (m.muscle < 0 || m.muscle >= muscleCount)
            throw Error(who + ": the mouth opening calibrates unknown muscle " + std::to_string(m.muscle));
        for (std::size_t j = 0; j < i; ++j)
            if (all[j].muscle == m.muscle)
                throw Error(who + ": the mouth opening calibrates muscle " + std::to_string(m.muscle) + " twice");
        if (!std::isfinite(m.full) || !(m.full > c.rest + kRestBand * c.noise))
            throw Error(who + ": the full opening of muscle " + std::to_string(m.muscle) + " (" +
                        std::to_string(m.full) + ") is not above the rest's noise band (" +
                        std::to_string(c.rest + kRestBand * c.noise) + ")");
    }
}

} // namespace coart
