#pragma once
// Reading and writing a FaceTemplate as JSON (format documented in docs/template-format.md).
// Separate reader and writer functions, as the model types do not serialise themselves.
#include "core/model/FaceTemplate.h"

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <string>

namespace coart {

/// Parses and validates a template. `source` names the input in error messages (a file name, "<string>").
/// Throws coart::Error naming the source and the problem.
FaceTemplate templateFromJson(const nlohmann::json& j, const std::string& source = "<json>");
FaceTemplate readTemplateJson(const std::string& text, const std::string& source = "<string>");
FaceTemplate loadTemplateFile(const std::filesystem::path& path);

nlohmann::json templateToJson(const FaceTemplate& t);
std::string writeTemplateJson(const FaceTemplate& t);

} // namespace coart
