#include "core/io/VideoFileBackend.h"

#include "core/io/MediaPlugin.h"

namespace coart::media {

const VideoFileBackend& videoFileBackend()
{
    static const VideoFileBackend& backend =
        mediaPluginBackend<VideoFileBackend>(kVideoFileBackendSymbol, Plugin::VideoFile); // resolved once
    return backend;
}

} // namespace coart::media
