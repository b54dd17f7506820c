// Benchmarks of rendering (issue 7): compositing one 512x512 frame with all 9 regions of the default template
// active, hard-switched (one sample per region) and blended (two samples per region).
#include "core/model/FaceTemplate.h"
#include "core/render/Compositor.h"

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

namespace {

using namespace coart;

Character benchCharacter()
{
    const FaceTemplate t = defaultTemplate();
    const cv::Size canvas(512, 512);
    cv::RNG rng(7);
    Character c;
    c.name = "bench";
    c.neutral = cv::Mat(canvas, CV_8UC4, cv::Scalar(180, 200, 220, 255)); // opaque base
    for (const Region& tr : t.regions) {
        CharacterRegion r = placeTemplateRegion(tr, canvas);
        for (int m : tr.muscles) {
            r.states.push_back(3);
            for (int k = 1; k <= 3; ++k) {
                StateSample s;
                s.muscle = m;
                s.state = k;
                s.image.create(r.placement.size(), CV_8UC4);
                rng.fill(s.image, cv::RNG::UNIFORM, 0, 256);
                r.samples.push_back(std::move(s));
            }
        }
        c.regions.push_back(std::move(r));
    }
    return c;
}

void BM_CompositeFrame(benchmark::State& state)
{
    const Character c = benchCharacter();
    const Compositor compositor(c);
    const bool blended = state.range(0) != 0;
    std::vector<RegionMix> mixes;
    for (const auto& r : c.regions)
        mixes.push_back(blended ? RegionMix{{r.muscles[0], 1, 0.4}, {r.muscles[0], 2, 0.6}}
                                : RegionMix{{r.muscles[0], 2, 1.0}});
    for (auto _ : state)
        benchmark::DoNotOptimize(compositor.compose(mixes));
    state.SetLabel(blended ? "512x512, 9 regions, blended" : "512x512, 9 regions, hard");
}
BENCHMARK(BM_CompositeFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

} // namespace
