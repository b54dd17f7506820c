#include "core/audio/AudioMuxer.h"

#include "core/audio/AudioBackend.h"

namespace coart {

// FFmpeg does the work, in the media plugin (core/media/FfmpegAudioMuxer.cpp).
void muxAudioIntoVideo(const std::filesystem::path& video, const AudioClip& audio, const std::filesystem::path& out)
{
    media::audioBackend().mux(video, audio, out);
}

} // namespace coart
