#include "core/io/TextFile.h"

#include "core/Error.h"

#include <fstream>
#include <sstream>
#include <system_error>

namespace coart {

std::string readTextFile(const std::filesystem::path& path, const std::string& what)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path.string() + ": cannot open " + what);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void writeTextFileAtomic(const std::filesystem::path& path, const std::string& text, const std::string& what)
{
    const std::filesystem::path tmp = path.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out || !(out << text) || !out.flush()) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw Error(path.string() + ": cannot write " + what);
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw Error(path.string() + ": cannot write " + what + " (" + ec.message() + ")");
    }
}

void ensureFolder(const std::filesystem::path& dir)
{
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir, ec))
        throw Error(dir.string() + ": cannot create the output folder");
}

} // namespace coart
