#pragma once
// AudioResampler — a mono clip at another rate (libswresample in the media plugin, as AudioDecoder resamples a
// file): a take keeps its sound at the source's rate (db/TakeAudio.h), the voice steps want 16 kHz (core/lipsync).
#include "core/audio/AudioClip.h"

namespace coart {

/// `clip` at `rate` Hz (8000..192000), same start and source; the clip itself when it is at that rate already.
/// Throws coart::Error naming the clip's source when the resampler refuses.
AudioClip resampleAudio(const AudioClip& clip, int rate);

} // namespace coart
