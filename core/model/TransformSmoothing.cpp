#include "core/model/TransformSmoothing.h"

#include "core/Error.h"

namespace coart {

std::optional<bool> parseTransformSmoothing(const std::string& name)
{
    if (name.empty())
        return std::nullopt;
    if (name == "one-euro" || name == "none")
        return name == "one-euro";
    throw Error("transform smoothing \"" + name + "\": unknown; use one-euro or none");
}

const char* transformSmoothingName(bool smooth) { return smooth ? "one-euro" : "none"; }

} // namespace coart
