#pragma once
// MouthCueEdits — the hand fixes an artist makes to a cue track (the studio's cue track under a take's curves):
// give a cue another shape, or move the boundary between two cues. Each returns the whole edited track, still
// covering the same span without gaps, so an edit is stored and undone as one replacement of the take's cues
// (db/TakeAudioStore::setCues).
#include "core/lipsync/MouthCue.h"

#include <cstddef>

namespace coart {

/// `cues` with cue `index` showing `shape`; throws coart::Error for an index outside the track.
MouthCueTrack withCueShape(const MouthCueTrack& cues, std::size_t index, MouthShape shape);

/// `cues` with the boundary before cue `index` (its start, the end of cue index-1) moved to `seconds`, clamped so
/// neither cue is shorter than `minimum` seconds; throws coart::Error when `index` is 0 or outside the track (the
/// track's own start and end do not move).
MouthCueTrack withCueBoundary(const MouthCueTrack& cues, std::size_t index, double seconds, double minimum = 0.01);

} // namespace coart
