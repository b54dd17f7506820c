#include "core/render/RenderCurves.h"

namespace coart {

CharacterRenderer::CharacterRenderer(const Character& character, const RenderOptions& options)
    : character_(character), compositor_(character), options_(options), fade_(options.crossFadeFrames)
{
}

cv::Mat CharacterRenderer::render(const std::vector<double>& levels)
{
    const cv::Size size = options_.size.empty() ? character_.canvas() : options_.size;
    return compositor_.compose(fade_.step(characterMix(character_, levels, options_.blend)), size);
}

void CharacterRenderer::setOptions(const RenderOptions& options)
{
    fade_ = StateCrossFade(options.crossFadeFrames);
    options_ = options;
}

void renderCurves(const Character& character, const MuscleCurves& curves, const RenderOptions& options,
                  const std::function<void(int, const cv::Mat&)>& sink)
{
    CharacterRenderer renderer(character, options);
    for (std::size_t i = 0; i < curves.levels.size(); ++i)
        sink(static_cast<int>(i), renderer.render(curves.levels[i]));
}

} // namespace coart
