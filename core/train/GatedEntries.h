#pragma once
// GatedEntries — the trained entries whose strongest training frame stays at or below their region's neutral gate
// (the training report's `peak_over_gate` ≤ 1, core/train/ActorTrainer.cpp): the appearance will never report
// them. Whether that loses a behaviour depends on the mouth calibration: a lips-apart / jaw-drop entry the
// landmarks' opening drives (core/analyze/OpeningFusion.h) is still read. `coart train` warns about every one,
// and says which are measured; the training wizard's report offers to redo only the clips of those that are lost.
#include "core/model/ActorModel.h"

#include <string>
#include <vector>

namespace coart {

struct GatedEntry {
    std::string region, entry, clip;
    double peakOverGate = 0; ///< the strongest training frame over the region's gate (≤ 1)
    bool measured = false;   ///< the calibrated mouth opening drives all of the entry's muscles
};

/// In the order of the report's regions and entries.
std::vector<GatedEntry> gatedEntries(const ActorModel& model);

} // namespace coart
