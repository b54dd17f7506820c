// ui: the training-session wizard (issue 15) driven as an actor drives it — Actor ▸ Training Session…, real
// buttons, the scrubber's slider and marks, real mouse drags on the review timeline — on real project files with
// the synthetic actor's footage: once with a clip per gesture, once from one long video with marked ranges, each
// to a stored model that `coart eval` measures on an unseen performance against `coart train` on the same clips.
// Also: cancel during training leaves the project's bytes unchanged; quit midway and resume; a clip with no
// motion is flagged on its page and in the report, and redone from there; the live picture with its face-found
// indicator on the Source page and the gesture pages; image folders, a co-articulation gesture and the regions
// page's proposal and merge, trained into the model.
#include "core/io/FrameSource.h"
#include "core/io/VideoWriter.h"
#include "core/model/RegionMask.h"
#include "core/model/SpeechGesture.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio/registry.hpp>

#include "db/Project.h"
#include "db/WizardSessions.h"
#include "tests/support/CoartProcess.h"
#include "tests/support/ScriptedPrompts.h"
#include "ui/MainWindow.h"
#include "ui/ProjectDocument.h"
#include "ui/wizard/ActuationPlot.h"
#include "ui/wizard/ClipCapture.h"
#include "ui/wizard/ClipPage.h"
#include "ui/wizard/FramingView.h"
#include "ui/wizard/RangeTimeline.h"
#include "ui/wizard/RegionsPage.h"
#include "ui/wizard/ReportPage.h"
#include "ui/wizard/ReviewPage.h"
#include "ui/wizard/TrainPage.h"
#include "ui/wizard/TrainingWizard.h"
#include "ui/wizard/VideoScrubber.h"
#include "ui/wizard/SourcePage.h"
#include "ui/wizard/WizardSession.h"

#include <QAbstractButton>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMouseEvent>
#include <QLineEdit>
#include <QListWidget>
#include <QPointer>
#include <QProgressDialog>
#include <QPushButton>
#include <QRadioButton>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QUndoStack>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <map>
#include <memory>

using namespace coart;
using ui::TrainingWizard;

namespace {

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Every frame of `video` as a numbered PNG in `folder` (an image-folder clip); the number of frames.
int toImageFolder(const QString& video, const QString& folder)
{
    QDir().mkpath(folder);
    const auto src = openFrameSource(video.toStdString());
    cv::Mat f;
    int n = 0;
    while (src->read(f))
        cv::imwrite(QString("%1/%2.png").arg(folder).arg(n++, 4, 10, QChar('0')).toStdString(), f);
    return n;
}

/// Whether two templates' regions cover the same canonical pixels.
bool sameMasks(const FaceTemplate& a, const FaceTemplate& b)
{
    if (a.regions.size() != b.regions.size())
        return false;
    for (std::size_t j = 0; j < a.regions.size(); ++j)
        if (cv::countNonZero(regionMask(a.regions[j], a.canonicalSize) != regionMask(b.regions[j], b.canonicalSize)))
            return false;
    return true;
}

/// Whether the model's region `region` has a signature entry named `entry` (a muscle or a pseudo-muscle).
bool hasEntry(const ActorModel& model, const std::string& region, const std::string& entry)
{
    const auto r = std::find_if(model.regions.begin(), model.regions.end(),
                                [&](const RegionModel& m) { return m.region == region; });
    return r != model.regions.end() &&
           std::any_of(r->entries.begin(), r->entries.end(), [&](const SignatureEntry& e) { return e.name == entry; });
}

/// The project file and its write-ahead log: what "the project's bytes" are while it is open.
QByteArray projectBytes(const QString& path) { return fileBytes(path) + "|" + fileBytes(path + "-wal"); }

void click(QWidget* parent, const char* name)
{
    auto* b = parent->findChild<QAbstractButton*>(name);
    QVERIFY2(b, name);
    QVERIFY2(b->isEnabled() && b->isVisibleTo(parent), name);
    b->click();
}

struct Eval {
    double active = 0, mae = 0;
};

} // namespace

class TestWizard : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    test::ScriptedPrompts prompts_;
    QStringList gestures_;            ///< the session's clips: neutral, then the template's gestures
    std::map<QString, FrameRange> longRanges_; ///< each clip's frames in long.mkv
    Eval reference_;                  ///< `coart train` on the same clips (bounded ranges detected, as the wizard does)
    QString path(const QString& name) const { return dir_.filePath(name); }

    Eval evaluate(const QString& project, const QString& actor)
    {
        const test::CliRun r = test::runCoart({"eval", project, path("perf/performance.mkv"), "--actor", actor, "--truth",
                                               path("perf/truth.csv")});
        if (r.code != 0)
            qWarning("%s", r.err.constData());
        const QJsonObject j = QJsonDocument::fromJson(r.out).object();
        return {j["active_muscle_accuracy"].toDouble(-1), j["actuation_mae"].toDouble(99)};
    }

    std::unique_ptr<ui::MainWindow> window(const QString& project)
    {
        auto w = std::make_unique<ui::MainWindow>();
        prompts_.install(*w);
        w->resize(1200, 800);
        w->show();
        prompts_.trigger(*w, QFile::exists(project) ? "actionOpenProject" : "actionNewProject", {project});
        return w;
    }

    TrainingWizard* openWizard(ui::MainWindow& w)
    {
        prompts_.trigger(w, "actionTrainingSession", {});
        return w.findChild<TrainingWizard*>();
    }

    /// Actor page then Source page: `source` is a radio button's name; `answers` what its dialogs answer.
    void start(TrainingWizard* z, const QString& actor, const char* source, const QStringList& answers = {})
    {
        QCOMPARE(z->currentId(), int(TrainingWizard::ActorPageId));
        z->currentPage()->findChild<QComboBox*>("actorName")->setCurrentText(actor);
        z->next();
        QCOMPARE(z->currentId(), int(TrainingWizard::SourcePageId));
        click(z->currentPage(), source);
        z->currentPage()->findChild<QCheckBox*>("markers")->setChecked(true); // the synthetic actor wears them
        prompts_.answers = answers;
        if (!answers.isEmpty())
            click(z->currentPage(), "chooseLongVideo");
        z->next();
    }

    /// On a clip page of the "videos" source: choose `video` and store it.
    ui::ClipCapture* storeVideo(TrainingWizard* z, const QString& video)
    {
        auto* page = qobject_cast<ui::ClipPage*>(z->currentPage());
        if (!page)
            return nullptr;
        prompts_.answers = {video};
        click(page, "chooseClip");
        click(page, "storeClip");
        return page->capture();
    }

    /// On a clip page of the long-video source: scrub to `r`, mark in and out with the buttons, store.
    ui::ClipCapture* storeMarked(TrainingWizard* z, const FrameRange& r)
    {
        auto* page = qobject_cast<ui::ClipPage*>(z->currentPage());
        if (!page)
            return nullptr;
        ui::VideoScrubber* s = page->capture()->scrubber();
        s->slider()->setValue(r.last);
        click(page, "markOut");
        s->slider()->setValue(r.first);
        click(page, "markIn");
        if (!(s->range() == r))
            return nullptr;
        click(page, "storeClip");
        return page->capture();
    }

    /// Past the optional last clip page, "Read a sentence aloud", as an actor who records no speech.
    void skipSpeech(TrainingWizard* z)
    {
        QCOMPARE(z->currentId(), z->clipPageId(kSpeechGesture));
        QVERIFY(z->currentPage()->isComplete());
        z->next();
    }

    /// From the page after the last gesture to the report: co-articulation (none), review, regions, train.
    void trainToReport(TrainingWizard* z)
    {
        QCOMPARE(z->currentId(), int(TrainingWizard::CoarticulationPageId));
        z->next();
        QCOMPARE(z->currentId(), int(TrainingWizard::ReviewPageId));
        QVERIFY(z->currentPage()->isComplete());
        z->next();
        QCOMPARE(z->currentId(), int(TrainingWizard::RegionsPageId));
        z->next();
        QCOMPARE(z->currentId(), int(TrainingWizard::TrainPageId));
        auto* train = qobject_cast<ui::TrainPage*>(z->currentPage());
        train->folds()->setValue(3);
        click(train, "train");
        QVERIFY(train->isComplete());
        z->next();
        QCOMPARE(z->currentId(), int(TrainingWizard::ReportPageId));
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        // A small session (15 fps: 10 clips of 18-28 frames) keeps the wizard quick; the markers aligner finds the
        // synthetic actor in every frame.
        QCOMPARE(test::runCoart({"synth", "session", "--identity", "3", "--seed", "1", "--markers", "--fps", "15", "--out",
                                 path("session")}).code, 0);
        QCOMPARE(test::runCoart({"synth", "performance", "--identity", "3", "--seed", "2", "--seconds", "4", "--markers",
                                 "--out", path("perf")}).code, 0);
        const SessionManifest m = loadSessionManifest(path("session/manifest.json").toStdString());
        // The same clips end to end in one long video (FFV1, lossless: the marked frames are the clips' frames).
        std::unique_ptr<VideoWriter> out;
        int frame = 0;
        for (const SessionClip& c : m.clips) {
            gestures_ << QString::fromStdString(c.gesture);
            const auto src = openFrameSource(m.clipPath(c).string());
            cv::Mat f;
            const int first = frame;
            while (src->read(f)) {
                if (!out)
                    out = std::make_unique<VideoWriter>(path("long.mkv").toStdString(), f.size(), 15, true);
                out->write(f);
                ++frame;
            }
            longRanges_[gestures_.last()] = {first, frame - 1};
        }
        out->close();
        QCOMPARE(gestures_.first(), QString("neutral"));

        // The reference: `coart session` from the same videos (no ranges given, so training detects them, as the
        // wizard does unless a range is dragged) and `coart train`.
        const QString s = path("ref-session");
        QCOMPARE(test::runCoart({"session", "new", "--actor", "ann", "--out", s}).code, 0);
        for (const SessionClip& c : m.clips)
            QCOMPARE(test::runCoart({"session", "add", s, "--gesture", QString::fromStdString(c.gesture), "--video",
                                     QString::fromStdString(m.clipPath(c).string())}).code, 0);
        QCOMPARE(test::runCoart({"session", "check", s}).code, 0);
        QCOMPARE(test::runCoart({"new", path("ref.coart")}).code, 0);
        const test::CliRun train = test::runCoart({"train", path("ref.coart"), "--actor", "ann", "--session",
                                                   s + "/manifest.json", "--aligner", "markers", "--folds", "3"});
        QVERIFY2(train.code == 0, train.err.constData());
        reference_ = evaluate(path("ref.coart"), "ann");
        qInfo("coart train: active-muscle accuracy %.3f, actuation MAE %.3f", reference_.active, reference_.mae);
        QVERIFY(reference_.active > 0.8);
    }

    void clipPerGestureToModel()
    {
        const QString project = path("videos.coart");
        auto w = window(project);
        TrainingWizard* z = openWizard(*w);
        QVERIFY(z);
        start(z, "ann", "source_videos");
        for (const QString& g : gestures_) {
            QCOMPARE(z->currentId(), z->clipPageId(g.toStdString()));
            ui::ClipCapture* c = storeVideo(z, path("session/" + g + ".mkv"));
            QVERIFY(c);
            QVERIFY2(c->lastCheck() && c->lastCheck()->ok(), qPrintable(g + ": " + c->findChild<QLabel*>("checkResult")->text()));
            z->next();
        }
        skipSpeech(z);
        // Every clip is in the project as it was stored, in an unfinished session that can be resumed.
        {
            const db::Project p = db::Project::open(project.toStdString(), db::Project::Access::ReadOnly);
            const auto actor = p.actors().find("ann");
            QVERIFY(actor);
            const auto open = db::unfinishedWizardSession(p, actor->id);
            QVERIFY(open);
            QCOMPARE(int(p.clips().list(open->session).size()), gestures_.size());
            QVERIFY(p.models().list().empty());
        }
        QCOMPARE(z->currentId(), int(TrainingWizard::CoarticulationPageId));
        z->next();
        z->next();
        z->next();
        QCOMPARE(z->currentId(), int(TrainingWizard::TrainPageId));
        auto* train = qobject_cast<ui::TrainPage*>(z->currentPage());
        train->folds()->setValue(3);

        // Cancel during training: the first progress report presses Cancel; nothing is stored.
        const QByteArray before = projectBytes(project);
        int reports = 0;
        auto cancel = connect(train, &ui::TrainPage::trainingProgressed, this, [&](double, QProgressDialog* d) {
            ++reports;
            d->cancel();
        });
        click(train, "train");
        disconnect(cancel);
        QVERIFY(reports >= 1);
        QVERIFY(!train->isComplete());
        QCOMPARE(projectBytes(project), before);

        click(train, "train");
        QVERIFY(train->isComplete());
        z->next();
        QCOMPARE(z->currentId(), int(TrainingWizard::ReportPageId));
        auto* report = qobject_cast<ui::ReportPage*>(z->currentPage());
        QVERIFY2(report->weakGestures().isEmpty(), qPrintable(report->weakGestures().join("; ")));
        QVERIFY(report->table()->rowCount() >= 9);
        // The columns are explained on the page; the figures are what `coart eval` finds below.
        QVERIFY(report->legend()->isVisible() && report->legend()->text().contains("held out"));
        const nlohmann::json cv = z->session().model()->report["summary"]["cross_validation"];
        const double reportedAccuracy = cv["accuracy"].get<double>(), reportedNeutral = cv["neutral_accuracy"].get<double>();
        long long previewed = 0;
        connect(z, &TrainingWizard::openLivePreview, this, [&](long long id) { previewed = id; });
        click(report, "openLivePreview");
        QCOMPARE(previewed, z->session().modelId());
        const long long wizardSession = z->session().sessionId();
        z->accept();
        {
            const db::Project p = db::Project::open(project.toStdString(), db::Project::Access::ReadOnly);
            const auto actor = p.actors().find("ann");
            QVERIFY(!db::unfinishedWizardSession(p, actor->id)); // the session is finished with its model
            QCOMPARE(p.models().find(actor->id, "default")->id, previewed);
        }
        const Eval e = evaluate(project, "ann");
        qInfo("wizard, a clip per gesture: active-muscle accuracy %.3f, actuation MAE %.3f; the report said %.3f, "
              "neutral %.3f", e.active, e.mae, reportedAccuracy, reportedNeutral);
        // The report predicts the model's accuracy on an unseen performance (issue 27: it said 0.5 where eval
        // found 0.8-0.9, as frames too weak to count as acting were counted as misses).
        QVERIFY2(std::abs(reportedAccuracy - e.active) <= 0.08,
                 qPrintable(QString("report %1, coart eval %2").arg(reportedAccuracy).arg(e.active)));
        QVERIFY(reportedNeutral >= 0.95);
        QVERIFY(e.active >= reference_.active - 0.02);
        QVERIFY(e.mae <= reference_.mae + 0.01);

        // Undo "Train actor" (issue 24): the model goes and the session can be resumed and trained again; redo
        // puts back both with their ids.
        QUndoStack* stack = w->document()->undoStack();
        QVERIFY2(stack->undoText().contains("Train actor"), qPrintable(stack->undoText()));
        const long long actorId = w->project()->actors().find("ann")->id;
        stack->undo();
        QVERIFY(!w->project()->models().find(actorId, "default"));
        const auto resumable = db::unfinishedWizardSession(*w->project(), actorId);
        QVERIFY(resumable);
        QCOMPARE(resumable->session, wizardSession);
        QVERIFY(!resumable->state.empty());
        stack->redo();
        QVERIFY(!db::unfinishedWizardSession(*w->project(), actorId));
        QCOMPARE(w->project()->models().find(actorId, "default")->id, previewed);
        const std::string firstReport = w->project()->models().load(previewed).report.dump();
        w.reset();

        // Trained again under the same name, the model is rewritten in place (its id, and the takes that refer to
        // it, stay); undoing that gives back the first model, not nothing.
        db::Project p = db::Project::open(project.toStdString());
        ActorModel second = p.models().load(previewed);
        second.report["trained_again"] = true;
        const db::WizardSession again = db::beginWizardSession(p, "ann", {{"page", "train"}});
        db::WizardTrainStep step = db::finishWizardSession(p, again.session, second, "default");
        QCOMPARE(step.model, previewed);
        QVERIFY(step.replaced);
        QVERIFY(p.models().load(previewed).report.contains("trained_again"));
        db::undoWizardTrainStep(p, step);
        QCOMPARE(p.models().load(previewed).report.dump(), firstReport);
        QCOMPARE(db::unfinishedWizardSession(p, actorId)->session, again.session);
        db::redoWizardTrainStep(p, step);
        QVERIFY(p.models().load(previewed).report.contains("trained_again"));
        QVERIFY(!db::unfinishedWizardSession(p, actorId));
        QCOMPARE(QString::fromStdString(p.integrityCheck()), QString("ok"));
    }

    void longVideoWithMarkedRangesToModel()
    {
        const QString project = path("long.coart");
        auto w = window(project);
        TrainingWizard* z = openWizard(*w);
        QVERIFY(z);
        start(z, "ann", "source_long-video", {path("long.mkv")});
        // The last gesture is first marked on the neutral part of the video: a clip with no motion.
        const QString weak = gestures_.last();
        for (const QString& g : gestures_) {
            const FrameRange r = g == weak ? longRanges_["neutral"] : longRanges_[g];
            ui::ClipCapture* c = storeMarked(z, r);
            QVERIFY2(c, qPrintable(g));
            QVERIFY(c->lastCheck());
            for (int region : c->lastCheck()->expectedRegions)
                qInfo("%s: %s moved %.1f neutral deviations", qPrintable(g),
                      z->session().faceTemplate().regions[std::size_t(region)].name.c_str(),
                      c->lastCheck()->motion[std::size_t(region)]);
            // Measured: the gestures' regions move 28 (chin-crinkle) to 208 (eye-blink) neutral deviations; the
            // snarl marked on the neutral face, 1.1 (the check's threshold is 8).
            double moved = 0;
            for (int region : c->lastCheck()->expectedRegions)
                moved = std::max(moved, c->lastCheck()->motion[std::size_t(region)]);
            if (g != "neutral")
                QVERIFY(g == weak ? moved < 3 : moved > 20);
            if (g == weak) {
                QVERIFY(c->lastCheck()->weak);
                QVERIFY2(c->findChild<QLabel*>("checkResult")->text().contains("barely moved"),
                         qPrintable(c->findChild<QLabel*>("checkResult")->text()));
            } else {
                QVERIFY2(c->lastCheck()->ok(), qPrintable(g + ": " + QString::fromStdString(c->lastCheck()->warning)));
            }
            z->next();
        }
        skipSpeech(z);
        trainToReport(z);
        if (QTest::currentTestFailed())
            return;
        auto* report = qobject_cast<ui::ReportPage*>(z->currentPage());
        QCOMPARE(report->weakGestures().size(), 1);
        QVERIFY(report->weakGestures().first().startsWith(weak + ":"));
        // At the wizard's default (smallest) size the warning and every gesture's curve get their full height, one
        // beside the other, never drawn over each other (issue 27); a scroll bar reaches what does not fit.
        z->resize(z->minimumSize());
        QTest::qWait(0);
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
        const QRect plotRect(report->plot()->mapTo(report, QPoint()), report->plot()->size());
        QVERIFY2(report->plot()->height() >= report->plot()->minimumHeight(),
                 qPrintable(QString("the curves squeezed to %1 of %2 px").arg(report->plot()->height()).arg(report->plot()->minimumHeight())));
        int warnings = 0;
        for (QLabel* label : report->findChildren<QLabel*>())
            if (label->text().contains("⚠")) {
                ++warnings;
                const QRect r(label->mapTo(report, QPoint()), label->size());
                QVERIFY2(!r.intersects(plotRect), qPrintable(label->text()));
                QVERIFY(label->height() >= label->heightForWidth(label->width()));
            }
        QCOMPARE(warnings, 1);
        // Redo it from the report: back to its page, marked right this time, and trained again.
        click(report, qPrintable("redo_" + weak));
        QCOMPARE(z->currentId(), z->clipPageId(weak.toStdString()));
        QVERIFY(storeMarked(z, longRanges_[weak])->lastCheck()->ok());
        z->next();
        skipSpeech(z);
        trainToReport(z);
        if (QTest::currentTestFailed())
            return;
        report = qobject_cast<ui::ReportPage*>(z->currentPage());
        QVERIFY2(report->weakGestures().isEmpty(), qPrintable(report->weakGestures().join("; ")));
        z->accept();
        const Eval e = evaluate(project, "ann");
        qInfo("wizard, one long video: active-muscle accuracy %.3f, actuation MAE %.3f", e.active, e.mae);
        QVERIFY(e.active >= reference_.active - 0.02);
        QVERIFY(e.mae <= reference_.mae + 0.01);
    }

    // Issue 24: the wizard's clips are steps on the document's undo stack. After a wizard that stored a neutral
    // face and a gesture twice (the second replacing the first) and was quit, each undo takes back one store — the
    // replaced clip comes back, then the gesture's clip goes, then the session and the actor the first clip began —
    // and redo restores each with its ids; nothing is overwritten or left behind.
    void wizardClipsAreUndoSteps()
    {
        const QString project = path("undo.coart");
        auto w = window(project);
        QUndoStack* stack = w->document()->undoStack();
        QCOMPARE(stack->count(), 0);
        TrainingWizard* z = openWizard(*w);
        start(z, "dee", "source_videos");
        QVERIFY(storeVideo(z, path("session/neutral.mkv")));
        z->next();
        const QString gesture = gestures_[1];
        QVERIFY(storeVideo(z, path("session/" + gestures_[2] + ".mkv"))); // the wrong video first …
        QVERIFY(storeVideo(z, path("session/" + gesture + ".mkv")));      // … replaced by the right one
        const long long session = z->session().sessionId();
        z->reject();
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        QCOMPARE(stack->count(), 3);
        QVERIFY(stack->text(2).contains(gesture));
        const auto clipSource = [&](const QString& g) {
            const auto c = w->project()->clips().find(session, g.toStdString());
            return c ? QFileInfo(QString::fromStdString(c->sourceFile)).fileName() : QString();
        };
        const long long actor = w->project()->actors().find("dee")->id;
        const long long neutral = w->project()->clips().find(session, "neutral")->id;
        const long long right = w->project()->clips().find(session, gesture.toStdString())->id;
        QCOMPARE(clipSource(gesture), gesture + ".mkv");
        stack->undo(); // the replacement undone: the first video is back, with its id
        QCOMPARE(clipSource(gesture), gestures_[2] + ".mkv");
        stack->undo(); // the gesture's clip gone; the neutral one stays
        QVERIFY(!w->project()->clips().find(session, gesture.toStdString()));
        QCOMPARE(w->project()->clips().find(session, "neutral")->id, neutral);
        stack->undo(); // the first clip's step began the session and made the actor: all gone
        QVERIFY(!w->project()->actors().find("dee"));
        QVERIFY(w->project()->clips().list(session).empty());
        for (int i = 0; i < 3; ++i)
            stack->redo();
        QCOMPARE(w->project()->actors().find("dee")->id, actor);
        QCOMPARE(w->project()->clips().find(session, "neutral")->id, neutral);
        QCOMPARE(w->project()->clips().find(session, gesture.toStdString())->id, right);
        QCOMPARE(clipSource(gesture), gesture + ".mkv");
        // The session is still resumable with its state (saved outside the stack, restored with its session).
        const auto open = db::unfinishedWizardSession(*w->project(), actor);
        QVERIFY(open && open->session == session);
        QVERIFY(open->state.value("markers", false));
        QCOMPARE(QString::fromStdString(w->project()->integrityCheck()), QString("ok"));
    }

    void quitMidwayAndResume()
    {
        const QString project = path("resume.coart");
        auto w = window(project);
        TrainingWizard* z = openWizard(*w);
        start(z, "cat", "source_videos");
        QVERIFY(storeVideo(z, path("session/neutral.mkv")));
        z->next();
        QVERIFY(storeVideo(z, path("session/" + gestures_[1] + ".mkv")));
        z->next();
        const QPointer<TrainingWizard> old = z;
        z->reject(); // quit in the middle: the two clips stay, nothing else
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        QVERIFY(!old);
        const QByteArray before = projectBytes(project);

        z = openWizard(*w);
        QVERIFY(z);
        z->currentPage()->findChild<QComboBox*>("actorName")->setCurrentText("cat");
        prompts_.answers = {"yes"}; // resume the unfinished session
        z->next();
        QVERIFY(prompts_.answers.isEmpty());
        QCOMPARE(z->currentId(), z->clipPageId(gestures_[2].toStdString())); // the first page without a clip
        QCOMPARE(projectBytes(project), before);                             // resuming wrote nothing
        QCOMPARE(z->session().clips().size(), std::size_t(2));
        QVERIFY(z->session().markers); // the source's settings came back with the session
        QVERIFY(z->currentPage()->findChild<QAbstractButton*>("chooseClip")->isVisible());
        QVERIFY(storeVideo(z, path("session/" + gestures_[2] + ".mkv")));
        QCOMPARE(z->session().clips().size(), std::size_t(3));
        {
            const db::Project p = db::Project::open(project.toStdString(), db::Project::Access::ReadOnly);
            QCOMPARE(p.actors().sessions(p.actors().find("cat")->id).size(), std::size_t(1)); // the same session
        }

        // The other gestures are left out; on the review, the peak of the first gesture is dragged 3 frames later
        // with the mouse, and the project keeps it as the clip's manual range.
        while (z->currentId() != TrainingWizard::ReviewPageId && z->currentId() != -1)
            z->next();
        auto* review = qobject_cast<ui::ReviewPage*>(z->currentPage());
        QVERIFY(review && review->isComplete());
        auto* timeline = review->findChild<ui::RangeTimeline*>("timeline_" + gestures_[1]);
        QVERIFY(timeline);
        timeline->resize(600, 96);
        const FrameRange detected = timeline->range();
        QVERIFY(detected.length() > 3 && detected.last + 3 < timeline->frameCount());
        const auto at = [&](int f) { return QPoint(int(timeline->xOfFrame(f)), timeline->height() / 2); };
        QTest::mousePress(timeline, Qt::LeftButton, {}, at(detected.last));
        QMouseEvent move(QEvent::MouseMove, QPointF(at(detected.last + 3)), timeline->mapToGlobal(QPointF(at(detected.last + 3))),
                         Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(timeline, &move);
        QTest::mouseRelease(timeline, Qt::LeftButton, {}, at(detected.last + 3));
        const FrameRange dragged{detected.first, detected.last + 3};
        QVERIFY(timeline->range() == dragged);
        const db::Project p = db::Project::open(project.toStdString(), db::Project::Access::ReadOnly);
        const auto clip = p.clips().find(z->session().sessionId(), gestures_[1].toStdString());
        QVERIFY(clip);
        const auto stored = p.clips().effectiveRange(clip->id, gestures_[1].toStdString());
        QVERIFY(stored && stored->kind == db::GestureRange::Kind::Manual);
        QCOMPARE(stored->firstFrame, dragged.first);
        QCOMPARE(stored->peakFrame, dragged.last);
        QVERIFY(z->session().manualRange(1) == dragged);
    }

    void liveStreamIsRecordedAfterACountdown()
    {
        if (!cv::videoio_registry::hasBackend(cv::CAP_GSTREAMER))
            QSKIP("this OpenCV has no GStreamer backend");
        const QString project = path("live.coart");
        auto w = window(project);
        TrainingWizard* z = openWizard(*w);
        z->currentPage()->findChild<QComboBox*>("actorName")->setCurrentText("dan");
        z->next();
        click(z->currentPage(), "source_stream");
        // A test pattern at 15 fps: a live source with no face in it.
        z->currentPage()->findChild<QLineEdit*>("liveSpec")->setText(
            "gst:videotestsrc is-live=true ! video/x-raw,width=320,height=240,framerate=15/1 ! videoconvert ! "
            "video/x-raw,format=BGR ! appsink");
        click(z->currentPage(), "testLive");
        ui::FramingView* picture = qobject_cast<ui::SourcePage*>(z->currentPage())->framing();
        QTRY_VERIFY_WITH_TIMEOUT(picture->framesShown() >= 3, 20000);
        QVERIFY(!picture->faceFound());
        const QString hints = picture->findChild<QLabel*>("liveHints")->text();
        QVERIFY2(hints.contains("no face found"), qPrintable(hints));
        z->next();
        QVERIFY(!picture->running()); // the Source page let go of the stream
        auto* page = qobject_cast<ui::ClipPage*>(z->currentPage());
        QVERIFY(page && page->gesture() == "neutral");
        QVERIFY(!page->capture()->scrubber()->isVisible());
        // The gesture page shows the live picture too, until the recording takes the stream.
        QTRY_VERIFY_WITH_TIMEOUT(page->capture()->framing()->framesShown() >= 3, 20000);
        page->capture()->setRecordSeconds(1);
        click(page, "storeClip"); // three seconds of countdown, then one second recorded
        // The recording is in the project at once; its check says no face was found.
        const db::Project p = db::Project::open(project.toStdString(), db::Project::Access::ReadOnly);
        const auto clip = p.clips().find(z->session().sessionId(), "neutral");
        QVERIFY(clip);
        QCOMPARE(clip->video.frameCount, 15);
        QCOMPARE(clip->video.size, cv::Size(320, 240));
        const QString check = page->findChild<QLabel*>("checkResult")->text();
        QVERIFY2(check.contains("no face was found"), qPrintable(check));
        QVERIFY(page->isComplete());
    }

    void liveStreamShowsTheFaceContinuously()
    {
        // A video of the synthetic actor played in real time stands in for a camera pointed at a face (there is no
        // camera here): the Source page shows it continuously, face found, without a click.
        const QString project = path("picture.coart");
        auto w = window(project);
        TrainingWizard* z = openWizard(*w);
        z->currentPage()->findChild<QComboBox*>("actorName")->setCurrentText("fay");
        z->next();
        auto* source = qobject_cast<ui::SourcePage*>(z->currentPage());
        QVERIFY(source);
        source->findChild<QCheckBox*>("markers")->setChecked(true);
        source->findChild<QLineEdit*>("liveSpec")->setText(path("perf/performance.mkv"));
        click(source, "source_stream");
        ui::FramingView* picture = source->framing();
        QVERIFY(picture->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(picture->framesShown() >= 10, 20000);
        QVERIFY2(picture->faceFound(), qPrintable(picture->statusText()));
        QVERIFY2(picture->statusText().contains("Face found"), qPrintable(picture->statusText()));
        const QPixmap shown = picture->findChild<QLabel*>("framingPicture")->pixmap();
        QVERIFY(!shown.isNull() && shown.width() > 100);
        // The picture goes on by itself: more frames come without anything pressed.
        const long long seen = picture->framesShown();
        QTRY_VERIFY_WITH_TIMEOUT(picture->framesShown() >= seen + 5, 20000);
        // Footage instead of a live source: the picture stops and hides; back to the stream, it starts again.
        click(source, "source_videos");
        QVERIFY(!picture->running());
        QVERIFY(!picture->isVisible());
        click(source, "source_stream");
        QVERIFY(picture->running());
        // A source that cannot be opened says so in the status line (no dialog, nothing stored).
        source->findChild<QLineEdit*>("liveSpec")->setText(path("no-such-video.mkv"));
        click(source, "testLive");
        QTRY_VERIFY_WITH_TIMEOUT(picture->statusText().contains("No picture"), 20000);
        QVERIFY2(picture->statusText().contains("no-such-video.mkv"), qPrintable(picture->statusText()));
        QVERIFY(prompts_.unexpected.isEmpty());
    }

    // Issue 28: the last clip page asks for a sentence read aloud. Natural clips (the actor blinks, glances and
    // says a word in them) pass their checks; the mouth learns the sentence as "speech" (core/train/
    // SpeechSamples.h), not as a gesture, and the review has no range to drag for it.
    void speechPageTeachesTalking()
    {
        QCOMPARE(test::runCoart({"synth", "session", "--identity", "3", "--seed", "1", "--markers", "--fps", "15",
                                 "--natural", "--out", path("natural")}).code, 0);
        const QString project = path("speech.coart");
        auto w = window(project);
        TrainingWizard* z = openWizard(*w);
        start(z, "eve", "source_videos");
        const QStringList recorded = {"neutral", "smile", "mouth-open", "eye-blink"};
        for (const QString& g : gestures_) {
            QCOMPARE(z->currentId(), z->clipPageId(g.toStdString()));
            if (recorded.contains(g)) {
                ui::ClipCapture* c = storeVideo(z, path("natural/" + g + ".mkv"));
                QVERIFY2(c && c->lastCheck(), qPrintable(g));
                QVERIFY2(c->lastCheck()->ok(), qPrintable(g + ": " + c->findChild<QLabel*>("checkResult")->text()));
            }
            z->next();
        }
        QCOMPARE(z->currentId(), z->clipPageId(kSpeechGesture));
        QCOMPARE(z->currentPage()->title(), QString("Read a sentence aloud"));
        QVERIFY(z->currentPage()->subTitle().contains("birch canoe"));
        QCOMPARE(z->currentPage()->findChild<QDoubleSpinBox*>("recordSeconds")->value(), 7.0);
        ui::ClipCapture* c = storeVideo(z, path("natural/speech.mkv"));
        QVERIFY(c && c->lastCheck());
        QVERIFY2(c->lastCheck()->ok(), qPrintable(c->findChild<QLabel*>("checkResult")->text()));
        QVERIFY(z->session().hasClip(kSpeechGesture));
        z->next();
        QCOMPARE(z->currentId(), int(TrainingWizard::CoarticulationPageId));
        z->next();
        auto* review = qobject_cast<ui::ReviewPage*>(z->currentPage());
        QVERIFY(review && review->isComplete());
        auto* timeline = review->findChild<ui::RangeTimeline*>("timeline_speech");
        QVERIFY(timeline);
        // Every frame of it counts: the range is the whole clip, and a drag at its end moves nothing.
        QVERIFY(timeline->isWholeClip());
        QCOMPARE(timeline->range().first, 0);
        QCOMPARE(timeline->range().last, timeline->frameCount() - 1);
        timeline->resize(600, 96);
        const auto at = [&](int f) { return QPoint(int(timeline->xOfFrame(f)), timeline->height() / 2); };
        const int last = timeline->frameCount() - 1, middle = timeline->frameCount() / 2;
        QTest::mousePress(timeline, Qt::LeftButton, {}, at(last));
        QMouseEvent move(QEvent::MouseMove, QPointF(at(middle)), timeline->mapToGlobal(QPointF(at(middle))), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(timeline, &move);
        QTest::mouseRelease(timeline, Qt::LeftButton, {}, at(middle));
        QCOMPARE(timeline->range().last, last);
        QVERIFY(!review->findChild<ui::RangeTimeline*>("timeline_smile")->isWholeClip());
        z->next();
        QCOMPARE(z->currentId(), int(TrainingWizard::RegionsPageId));
        z->next();
        auto* train = qobject_cast<ui::TrainPage*>(z->currentPage());
        QVERIFY(train);
        train->folds()->setValue(0);
        click(train, "train");
        QVERIFY(train->isComplete());
        z->next();
        z->accept();

        const db::Project p = db::Project::open(project.toStdString(), db::Project::Access::ReadOnly);
        const ActorModel model = p.models().load(p.models().find(p.actors().find("eve")->id, "default")->id);
        for (const char* corner : {"mouth-left", "mouth-right"})
            QVERIFY2(hasEntry(model, corner, kSpeechGesture), corner);
        // The speech entries drive the jaw's muscles, never the smile's.
        const FaceTemplate& t = model.faceTemplate;
        const std::vector<int> jaw = speechMuscles(t);
        for (const RegionModel& r : model.regions)
            for (const SignatureEntry& e : r.entries)
                if (e.name == kSpeechGesture)
                    for (int m : e.muscles)
                        QVERIFY2(std::find(jaw.begin(), jaw.end(), m) != jaw.end(), t.muscles[std::size_t(m)].name.c_str());
    }

    void imageFoldersCoarticulationAndMergedRegions()
    {
        // The same actor's session with the co-articulation gestures; every clip as a folder of PNGs.
        QCOMPARE(test::runCoart({"synth", "session", "--identity", "3", "--seed", "1", "--markers", "--fps", "15",
                                 "--coarticulation", "--out", path("co-session")}).code, 0);
        const QStringList clips = QStringList(gestures_) << "smile-pinch";
        for (const QString& g : clips)
            QVERIFY(toImageFolder(path("co-session/" + g + ".mkv"), path("folders/" + g)) > 10);

        const QString project = path("folders.coart");
        auto w = window(project);
        TrainingWizard* z = openWizard(*w);
        start(z, "gil", "source_image-folders");
        for (const QString& g : gestures_) {
            ui::ClipCapture* c = storeVideo(z, path("folders/" + g)); // the folder chooser answers the folder
            QVERIFY2(c && c->lastCheck() && c->lastCheck()->ok(), qPrintable(g));
            z->next();
        }
        skipSpeech(z);
        // Co-articulation: a smile with a cheek pinch (paper §5.1.1: the mouth corners learn it as one
        // pseudo-muscle), from the session's "smile-pinch" clip.
        QCOMPARE(z->currentId(), int(TrainingWizard::CoarticulationPageId));
        QWidget* co = z->currentPage();
        co->findChild<QComboBox*>("coarticulationFirst")->setCurrentText("smile");
        co->findChild<QComboBox*>("coarticulationSecond")->setCurrentText("cheek-pinch");
        prompts_.answers = {path("folders/smile-pinch")};
        click(co, "chooseClip");
        click(co, "storeClip");
        QVERIFY(z->session().hasClip("smile+cheek-pinch"));
        auto* list = co->findChild<QListWidget*>("coarticulationList");
        QCOMPARE(list->count(), 1);
        QCOMPARE(list->item(0)->text(), QString("smile+cheek-pinch"));
        z->next();
        QCOMPARE(z->currentId(), int(TrainingWizard::ReviewPageId));
        z->next();

        // Regions: the proposal differs from the template; choosing it trains on it, merging on the unions.
        auto* regions = qobject_cast<ui::RegionsPage*>(z->currentPage());
        QVERIFY(regions && regions->hasProposal());
        const FaceTemplate& t = z->session().faceTemplate();
        QVERIFY(!sameMasks(regions->proposal(), t));
        click(regions, "regionsProposal");
        z->next();
        QVERIFY(sameMasks(z->session().trainingTemplate, regions->proposal()));
        z->back();
        click(regions, "regionsMerge");
        z->next();
        const FaceTemplate merged = ui::RegionsPage::merged(t, regions->proposal());
        QVERIFY(sameMasks(z->session().trainingTemplate, merged));
        for (std::size_t j = 0; j < t.regions.size(); ++j) { // each merged region holds both
            const cv::Mat1b m = regionMask(merged.regions[j], t.canonicalSize);
            QCOMPARE(cv::countNonZero(regionMask(t.regions[j], t.canonicalSize) & ~m), 0);
            QCOMPARE(cv::countNonZero(regionMask(regions->proposal().regions[j], t.canonicalSize) & ~m), 0);
        }
        QVERIFY(!sameMasks(merged, t));

        QCOMPARE(z->currentId(), int(TrainingWizard::TrainPageId));
        auto* train = qobject_cast<ui::TrainPage*>(z->currentPage());
        train->folds()->setValue(3);
        click(train, "train");
        QVERIFY(train->isComplete());
        z->next();
        z->accept();

        // The stored model: trained on the merged regions, and with the pseudo-muscle in both mouth corners.
        const db::Project p = db::Project::open(project.toStdString(), db::Project::Access::ReadOnly);
        const auto actor = p.actors().find("gil");
        QVERIFY(actor);
        const ActorModel model = p.models().load(p.models().find(actor->id, "default")->id);
        QVERIFY(sameMasks(model.faceTemplate, merged));
        for (const char* corner : {"mouth-left", "mouth-right"})
            QVERIFY2(hasEntry(model, corner, "smile+cheek-pinch"), corner);
        const Eval e = evaluate(project, "gil");
        qInfo("wizard, image folders + smile+cheek-pinch, merged regions: active-muscle accuracy %.3f, MAE %.3f",
              e.active, e.mae);
        // Measured: 0.945 / 0.021, as `coart train` on the template's regions without the co-articulation clip.
        QVERIFY(e.active >= reference_.active - 0.02);
        QVERIFY(e.mae <= reference_.mae + 0.01);
    }
};

QTEST_MAIN(TestWizard)
#include "test_wizard.moc"
