#pragma once
// The real face the landmark benchmarks run on: a photo Debian ships with dlib (libdlib19.1's examples), letterboxed
// to 640x480, and that frame under small head motions (synthetic, by warping it), as a webcam sees a performer.
#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include <vector>

namespace coart::bench {

inline constexpr const char* kFacePhoto = "/usr/share/doc/libdlib19.1/examples/faces/2008_002506.jpg";

/// The photo scaled to fit 640x480 and centred on a grey background, 8-bit grey (empty when the file is absent).
cv::Mat vgaFace();
/// `frame` under `count` small head motions: ±1.5° roll, ±2 % scale and ±3 px of translation about the centre, in a
/// smooth cycle (every frame differs from the last by about what 1/30 s of a performer's motion does).
std::vector<cv::Mat> movingHead(const cv::Mat& frame, int count);
/// False, with the benchmark skipped and the file named, when `frame` is empty.
bool needFace(benchmark::State& state, const cv::Mat& frame);

} // namespace coart::bench
