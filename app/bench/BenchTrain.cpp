// Benchmarks of the foundation: training one region and classifying region samples (issue: foundation §6).
#include "core/model/RegionClassifier.h"
#include "core/synth/ToyRegion.h"
#include "core/toy/ToyEvaluation.h"
#include "core/train/SignatureBasis.h"

#include <benchmark/benchmark.h>

namespace {

using namespace coart;

// ≈100 samples of ≈4,000 pixels (a 64x64 patch, 4 muscles x 25 frames), the size of a real region.
RegionTrainingSet standardRegion(const ToyRegion& region)
{
    std::mt19937_64 rng(11);
    return makeToyTrainingSet(region, 30, 25, 0.01, rng);
}

void BM_TrainRegion(benchmark::State& state)
{
    const ToyRegion region({64, 64}, 4, 3);
    const RegionTrainingSet set = standardRegion(region);
    BasisOptions o;
    o.kind = state.range(0) ? BasisKind::Ica : BasisKind::Pca;
    for (auto _ : state)
        benchmark::DoNotOptimize(trainRegion(set, o));
    state.SetLabel(state.range(0) ? "ica, 100x4096" : "pca, 100x4096");
}
BENCHMARK(BM_TrainRegion)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_ClassifyRegion(benchmark::State& state)
{
    const ToyRegion region({64, 64}, 4, 3);
    const RegionModel model = trainRegion(standardRegion(region));
    std::mt19937_64 rng(5);
    const Eigen::VectorXd x = region.sample({0, 0.6, 0, 0}, 0.02, rng);
    for (auto _ : state)
        benchmark::DoNotOptimize(classifyRegion(model, x));
}
BENCHMARK(BM_ClassifyRegion)->Unit(benchmark::kMicrosecond);

// Nine regions of the default template's sizes at the 160x200 canonical frame (about 1,200–2,100 pixels each).
void BM_ClassifyNineRegions(benchmark::State& state)
{
    std::vector<RegionModel> models;
    std::vector<Eigen::VectorXd> samples;
    std::mt19937_64 rng(9);
    const int sides[9] = {38, 38, 38, 42, 42, 36, 44, 44, 36};
    const int muscles[9] = {1, 2, 1, 2, 2, 1, 3, 3, 1};
    for (int r = 0; r < 9; ++r) {
        const ToyRegion region({sides[r], sides[r]}, muscles[r], 100 + r);
        models.push_back(trainRegion(standardRegion(region)));
        std::vector<double> levels(static_cast<std::size_t>(muscles[r]), 0.0);
        levels[0] = 0.5;
        samples.push_back(region.sample(levels, 0.02, rng));
    }
    for (auto _ : state)
        for (int r = 0; r < 9; ++r)
            benchmark::DoNotOptimize(classifyRegion(models[static_cast<std::size_t>(r)], samples[static_cast<std::size_t>(r)]));
}
BENCHMARK(BM_ClassifyNineRegions)->Unit(benchmark::kMicrosecond);

} // namespace
