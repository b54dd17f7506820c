#include "core/model/TransformSmoothing.h"

#include "core/Error.h"
#include "core/io/EnumNames.h"

namespace coart {

namespace {
constexpr EnumNames<bool, 2> kSmoothing{{{true, "one-euro"}, {false, "none"}}};
} // namespace

std::optional<bool> parseTransformSmoothing(const std::string& name)
{
    if (name.empty())
        return std::nullopt;
    return enumFromName(kSmoothing, name, "transform smoothing");
}

const char* transformSmoothingName(bool smooth) { return enumName(kSmoothing, smooth); }

} // namespace coart
