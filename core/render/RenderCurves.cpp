#include "core/render/RenderCurves.h"

#include "core/render/Compositor.h"
#include "core/render/StateCrossFade.h"

namespace coart {

void renderCurves(const Character& character, const MuscleCurves& curves, const RenderOptions& options,
                  const std::function<void(int, const cv::Mat&)>& sink)
{
    const Compositor compositor(character);
    StateCrossFade fade(options.crossFadeFrames);
    const cv::Size size = options.size.empty() ? character.canvas() : options.size;
    for (std::size_t i = 0; i < curves.levels.size(); ++i) {
        const std::vector<RegionMix>& mixes = fade.step(characterMix(character, curves.levels[i], options.blend));
        sink(static_cast<int>(i), compositor.compose(mixes, size));
    }
}

} // namespace coart
