// ui + db: the studio killed while it records a take (issue "the studio never loses work", faults). The parent
// runs this same executable as a child that opens the project in the real live preview and records a take from a
// video played in real time, reporting each count of frames its connection sees committed; the parent SIGKILLs it
// mid-take — no destructor, no flush, no checkpoint — then checks what a user reopening the file finds: a file that
// opens clean and passes integrity_check, the take with at least every frame reported committed, each frame the
// very analysis `coart analyze` writes for that frame of the video, and the studio opening it without a complaint.
#include "db/Project.h"
#include "db/TakeStore.h"
#include "tests/support/CoartProcess.h"
#include "tests/support/CsvTable.h"
#include "tests/support/ScriptedPrompts.h"
#include "ui/LivePreview.h"
#include "ui/MainWindow.h"
#include "ui/ProjectDocument.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <cstdio>

#include <signal.h>

namespace {

using namespace coart;

constexpr int kSeconds = 20;     // the performance: 600 frames at 30 fps, played in real time
constexpr int kKillAfter = 45;   // frames reported committed before the kill (more than one flush of the recorder)
constexpr char kChildEnv[] = "COART_CRASH_CHILD_PROJECT";

} // namespace

class TestStudioCrash : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }
    bool child() const { return qEnvironmentVariableIsSet(kChildEnv); }

private slots:
    void initTestCase()
    {
        if (child())
            return;
        QVERIFY(dir_.isValid());
        const QByteArray error = test::makeSmallTrainedActor(dir_.path(), kSeconds);
        QVERIFY2(error.isEmpty(), error.constData());
        QCOMPARE(test::runCoart({"character", "import", path("p.coart"),
                                 qEnvironmentVariable("COART_SOURCE_DIR") + "/characters/pip"}).code, 0);
        const test::CliRun analyze = test::runCoart({"analyze", path("p.coart"), path("perf/performance.mkv"),
                                                     "--actor", "ann", "--out", path("curves.csv")});
        QVERIFY2(analyze.code == 0, analyze.err.constData());
    }

    void aTakeKilledMidRecordingKeepsEveryCommittedFrame()
    {
        if (child()) { // the studio being killed: records until the parent ends it
            const QString project = qEnvironmentVariable(kChildEnv);
            ui::ProjectDocument document(std::make_unique<db::Project>(db::Project::open(project.toStdString())),
                                         false);
            ui::LivePreview preview(document);
            preview.show();
            QVERIFY(preview.setModel("ann/default"));
            preview.setSource(QFileInfo(project).dir().filePath("perf/performance.mkv"));
            preview.setRealTime(true);
            QVERIFY(preview.start());
            QVERIFY(preview.startRecording("killed"));
            long long reported = 0;
            QTimer poll;
            QObject::connect(&poll, &QTimer::timeout, [&] {
                const auto info = document.project().takes().find("killed");
                if (info && info->frames != reported) {
                    reported = info->frames;
                    std::printf("committed %lld\n", reported);
                    std::fflush(stdout);
                }
            });
            poll.start(20);
            QSignalSpy stopped(&preview, &ui::LivePreview::stopped);
            QVERIFY(stopped.wait(kSeconds * 3000));
            std::printf("ended\n"); // the parent did not kill it in time: it fails on this
            return;
        }

        QProcess studio;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(kChildEnv, path("p.coart"));
        studio.setProcessEnvironment(env);
        studio.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        studio.start(QCoreApplication::applicationFilePath(), {"aTakeKilledMidRecordingKeepsEveryCommittedFrame"});
        QVERIFY(studio.waitForStarted());
        long long committed = 0;
        int reports = 0;
        QByteArray seen;
        while (committed < kKillAfter && studio.state() == QProcess::Running) {
            studio.waitForReadyRead(1000);
            while (studio.canReadLine()) {
                const QByteArray line = studio.readLine().trimmed();
                seen += line + '\n';
                if (line.startsWith("committed ")) {
                    committed = line.mid(10).toLongLong();
                    ++reports;
                }
            }
        }
        QVERIFY2(studio.state() == QProcess::Running, seen.constData());
        ::kill(static_cast<pid_t>(studio.processId()), SIGKILL);
        QVERIFY(studio.waitForFinished(10000));
        QCOMPARE(studio.exitStatus(), QProcess::CrashExit);
        QVERIFY2(reports >= 2, seen.constData()); // the kill came after several commits, not at the first
        // A kill can land after a commit the child had no time to report: what was reported is the floor.
        db::Project reopened = db::Project::open(path("p.coart").toStdString());
        QCOMPARE(QString::fromStdString(reopened.integrityCheck()), QString("ok"));
        const auto info = reopened.takes().find("killed");
        QVERIFY(info);
        qInfo("killed after %lld frames reported committed (%d reports); the reopened take has %lld", committed,
              reports, info->frames);
        QVERIFY2(info->frames >= committed, qPrintable(QString::number(info->frames)));
        QVERIFY2(info->frames < kSeconds * 30, qPrintable(QString::number(info->frames))); // it was mid-take
        const db::Take take = reopened.takes().load(info->id);
        const test::CsvTable csv = test::readCsvTable(path("curves.csv"));
        const std::vector<std::string> muscles = [&] {
            std::vector<std::string> names;
            for (const auto& m : reopened.faceTemplate().muscles)
                names.push_back(m.name);
            return names;
        }();
        for (std::size_t f = 0; f < take.frames.size(); ++f) {
            QCOMPARE(take.frames[f].levels.size(), muscles.size());
            for (std::size_t m = 0; m < muscles.size(); ++m)
                QVERIFY2(std::abs(take.frames[f].levels[m] -
                                  csv.value(int(f), QString::fromStdString(muscles[m]))) <= 0.5e-5,
                         qPrintable(QString("frame %1, %2").arg(f).arg(QString::fromStdString(muscles[m]))));
            if (f > 0)
                QVERIFY(take.frames[f].time > take.frames[f - 1].time);
        }

        // The studio opens the file as if nothing had happened, the take among the others.
        ui::MainWindow w;
        test::ScriptedPrompts prompts;
        prompts.install(w);
        QVERIFY2(w.openProject(path("p.coart")), qPrintable(prompts.errors.join("\n")));
        QVERIFY(prompts.errors.isEmpty());
        QVERIFY(w.project()->takes().find("killed"));
        w.closeProject();
        // And the take renders from the command line.
        const test::CliRun render = test::runCoart({"take", "render", path("p.coart"), "killed", "--character", "pip",
                                                    "--out", path("killed.mp4")});
        QVERIFY2(render.code == 0, render.err.constData());
    }
};

QTEST_MAIN(TestStudioCrash)
#include "test_studio_crash.moc"
