// db_crash_child — the victim of test_db_crash: edits a project, imports media, saves and replaces models and
// writes takes in an endless loop, one transaction per change, until it is SIGKILLed. After each commit RETURNS
// it appends a line describing the change to a report file (write(2) on an O_APPEND descriptor: the kernel keeps
// it when the process is killed), so the test knows which changes must have survived.
//
// usage: db_crash_child PROJECT REPORT MEDIA SEED
//   report lines: "ready", "actor ID NAME", "clip ID BYTES CRC", "model ID SEED", "setting SEED N", "take ID FRAMES",
//   "recording ID FRAMES SAMPLES" (a take recorded live with its sound, after each flush)
#include "core/toy/ToyFixtures.h"

#include "db/Project.h"
#include "db/TakeRecorder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

using namespace coart;

namespace {

int reportFd = -1;

void report(const std::string& line)
{
    const std::string l = line + "\n";
    if (::write(reportFd, l.data(), l.size()) != static_cast<ssize_t>(l.size()))
        std::_Exit(3);
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 5) {
        std::cerr << "usage: db_crash_child PROJECT REPORT MEDIA SEED\n";
        return 2;
    }
    try {
        const std::uint64_t seed = std::stoull(argv[4]);
        reportFd = ::open(argv[2], O_WRONLY | O_APPEND | O_CREAT, 0644);
        if (reportFd < 0)
            throw Error(std::string(argv[2]) + ": cannot open the report file");
        // The two models "current" alternates between (the test recomputes them to compare).
        const ActorModel models[2] = {testing::toyActorModel("ann", 12, 1), testing::toyActorModel("ann", 12, 2)};
        db::Project p = db::Project::open(argv[1]);
        const auto ann = p.actors().find("ann");
        const auto session = ann ? p.actors().findSession(ann->id, "s") : std::nullopt;
        if (!session)
            throw Error(std::string(argv[1]) + ": needs actor \"ann\" with session \"s\"");
        const long long actor = ann->id;
        std::mt19937_64 rng(seed);
        report("ready");
        for (long long n = 0;; ++n) {
            const std::string tag = std::to_string(seed) + "-" + std::to_string(n);
            switch (rng() % 6) {
            case 0: {
                const std::string name = "actor-" + tag;
                report("actor " + std::to_string(p.actors().add(name)) + " " + name);
                break;
            }
            case 1: {
                const long long id = p.clips().import(session->id, "clip-" + tag, "smile", argv[3], {30, 30, {64, 48}});
                const db::Clip c = p.clips().get(id);
                report("clip " + std::to_string(id) + " " + std::to_string(c.mediaBytes) + " " +
                       std::to_string(c.mediaCrc32));
                break;
            }
            case 2: {
                const int which = static_cast<int>(rng() % 2);
                report("model " + std::to_string(p.models().save(actor, "current", models[which])) + " " +
                       std::to_string(which + 1));
                break;
            }
            case 3:
                p.setSetting("counter-" + std::to_string(seed), std::to_string(n));
                report("setting " + std::to_string(seed) + " " + std::to_string(n));
                break;
            case 4: {
                // A live recording with its sound: each flush writes 3 frames and 0.1 s of a tone together.
                db::TakeRecorder rec(p, "recording-" + tag, 16, 30);
                for (int flush = 0; flush < 20; ++flush) {
                    AudioClip chunk;
                    chunk.start = flush * 0.1;
                    for (int i = 0; i < 1600; ++i)
                        chunk.samples.push_back(static_cast<float>(0.5 * std::sin((flush * 1600 + i) * 0.05)));
                    for (int f = 0; f < 3; ++f) {
                        CurveFrame frame;
                        frame.time = (flush * 3 + f) / 30.0;
                        frame.analysis.levels.assign(16, f / 3.0);
                        rec.queue(frame);
                    }
                    rec.queueAudio(chunk);
                    rec.flush(db::TakeRecorder::Wait::Yes);
                    report("recording " + std::to_string(rec.id()) + " " + std::to_string(rec.frames()) + " " +
                           std::to_string(rec.audioSamples()));
                }
                break;
            }
            default: {
                db::Take take{"take-" + tag, 0, 0, 16, 30, {}};
                for (int f = 0; f < 60; ++f)
                    take.frames.push_back({f / 30.0, std::vector<double>(16, (f % 10) / 10.0)});
                report("take " + std::to_string(p.takes().save(take)) + " 60");
                break;
            }
            }
        }
    } catch (const std::exception& e) {
        std::cerr << "db_crash_child: " << e.what() << "\n";
        return 1;
    }
}
