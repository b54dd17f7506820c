#include "core/audio/AudioDecoder.h"

#include "core/audio/AudioBackend.h"

namespace coart {

// FFmpeg does the work, in the media plugin (core/media/FfmpegAudioDecoder.cpp).
AudioClip decodeAudio(const std::filesystem::path& file, const AudioDecodeOptions& options)
{
    return media::audioBackend().decode(file, options);
}

} // namespace coart
