#include "core/analyze/OpeningFusion.h"

#include "core/model/SpeechGesture.h"

#include <algorithm>
#include <cmath>

namespace coart {

namespace {

// The region's entry a measured opening is shown as: the gesture's own (lips-apart-left, jaw-drop), else speech.
int openingEntry(const MouthCalibration& c, const RegionModel& rm)
{
    int found = -1;
    for (std::size_t e = 0; e < rm.entries.size(); ++e)
        if (c.drivesAll(rm.entries[e].muscles) && (found < 0 || rm.entries[static_cast<std::size_t>(found)].name == kSpeechGesture))
            found = static_cast<int>(e);
    return found;
}

int stateNearest(const SignatureEntry& e, double level)
{
    Eigen::Index best = 0;
    (e.levels.array() - level).abs().minCoeff(&best);
    return static_cast<int>(best);
}

} // namespace

void followMouthOpening(const ActorModel& model, double opening, FrameAnalysis& a)
{
    const MouthCalibration& cal = model.mouthCalibration;
    if (!cal.calibrated() || !std::isfinite(opening))
        return;
    // What the appearance's other active muscles explain of the opening (a smile parts the inner lips too).
    const double base = cal.explainedOpening(a.levels);
    for (std::size_t j = 0; j < model.regions.size() && j < a.regions.size(); ++j) {
        const RegionModel& rm = model.regions[j];
        double widest = 0;
        bool any = false;
        for (int m : model.faceTemplate.regions[j].muscles)
            if (const MouthCalibration::Muscle* c = cal.find(m)) {
                const double level = cal.level(*c, opening, base);
                a.levels[static_cast<std::size_t>(m)] = level;
                widest = std::max(widest, level);
                any = true;
            }
        if (!any)
            continue;
        RegionState& s = a.regions[j];
        if (!s.neutral() && !cal.drivesAll(rm.entries[static_cast<std::size_t>(s.entry)].muscles))
            continue; // another muscle won the region: it stays, the lips open beside it
        const int entry = s.neutral() ? openingEntry(cal, rm) : s.entry;
        if (widest <= 0 || entry < 0) {
            s = RegionState{};
            s.confidence = 1.0; // the lips are measured at rest
            continue;
        }
        const SignatureEntry& e = rm.entries[static_cast<std::size_t>(entry)];
        s.entry = entry;
        s.state = stateNearest(e, widest);
        s.level = widest;
        s.confidence = 1.0;
    }
}

} // namespace coart
