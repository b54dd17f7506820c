#include "ui/wizard/WizardScreenshot.h"

#include "core/model/SessionManifest.h"
#include "ui/MainWindow.h"
#include "ui/ProjectDocument.h"
#include "ui/wizard/ClipCapture.h"
#include "ui/wizard/ClipPage.h"
#include "ui/wizard/FramingView.h"
#include "ui/wizard/SourcePage.h"
#include "ui/wizard/TrainPage.h"
#include "ui/wizard/TrainingWizard.h"
#include "ui/wizard/VideoScrubber.h"
#include "ui/wizard/WizardSession.h"

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QThread>
#include <QGroupBox>

namespace coart::ui {

QStringList wizardScreenshotPages()
{
    return {"actor",  "source",         "source-live", "neutral", "GESTURE", "GESTURE-live",
            "coarticulation", "review", "regions", "train",   "report"};
}

namespace {

QImage grab(TrainingWizard& z)
{
    QApplication::processEvents();
    return z.grab().toImage();
}

const SessionClip* clipOf(const SessionManifest& session, const std::string& gesture)
{
    const auto it = std::find_if(session.clips.begin(), session.clips.end(),
                                 [&](const SessionClip& k) { return k.gesture == gesture; });
    return it != session.clips.end() ? &*it : nullptr;
}

/// Stores clip `k` of the session on `page` as a user would: its video opened in the page's scrubber, then Store
/// (which checks it). False with `error` set when the video cannot be opened or nothing was stored.
bool storeFromVideo(ClipPage& page, const SessionManifest& session, const SessionClip& k, QString& error)
{
    ClipCapture* capture = page.capture();
    try {
        capture->scrubber()->open(QString::fromStdString(session.clipPath(k).string()));
    } catch (const std::exception& e) {
        error = QString::fromStdString(k.name) + ": " + e.what();
        return false;
    }
    capture->refresh();
    if (!capture->store()) {
        error = QString::fromStdString(k.name) + ": the clip was not stored";
        return false;
    }
    return true;
}

/// Runs the event loop until `view` has shown its first frame and then `seconds` more have gone (a video played in
/// real time is then at that moment of the clip), or 20 s in all.
void watch(const FramingView& view, double seconds)
{
    QElapsedTimer clock, shown;
    clock.start();
    while (clock.elapsed() < 20000 && (view.framesShown() == 0 || shown.elapsed() < seconds * 1000)) {
        if (view.framesShown() > 0 && !shown.isValid())
            shown.start();
        QApplication::processEvents();
        QThread::msleep(10);
    }
}

/// The live picture of a camera or stream (there may be no camera): the session's clip of the gesture on the page,
/// played in real time, stands in for the actor in front of it. `page` is "source" (the neutral clip, a second
/// in) or a gesture: the neutral face is first stored from its video (a session may mix sources), then the Source
/// page is switched to the stream, and the gesture's page is grabbed before its recording, with the stream at the
/// gesture's peak. The wizard is on the Source page when called.
QImage liveScreenshot(TrainingWizard& z, const QString& page, const SessionManifest& session, QString& error)
{
    const std::string gesture = page == "source" ? "neutral" : page.toStdString();
    const SessionClip* neutral = clipOf(session, "neutral");
    const SessionClip* shown = clipOf(session, gesture);
    if (!neutral || !shown) {
        error = "--wizard-page " + page + "-live: the session has no " +
                QString::fromStdString(neutral ? gesture : "neutral") + " clip";
        return {};
    }
    const auto source = [&] { return qobject_cast<SourcePage*>(z.currentPage()); };
    const auto stream = [&] {
        source()->findChild<QLineEdit*>("liveSpec")->setText(QString::fromStdString(session.clipPath(*shown).string()));
        source()->findChild<QAbstractButton*>("source_stream")->click();
    };
    if (page == "source") {
        stream();
        watch(*source()->framing(), 1);
        return grab(z);
    }
    source()->findChild<QAbstractButton*>("source_videos")->click();
    z.next();
    auto* clipPage = qobject_cast<ClipPage*>(z.currentPage());
    if (!storeFromVideo(*clipPage, session, *neutral, error))
        return {};
    z.back();
    stream();
    z.next();
    while (clipPage && clipPage->gesture() != gesture) {
        z.next();
        clipPage = qobject_cast<ClipPage*>(z.currentPage());
    }
    if (!clipPage) {
        error = "--wizard-page " + page + "-live: the wizard has no page for " + page;
        return {};
    }
    const int peak = shown->bounded ? shown->bounded->last : shown->frames * 3 / 4;
    watch(*clipPage->capture()->framing(), peak / std::max(shown->fps, 1.0));
    return grab(z);
}

} // namespace

QImage wizardScreenshot(MainWindow& window, const QString& page, const QString& sessionDir, const QString& actor,
                        QString& error)
{
    TrainingWizard* z = window.openTrainingWizard(actor);
    if (!z) {
        error = "the training wizard needs a writable PROJECT";
        return {};
    }
    z->setAttribute(Qt::WA_DontShowOnScreen);
    z->resize(900, 680);
    const auto at = [&](int id) { return z->currentId() == id; };
    const std::vector<std::string>& gestures = z->clipGestures();
    const std::string base = (page.endsWith("-live") ? page.chopped(5) : page).toStdString();
    const bool gesturePage = std::find(gestures.begin(), gestures.end(), base) != gestures.end();
    if (!gesturePage && !wizardScreenshotPages().contains(page)) {
        error = "--wizard-page " + page + ": expected " + wizardScreenshotPages().join(", ") +
                " (GESTURE: a gesture of the template)";
        return {};
    }
    if (page == "actor")
        return grab(*z);
    SessionManifest session;
    try {
        session = loadSessionManifest((sessionDir + "/manifest.json").toStdString());
    } catch (const std::exception& e) {
        error = QString("--wizard-session: ") + e.what();
        return {};
    }
    z->next();
    z->currentPage()->findChild<QCheckBox*>("markers")->setChecked(session.markers);
    if (page == "source")
        return grab(*z);
    if (page.endsWith("-live"))
        return liveScreenshot(*z, page.chopped(5), session, error);
    z->next();
    // Each clip page in turn: the session's clip of that gesture chosen and stored (a gesture it lacks is skipped).
    while (auto* clipPage = qobject_cast<ClipPage*>(z->currentPage())) {
        const int c = session.clipIndex(clipPage->gesture());
        const SessionClip* clip = clipOf(session, clipPage->gesture());
        if (c < 0 && !clip) {
            z->next();
            continue;
        }
        if (!storeFromVideo(*clipPage, session, clip ? *clip : session.clips[std::size_t(c)], error))
            return {};
        ClipCapture* capture = clipPage->capture();
        if (clipPage->gesture() == page.toStdString()) {
            // The gesture at its peak, as the check found it.
            const auto& check = capture->lastCheck();
            capture->scrubber()->showFrame(check && check->bounded ? check->bounded->last : capture->scrubber()->frameCount() / 2);
            return grab(*z);
        }
        z->next();
    }
    while (!at(TrainingWizard::CoarticulationPageId) && z->currentId() != -1)
        z->next();
    if (page == "coarticulation")
        return grab(*z);
    for (const auto& [name, id] : {std::pair{"review", int(TrainingWizard::ReviewPageId)},
                                   {"regions", int(TrainingWizard::RegionsPageId)},
                                   {"train", int(TrainingWizard::TrainPageId)}}) {
        z->next();
        if (!at(id)) {
            error = QString("the wizard did not reach the %1 page").arg(name);
            return {};
        }
        if (page == name) {
            if (id == TrainingWizard::TrainPageId)
                z->currentPage()->findChild<QGroupBox*>("advanced")->setChecked(true);
            return grab(*z);
        }
    }
    auto* train = qobject_cast<TrainPage*>(z->currentPage());
    if (!train->train()) {
        error = "training failed";
        return {};
    }
    z->next();
    return grab(*z);
}

} // namespace coart::ui
