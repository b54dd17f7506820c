#include "core/model/SpeechGesture.h"

namespace coart {

std::vector<int> speechMuscles(const FaceTemplate& t)
{
    const int g = t.gestureIndex("mouth-open");
    return g < 0 ? std::vector<int>{} : t.gestures[static_cast<std::size_t>(g)].muscles;
}

} // namespace coart
