#include "core/audio/AudioBackend.h"

#include "core/io/MediaPlugin.h"

namespace coart::media {

const AudioBackend& audioBackend()
{
    static const AudioBackend& backend = mediaPluginBackend<AudioBackend>(kAudioBackendSymbol); // resolved once
    return backend;
}

} // namespace coart::media
