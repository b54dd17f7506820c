// Benchmarks of the project file (issue 5): open a project with 10 clips and 3 characters (including the quick
// check every open runs), save a trained model (replacing it, as retraining does), write a 30 s take.
#include "core/toy/ToyFixtures.h" // the same toy model and character the db tests use
#include "db/Project.h"

#include <benchmark/benchmark.h>

#include <fstream>
#include <random>

#include <unistd.h>

namespace {

using namespace coart;
namespace fs = std::filesystem;

// The benchmarks' scratch folder, removed when coart-bench exits.
struct ScratchDir {
    fs::path path = fs::temp_directory_path() / ("coart-bench-db-" + std::to_string(::getpid()));
    ScratchDir() { fs::create_directories(path); }
    ~ScratchDir()
    {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

fs::path benchDir()
{
    static const ScratchDir dir;
    return dir.path;
}

// 10 clips of 2 MB (about 10 s of 640x360 FFV1 each would be more; 2 MB keeps the setup quick) + 3 characters.
const fs::path& filledProject()
{
    static const fs::path file = [] {
        const fs::path dir = benchDir();
        const fs::path f = dir / "ten-clips.coart", media = dir / "clip.bin";
        fs::remove(f);
        std::mt19937_64 rng(1);
        {
            std::ofstream m(media, std::ios::binary);
            for (int i = 0; i < (2 << 20); ++i)
                m.put(static_cast<char>(rng() & 0xff));
        }
        db::Project p = db::Project::create(f);
        const long long session = p.actors().addSession(p.actors().add("ann"), "s");
        for (int c = 0; c < 10; ++c)
            p.clips().import(session, "clip-" + std::to_string(c), "smile", media, {300, 30, {640, 360}});
        for (int c = 0; c < 3; ++c)
            p.characters().save(testing::toyCharacter("character-" + std::to_string(c), static_cast<std::uint64_t>(c)));
        fs::remove(media);
        return f;
    }();
    return file;
}

void BM_OpenProject(benchmark::State& state)
{
    const fs::path& file = filledProject();
    for (auto _ : state) {
        db::Project p = db::Project::open(file);
        benchmark::DoNotOptimize(p.clips().listAll().size() + p.characters().list().size());
    }
    state.SetLabel("10 clips x 2 MB + 3 characters, with quick_check");
}
BENCHMARK(BM_OpenProject)->Unit(benchmark::kMillisecond);

void BM_SaveModel(benchmark::State& state)
{
    const fs::path file = benchDir() / "model.coart";
    fs::remove(file);
    db::Project p = db::Project::create(file);
    const long long actor = p.actors().add("ann");
    // Nine regions of 40x40 = 1,600 pixels, about the default template's region size at the 160x200 frame.
    const ActorModel model = testing::toyActorModel("ann", 40);
    for (auto _ : state)
        benchmark::DoNotOptimize(p.models().save(actor, "default", model));
    state.SetLabel("9 regions x 1600 px, replaced in place");
}
BENCHMARK(BM_SaveModel)->Unit(benchmark::kMillisecond);

void BM_WriteTake(benchmark::State& state)
{
    const fs::path file = benchDir() / "take.coart";
    fs::remove(file);
    db::Project p = db::Project::create(file);
    db::Take take{"performance", 0, 0, 16, 30, {}};
    for (int f = 0; f < 900; ++f)
        take.frames.push_back({f / 30.0, std::vector<double>(16, (f % 30) / 30.0)});
    for (auto _ : state)
        benchmark::DoNotOptimize(p.takes().save(take));
    state.SetLabel("30 s at 30 fps, 16 levels");
}
BENCHMARK(BM_WriteTake)->Unit(benchmark::kMillisecond);

} // namespace
