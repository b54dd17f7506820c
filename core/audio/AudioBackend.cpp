#include "core/audio/AudioBackend.h"

#include "core/io/MediaPlugin.h"

namespace coart::media {

const AudioBackend& audioBackend()
{
    // Resolved once; the plugin's backend is a static object that lives as long as the process.
    static const AudioBackend* backend =
        reinterpret_cast<const AudioBackend* (*)()>(mediaPluginSymbol(kAudioBackendSymbol))();
    return *backend;
}

} // namespace coart::media
