#include "core/io/MediaPlugin.h"

#include "core/Error.h"
#include "core/io/DataPaths.h"

#include <dlfcn.h>

#include <atomic>
#include <mutex>
#include <string>

namespace coart {

namespace {

std::mutex loadMutex;
void* handle = nullptr; // guarded by loadMutex; never closed: backends and their objects live as long as the process
std::atomic<bool> loaded{false};

} // namespace

std::filesystem::path mediaPluginPath() { return installPrefix() / COART_PLUGIN_DIR / "coart-media.so"; }

void* mediaPluginSymbol(const char* name)
{
    std::lock_guard<std::mutex> lock(loadMutex);
    if (!handle) {
        const std::string file = mediaPluginPath().string();
        // RTLD_LAZY: RTLD_NOW would bind every function of the ~230 libraries under the plugin at once (measured:
        // a video's first frame 0.5 s later); the plugin itself is linked with --no-undefined, so nothing of its
        // own is left to fail later. RTLD_LOCAL: its symbols stay out of the global namespace.
        handle = dlopen(file.c_str(), RTLD_LAZY | RTLD_LOCAL);
        if (!handle) {
            const char* why = dlerror();
            throw Error(file + ": cannot load the media plugin that reads video, audio and images (" +
                        (why ? why : "unknown reason") + "); reinstall the program");
        }
        loaded = true;
    }
    dlerror();
    void* symbol = dlsym(handle, name);
    if (!symbol)
        throw Error(mediaPluginPath().string() + ": the media plugin has no " + name +
                    " (a plugin from another version of the program?)");
    return symbol;
}

bool mediaPluginLoaded() { return loaded; }

} // namespace coart
