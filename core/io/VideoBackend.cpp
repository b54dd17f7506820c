#include "core/io/VideoBackend.h"

#include "core/io/MediaPlugin.h"

namespace coart::media {

const VideoBackend& videoBackend()
{
    static const VideoBackend& backend = mediaPluginBackend<VideoBackend>(kVideoBackendSymbol); // resolved once
    return backend;
}

} // namespace coart::media
