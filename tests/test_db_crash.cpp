// db: crash safety. A child process changes a project in a loop and is SIGKILLed at random moments, 200 times;
// after each kill the file must open, pass integrity_check, and hold every change whose commit had returned.
#include "core/toy/ToyFixtures.h"

#include "db/Project.h"
#include "db/TakeAudio.h"

#include <QCoreApplication>
#include <QTemporaryDir>
#include <QtTest>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <set>
#include <random>
#include <sstream>
#include <thread>

extern char** environ;

using namespace coart;
namespace fs = std::filesystem;

namespace {

constexpr int kProjects = 10;
constexpr int kKillsPerProject = 20; // 200 kills in all

std::vector<std::string> readLines(const fs::path& file)
{
    std::vector<std::string> out;
    std::ifstream in(file);
    for (std::string l; std::getline(in, l);)
        if (!l.empty())
            out.push_back(l);
    return out;
}

bool sameModel(const ActorModel& a, const ActorModel& b)
{
    if (a.regions.size() != b.regions.size())
        return false;
    for (std::size_t r = 0; r < a.regions.size(); ++r)
        if (a.regions[r].B != b.regions[r].B || a.regions[r].M != b.regions[r].M ||
            a.regions[r].entries.size() != b.regions[r].entries.size())
            return false;
    return a.trainingParameters == b.trainingParameters;
}

} // namespace

class TestDbCrash : public QObject {
    Q_OBJECT
private:
    // Opens the project after a kill and checks it holds every change the children reported as committed.
    static void verify(const fs::path& file, const std::vector<std::string>& committed, const ActorModel (&expected)[2],
                       int kills, long long& verified)
    {
        db::Project p = db::Project::open(file);
        QCOMPARE(p.integrityCheck(), std::string("ok"));
        std::set<long long> modelsChecked;
        std::map<long long, long long> lastSetting; // per child (seed): the last counter it reported
        for (const std::string& line : committed) {
            std::istringstream ss(line);
            std::string kind;
            long long id = 0;
            ss >> kind >> id;
            const QByteArray where = QByteArray::fromStdString("after kill " + std::to_string(kills) + ": " + line);
            if (kind == "actor") {
                std::string name;
                ss >> name;
                QVERIFY2(p.actors().get(id).name == name, where);
            } else if (kind == "clip") {
                long long bytes = 0, crc = 0;
                ss >> bytes >> crc;
                const db::Clip c = p.clips().get(id);
                QVERIFY2(c.mediaBytes == bytes && c.mediaCrc32 == static_cast<std::uint32_t>(crc), where);
            } else if (kind == "model") {
                // The stored "current" is one of the two whole models (a later unreported replace may have
                // committed), never a mixture.
                if (modelsChecked.insert(id).second) {
                    const ActorModel m = p.models().load(id);
                    QVERIFY2(sameModel(m, expected[0]) || sameModel(m, expected[1]), where);
                }
            } else if (kind == "setting") {
                ss >> lastSetting[id];
            } else if (kind == "take") {
                QVERIFY2(p.takes().get(id).frames == 60, where);
            } else if (kind == "recording") {
                // Frames and sound were flushed together: at least what was reported, a whole tone chunk per three
                // frames (a later unreported flush may have committed), and every chunk decodes.
                long long frames = 0, samples = 0;
                ss >> frames >> samples;
                const long long stored = p.takes().get(id).frames;
                const AudioClip sound = db::TakeAudioStore(p.connection()).load(id);
                QVERIFY2(stored >= frames && static_cast<long long>(sound.samples.size()) >= samples, where);
                QVERIFY2(static_cast<long long>(sound.samples.size()) == stored / 3 * 1600, where);
                QVERIFY2(sound.sampleRate == 16000 && sound.start == 0, where);
            } else {
                QFAIL(where);
            }
            ++verified;
        }
        // A setting holds its last reported value, or a later one whose report the kill cut off.
        for (const auto& [seed, n] : lastSetting)
            QVERIFY(std::stoll(p.setting("counter-" + std::to_string(seed)).value_or("-1")) >= n);
        // The newest clip's media reads back whole (checksum verified).
        const auto clips = p.clips().listAll();
        if (!clips.empty())
            QCOMPARE(static_cast<long long>(p.clips().media(clips.back().id).size()), clips.back().mediaBytes);
    }

private slots:
    void survivesSigkillAtRandomMoments()
    {
        const std::string child = (QCoreApplication::applicationDirPath() + "/db_crash_child").toStdString();
        QVERIFY2(fs::exists(child), child.c_str());
        const ActorModel expected[2] = {testing::toyActorModel("ann", 12, 1), testing::toyActorModel("ann", 12, 2)};
        std::mt19937_64 rng(20261212);
        int kills = 0;
        long long verified = 0;
        for (int project = 0; project < kProjects; ++project) {
            QTemporaryDir dir;
            const fs::path file = fs::path(dir.path().toStdString()) / "crash.coart";
            const fs::path media = fs::path(dir.path().toStdString()) / "media.bin";
            {
                std::ofstream m(media, std::ios::binary);
                for (int i = 0; i < 32 * 1024; ++i)
                    m.put(static_cast<char>(rng() & 0xff));
                db::Project p = db::Project::create(file);
                p.actors().addSession(p.actors().add("ann"), "s");
            }
            std::vector<std::string> committed; // every reported change so far, over all kills of this project
            for (int k = 0; k < kKillsPerProject; ++k) {
                const fs::path reportFile = fs::path(dir.path().toStdString()) / ("report-" + std::to_string(k));
                const std::string seed = std::to_string(project * 1000 + k);
                std::vector<std::string> args = {child, file.string(), reportFile.string(), media.string(), seed};
                std::vector<char*> argv;
                for (auto& a : args)
                    argv.push_back(a.data());
                argv.push_back(nullptr);
                pid_t pid = 0;
                QCOMPARE(posix_spawn(&pid, child.c_str(), nullptr, nullptr, argv.data(), environ), 0);
                // Wait until the child is in its loop, then let it run for a random while and kill it.
                const auto start = std::chrono::steady_clock::now();
                while (readLines(reportFile).empty()) {
                    int status = 0;
                    if (waitpid(pid, &status, WNOHANG) == pid)
                        QFAIL("db_crash_child exited before its loop (see its message above)");
                    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(60)) {
                        kill(pid, SIGKILL);
                        waitpid(pid, nullptr, 0);
                        QFAIL("db_crash_child did not start");
                    }
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                }
                std::this_thread::sleep_for(std::chrono::microseconds(rng() % 25000));
                kill(pid, SIGKILL);
                int status = 0;
                waitpid(pid, &status, 0);
                QVERIFY2(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL, "the child died of something else");
                ++kills;
                for (const auto& l : readLines(reportFile))
                    if (l != "ready")
                        committed.push_back(l);

                // A damaged file throws: report it as the failure it is, naming the kill.
                try {
                    verify(file, committed, expected, kills, verified);
                } catch (const std::exception& e) {
                    QFAIL(qPrintable("after kill " + QString::number(kills) + ": " + e.what()));
                }
                if (QTest::currentTestFailed())
                    return;
            }
        }
        QCOMPARE(kills, kProjects * kKillsPerProject);
        qInfo("%d kills, %lld committed changes verified", kills, verified);
        QVERIFY(verified > kills); // the kills landed in a busy loop, not before it
    }
};

QTEST_GUILESS_MAIN(TestDbCrash)
#include "test_db_crash.moc"
