#pragma once
// MediaPlugin — the heavy media libraries, loaded the first time something needs them. OpenCV's videoio and
// imgcodecs, FFmpeg and GStreamer bring about 230 shared libraries with them (GDAL, codecs, camera stacks); linked
// into the programs, the dynamic loader mapped and relocated every one of them before main(), on every run,
// including `coart --version` and an analysis of a photo. They live in one plugin instead, core/media's
// PREFIX/COART_PLUGIN_DIR/coart-media.so (lib/x86_64-linux-gnu/coart-studio on Debian, lib/coart-studio where
// CMake knows no multiarch folder), which core/io (video, images other than PNG and JPEG) and core/audio open with
// dlopen on first use: a run that reads no video and no unusual image never loads it.
//
// The plugin is built with the programs, into the build tree's same folder (the build tree is a prefix too), so
// it always matches them; its entry points are C functions returning the backends' interfaces
// (core/io/VideoBackend.h, core/audio/AudioBackend.h).
#include <filesystem>

namespace coart {

/// Where the plugin is: installPrefix()/COART_PLUGIN_DIR/coart-media.so (core/io/DataPaths.h).
std::filesystem::path mediaPluginPath();

/// The plugin's exported symbol `name`, loading the plugin on the first call (thread-safe). Throws coart::Error
/// naming the plugin's file when it is missing or cannot be loaded (with the loader's reason), or lacks `name`.
void* mediaPluginSymbol(const char* name);

/// The backend the plugin's entry point `symbol` (a C function `const Backend* symbol()`) returns: a static object
/// of the plugin's that lives as long as the process. Throws as mediaPluginSymbol does.
template <class Backend>
const Backend& mediaPluginBackend(const char* symbol)
{
    return *reinterpret_cast<const Backend* (*)()>(mediaPluginSymbol(symbol))();
}

/// Whether this process has loaded the plugin (for diagnostics and for the tests that check a run did not need it).
bool mediaPluginLoaded();

} // namespace coart
