#pragma once
// Transform smoothing by name — how the CLI and the project file spell NormalisationSettings::smoothTransform.
// Lives in core/model beside the settings it names, so a reader of stored models (db/) needs no aligner.
#include <optional>
#include <string>

namespace coart {

/// Transform smoothing by name, as the CLI and the project file spell it: "one-euro" → true, "none" → false,
/// "" → unset (the aligner's default). Throws coart::Error naming the value otherwise.
std::optional<bool> parseTransformSmoothing(const std::string& name);
const char* transformSmoothingName(bool smooth); ///< "one-euro" | "none"

} // namespace coart
