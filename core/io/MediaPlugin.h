#pragma once
// MediaPlugin — the heavy media libraries, loaded the first time something needs them. OpenCV's videoio and
// imgcodecs, FFmpeg and GStreamer bring about 230 shared libraries with them (GDAL, codecs, camera stacks); linked
// into the programs, the dynamic loader mapped and relocated every one of them before main(), on every run,
// including `coart --version` and an analysis of a photo. They live in plugins instead, in PREFIX/COART_PLUGIN_DIR
// (lib/x86_64-linux-gnu/coart-studio on Debian, lib/coart-studio where CMake knows no multiarch folder), which
// core/io and core/audio open with dlopen on first use:
//   - coart-media.so (Plugin::Media): videoio and imgcodecs (cameras, GStreamer pipelines, writing video, images
//     other than PNG and JPEG: core/io/VideoBackend.h) and the sound (core/audio/AudioBackend.h);
//   - coart-video-file.so (Plugin::VideoFile): reading video files with FFmpeg's libavformat, libavcodec and
//     libswscale alone (core/io/VideoFileBackend.h), a third of the libraries — a video's first frame does not
//     wait for videoio's.
// A run that reads no video and no unusual image loads neither.
//
// The plugins are built with the programs, into the build tree's same folder (the build tree is a prefix too), so
// they always match them; their entry points are C functions returning the backends' interfaces.
#include <filesystem>

namespace coart {

enum class Plugin { Media, VideoFile };

/// Where a plugin is: installPrefix()/COART_PLUGIN_DIR/coart-media.so or coart-video-file.so (core/io/DataPaths.h).
std::filesystem::path mediaPluginPath(Plugin plugin = Plugin::Media);

/// The plugin's exported symbol `name`, loading the plugin on the first call (thread-safe). Throws coart::Error
/// naming the plugin's file when it is missing or cannot be loaded (with the loader's reason), or lacks `name`.
void* mediaPluginSymbol(const char* name, Plugin plugin = Plugin::Media);

/// The backend the plugin's entry point `symbol` (a C function `const Backend* symbol()`) returns: a static object
/// of the plugin's that lives as long as the process. Throws as mediaPluginSymbol does.
template <class Backend>
const Backend& mediaPluginBackend(const char* symbol, Plugin plugin = Plugin::Media)
{
    return *reinterpret_cast<const Backend* (*)()>(mediaPluginSymbol(symbol, plugin))();
}

/// Whether this process has loaded the plugin (for diagnostics and for the tests that check a run did not need it).
bool mediaPluginLoaded(Plugin plugin = Plugin::Media);

} // namespace coart
