#pragma once
// AudioFileWriter — a mono clip as a sound file any player reads: `.wav` (16-bit PCM) or `.flac`
// (core/audio/FlacCodec), by the extension (`coart take export --audio`). The clip's `start` is not kept: the
// file's first sample is the clip's first.
#include "core/audio/AudioClip.h"

#include <filesystem>

namespace coart {

/// Writes `clip` to `path` atomically. Throws coart::Error naming the file for another extension, an empty clip or
/// a write that fails.
void writeAudioFile(const std::filesystem::path& path, const AudioClip& clip);

} // namespace coart
