#include "core/io/VideoBackend.h"

#include "core/io/MediaPlugin.h"

namespace coart::media {

const VideoBackend& videoBackend()
{
    // Resolved once; the plugin's backend is a static object that lives as long as the process.
    static const VideoBackend* backend =
        reinterpret_cast<const VideoBackend* (*)()>(mediaPluginSymbol(kVideoBackendSymbol))();
    return *backend;
}

} // namespace coart::media
