#pragma once
// Whole-file text reading and atomic writing with errors that name the file, for the JSON and CSV formats.
#include <filesystem>
#include <string>

namespace coart {

/// The file's contents. Throws coart::Error "<path>: cannot open <what>" when it cannot be read.
std::string readTextFile(const std::filesystem::path& path, const std::string& what);

/// Writes `text` to a temporary file beside `path` and renames it over `path`, so a failed write never leaves a
/// half-written file. Throws coart::Error "<path>: cannot write <what> (...)".
void writeTextFileAtomic(const std::filesystem::path& path, const std::string& text, const std::string& what);

/// Creates `dir` (and its parents) when missing; throws coart::Error naming it when that is impossible.
void ensureFolder(const std::filesystem::path& dir);

} // namespace coart
