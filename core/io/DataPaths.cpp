#include "core/io/DataPaths.h"

#include "core/Error.h"

#include <cstdlib>

namespace coart {

namespace fs = std::filesystem;

namespace {
constexpr const char* kDlibModelName = "shape_predictor_68_face_landmarks.dat";
} // namespace

fs::path executableDir()
{
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec || exe.empty())
        throw Error("cannot find the running program's folder (/proc/self/exe: " + ec.message() + ")");
    return exe.parent_path();
}

fs::path installPrefix() { return executableDir().parent_path(); }

fs::path dataDir() { return installPrefix() / "share" / "coart-studio"; }

fs::path docDir() { return installPrefix() / "share" / "doc" / "coart-studio"; }

fs::path bundledCharacterDir(const std::string& name) { return dataDir() / "characters" / name; }

fs::path defaultTemplateFile() { return dataDir() / "templates" / "default.json"; }

fs::path exampleProjectFile() { return dataDir() / "example" / "example.coart"; }

std::string dlibModelPath()
{
    if (const char* env = std::getenv("COART_DLIB_MODEL"); env && *env)
        return env;
    try {
        std::error_code ec;
        const fs::path besideUs = installPrefix() / "share" / "dlib" / kDlibModelName;
        if (fs::is_regular_file(besideUs, ec))
            return besideUs.string();
    } catch (const Error&) {
        // no /proc: the configured path is all there is
    }
    return COART_DLIB_MODEL_PATH;
}

} // namespace coart
