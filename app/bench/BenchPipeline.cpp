// Benchmark of the live pipeline (issue 14): can the preview keep up with a 30 fps 640x480 source with the
// markerless aligner (dlib landmarks registered onto the neutral face) on this machine? A synthetic actor's
// session (identity 3, no markers) is trained once; its 10 s 640x480 performance is then played at real-time
// speed (a live source: frames arrive on their own clock and are dropped when analysis falls behind) through
// LivePipeline with a 512x512 character. Counters: analysed fps, dropped frames, latency capture → result
// (median, 95th percentile) and the mean time of each stage. The stages alone: BM_AlignFrame,
// BM_RegisterToReference (BenchFace), BM_AnalyzeFrame (BenchActor), BM_CompositeFrame (BenchRender),
// BM_OscSendFrame (BenchLive).
#include "core/io/LiveSource.h"
#include "core/pipeline/LivePipeline.h"
#include "core/synth/PerformanceGenerator.h"
#include "core/synth/SessionGenerator.h"
#include "core/toy/ToyFixtures.h"
#include "core/train/ActorTrainer.h"
#include "core/train/SessionLoader.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <future>

namespace {

using namespace coart;
namespace fs = std::filesystem;

void BM_LivePipelineMarkerless(benchmark::State& state)
{
    const fs::path dir = fs::temp_directory_path() / "coart-bench-live";
    fs::remove_all(dir);
    SessionOptions so;
    so.identity = 3;
    so.seed = 1;
    const SessionManifest manifest = generateSession(so, dir / "session");
    SessionLoadOptions lo; // landmarks, registered onto the neutral face (the defaults)
    cv::Mat reference;
    const std::vector<TrainingClip> clips = loadSession(manifest, defaultTemplate(), lo, nullptr, {}, &reference);
    ActorTrainingOptions to;
    to.normalisation = normalisationOf(lo);
    to.normalisation.reference = reference;
    to.crossValidationFolds = 0;
    const ActorModel model = trainActor("bench", defaultTemplate(), clips, to);
    PerformanceOptions po;
    po.identity = 3;
    po.seed = 2;
    po.seconds = 10;
    po.size = {640, 480};
    generatePerformance(po, dir / "performance");
    const Character character = testing::flatCharacter(model.faceTemplate, {512, 512}, "bench"); // as BM_FramePipeline's
    LivePipelineOptions o;
    o.characters = {&character};
    o.render.blend = BlendMode::Linear;
    LiveStats s;
    long long found = 0;
    for (auto _ : state) {
        LivePipeline pipeline(model, o);
        std::promise<void> ended;
        pipeline.start(openRealtimeSource((dir / "performance" / "performance.mkv").string()),
                       [&](LiveFrame&& f) { found += f.aligned.found; },
                       [&](const std::string&) { ended.set_value(); });
        ended.get_future().wait();
        s = pipeline.stats();
    }
    state.counters["found"] = static_cast<double>(found);
    state.counters["seconds"] = s.seconds; // wall time of the 10 s stream: more than 10 when even capture lagged
    state.counters["fps"] = s.fps;
    state.counters["dropped"] = static_cast<double>(s.dropped);
    state.counters["analysed"] = static_cast<double>(s.analysed);
    state.counters["latency_median_ms"] = s.latencyMedian;
    state.counters["latency_p95_ms"] = s.latency95;
    state.counters["align_ms"] = s.mean.align;
    state.counters["classify_ms"] = s.mean.classify;
    state.counters["compose_ms"] = s.mean.compose;
    state.SetLabel("10 s 640x480 at 30 fps, real time: landmarks + registration + DoG + 9 regions + 512x512 composite");
    fs::remove_all(dir);
}
BENCHMARK(BM_LivePipelineMarkerless)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace
