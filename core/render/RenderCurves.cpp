#include "core/render/RenderCurves.h"

#include "core/Error.h"

namespace coart {

namespace {

// Frames over which one mouth drawing blends into the next: the cross-fade's, or two with the linear blend.
int mouthFadeFrames(const RenderOptions& o)
{
    return o.crossFadeFrames > 0 ? o.crossFadeFrames : (o.blend == BlendMode::Linear ? 2 : 0);
}

} // namespace

CharacterRenderer::CharacterRenderer(const Character& character, const RenderOptions& options)
    : character_(character), compositor_(character), options_(options), fade_(options.crossFadeFrames),
      mouthFade_(mouthFadeFrames(options))
{
}

cv::Mat CharacterRenderer::render(const std::vector<double>& levels, std::optional<MouthShape> voice)
{
    const cv::Size size = options_.size.empty() ? character_.canvas() : options_.size;
    return compositor_.compose(fade_.step(characterMix(character_, levels, options_.blend)), size,
                               mouthFade_.step(voice));
}

void CharacterRenderer::setOptions(const RenderOptions& options)
{
    fade_ = StateCrossFade(options.crossFadeFrames);
    mouthFade_ = MouthCrossFade(mouthFadeFrames(options));
    options_ = options;
}

void renderCurves(const Character& character, const MuscleCurves& curves, const RenderOptions& options,
                  const std::function<void(int, const cv::Mat&)>& sink)
{
    CharacterRenderer renderer(character, options);
    const bool voiced = !curves.mouth.empty();
    if (voiced && curves.mouth.size() != curves.levels.size())
        throw Error("muscle curves: " + std::to_string(curves.mouth.size()) + " mouth cues for " +
                    std::to_string(curves.levels.size()) + " frames");
    for (std::size_t i = 0; i < curves.levels.size(); ++i)
        sink(static_cast<int>(i), renderer.render(curves.levels[i], voiced ? std::optional(curves.mouth[i]) : std::nullopt));
}

} // namespace coart
