// Benchmarks of face normalisation (issue 4): detection, the bare landmark fit, tracked alignment and marker
// alignment, all on 640x480 frames. The landmark cases use a real photo Debian ships with dlib
// (libdlib19.1's examples), letterboxed to 640x480 (BenchFacePhoto.h); they report an error when it is absent.
#include "core/face/FaceLandmarker.h"
#include "core/face/LandmarkAligner.h"
#include "core/face/MarkerAligner.h"
#include "core/face/NeutralReference.h"
#include "core/face/Transform2D.h"

#include "BenchFacePhoto.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace {

using namespace coart;

using bench::needFace;
using bench::vgaFace;

void BM_DetectFace(benchmark::State& state)
{
    const cv::Mat frame = vgaFace();
    if (!needFace(state, frame))
        return;
    FaceLandmarker landmarker;
    for (auto _ : state)
        benchmark::DoNotOptimize(landmarker.detect(frame));
    state.SetLabel("dlib HOG, 640x480");
}
BENCHMARK(BM_DetectFace)->Unit(benchmark::kMillisecond);

void BM_LandmarkFit(benchmark::State& state)
{
    const cv::Mat frame = vgaFace();
    if (!needFace(state, frame))
        return;
    FaceLandmarker landmarker;
    const auto faces = landmarker.detect(frame);
    if (faces.empty()) {
        state.SkipWithError("no face detected in the benchmark photo");
        return;
    }
    for (auto _ : state)
        benchmark::DoNotOptimize(landmarker.fit(frame, faces.front().box));
    state.SetLabel("dlib 68 points from a box, 640x480");
}
BENCHMARK(BM_LandmarkFit)->Unit(benchmark::kMillisecond);

void BM_AlignFrame(benchmark::State& state)
{
    const cv::Mat frame = vgaFace();
    if (!needFace(state, frame))
        return;
    AlignerOptions o;
    o.fitResolution = static_cast<double>(state.range(0));
    LandmarkAligner aligner(o);
    if (aligner.align(frame).lost) {
        state.SkipWithError("no face detected in the benchmark photo");
        return;
    }
    for (auto _ : state)
        benchmark::DoNotOptimize(aligner.align(frame)); // tracked: fit + similarity + filter + warp + DoG lighting (the default)
    state.SetLabel(state.range(0) ? "tracked landmarks (sub-pixel fit) + warp + DoG lighting, 640x480"
                                  : "tracked landmarks (native fit) + warp + DoG lighting, 640x480");
}
// Arg: AlignerOptions::fitResolution (320, the default: sub-pixel landmarks; 0: dlib's whole-pixel fit).
BENCHMARK(BM_AlignFrame)->Arg(320)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_RegisterToReference(benchmark::State& state)
{
    // The registration onto the neutral face alone (NeutralReference.h), on a real face: the photo's own aligned crop
    // is the reference, and the stream is the photo under 30 frames of small synthetic head motion, each with the
    // pose dlib's landmarks give it (so the landmark jitter and the motion are real work for the registration).
    const cv::Mat frame = vgaFace();
    if (!needFace(state, frame))
        return;
    AlignerOptions o;
    o.smooth = false;
    LandmarkAligner aligner(o);
    const AlignedFace face = aligner.align(frame);
    if (face.lost) {
        state.SkipWithError("no face detected in the benchmark photo");
        return;
    }
    const std::vector<cv::Mat> frames = bench::movingHead(frame, 30);
    std::vector<cv::Matx23d> poses;
    for (const cv::Mat& f : frames)
        poses.push_back(aligner.align(f).transform);
    const int mode = static_cast<int>(state.range(0));
    NeutralReference reference(face.canonical,
                               mode == 2 ? RegistrationMethod::Ecc : RegistrationMethod::InverseCompositional);
    std::size_t i = 0;
    long iterations = 0;
    for (auto _ : state) {
        if (mode == 1)
            reference.reset();
        benchmark::DoNotOptimize(reference.registerFrame(frames[i % frames.size()], poses[i % frames.size()]));
        iterations += reference.lastIterations();
        ++i;
    }
    if (mode != 2)
        state.counters["iterations"] = benchmark::Counter(static_cast<double>(iterations) / static_cast<double>(i));
    static const char* const labels[] = {
        "inverse-compositional affine LK, 3 levels, warm-started, real face moving, 160x200 canonical",
        "inverse-compositional affine LK, 3 levels, from the landmark pose each frame, real face moving",
        "affine ECC at full resolution (the former registration), real face moving"};
    state.SetLabel(labels[mode]);
}
// Arg: 0 inverse-compositional LK warm-started (the default), 1 the same started cold every frame, 2 ECC.
BENCHMARK(BM_RegisterToReference)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_MarkerAlign(benchmark::State& state)
{
    // A mid-grey noisy frame with the head frame's four markers (radius 4 px) under a 1.8x scale, 5° roll.
    cv::Mat frame(cv::Size(640, 480), CV_8UC1);
    cv::randn(frame, 110, 25);
    const cv::Matx23d toImage(1.8 * std::cos(0.087), -1.8 * std::sin(0.087), 180, 1.8 * std::sin(0.087),
                              1.8 * std::cos(0.087), 60);
    for (const auto& m : canonical::kMarkers)
        cv::circle(frame, apply(toImage, canonical::toPixels(m, {canonical::kWidth, canonical::kHeight})) * 16, 4 * 16,
                   cv::Scalar(255), -1, cv::LINE_AA, 4);
    MarkerAligner aligner;
    for (auto _ : state)
        benchmark::DoNotOptimize(aligner.align(frame));
    state.SetLabel("4 markers + warp + DoG lighting, 640x480");
}
BENCHMARK(BM_MarkerAlign)->Unit(benchmark::kMillisecond);

} // namespace
