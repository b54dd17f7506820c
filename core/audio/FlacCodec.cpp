#include "core/audio/FlacCodec.h"

#include "core/audio/AudioBackend.h"

namespace coart {

// libavcodec's FLAC is in the media plugin (core/media/FfmpegFlacCodec.cpp), loaded on the first chunk.
std::vector<std::uint8_t> encodeFlac(const AudioClip& clip) { return media::audioBackend().encodeFlac(clip); }

AudioClip decodeFlac(const std::uint8_t* data, std::size_t size, const std::string& what)
{
    return media::audioBackend().decodeFlac(data, size, what);
}

} // namespace coart
