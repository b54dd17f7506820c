#pragma once
// FlacCodec — a mono clip as a complete FLAC stream in memory and back (FFmpeg's native FLAC encoder and decoder,
// libavcodec/libavformat, in the media plugin as AudioMuxer's and AudioDecoder's: core/audio/AudioBackend.h). Takes store their sound this way (db/TakeAudio):
// lossless, about half the size of 16-bit PCM for speech, at the clip's own rate, and every stored chunk is a
// whole `.flac` file ("fLaC", STREAMINFO, frames) that decodes on its own — a recording killed mid-take keeps every
// chunk written before, and any FLAC tool reads a chunk copied out of the project.
//
// Samples are quantised to 16 bits (what a microphone or a video's AAC/Opus track carries): a sample comes back as
// the nearest multiple of 1/32768 (+1.0 as 32767/32768).
#include "core/audio/AudioClip.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace coart {

/// The clip's samples as a FLAC stream at its rate (1..655350 Hz). `start` and `source` are not kept (the caller
/// keeps where the chunk sits). Throws coart::Error when the clip is empty or the encoder refuses it.
std::vector<std::uint8_t> encodeFlac(const AudioClip& clip);

/// Decodes a stream encodeFlac wrote (or any mono FLAC; several channels are averaged). `what` names it in the
/// coart::Error thrown for bytes that are not FLAC or are damaged (a frame's CRC does not match).
AudioClip decodeFlac(const std::uint8_t* data, std::size_t size, const std::string& what);

} // namespace coart
