// Benchmarks of the character editor's work (issue 13): one state edit of a 512x512 character as the studio does
// it — the db operation (load, change, validate, write one sample: one transaction) and the pose preview's
// refresh (a Compositor over the new character, then a frame). The target for the whole is <= 50 ms.
#include "core/render/CharacterEditing.h"
#include "core/render/Compositor.h"
#include "db/CharacterEdits.h"
#include "db/Project.h"

#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include <filesystem>

#include <unistd.h>

namespace {

using namespace coart;
namespace fs = std::filesystem;

struct EditFixture {
    fs::path file = fs::temp_directory_path() / ("coart-bench-studio-" + std::to_string(::getpid()) + ".coart");
    db::Project project;
    long long id = 0;
    Character character;

    EditFixture() : project(db::Project::create(file))
    {
        cv::Mat neutral(512, 512, CV_8UC3, cv::Scalar(180, 160, 150));
        cv::circle(neutral, {256, 256}, 200, {200, 180, 170}, cv::FILLED);
        character = newCharacter("bench", neutral, {}, defaultTemplate());
        // Three drawn states per muscle, as a finished character has.
        for (auto& r : character.regions)
            for (int m : r.muscles) {
                setMuscleStateCount(character, r, m, 3);
                for (auto& s : r.samples)
                    if (s.muscle == m)
                        cv::randu(s.image, cv::Scalar::all(0), cv::Scalar::all(255));
            }
        id = project.characters().save(character);
    }
    ~EditFixture()
    {
        std::error_code ec;
        for (const char* suffix : {"", "-wal", "-shm"})
            fs::remove(file.string() + suffix, ec);
    }
};

EditFixture& fixture()
{
    static EditFixture f;
    return f;
}

// One drop on a state slot: db::setStateSample of the mouth-left smile's state 2.
void BM_StateEditStore(benchmark::State& state)
{
    EditFixture& f = fixture();
    const CharacterRegion& r = regionNamed(f.character, "mouth-left");
    StateSample s = *r.sample(9, 2);
    int i = 0;
    for (auto _ : state) {
        s.image.setTo(cv::Scalar::all(++i % 255));
        benchmark::DoNotOptimize(db::setStateSample(f.project, f.id, "mouth-left", s));
    }
}
BENCHMARK(BM_StateEditStore)->Unit(benchmark::kMillisecond);

// The pose preview's refresh after an edit: a Compositor over the character (feathered masks) and one frame.
void BM_PosePreviewRefresh(benchmark::State& state)
{
    EditFixture& f = fixture();
    std::vector<double> levels(defaultTemplate().muscles.size(), 0.0);
    levels[9] = 0.7;
    for (auto _ : state) {
        const Compositor c(f.character);
        benchmark::DoNotOptimize(c.compose(characterMix(f.character, levels, BlendMode::Hard)));
    }
}
BENCHMARK(BM_PosePreviewRefresh)->Unit(benchmark::kMillisecond);

} // namespace
