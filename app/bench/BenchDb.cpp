// Benchmarks of the project file (issue 5): open a project with 10 clips and 3 characters (including the quick
// check every open runs), save a trained model (replacing it, as retraining does) and load it, move it through an
// actor pack into another project (both through the one model codec, db/ActorModelCodec.h), write a 30 s take.
#include "core/toy/ToyFixtures.h" // the same toy model and character the db tests use
#include "db/ActorPack.h"
#include "db/Project.h"
#include "db/TakeRecorder.h"

#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include <atomic>
#include <fstream>
#include <random>
#include <thread>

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

// The default template's nine regions at 40x40 px, landmarks-registered: with a 160x200 neutral reference face.
ActorModel referenceModel()
{
    ActorModel model = testing::toyActorModel("ann", 40);
    model.normalisation.aligner = "landmarks";
    model.normalisation.reference = cv::Mat(200, 160, CV_8UC1);
    cv::randu(model.normalisation.reference, 60, 200);
    cv::GaussianBlur(model.normalisation.reference, model.normalisation.reference, {0, 0}, 3);
    return model;
}

void BM_LoadModel(benchmark::State& state)
{
    const fs::path file = benchDir() / "load.coart";
    fs::remove(file);
    long long id = 0;
    {
        db::Project created = db::Project::create(file);
        id = created.models().save(created.actors().add("ann"), "default", referenceModel());
    }
    // What the model costs on disk: the closed (checkpointed) file, with nothing else in it but an actor.
    state.counters["file_KiB"] = static_cast<double>(fs::file_size(file)) / 1024.0;
    db::Project p = db::Project::open(file);
    for (auto _ : state)
        benchmark::DoNotOptimize(p.models().load(id).regions.size());
    state.SetLabel("9 regions x 1600 px + reference face, decoded and validated");
}
BENCHMARK(BM_LoadModel)->Unit(benchmark::kMillisecond);

void BM_ActorPackRoundTrip(benchmark::State& state)
{
    const fs::path file = benchDir() / "pack-source.coart", pack = benchDir() / "ann.zip",
                   target = benchDir() / "pack-target.coart";
    fs::remove(file);
    db::Project p = db::Project::create(file);
    p.models().save(p.actors().add("ann"), "default", referenceModel());
    for (auto _ : state) {
        db::exportActorPack(p, "ann", pack);
        std::error_code ec;
        for (const char* suffix : {"", "-wal", "-shm"})
            fs::remove(target.string() + suffix, ec);
        db::Project other = db::Project::create(target);
        benchmark::DoNotOptimize(db::importActorPack(other, pack));
    }
    state.SetLabel("export one model (9 regions x 1600 px + reference), import into a new project");
}
BENCHMARK(BM_ActorPackRoundTrip)->Unit(benchmark::kMillisecond);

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

// What the live preview's recording costs: one frame appended per transaction (db::TakeRecorder), alone and with
// another thread reading the same connection all the while (the studio's worker beside the recorder). Every use
// of the connection holds its lock (db/Sqlite.h), so the two take turns; items/s is frames written per second.
void BM_RecordTakeFrames(benchmark::State& state)
{
    const fs::path file = benchDir() / "record.coart";
    fs::remove(file);
    fs::remove(file.string() + "-wal");
    fs::remove(file.string() + "-shm");
    db::Project p = db::Project::create(file);
    db::TakeRecorder recorder(p, "live", 19, 30.0);
    std::atomic<bool> stop{false};
    std::atomic<long long> reads{0};
    std::thread reader;
    if (state.range(0))
        reader = std::thread([&] {
            while (!stop) {
                benchmark::DoNotOptimize(p.takes().list());
                ++reads;
            }
        });
    CurveFrame f;
    f.analysis.levels.assign(19, 0.25);
    long long n = 0;
    for (auto _ : state) {
        f.frame = static_cast<int>(n);
        f.time = static_cast<double>(n) / 30.0;
        recorder.append(f);
        ++n;
    }
    stop = true;
    if (reader.joinable())
        reader.join();
    state.SetItemsProcessed(n);
    state.SetLabel(state.range(0) ? "19 levels a frame; another thread reading the connection (" +
                                        std::to_string(reads.load()) + " listings)"
                                  : "19 levels a frame, one transaction each");
}
BENCHMARK(BM_RecordTakeFrames)->Arg(0)->Arg(1)->UseRealTime()->Unit(benchmark::kMicrosecond);

} // namespace
