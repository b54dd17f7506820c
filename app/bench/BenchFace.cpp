// Benchmarks of face normalisation (issue 4): detection, the bare landmark fit, tracked alignment and marker
// alignment, all on 640x480 frames. The landmark cases use a real photo Debian ships with dlib
// (libdlib19.1's examples), letterboxed to 640x480; they report an error when it is absent.
#include "core/face/FaceLandmarker.h"
#include "core/face/LandmarkAligner.h"
#include "core/face/MarkerAligner.h"
#include "core/face/NeutralReference.h"
#include "core/face/Transform2D.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace {

using namespace coart;

const char* const kFacePhoto = "/usr/share/doc/libdlib19.1/examples/faces/2008_002506.jpg";
const cv::Size kVga{640, 480};

// The photo scaled to fit 640x480 and centred on a grey background (empty when the file is absent).
cv::Mat vgaFace()
{
    const cv::Mat photo = cv::imread(kFacePhoto, cv::IMREAD_GRAYSCALE);
    if (photo.empty())
        return {};
    const double s = std::min(double(kVga.width) / photo.cols, double(kVga.height) / photo.rows);
    cv::Mat scaled;
    cv::resize(photo, scaled, {}, s, s, cv::INTER_LINEAR);
    cv::Mat frame(kVga, CV_8UC1, cv::Scalar(128));
    scaled.copyTo(frame(cv::Rect((kVga.width - scaled.cols) / 2, (kVga.height - scaled.rows) / 2, scaled.cols,
                                 scaled.rows)));
    return frame;
}

bool needFace(benchmark::State& state, const cv::Mat& frame)
{
    if (!frame.empty())
        return true;
    state.SkipWithError((std::string(kFacePhoto) + " not found (Debian package libdlib19.1)").c_str());
    return false;
}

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
    // The registration onto the neutral face alone (NeutralReference.h): the photo's own aligned crop as reference,
    // the frame's landmark transform nudged by a pixel, as dlib's jitter does.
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
    cv::Matx23d start = face.transform;
    start(0, 2) += 1.0;
    const NeutralReference reference(face.canonical);
    for (auto _ : state)
        benchmark::DoNotOptimize(reference.registerFrame(frame, start));
    state.SetLabel("affine ECC of the rigid face onto the neutral reference, 160x200 canonical");
}
BENCHMARK(BM_RegisterToReference)->Unit(benchmark::kMillisecond);

void BM_MarkerAlign(benchmark::State& state)
{
    // A mid-grey noisy frame with the head frame's four markers (radius 4 px) under a 1.8x scale, 5° roll.
    cv::Mat frame(kVga, CV_8UC1);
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
