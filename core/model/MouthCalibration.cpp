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

double MouthCalibration::level(const Muscle& m, double opening) const
{
    if (!std::isfinite(opening))
        return std::numeric_limits<double>::quiet_NaN();
    // A gate, as the regions' neutral gate: inside the rest's noise band the lips are closed; past it the level is
    // the opening's share of the way from rest to full, so a half-open mouth reads a half level.
    if (opening <= rest + kRestBand * noise)
        return 0.0;
    return std::clamp((opening - rest) / (m.full - rest), 0.0, 1.0);
}

void validateMouthCalibration(const MouthCalibration& c, int muscleCount, const std::string& who)
{
    if (!c.calibrated())
        return;
    if (!std::isfinite(c.rest) || c.rest < 0 || !std::isfinite(c.noise) || c.noise < 0)
        throw Error(who + ": the mouth opening's rest (" + std::to_string(c.rest) + ") or noise (" +
                    std::to_string(c.noise) + ") is not a non-negative number");
    for (std::size_t i = 0; i < c.muscles.size(); ++i) {
        const MouthCalibration::Muscle& m = c.muscles[i];
        if (m.muscle < 0 || m.muscle >= muscleCount)
            throw Error(who + ": the mouth opening calibrates unknown muscle " + std::to_string(m.muscle));
        for (std::size_t j = 0; j < i; ++j)
            if (c.muscles[j].muscle == m.muscle)
                throw Error(who + ": the mouth opening calibrates muscle " + std::to_string(m.muscle) + " twice");
        if (!std::isfinite(m.full) || !(m.full > c.rest + kRestBand * c.noise))
            throw Error(who + ": the full opening of muscle " + std::to_string(m.muscle) + " (" +
                        std::to_string(m.full) + ") is not above the rest's noise band (" +
                        std::to_string(c.rest + kRestBand * c.noise) + ")");
    }
}

} // namespace coart
