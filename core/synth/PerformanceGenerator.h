#pragma once
// PerformanceGenerator — a seeded, natural-looking synthetic performance: expression events that overlap in
// time (several regions active at once), co-articulation within a region, blinks, head motion and lighting
// drift, optionally speech (the jaw and lips moving syllable by syllable), with per-frame ground truth
// (core/model/TruthCsv.h). Used by the demo, evaluation and benchmarks.
#include "core/model/TruthCsv.h"
#include "core/synth/FaceRenderer.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace coart {

struct PerformanceOptions {
    int identity = 0;
    std::uint64_t seed = 0;
    double seconds = 10;
    cv::Size size{360, 240};
    double fps = 30;
    bool markers = false;
    bool colour = true;
    double noise = 2.5;
    /// The performer talks: utterances of 1.5–4 s at 4–6 syllables a second with pauses between, the jaw
    /// (jaw-drop) and the lips (lips-apart-left/-right) opening on each syllable. Drawn from a stream of its own,
    /// so the expressions, blinks and head motion of a seed are the same with and without speech.
    bool talk = false;
};

/// The frames of the performance, without rendering. Throws coart::Error for bad options (seconds not in
/// (0, 3600], bad size or fps).
std::vector<SynthFrame> planPerformance(const PerformanceOptions& options);

/// The ground-truth table of planned frames (muscle names of the default template).
TruthTable performanceTruth(const std::vector<SynthFrame>& frames, double fps);

/// Renders `dir/performance.mkv` and writes `dir/truth.csv` (dir is created if missing); returns the truth.
TruthTable generatePerformance(const PerformanceOptions& options, const std::filesystem::path& dir);

} // namespace coart
