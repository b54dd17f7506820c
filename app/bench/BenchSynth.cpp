// Benchmarks of the synthetic actor (issue 3): rendering one frame, and generating a whole training session.
#include "core/synth/FaceRenderer.h"
#include "core/synth/SessionGenerator.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

using namespace coart;

// One 360x240 colour frame with three regions active, pose, light, noise and markers.
void BM_RenderFrame(benchmark::State& state)
{
    const FaceRenderer renderer(makeIdentity(1), {360, 240}, true);
    SynthFrame f;
    f.levels[9] = 0.8;
    f.levels[10] = 0.7;
    f.levels[4] = 0.4;
    f.levels[1] = 0.5;
    f.pose = {4, -2, 3, 1.02, 5, -2};
    f.light = {1.03, 0.1, 0.05};
    f.noise = 2;
    f.markers = true;
    for (auto _ : state) {
        ++f.noiseSeed;
        benchmark::DoNotOptimize(renderer.render(f));
    }
    state.SetLabel("360x240 colour, 4 muscles");
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond);

// The standard session (neutral + 9 gestures, 30 fps, 360x240), rendered and written as FFV1 videos.
void BM_GenerateSession(benchmark::State& state)
{
    const auto dir = std::filesystem::temp_directory_path() / "coart-bench-session";
    SessionOptions o;
    o.identity = 2;
    o.seed = 3;
    int frames = 0;
    for (auto _ : state) {
        const SessionManifest m = generateSession(o, dir);
        frames = 0;
        for (const auto& c : m.clips)
            frames += c.frames;
    }
    std::filesystem::remove_all(dir);
    state.SetLabel(std::to_string(frames) + " frames, 10 clips");
}
BENCHMARK(BM_GenerateSession)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace
