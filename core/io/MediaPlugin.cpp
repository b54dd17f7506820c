#include "core/io/MediaPlugin.h"

#include "core/Error.h"
#include "core/io/DataPaths.h"

#include <dlfcn.h>

#include <array>
#include <atomic>
#include <mutex>
#include <string>

namespace coart {

namespace {

struct Loaded {
    void* handle = nullptr; // guarded by loadMutex; never closed: backends and their objects live as long as the process
    std::atomic<bool> loaded{false};
};

std::mutex loadMutex;
std::array<Loaded, 2> plugins; // by Plugin

const char* fileName(Plugin plugin) { return plugin == Plugin::Media ? "coart-media.so" : "coart-video-file.so"; }

const char* purpose(Plugin plugin)
{
    return plugin == Plugin::Media ? "the media plugin that reads and writes video, audio and images"
                                   : "the plugin that reads video files";
}

} // namespace

std::filesystem::path mediaPluginPath(Plugin plugin) { return installPrefix() / COART_PLUGIN_DIR / fileName(plugin); }

void* mediaPluginSymbol(const char* name, Plugin plugin)
{
    std::lock_guard<std::mutex> lock(loadMutex);
    Loaded& p = plugins[static_cast<std::size_t>(plugin)];
    if (!p.handle) {
        const std::string file = mediaPluginPath(plugin).string();
        // RTLD_LAZY: RTLD_NOW would bind every function of the libraries under the plugin at once (measured with
        // the media plugin's ~230: a video's first frame 0.5 s later); the plugins themselves are linked with
        // --no-undefined, so nothing of their own is left to fail later. RTLD_LOCAL: their symbols stay out of
        // the global namespace.
        p.handle = dlopen(file.c_str(), RTLD_LAZY | RTLD_LOCAL);
        if (!p.handle) {
            const char* why = dlerror();
            throw Error(file + ": cannot load " + purpose(plugin) + " (" + (why ? why : "unknown reason") +
                        "); reinstall the program");
        }
        p.loaded = true;
    }
    dlerror();
    void* symbol = dlsym(p.handle, name);
    if (!symbol)
        throw Error(mediaPluginPath(plugin).string() + ": the plugin has no " + name +
                    " (a plugin from another version of the program?)");
    return symbol;
}

bool mediaPluginLoaded(Plugin plugin) { return plugins[static_cast<std::size_t>(plugin)].loaded; }

} // namespace coart
