// The studio's live preview (issue 14) on real widgets, offscreen: a small synthetic actor trained through the CLI
// previews a synthetic performance. What the preview shows equals what the exports say — the meters of every
// frame shown, the plot's data and a recorded take's curves are `coart analyze`'s CSV, frame for frame; the
// character view changes when the true levels change; a truncated video keeps the take recorded before the
// damage; a live GStreamer stream counts its drops; no camera is a clear message and the preview still works.
// The Voice option (issue 25): a WAV played in real time beside a live test stream shows the cue's mouth drawing
// while the voice speaks and the face's mouth in silence; the video's own sound gives each frame the cue of its
// time; no microphone is a clear message at once.
#include "core/analyze/Curves.h"
#include "core/audio/AudioDecoder.h"
#include "core/lipsync/LipSync.h"
#include "core/render/FeatherMask.h"
#include "core/render/StateMapping.h"
#include "tests/support/EspeakSpeech.h"
#include "core/io/LiveSource.h"
#include "db/ActorModels.h"
#include "db/TakeAudio.h"
#include "db/Project.h"
#include "db/Sqlite.h"
#include "tests/support/CoartProcess.h"
#include "tests/support/CsvTable.h"
#include "core/render/Compositor.h"
#include "db/CharacterTransfer.h"
#include "tests/support/ScriptedPrompts.h"
#include "core/render/CharacterEditing.h"
#include "ui/CharacterEditor.h"
#include "ui/ClipFramePicker.h"
#include "ui/DiscretisationEditor.h"
#include "ui/ImageConvert.h"
#include "ui/RegionEditor.h"
#include "ui/RegionView.h"
#include "ui/LivePlot.h"
#include "ui/MouthShapesPane.h"
#include "ui/LivePreview.h"
#include "ui/MainWindow.h"
#include "ui/ProjectDocument.h"
#include "ui/TakePlayer.h"
#include "ui/commands/EntityCommands.h"

#include <opencv2/videoio/registry.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QScopeGuard>
#include <QSlider>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <filesystem>
#include <future>
#include <map>
#include <set>
#include <thread>

namespace {

using namespace coart;
using Run = coart::test::CliRun;

Run runCli(const QStringList& args) { return coart::test::runCoart(args); }

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestLivePreview : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }
    QString performance() const { return path("perf/performance.mkv"); }
    /// The label of ann's clip of `gesture` among the clip frame picker's clips (empty when it has none).
    static QString annsClip(const ui::ClipFramePicker& picker, const QString& gesture)
    {
        for (const QString& label : picker.clipLabels())
            if (label.startsWith("ann / ") && label.endsWith("(" + gesture + ")"))
                return label;
        return {};
    }
    static constexpr int kFrames = 60; // two seconds at 30 fps

    /// The preview set to analyse the performance with ann's model.
    bool onPerformance(ui::LivePreview& preview) const
    {
        preview.setSource(performance());
        return preview.setModel("ann/default");
    }

    std::unique_ptr<ui::ProjectDocument> openDocument() const
    {
        return std::make_unique<ui::ProjectDocument>(
            std::make_unique<db::Project>(db::Project::open(path("p.coart").toStdString())), false);
    }

    // Runs the preview on its source to the end; the frames shown and their meters and first character picture.
    struct Shown {
        int frame;
        std::vector<double> levels;
        QImage character;
    };
    static std::vector<Shown> runToEnd(ui::LivePreview& preview, QString* error = nullptr)
    {
        std::vector<Shown> shown;
        const QMetaObject::Connection c =
            QObject::connect(&preview, &ui::LivePreview::frameShown, &preview, [&](int frame) {
                shown.push_back({frame, preview.meterLevels(), preview.characterImage(0)});
            });
        QSignalSpy stopped(&preview, &ui::LivePreview::stopped);
        if (preview.start())
            stopped.wait(120000);
        QObject::disconnect(c); // `shown` ends here; the preview may run again
        if (error && !stopped.isEmpty())
            *error = stopped.first().first().toString();
        return shown;
    }

    /// Records a take `name` until the source ends; its id, or 0 when no take (or more than one) was recorded.
    static long long recordToEnd(ui::LivePreview& preview, const QString& name)
    {
        QSignalSpy recorded(&preview, &ui::LivePreview::takeRecorded);
        QSignalSpy stopped(&preview, &ui::LivePreview::stopped);
        if (!preview.startRecording(name) || !stopped.wait(120000) || recorded.size() != 1)
            return 0;
        return recorded.first().first().toLongLong();
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        const QByteArray error = coart::test::makeSmallTrainedActor(dir_.path(), 2);
        QVERIFY2(error.isEmpty(), error.constData());
        QCOMPARE(runCli({"character", "import", path("p.coart"),
                         qEnvironmentVariable("COART_SOURCE_DIR") + "/characters/pip"}).code, 0);
        const Run analyze = runCli({"analyze", path("p.coart"), performance(), "--actor", "ann", "--out",
                                    path("curves.csv")});
        QVERIFY2(analyze.code == 0, analyze.err.constData());
    }

    void metersMatchAnalyzeAndTheCharacterFollows()
    {
        auto document = openDocument();
        ui::LivePreview preview(*document);
        preview.show();
        QVERIFY(preview.modelLabels().contains("ann/default"));
        QVERIFY(preview.setModel("ann/default"));
        preview.setCharacters({"pip"});
        preview.setSource(performance());
        const std::vector<Shown> shown = runToEnd(preview);
        const test::CsvTable csv = test::readCsvTable(path("curves.csv"));
        const test::CsvTable truth = test::readCsvTable(path("perf/truth.csv"));
        QCOMPARE(csv.rows.size(), kFrames);
        // Every analysed frame is the CSV's row (its five decimals).
        const auto& analysed = preview.analysedFrames();
        QCOMPARE(analysed.size(), std::size_t(kFrames));
        const FaceTemplate& t = document->faceTemplate();
        for (int f = 0; f < kFrames; ++f)
            for (std::size_t m = 0; m < t.muscles.size(); ++m)
                QVERIFY(std::abs(analysed[std::size_t(f)].analysis.levels[m] -
                                 csv.value(f, QString::fromStdString(t.muscles[m].name))) <= 0.5e-5);
        // The meters of every frame shown are that frame's analysis; the plot holds every frame.
        QVERIFY(!shown.empty());
        for (const Shown& s : shown)
            QCOMPARE(s.levels, analysed[std::size_t(s.frame)].analysis.levels);
        QCOMPARE(preview.plot()->points(9).size(), qsizetype(kFrames));
        QCOMPARE(preview.plot()->points(9).back().y(), analysed.back().analysis.levels[9]);
        // The character follows the true levels: frames where the truth is at rest look alike and differ from
        // frames where a muscle is strongly actuated.
        QImage rest;
        int restFrames = 0, activeDiffering = 0, active = 0;
        for (const Shown& s : shown) {
            double peak = 0;
            for (const MuscleGroup& m : t.muscles)
                peak = std::max(peak, truth.value(s.frame, QString::fromStdString(m.name)));
            if (peak == 0 && rest.isNull())
                rest = s.character;
            restFrames += peak == 0;
            if (peak > 0.6 && !rest.isNull()) {
                ++active;
                activeDiffering += s.character != rest;
            }
        }
        qInfo("%zu of %d frames shown; %d at rest, %d strongly actuated of which %d changed the character",
              shown.size(), kFrames, restFrames, active, activeDiffering);
        QVERIFY(restFrames > 0 && active > 0);
        QVERIFY(activeDiffering >= active * 8 / 10);
        QVERIFY2(preview.readout().contains("fps") && preview.readout().contains("dropped 0"), qPrintable(preview.readout()));
    }

    void everyPlotLineLooksItsOwnAndTheMetersAreItsKey()
    {
        // Qt's chart theme repeats five colours: with 19 muscles, a line could not be told from four others.
        auto document = openDocument();
        ui::LivePreview preview(*document);
        const FaceTemplate& t = document->faceTemplate();
        QVERIFY(t.muscles.size() >= 16);
        const auto name = [&](std::size_t m) { return QString::fromStdString(t.muscles[m].name); };
        for (std::size_t a = 0; a < t.muscles.size(); ++a) {
            const QPen pa = preview.plot()->pen(int(a));
            for (std::size_t b = a + 1; b < t.muscles.size(); ++b) {
                const QPen pb = preview.plot()->pen(int(b));
                QVERIFY2(pa.color() != pb.color() || pa.style() != pb.style(),
                         qPrintable(name(a) + " and " + name(b) + " have the same line"));
                // The two sides of a muscle share its colour's hue; the right one is dashed.
                if (name(a).endsWith("-left") && name(b) == name(a).chopped(5) + "-right") {
                    QCOMPARE(pa.color().hue(), pb.color().hue());
                    QCOMPARE(pa.style(), Qt::SolidLine);
                    QCOMPARE(pb.style(), Qt::DashLine);
                }
            }
        }
        // Each meter's check box is the key of its line: unticking hides the line, and hiding the line from the plot
        // unticks it.
        const int smile = t.muscleIndex("zygomaticus-major-left");
        QVERIFY(smile >= 0);
        auto* box = preview.findChild<QCheckBox*>("plotLine:zygomaticus-major-left");
        QVERIFY(box && box->isChecked());
        QVERIFY(!box->icon().isNull());
        QVERIFY(preview.plot()->isMuscleVisible(smile));
        box->click();
        QVERIFY(!preview.plot()->isMuscleVisible(smile));
        box->click();
        QVERIFY(preview.plot()->isMuscleVisible(smile));
        preview.plot()->setMuscleVisible(smile, false);
        QVERIFY(!box->isChecked());
    }

    void recordedTakeIsTheAnalysisAfterReopening()
    {
        {
            auto document = openDocument();
            ui::LivePreview preview(*document);
            QVERIFY(onPerformance(preview));
            QSignalSpy recorded(&preview, &ui::LivePreview::takeRecorded);
            QSignalSpy stopped(&preview, &ui::LivePreview::stopped);
            QVERIFY(preview.start());
            QVERIFY(preview.startRecording("live")); // before the first frame reaches the window
            QVERIFY(stopped.wait(120000));
            QCOMPARE(recorded.size(), 1); // the end of the source ends the recording
            QCOMPARE(document->undoStack()->count(), 1);
            QVERIFY(document->undoStack()->text(0).contains("live"));
            // Undoable: undo removes the take, redo brings it back with the same id.
            const long long id = recorded.first().first().toLongLong();
            document->undoStack()->undo();
            QVERIFY(!document->project().takes().find("live"));
            document->undoStack()->redo();
            QCOMPARE(document->project().takes().find("live")->id, id);
        }
        const db::Project p = db::Project::open(path("p.coart").toStdString(), db::Project::Access::ReadOnly);
        const auto info = p.takes().find("live");
        QVERIFY(info);
        const ActorModel model = db::loadActorModel(p, "ann");
        const std::string csv =
            curvesToCsv(model.faceTemplate, entryNames(model), db::takeCurves(p.takes().load(info->id)));
        QCOMPARE(QByteArray::fromStdString(csv), readAll(path("curves.csv")));
    }

    void listsFollowTheProject()
    {
        // A model stored while the preview is open (the wizard's Report ▸ Open live preview) is listed and chosen.
        auto document = openDocument();
        ui::LivePreview preview(*document);
        QVERIFY(!preview.modelLabels().contains("bob/default"));
        // (Stored by another connection, as the wizard's steps are not reachable from here; the document notices.)
        db::Project other = db::Project::open(path("p.coart").toStdString());
        const ActorModel ann = db::loadActorModel(other, "ann");
        const long long bob = other.actors().add("bob");
        other.models().save(bob, "default", ann);
        QCOMPARE(document->checkFile(), ui::ProjectDocument::FileCheck::ChangedElsewhere);
        QVERIFY(preview.setModel("bob/default"));
        auto* box = preview.findChild<QComboBox*>("modelBox");
        QVERIFY(box);
        QCOMPARE(box->currentText(), QString("bob/default"));
        QVERIFY(box->findText("ann/default") >= 0);
        other.actors().remove(bob);
        QCOMPARE(document->checkFile(), ui::ProjectDocument::FileCheck::ChangedElsewhere);

        // The chosen character renamed in the studio stays chosen under its new name; removed, the box is empty.
        auto* character = preview.findChild<QComboBox*>("characterBox0");
        QVERIFY(character);
        QCOMPARE(character->currentText(), QString("pip"));
        const long long pip = document->project().characters().find("pip")->id;
        QVERIFY(document->push(new ui::RenameEntityCommand(*document, db::EntityKind::Character, pip, "pip-2")));
        QCOMPARE(character->currentText(), QString("pip-2"));
        QCOMPARE(character->findText("pip"), -1);
        document->undoStack()->undo();
        QCOMPARE(character->currentText(), QString("pip"));
        QVERIFY(document->push(new ui::RemoveEntityCommand(*document, db::EntityKind::Character, pip)));
        QCOMPARE(character->currentIndex(), 0);
        QCOMPARE(character->findText("pip"), -1);
        document->undoStack()->undo();
        QVERIFY(character->findText("pip") > 0);
    }

    void recordedTakePlaysRendersAndExports()
    {
        // The take of recordedTakeIsTheAnalysisAfterReopening, selected in the studio's project tree.
        ui::MainWindow w;
        test::ScriptedPrompts prompts;
        prompts.install(w);
        QVERIFY(w.openProject(path("p.coart")));
        const auto info = w.project()->takes().find("live");
        QVERIFY(info);
        w.playTake(info->id);
        ui::TakePlayer* player = w.takePlayer();
        QVERIFY(player && player->isVisibleTo(&w));
        QCOMPARE(player->take(), info->id);
        QCOMPARE(player->frameCount(), kFrames);
        // It opens with the project's character chosen and shown (issue 27: it said "(no character)").
        auto* character = player->findChild<QComboBox*>("takeCharacter");
        QVERIFY(character);
        QCOMPARE(character->currentText(), QString("pip"));
        QVERIFY(!player->characterImage().isNull());
        // "(no character)" chosen on purpose survives the list's reload (a change anywhere in the project).
        character->setCurrentIndex(0);
        w.document()->contentsChanged();
        QCOMPARE(character->currentText(), QString("(no character)"));
        QVERIFY(player->setCharacter("pip"));
        // Each frame shown is the compositor's picture of the take's stored levels, as `coart take render` draws it.
        const db::Take take = w.project()->takes().load(info->id);
        const Character pip = db::loadProjectCharacter(*w.project(), "pip");
        const Compositor compositor(pip);
        int differing = 0;
        for (int f = 0; f < kFrames; f += 7) {
            player->seek(f);
            QCOMPARE(player->currentFrame(), f);
            const QImage expected =
                ui::toQImage(compositor.compose(characterMix(pip, take.frames[std::size_t(f)].levels, BlendMode::Hard)));
            QCOMPARE(player->characterImage(), expected);
            differing += player->characterImage() != ui::toQImage(compositor.compose(characterMix(pip, take.frames[0].levels, BlendMode::Hard)));
        }
        QVERIFY(differing > 0); // the performance moves the character
        QCOMPARE(player->plot()->points(9).size(), qsizetype(kFrames));
        // The plot and its legend list the muscles the take moves, and only those (19 entries did not fit).
        int listed = 0, quiet = 0;
        for (int m = 0; m < static_cast<int>(take.frames.front().levels.size()); ++m) {
            double peak = 0;
            for (const auto& f : take.frames)
                peak = std::max(peak, f.levels[std::size_t(m)]);
            const bool acts = peak >= ui::LivePlot::kActsInTake;
            QCOMPARE(player->plot()->isMuscleListed(m), acts);
            QCOMPARE(player->plot()->isMuscleVisible(m), acts);
            (acts ? listed : quiet) += 1;
        }
        QVERIFY2(listed > 0 && quiet > 0, qPrintable(QString("%1 listed, %2 quiet").arg(listed).arg(quiet)));
        // The slider scrubs; Play moves on by itself and stops at the end.
        auto* slider = player->findChild<QSlider*>();
        QVERIFY(slider);
        slider->setValue(50);
        QCOMPARE(player->currentFrame(), 50);
        player->play(true);
        QTRY_COMPARE_WITH_TIMEOUT(player->currentFrame(), kFrames - 1, 10000);
        QTRY_VERIFY(!player->isPlaying());
        // Render: PNG frames through the button, one per take frame.
        auto* render = player->findChild<QPushButton*>("renderTake");
        prompts.answers = {path("take-frames")};
        render->click();
        QVERIFY2(prompts.errors.isEmpty(), qPrintable(prompts.errors.join("; ")));
        QCOMPARE(QDir(path("take-frames")).entryList({"*.png"}).size(), kFrames);
        // … and says so, naming the folder (the studio's message offers to open it).
        QCOMPARE(prompts.written.size(), 1);
        QVERIFY2(prompts.written.first().contains(path("take-frames")), qPrintable(prompts.written.first()));
        // A bad output name: a message naming it, nothing written.
        prompts.answers = {path("take.txt")};
        render->click();
        QCOMPARE(prompts.errors.size(), 1);
        QVERIFY2(prompts.errors.first().contains("take.txt"), qPrintable(prompts.errors.first()));
        QVERIFY(!QFile::exists(path("take.txt")));
        QCOMPARE(prompts.written.size(), 1); // nothing written, nothing announced
        // Export: the coart columns are `coart analyze --out`'s file, byte for byte; OpenFace names its AUs.
        auto* exportButton = player->findChild<QPushButton*>("exportCurves");
        prompts.answers = {"coart (one column per muscle)", path("take.csv")};
        exportButton->click();
        QCOMPARE(readAll(path("take.csv")), readAll(path("curves.csv")));
        QCOMPARE(prompts.written.size(), 2);
        QVERIFY2(prompts.written.last().contains(path("take.csv")), qPrintable(prompts.written.last()));
        prompts.answers = {"OpenFace 2.x (AUxx_r, AUxx_c)", path("take-openface.csv")};
        exportButton->click();
        const QByteArray openFace = readAll(path("take-openface.csv"));
        QVERIFY(openFace.contains("AU12_r") && openFace.count('\n') == kFrames + 1);
        QVERIFY(prompts.unexpected.isEmpty());
    }

    // Issue 27: Browse… fills the source through the studio's prompts; Record before Start starts the preview; a
    // video is recorded whole, every frame at its own time, whether Record comes before the first frame or after
    // frames went by in real time; "● recording" goes when the recording does.
    void recordingAFileKeepsEveryFrameAndBrowseChoosesIt()
    {
        auto document = openDocument();
        ui::StudioPrompts prompts;
        QStringList asked;
        prompts.openFile = [&](const QString& title, const QString&) {
            asked << title;
            return performance();
        };
        ui::LivePreview preview(*document, nullptr, &prompts);
        preview.show();
        QVERIFY(preview.setModel("ann/default"));
        auto* browse = preview.findChild<QPushButton*>("browseSource");
        QVERIFY(browse && browse->isVisible());
        browse->click();
        QCOMPARE(asked.size(), 1);
        QCOMPARE(preview.findChild<QLineEdit*>("sourceEdit")->text(), performance());
        auto* record = preview.findChild<QPushButton*>("recordButton");
        auto* name = preview.findChild<QLineEdit*>("takeName");
        auto* readout = preview.findChild<QLabel*>("readout");
        QVERIFY(record && name && readout);
        const ActorModel model = db::loadActorModel(document->project(), "ann");
        const auto takeCsv = [&](const QString& take) {
            const auto info = document->project().takes().find(take.toStdString());
            return info ? QByteArray::fromStdString(curvesToCsv(model.faceTemplate, entryNames(model),
                                                                 db::takeCurves(document->project().takes().load(info->id))))
                        : QByteArray();
        };
        QSignalSpy recorded(&preview, &ui::LivePreview::takeRecorded);
        QSignalSpy stopped(&preview, &ui::LivePreview::stopped);
        // Record, the preview not started: it starts and records.
        QVERIFY(!preview.isRunning());
        name->setText("first");
        record->click();
        QVERIFY(preview.isRunning() && preview.isRecording());
        QVERIFY(stopped.wait(120000));
        QCOMPARE(recorded.size(), 1);
        QVERIFY2(!readout->text().contains("recording"), qPrintable(readout->text()));
        // Every frame, at the file's times (the CSV's time column), with `coart analyze`'s levels.
        QCOMPARE(takeCsv("first"), readAll(path("curves.csv")));
        // In real time, Record after the first frames went by: the file starts again and is recorded whole.
        preview.setRealTime(true);
        QVERIFY(preview.start());
        QTRY_VERIFY_WITH_TIMEOUT(preview.shownFrame() >= 10, 60000);
        name->setText("second");
        record->click();
        QVERIFY(preview.isRecording());
        QVERIFY(readout->text().contains("● recording"));
        stopped.clear();
        QVERIFY(stopped.wait(120000));
        QCOMPARE(recorded.size(), 2);
        QCOMPARE(takeCsv("second"), readAll(path("curves.csv")));
        QVERIFY2(!readout->text().contains("recording"), qPrintable(readout->text()));
        // Stopped by hand, the mark goes too.
        preview.setRealTime(false);
        QVERIFY(preview.start());
        name->setText("third");
        record->click();
        QVERIFY(preview.isRecording());
        record->click();
        QVERIFY(!preview.isRecording());
        QVERIFY2(!readout->text().contains("recording"), qPrintable(readout->text()));
        preview.stop();
        QCOMPARE(recorded.size(), 3);
        for (int i = 0; i < 3; ++i)
            document->undoStack()->undo(); // leave the project as the other cases expect it
        QVERIFY(document->project().takes().list().size() == 1); // recordedTakeIsTheAnalysisAfterReopening's
    }

    // Issue 24: the recorder never waits for the connection on the GUI thread. Another thread holds it (the
    // studio's worker in a long import) for the whole performance: the preview plays to the end, the frames wait
    // in the take's queue, nothing fails; once the connection is free every frame is written and the take is a step.
    void aBusyConnectionNeitherBlocksNorLosesTheTake()
    {
        auto document = openDocument();
        ui::LivePreview preview(*document);
        QVERIFY(onPerformance(preview));
        QSignalSpy recorded(&preview, &ui::LivePreview::takeRecorded);
        QSignalSpy stopped(&preview, &ui::LivePreview::stopped);
        QSignalSpy failed(&preview, &ui::LivePreview::failed);
        QVERIFY(preview.startRecording("busy"));
        std::promise<void> held, release;
        std::thread worker([&] {
            const db::Connection::Lock lock = document->project().connection().lock();
            held.set_value();
            release.get_future().wait();
        });
        held.get_future().wait();
        QVERIFY(stopped.wait(120000));
        const bool blocked = !failed.isEmpty();
        const std::size_t waiting = preview.unwrittenTakeFrames();
        const int recordedWhileHeld = int(recorded.size());
        const QString readout = preview.findChild<QLabel*>("readout")->text();
        release.set_value();
        worker.join();
        QVERIFY2(!blocked, qPrintable(failed.isEmpty() ? QString() : failed.first().at(1).toString()));
        QCOMPARE(static_cast<int>(preview.analysedFrames().size()), kFrames);
        QVERIFY(waiting > 0);
        QCOMPARE(recordedWhileHeld, 0);
        QVERIFY2(readout.contains("writing the take"), qPrintable(readout));
        QVERIFY(recorded.wait(30000));
        QCOMPARE(preview.unwrittenTakeFrames(), std::size_t(0));
        const auto info = document->project().takes().find("busy");
        QVERIFY(info);
        QCOMPARE(info->frames, static_cast<long long>(kFrames));
        QCOMPARE(document->undoStack()->count(), 1);
        document->undoStack()->undo();
        QVERIFY(!document->project().takes().find("busy"));
    }

    // Render… and Export Curves… say what they wrote; the studio's message offers to open it or its folder in the
    // desktop's program for it — the real xdg-open, configured as a desktop is, with a desktop entry whose program
    // writes down what it was given — and says so, naming the folder, when no program can open it (xdg-open ends
    // with "no method available", and the button used to do nothing at all).
    void theWrittenMessageOpensTheFileOrItsFolder()
    {
        if (QStandardPaths::findExecutable("xdg-open").isEmpty())
            QSKIP("xdg-open (xdg-utils) is not installed");
        const QString xdg = path("xdg"), opened = path("xdg/opened.txt");
        QVERIFY(QDir().mkpath(xdg + "/data/applications") && QDir().mkpath(xdg + "/config"));
        const auto write = [](const QString& file, const QString& text) {
            QFile f(file);
            return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(text.toUtf8()) == text.toUtf8().size();
        };
        QVERIFY(write(xdg + "/opener.sh", "#!/bin/sh\necho \"$1\" >> " + opened + "\n"));
        QVERIFY(QFile::setPermissions(xdg + "/opener.sh", QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner));
        QVERIFY(write(xdg + "/data/applications/coart-test-opener.desktop",
                      "[Desktop Entry]\nType=Application\nName=Opener\nExec=" + xdg +
                          "/opener.sh %f\nMimeType=inode/directory;\n"));
        QVERIFY(write(xdg + "/config/mimeapps.list", "[Default Applications]\ninode/directory=coart-test-opener.desktop\n"));
        // xdg-open's generic mode (no desktop environment named) looks the entry up through mimeapps.list when there
        // is a display; BROWSER names no program, so that no browser this machine may have opens the folder.
        const QList<QByteArray> names{"XDG_DATA_HOME", "XDG_CONFIG_HOME", "XDG_DATA_DIRS", "XDG_CONFIG_DIRS",
                                      "XDG_CURRENT_DESKTOP", "DISPLAY", "BROWSER"};
        QList<QPair<QByteArray, QByteArray>> saved;
        for (const QByteArray& n : names)
            saved << qMakePair(n, qgetenv(n.constData()));
        const auto restore = qScopeGuard([&] {
            for (const auto& [n, v] : saved)
                v.isNull() ? qunsetenv(n.constData()) : qputenv(n.constData(), v);
        });
        qputenv("XDG_DATA_HOME", (xdg + "/data").toLocal8Bit());
        qputenv("XDG_CONFIG_HOME", (xdg + "/config").toLocal8Bit());
        qputenv("XDG_DATA_DIRS", (xdg + "/none").toLocal8Bit());
        qputenv("XDG_CONFIG_DIRS", (xdg + "/none").toLocal8Bit());
        qunsetenv("XDG_CURRENT_DESKTOP");
        qputenv("DISPLAY", ":97");
        qputenv("BROWSER", "coart-test-no-browser");
        const auto openedPaths = [&] { return QString::fromUtf8(readAll(opened)).trimmed().split('\n'); };

        QWidget parent;
        parent.show();
        const ui::StudioPrompts prompts = ui::StudioPrompts::dialogs(&parent);
        const QString video = path("written.mp4");
        QFile f(video);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.close();
        prompts.showWritten("Take rendered", "Rendered take \"t\" to " + video, video);
        // It does not block: this line runs while it is shown.
        auto* box = parent.findChild<QMessageBox*>("writtenMessage");
        QVERIFY(box && box->isVisible());
        QVERIFY(box->text().contains(video));
        box->findChild<QPushButton*>("showWrittenFolder")->click();
        QTRY_COMPARE_WITH_TIMEOUT(openedPaths(), QStringList{dir_.path()}, 20000);
        QDir().mkpath(path("take-frames"));
        // The one message shown (the one before closed itself when its button was clicked).
        const auto showFrames = [&]() -> QMessageBox* {
            prompts.showWritten("Take rendered", "frames", path("take-frames"));
            (void)QTest::qWaitFor([&] { return parent.findChildren<QMessageBox*>("writtenMessage").size() == 1; });
            const auto shown = parent.findChildren<QMessageBox*>("writtenMessage");
            return shown.size() == 1 ? shown.first() : nullptr;
        };
        box = showFrames();
        QVERIFY(box);
        QVERIFY(!box->findChild<QPushButton*>("showWrittenFolder")); // a folder opens as itself
        box->findChild<QPushButton*>("openWritten")->click();
        QTRY_COMPARE_WITH_TIMEOUT(openedPaths(), QStringList({dir_.path(), path("take-frames")}), 20000);

        // No program for folders any more (xdg-mime also finds an entry by its MimeType line): the click says so,
        // naming the folder and why.
        QVERIFY(QFile::remove(xdg + "/config/mimeapps.list"));
        QVERIFY(QFile::remove(xdg + "/data/applications/coart-test-opener.desktop"));
        box = showFrames();
        QVERIFY(box);
        box->findChild<QPushButton*>("openWritten")->click();
        const auto error = [&]() -> QString {
            for (QMessageBox* m : parent.findChildren<QMessageBox*>())
                if (m->icon() == QMessageBox::Warning)
                    return m->text();
            return {};
        };
        QTRY_VERIFY_WITH_TIMEOUT(!error().isEmpty(), 20000);
        QVERIFY2(error().startsWith(path("take-frames") + ": no program opened it (") &&
                     error().contains("no method available"),
                 qPrintable(error()));
        QCOMPARE(openedPaths().size(), 2);
    }

    void pausedVideoStepsAndScrubs()
    {
        auto document = openDocument();
        ui::LivePreview preview(*document);
        QVERIFY(preview.setModel("ann/default"));
        preview.setSource(performance());
        preview.setPaused(true); // held before the first frame
        QSignalSpy shown(&preview, &ui::LivePreview::frameShown);
        QSignalSpy stopped(&preview, &ui::LivePreview::stopped);
        QVERIFY(preview.start());
        QCOMPARE(preview.sourceFrames(), kFrames);
        QTest::qWait(300);
        QCOMPARE(preview.analysedFrames().size(), std::size_t(0));
        // Step: one frame at a time, in order.
        preview.step();
        QTRY_COMPARE(preview.shownFrame(), 0);
        preview.step();
        QTRY_COMPARE(preview.shownFrame(), 1);
        QTest::qWait(200);
        QCOMPARE(preview.analysedFrames().size(), std::size_t(2));
        // Scrub: the slider jumps there, the frame is analysed and shown, and the pipeline holds again.
        auto* slider = preview.findChild<QSlider*>("scrubSlider");
        QVERIFY(slider && slider->isEnabled());
        QCOMPARE(slider->maximum(), kFrames - 1);
        slider->setValue(40);
        QTRY_COMPARE(preview.shownFrame(), 40);
        QTest::qWait(200);
        QCOMPARE(preview.analysedFrames().size(), std::size_t(3));
        QCOMPARE(preview.analysedFrames().back().frame, 40);
        // Play on from there to the end: frames 41..59.
        preview.setPaused(false);
        QVERIFY(stopped.wait(120000));
        QCOMPARE(preview.analysedFrames().size(), std::size_t(3 + kFrames - 41));
        QCOMPARE(preview.analysedFrames().back().frame, kFrames - 1);
        // While recording, scrubbing is refused with a message (a take's time only runs forward).
        QVERIFY(preview.start());
        QVERIFY(preview.startRecording("scrubbed"));
        QSignalSpy failed(&preview, &ui::LivePreview::failed);
        preview.seek(10);
        QCOMPARE(failed.size(), 1);
        QVERIFY(preview.status().contains("stop recording"));
        preview.stop();
        QVERIFY(document->project().takes().find("scrubbed"));
        document->undoStack()->undo(); // leave the project as the other cases expect it
    }

    void clipFramePickerSetsOneState()
    {
        // The artist's hand-picked video sample: pip's first smile state from a frame of ann's smile clip.
        ui::MainWindow w;
        test::ScriptedPrompts prompts;
        prompts.install(w);
        QVERIFY(w.openProject(path("p.coart")));
        const long long pip = w.project()->characters().find("pip")->id;
        w.editCharacter(pip);
        w.characterEditor()->regionEditor()->view()->selectRegion("mouth-left");
        const int smileLeft = w.document()->faceTemplate().muscleIndex("zygomaticus-major-left");
        ui::ClipFramePicker* picker = w.characterEditor()->discretisationEditor()->pickFromClip(smileLeft, 1);
        QVERIFY(picker && picker->isVisible());
        const QString smile = annsClip(*picker, "smile");
        QVERIFY2(!smile.isEmpty(), qPrintable(picker->clipLabels().join(", ")));
        QVERIFY(picker->chooseClip(smile));
        QVERIFY(picker->frameCount() > 10);
        // It opens on Suggest's frame for state 1 of pip's states: the level nearest 1/n among the analysed frames.
        const Character before = db::loadProjectCharacter(*w.project(), "pip");
        const int states = regionNamed(before, "mouth-left").statesOf(smileLeft);
        const int suggested = picker->currentFrame();
        QVERIFY(suggested >= 0);
        // Scrubbing shows other crops; the artist settles on the clip's last analysed frame (the smile's peak).
        const QImage first = picker->samplePicture();
        auto* slider = picker->findChild<QSlider*>("frameSlider");
        QVERIFY(slider);
        slider->setValue(picker->frameCount() - 1);
        QCOMPARE(picker->currentFrame(), picker->frameCount() - 1);
        QVERIFY(!picker->samplePicture().isNull() && picker->samplePicture() != first);
        const QImage chosen = picker->samplePicture();
        const int clipFrame = picker->clipFrame();
        const int undoBefore = w.document()->undoStack()->count();
        QVERIFY(picker->useFrame());
        QCOMPARE(w.document()->undoStack()->count(), undoBefore + 1);
        // Stored: the crop shown, with the clip and frame as provenance; the other states untouched; undo restores.
        const auto storedSample = [&](int state) {
            const Character c = db::loadProjectCharacter(
                db::Project::open(path("p.coart").toStdString(), db::Project::Access::ReadOnly), "pip");
            for (const StateSample& sample : regionNamed(c, "mouth-left").samples)
                if (sample.muscle == smileLeft && sample.state == state)
                    return sample;
            return StateSample{};
        };
        const StateSample after = storedSample(1);
        QCOMPARE(int(after.provenance.kind), int(SampleProvenance::Kind::Clip));
        QCOMPARE(after.provenance.frame, clipFrame);
        QCOMPARE(ui::toQImage(after.image), chosen);
        QCOMPARE(regionNamed(db::loadProjectCharacter(*w.project(), "pip"), "mouth-left").statesOf(smileLeft), states);
        w.document()->undoStack()->undo();
        QCOMPARE(int(storedSample(1).provenance.kind), int(SampleProvenance::Kind::File));
        QVERIFY(prompts.errors.isEmpty());
    }

    void clipFramePickerSetsAMouthShape()
    {
        // A Mouth shapes slot takes a clip frame as the states do (issue 25): pip's wide-open D from ann's
        // mouth-open clip. Suggest starts on the frame whose mouth opening (lips-apart, jaw-drop) is nearest D's.
        ui::MainWindow w;
        test::ScriptedPrompts prompts;
        prompts.install(w);
        QVERIFY(w.openProject(path("p.coart")));
        const long long pip = w.project()->characters().find("pip")->id;
        w.editCharacter(pip);
        ui::ClipFramePicker* picker = w.characterEditor()->mouthShapesPane()->pickFromClip(MouthShape::D);
        QVERIFY(picker && picker->isVisible());
        const QString open = annsClip(*picker, "mouth-open");
        QVERIFY2(!open.isEmpty(), qPrintable(picker->clipLabels().join(", ")));
        QVERIFY(picker->chooseClip(open));
        QVERIFY(picker->frameCount() > 10);
        const int wide = picker->currentFrame();
        const QImage widePicture = picker->samplePicture();
        const cv::Rect area = db::loadProjectCharacter(*w.project(), "pip").mouth.area;
        QCOMPARE(widePicture.size(), QSize(area.width, area.height));
        // The least open frame of the same clip (where it starts, at rest) is another picture.
        picker->setFrame(0);
        QVERIFY(picker->samplePicture() != widePicture);
        picker->setFrame(wide);
        QVERIFY(wide > 0);
        const int clipFrame = picker->clipFrame();
        const int undoBefore = w.document()->undoStack()->count();
        QVERIFY(picker->useFrame());
        QCOMPARE(w.document()->undoStack()->count(), undoBefore + 1);
        const auto storedD = [&] {
            return db::loadProjectCharacter(db::Project::open(path("p.coart").toStdString(), db::Project::Access::ReadOnly),
                                            "pip")
                .mouth.drawings[static_cast<std::size_t>(MouthShape::D)];
        };
        const MouthDrawing d = storedD();
        QCOMPARE(int(d.provenance.kind), int(SampleProvenance::Kind::Clip));
        QCOMPARE(d.provenance.frame, clipFrame);
        QCOMPARE(ui::toQImage(d.image), widePicture);
        w.document()->undoStack()->undo(); // pip's own drawing of D is back
        QCOMPARE(int(storedD().provenance.kind), int(SampleProvenance::Kind::File));
        QVERIFY(prompts.errors.isEmpty());
    }

    void truncatedSourceKeepsTheTakeSoFar()
    {
        const QString broken = path("broken.mkv");
        QVERIFY(QFile::copy(performance(), broken));
        std::filesystem::resize_file(broken.toStdString(), std::filesystem::file_size(broken.toStdString()) / 2);
        auto document = openDocument();
        ui::LivePreview preview(*document);
        QVERIFY(preview.setModel("ann/default"));
        preview.setSource(broken);
        QSignalSpy failed(&preview, &ui::LivePreview::failed);
        QSignalSpy stopped(&preview, &ui::LivePreview::stopped);
        QVERIFY(preview.start());
        QVERIFY(preview.startRecording("broken"));
        QVERIFY(stopped.wait(120000));
        const QString error = stopped.first().first().toString();
        QVERIFY2(error.contains(broken) && error.contains("truncated"), qPrintable(error));
        QCOMPARE(failed.size(), 1);
        QVERIFY(preview.status().contains("truncated"));
        const auto info = document->project().takes().find("broken");
        QVERIFY(info);
        // A source that fails mid-take (a camera unplugged) ends the take as a step like any other: undoable.
        QCOMPARE(document->undoStack()->count(), 1);
        QVERIFY(document->undoStack()->text(0).contains("broken"));
        QVERIFY(info->frames > 0 && info->frames < kFrames);
        QCOMPARE(info->frames, static_cast<long long>(preview.analysedFrames().size()));
        const db::Take take = document->project().takes().load(info->id);
        for (std::size_t f = 0; f < take.frames.size(); ++f)
            QCOMPARE(take.frames[f].levels, preview.analysedFrames()[f].analysis.levels);
    }

    // The disk fills up during a take: recording stops with a message naming the project, every frame committed
    // before stays in the take, the take is a step on the undo stack, and the preview goes on.
    void aFullDiskStopsTheTakeAndKeepsItsFrames()
    {
        auto document = openDocument();
        ui::LivePreview preview(*document);
        QVERIFY(preview.setModel("ann/default"));
        preview.setSource(performance());
        QSignalSpy failed(&preview, &ui::LivePreview::failed);
        QSignalSpy stopped(&preview, &ui::LivePreview::stopped);
        db::Connection& c = document->project().connection();
        QVERIFY(preview.start());
        QVERIFY(preview.startRecording("full"));
        // From now on the project may grow by one page (4 KB): a few frames fit, then the disk is "full". (The
        // file's free pages, left by the takes other cases removed, would be reused first: VACUUM drops them.)
        c.exec("VACUUM");
        document->project().setSizeLimit((c.scalar("PRAGMA page_count") + 1) * c.scalar("PRAGMA page_size"));
        QVERIFY(stopped.wait(120000));
        QCOMPARE(stopped.first().first().toString(), QString()); // the source itself ended well
        QCOMPARE(failed.size(), 1);
        QCOMPARE(failed.first().first().toString(), QString("Recording stopped"));
        const QString why = failed.first().at(1).toString();
        QVERIFY2(why.contains(path("p.coart")) && why.contains("disk is full"), qPrintable(why));
        QVERIFY(!preview.isRecording());
        QCOMPARE(static_cast<int>(preview.analysedFrames().size()), kFrames); // the preview went on to the end
        const auto info = document->project().takes().find("full");
        QVERIFY(info);
        QVERIFY2(info->frames > 0 && info->frames < kFrames, qPrintable(QString::number(info->frames)));
        const db::Take take = document->project().takes().load(info->id);
        for (std::size_t f = 0; f < take.frames.size(); ++f)
            QCOMPARE(take.frames[f].levels, preview.analysedFrames()[f].analysis.levels);
        QCOMPARE(document->undoStack()->count(), 1);
        document->project().setSizeLimit(1LL << 40);
        document->undoStack()->undo();
        QVERIFY(!document->project().takes().find("full"));
        QCOMPARE(QString::fromStdString(document->project().integrityCheck()), QString("ok"));
    }

    void liveStreamCountsDrops()
    {
        if (!cv::videoio_registry::hasBackend(cv::CAP_GSTREAMER))
            QSKIP("this OpenCV has no GStreamer backend");
        auto document = openDocument();
        ui::LivePreview preview(*document);
        QVERIFY(preview.setModel("ann/default"));
        preview.setSource("gst:videotestsrc is-live=true num-buffers=45 pattern=black ! video/x-raw,width=320,height=240,"
                          "framerate=30/1 ! videoconvert ! video/x-raw,format=BGR ! appsink");
        runToEnd(preview);
        const LiveStats s = preview.stats();
        qInfo("black test pattern, 45 frames at 30 fps: %lld analysed, %lld dropped; %s", s.analysed, s.dropped,
              qPrintable(preview.readout()));
        QCOMPARE(s.analysed + s.dropped, 45LL);
        QCOMPARE(static_cast<long long>(preview.analysedFrames().size()), s.analysed);
        QCOMPARE(preview.trackingState(), QString("lost")); // no face (nor markers) in black frames: held, then lost
    }

    void noCameraIsAClearMessage()
    {
        auto document = openDocument();
        ui::LivePreview preview(*document);
        QVERIFY(preview.setModel("ann/default"));
        preview.setSource("camera:7");
        QSignalSpy failed(&preview, &ui::LivePreview::failed);
        QVERIFY(!preview.start());
        QCOMPARE(failed.size(), 1);
        QVERIFY2(preview.status().startsWith("no camera: /dev/video7 does not exist"), qPrintable(preview.status()));
        QVERIFY(!preview.isRunning());
        // The Camera menu lists the devices present when it opens: here none, and says so.
        auto* camera = preview.findChild<QPushButton*>("cameraButton");
        QVERIFY(camera && camera->menu());
        emit camera->menu()->aboutToShow();
        const QList<QAction*> entries = camera->menu()->actions();
        if (cameraDevices().empty()) {
            QCOMPARE(entries.size(), 1);
            QVERIFY(!entries.first()->isEnabled() && entries.first()->text().contains("No camera"));
        } else {
            QCOMPARE(entries.size(), qsizetype(3 * cameraDevices().size()));
        }
        // Nothing else breaks: the same preview then plays a video.
        preview.setSource(performance());
        runToEnd(preview);
        QCOMPARE(preview.analysedFrames().size(), std::size_t(kFrames));
    }
    // The Voice option with a live test stream (black frames: no face, so the face's levels rest) and a WAV played in
    // real time (espeak-ng after 0.6 s of silence): every frame shown while the voice speaks has pip's drawing of
    // its cue in the mouth area where the area's mask is full; every frame in silence is exactly the face's render.
    void voiceDrivesTheMouthLive()
    {
        if (!cv::videoio_registry::hasBackend(cv::CAP_GSTREAMER))
            QSKIP("this OpenCV has no GStreamer backend");
        const QString wav = path("voice.wav");
        const test::Speech speech =
            test::speakToWav("Bob bought my big maple table. Mum may bake a pumpkin pie.", wav.toStdString(), 150, 0.6);
        QVERIFY(speech.duration > 3);
        auto document = openDocument();
        ui::LivePreview preview(*document);
        QVERIFY(preview.setModel("ann/default"));
        preview.setCharacters({"pip"});
        const int frames = static_cast<int>((speech.duration + 0.7) * 30);
        preview.setSource(QString("gst:videotestsrc is-live=true num-buffers=%1 pattern=black ! video/x-raw,width=320,"
                                  "height=240,framerate=30/1 ! videoconvert ! video/x-raw,format=BGR ! appsink")
                              .arg(frames));
        preview.setVoice(wav);
        QCOMPARE(preview.voice(), wav);
        QString readout;
        connect(&preview, &ui::LivePreview::frameShown, &preview, [&] { readout = preview.readout(); });
        QString error;
        const std::vector<Shown> shown = runToEnd(preview, &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));

        const auto info = document->project().characters().find("pip");
        QVERIFY(info);
        const Character pip = document->character(info->id);
        QVERIFY(pip.mouth.talks());
        const Compositor compositor(pip);
        const cv::Mat1b full = featherMask(pip.mouth.mask, pip.featherPixels) >= 1.0f;
        std::map<int, CurveFrame> analysed;
        for (const CurveFrame& c : preview.analysedFrames())
            analysed[c.frame] = c;
        int voiced = 0, silent = 0;
        std::set<MouthShape> seen;
        for (const Shown& s : shown) {
            const CurveFrame& c = analysed.at(s.frame);
            QVERIFY(c.mouthCue);
            const cv::Mat image = ui::toBgraMat(s.character);
            const cv::Mat face = compositor.compose(characterMix(pip, c.analysis.levels, BlendMode::Hard));
            const std::string what = "frame " + std::to_string(s.frame) + ", cue " + shapeLetter(*c.mouthCue);
            if (*c.mouthCue == MouthShape::X) {
                ++silent;
                QVERIFY2(cv::norm(image, face, cv::NORM_INF) == 0, what.c_str());
            } else {
                ++voiced;
                seen.insert(*c.mouthCue);
                QVERIFY2(cv::norm(image(pip.mouth.area), *pip.mouth.drawingFor(*c.mouthCue), cv::NORM_INF, full) == 0,
                         what.c_str());
            }
        }
        // How far the live cues (shown) agree with the file's own (`coart lipsync`): a measure, not a promise.
        LipSyncOptions offline;
        offline.recognizer = "phonetic";
        offline.cues.fps = 30;
        const MouthCueTrack fileCues = lipSync(decodeAudio(wav.toStdString()), offline).cues;
        const MouthCueTrack liveCues = preview.voiceCues();
        int agree = 0, compared = 0;
        for (double t = 0; t < speech.duration; t += 1 / 30.0, ++compared)
            agree += shapeForFrame(liveCues, t, 1 / 30.0) == shapeForFrame(fileCues, t, 1 / 30.0);
        qInfo("live cues agree with the file's on %d of %d frames", agree, compared);
        const LiveVoiceStats v = preview.voiceStats().value();
        qInfo("%zu frames shown: %d voiced (%zu shapes), %d silent; voice: %lld updates over %.2f s, cue latency "
              "median %.0f ms, p95 %.0f ms, %.2f ms CPU per s of sound; %s",
              shown.size(), voiced, seen.size(), silent, v.updates, v.heard, v.latencyMedian, v.latency95,
              1000 * v.cpuPerSecond, qPrintable(readout));
        QVERIFY(voiced >= 20 && silent >= 5 && seen.size() >= 3);
        QVERIFY(v.heard > speech.duration - 0.3 && v.updates > 10 && v.error.empty());
        QVERIFY2(readout.contains("cue latency"), qPrintable(readout));

        // Recorded with the voice on, a live take keeps what the voice heard while it ran, and the cues shown.
        const long long id = recordToEnd(preview, "spoken");
        QVERIFY(id > 0);
        const db::TakeAudioStore store(document->project().connection());
        const AudioClip kept = store.load(id);
        const double takeSeconds = static_cast<double>(preview.analysedFrames().back().time -
                                                       preview.analysedFrames().front().time);
        qInfo("take \"spoken\": %.2f s of sound from %.3f s, frames over %.2f s", kept.duration(), kept.start,
              takeSeconds);
        QVERIFY(kept.start >= 0 && kept.start < 0.2);
        QVERIFY(kept.end() < takeSeconds + 0.3 && kept.duration() > speech.duration - 0.3); // the WAV ends first
        const MouthCueTrack takeCues = store.cues(id);
        QVERIFY(!takeCues.empty() && takeCues.front().start == 0.0);
        int voicedCues = 0;
        for (const MouthCue& c : takeCues)
            voicedCues += c.shape != MouthShape::X;
        QVERIFY(voicedCues >= 5);
        // How often the cue a frame showed (the newest one when it was shown) is the take's settled cue at its time:
        // a measure of the live latency's effect, not a promise.
        const double first = preview.analysedFrames().front().time;
        int same = 0, recordedFrames = 0;
        for (const CurveFrame& c : preview.analysedFrames()) {
            ++recordedFrames;
            same += shapeForFrame(takeCues, c.time - first, 1 / 30.0) == c.mouthCue.value();
        }
        qInfo("%d of %d recorded frames showed the take's cue at their time", same, recordedFrames);
    }

    // The video's own sound: its cues are made on the video's clock, so every frame (here analysed one by one, not in
    // real time) carries the cue of its own time, as `coart lipsync` gives it for the same file.
    void voiceFromTheVideosOwnSound()
    {
        const QString wav = path("own.wav"), talking = path("talking.mkv");
        test::speakToWav("Wide open jaw, and a puckered ooh.", wav.toStdString(), 170, 0.3);
        QProcess ffmpeg;
        ffmpeg.start("ffmpeg", {"-hide_banner", "-loglevel", "error", "-y", "-i", performance(), "-i", wav, "-map",
                                "0:v", "-map", "1:a", "-c:v", "copy", "-c:a", "flac", talking});
        QVERIFY(ffmpeg.waitForFinished(60000) && ffmpeg.exitCode() == 0);
        auto document = openDocument();
        ui::LivePreview preview(*document);
        QVERIFY(preview.setModel("ann/default"));
        preview.setCharacters({"pip"});
        preview.setSource(talking);
        preview.setVoice("video");
        runToEnd(preview);
        LipSyncOptions o;
        o.recognizer = "phonetic";
        o.cues.fps = 30;
        const MouthCueTrack cues = lipSync(decodeAudio(talking.toStdString()), o).cues;
        QCOMPARE(preview.analysedFrames().size(), std::size_t(kFrames));
        int voiced = 0;
        for (const CurveFrame& c : preview.analysedFrames()) {
            QVERIFY(c.mouthCue);
            QCOMPARE(*c.mouthCue, shapeForFrame(cues, c.time, 1 / 30.0));
            voiced += *c.mouthCue != MouthShape::X;
        }
        QVERIFY(voiced > 10);
        // Recorded with the voice on, the take keeps the video's sound and those cues, on its clock.
        {
            const long long id = recordToEnd(preview, "talking");
            QVERIFY(id > 0);
            const db::TakeAudioStore store(document->project().connection());
            const AudioClip own = decodeAudio(talking.toStdString()), kept = store.load(id);
            QCOMPARE(kept.start, own.start);
            QVERIFY(std::abs(kept.duration() - own.duration()) < 0.05);
            const MouthCueTrack takeCues = store.cues(id);
            QVERIFY(!takeCues.empty());
            QCOMPARE(takeCues.front().start, 0.0);
            QVERIFY(std::abs(takeCues.back().end - kFrames / 30.0) < 1e-6); // to the end of the take's last frame
            for (int f = 0; f < kFrames; ++f)
                QCOMPARE(shapeForFrame(takeCues, f / 30.0, 1 / 30.0), shapeForFrame(cues, f / 30.0, 1 / 30.0));
        }
        // A live stream has no sound of its own: refused, saying what to choose instead.
        preview.setSource("gst:videotestsrc is-live=true num-buffers=5 ! videoconvert ! video/x-raw,format=BGR ! appsink");
        QVERIFY(!preview.start());
        QVERIFY2(preview.status().contains("needs a video file"), qPrintable(preview.status()));
    }

    // No microphone on this machine: Start refuses at once with the reason, and the preview works without the voice.
    void voiceWithoutAMicrophoneIsAClearMessage()
    {
        auto document = openDocument();
        ui::LivePreview preview(*document);
        QVERIFY(preview.setModel("ann/default"));
        preview.setSource(performance());
        preview.setVoice("mic");
        QSignalSpy failed(&preview, &ui::LivePreview::failed);
        QElapsedTimer clock;
        clock.start();
        if (preview.start()) {
            preview.stop();
            QSKIP("this machine has a microphone");
        }
        QVERIFY(clock.elapsed() < 10000);
        QCOMPARE(failed.size(), 1);
        QVERIFY2(preview.status().startsWith("no microphone"), qPrintable(preview.status()));
        QVERIFY(!preview.isRunning());
        preview.setVoice("");
        runToEnd(preview);
        QCOMPARE(preview.analysedFrames().size(), std::size_t(kFrames));
        QVERIFY(!preview.analysedFrames().front().mouthCue); // no voice, no cue
        // The test tone instead: every frame gets a cue, and the latency is measured.
        preview.setVoice("test");
        preview.setRealTime(true);
        runToEnd(preview);
        QVERIFY(!preview.analysedFrames().empty());
        for (const CurveFrame& c : preview.analysedFrames())
            QVERIFY(c.mouthCue);
        const LiveVoiceStats v = preview.voiceStats().value();
        qInfo("test tone: %lld updates over %.2f s, cue latency median %.0f ms, p95 %.0f ms, %.2f ms CPU per s of sound",
              v.updates, v.heard, v.latencyMedian, v.latency95, 1000 * v.cpuPerSecond);
        QVERIFY(v.updates > 0 && v.error.empty());
    }
};

QTEST_MAIN(TestLivePreview)
#include "test_livepreview.moc"
