// Benchmarks of the actor pipeline on the standard synthetic session (issues 6 and 8): training, analysing a
// normalised frame, and the whole per-frame pipeline (align + analyse + composite) on 640x480 input.
#include "core/analyze/FrameAnalyzer.h"
#include "core/analyze/StreamAnalyzer.h"
#include "core/face/LandmarkAligner.h"
#include "core/io/FrameSource.h"
#include "core/render/Compositor.h"
#include "core/render/StateMapping.h"
#include "core/synth/PerformanceGenerator.h"
#include "core/toy/ToyFixtures.h"
#include "core/synth/SessionGenerator.h"
#include "core/train/SessionLoader.h"

#include "BenchFacePhoto.h"

#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include <ctime>
#include <filesystem>

namespace {

using namespace coart;
namespace fs = std::filesystem;

// Generated once per run: the standard session (identity 3, markers, 360x240), its aligned clips and the model,
// and a 640x480 performance.
struct Fixture {
    std::vector<TrainingClip> clips;
    ActorModel model;
    std::vector<cv::Mat> performance;
    Fixture()
    {
        const fs::path dir = fs::temp_directory_path() / "coart-bench-actor";
        SessionOptions so;
        so.identity = 3;
        so.seed = 1;
        so.markers = true;
        const SessionManifest manifest = generateSession(so, dir / "session");
        SessionLoadOptions lo;
        lo.aligner = "markers";
        clips = loadSession(manifest, defaultTemplate(), lo);
        ActorTrainingOptions to;
        to.normalisation = normalisationOf(lo);
        to.crossValidationFolds = 0;
        model = trainActor("bench", defaultTemplate(), clips, to);
        PerformanceOptions po;
        po.identity = 3;
        po.seed = 2;
        po.seconds = 2;
        po.size = {640, 480};
        po.markers = true;
        generatePerformance(po, dir / "performance");
        auto source = openFrameSource((dir / "performance" / "performance.mkv").string());
        cv::Mat f;
        while (source->read(f))
            performance.push_back(f.clone());
        fs::remove_all(dir);
    }
};

const Fixture& fixture()
{
    static const Fixture f;
    return f;
}

void BM_TrainSession(benchmark::State& state)
{
    const Fixture& f = fixture();
    SessionLoadOptions lo;
    lo.aligner = "markers";
    ActorTrainingOptions to;
    to.normalisation = normalisationOf(lo);
    to.crossValidationFolds = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(trainActor("bench", defaultTemplate(), f.clips, to));
    state.SetLabel("10 clips, aligned; ICA, no cross-validation");
}
BENCHMARK(BM_TrainSession)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_AnalyzeFrame(benchmark::State& state)
{
    const Fixture& f = fixture();
    const FrameAnalyzer analyzer(f.model, state.range(0) ? SeparationMode::Separate : SeparationMode::Single);
    const cv::Mat& frame = f.clips[4].frames[20]; // the smile clip, mid-gesture
    for (auto _ : state)
        benchmark::DoNotOptimize(analyzer.analyze(frame));
    state.SetLabel(state.range(0) ? "9 regions, separation" : "9 regions, single");
}
BENCHMARK(BM_AnalyzeFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

double processCpuMs()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

// The whole per-frame pipeline: StreamAnalyzer (align + lighting + 9 regions + smoothing) and a 512x512 character
// with every region's states, like BM_CompositeFrame's, from the model's own template. The counters split each
// frame's CPU time into the analysis and the composite; they count the whole process's, OpenCV's worker threads
// included, where Google Benchmark's CPU column counts the benchmark's thread only. What the composite costs
// depends on the levels it is given, which differ between the two benchmarks' faces, so it is the analysis_ms of
// BM_FramePipeline and BM_FramePipeline/landmarks that compares the aligners alone.
void framePipeline(benchmark::State& state, const ActorModel& model, const std::vector<cv::Mat>& frames)
{
    const Character c = testing::flatCharacter(model.faceTemplate, {512, 512}, "bench");
    const Compositor compositor(c);
    StreamAnalyzer stream(model);
    std::size_t i = 0;
    double analysis = 0, composite = 0;
    for (auto _ : state) {
        const double start = processCpuMs();
        const CurveFrame out = stream.push(frames[i % frames.size()], 0.0);
        const double analysed = processCpuMs();
        benchmark::DoNotOptimize(compositor.compose(characterMix(c, out.analysis.levels, BlendMode::Linear)));
        composite += processCpuMs() - analysed;
        analysis += analysed - start;
        ++i;
    }
    state.counters["analysis_ms"] = benchmark::Counter(analysis, benchmark::Counter::kAvgIterations);
    state.counters["composite_ms"] = benchmark::Counter(composite, benchmark::Counter::kAvgIterations);
}

void BM_FramePipeline(benchmark::State& state)
{
    const Fixture& f = fixture();
    framePipeline(state, f.model, f.performance);
    state.SetLabel("640x480 in: markers (affine) + DoG + 9 regions + smoothing + 512x512 composite");
}
BENCHMARK(BM_FramePipeline)->Unit(benchmark::kMillisecond);

void BM_FramePipelineLandmarks(benchmark::State& state)
{
    // The markerless pipeline on a real face (BenchFacePhoto.h) under 30 frames of synthetic head motion, in BGR as a
    // camera gives it: track (or detect) + 68 landmarks + registration onto the neutral face + DoG + 9 regions +
    // smoothing + composite. The model is the standard session's, told to align by landmarks with the photo's own
    // canonical face as its neutral reference: its levels mean nothing on this face, its cost is the markerless one.
    const cv::Mat photo = bench::vgaFace();
    if (!bench::needFace(state, photo))
        return;
    ActorModel model = fixture().model;
    model.normalisation.aligner = "landmarks";
    model.normalisation.smoothTransform = false; // as training stores it for a registered model
    {
        AlignerOptions o;
        o.smooth = false;
        LandmarkAligner aligner(o);
        const AlignedFace face = aligner.align(photo);
        if (face.lost) {
            state.SkipWithError("no face detected in the benchmark photo");
            return;
        }
        model.normalisation.reference = face.canonical;
    }
    std::vector<cv::Mat> frames = bench::movingHead(photo, 30);
    for (cv::Mat& f : frames)
        cv::cvtColor(f, f, cv::COLOR_GRAY2BGR);
    framePipeline(state, model, frames);
    state.SetLabel("640x480 BGR in: tracked landmarks + registration + DoG + 9 regions + smoothing + 512x512 composite");
}
const auto* const kFramePipelineLandmarks =
    benchmark::RegisterBenchmark("BM_FramePipeline/landmarks", BM_FramePipelineLandmarks)->Unit(benchmark::kMillisecond);

} // namespace
