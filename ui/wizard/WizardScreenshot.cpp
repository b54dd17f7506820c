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
    return {"actor", "source", "source-live", "neutral", "GESTURE", "coarticulation", "review", "regions", "train", "report"};
}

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
    const auto grab = [&] {
        QApplication::processEvents();
        return z->grab().toImage();
    };
    const auto at = [&](int id) { return z->currentId() == id; };
    const std::vector<std::string>& gestures = z->clipGestures();
    const bool gesturePage = std::find(gestures.begin(), gestures.end(), page.toStdString()) != gestures.end();
    if (!gesturePage && !wizardScreenshotPages().contains(page)) {
        error = "--wizard-page " + page + ": expected " + wizardScreenshotPages().join(", ") + " (GESTURE: a gesture of the template)";
        return {};
    }
    if (page == "actor")
        return grab();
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
        return grab();
    if (page == "source-live") {
        // A live stream: the session's neutral clip played in real time stands in for a camera (there may be none),
        // shown continuously with its face-found indicator; grabbed once a second of it has been looked at.
        auto* source = qobject_cast<SourcePage*>(z->currentPage());
        const auto neutral = std::find_if(session.clips.begin(), session.clips.end(),
                                          [](const SessionClip& k) { return k.gesture == "neutral"; });
        if (!source || neutral == session.clips.end()) {
            error = "--wizard-page source-live: the session has no neutral clip";
            return {};
        }
        source->findChild<QLineEdit*>("liveSpec")->setText(QString::fromStdString(session.clipPath(*neutral).string()));
        source->findChild<QAbstractButton*>("source_stream")->click();
        QElapsedTimer clock;
        clock.start();
        while (source->framing()->framesShown() < 12 && clock.elapsed() < 20000) {
            QApplication::processEvents();
            QThread::msleep(10);
        }
        return grab();
    }
    z->next();
    // Each clip page in turn: the session's clip of that gesture chosen and stored (a gesture it lacks is skipped).
    while (auto* clipPage = qobject_cast<ClipPage*>(z->currentPage())) {
        const int c = session.clipIndex(clipPage->gesture());
        const auto clip = std::find_if(session.clips.begin(), session.clips.end(),
                                       [&](const SessionClip& k) { return k.gesture == clipPage->gesture(); });
        if (c < 0 && clip == session.clips.end()) {
            z->next();
            continue;
        }
        const SessionClip& k = clip != session.clips.end() ? *clip : session.clips[std::size_t(c)];
        ClipCapture* capture = clipPage->capture();
        try {
            capture->scrubber()->open(QString::fromStdString(session.clipPath(k).string()));
        } catch (const std::exception& e) {
            error = QString::fromStdString(k.name) + ": " + e.what();
            return {};
        }
        capture->refresh();
        if (!capture->store()) {
            error = QString::fromStdString(k.name) + ": the clip was not stored";
            return {};
        }
        if (clipPage->gesture() == page.toStdString()) {
            // The gesture at its peak, as the check found it.
            const auto& check = capture->lastCheck();
            capture->scrubber()->showFrame(check && check->bounded ? check->bounded->last : capture->scrubber()->frameCount() / 2);
            return grab();
        }
        z->next();
    }
    while (!at(TrainingWizard::CoarticulationPageId) && z->currentId() != -1)
        z->next();
    if (page == "coarticulation")
        return grab();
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
            return grab();
        }
    }
    auto* train = qobject_cast<TrainPage*>(z->currentPage());
    if (!train->train()) {
        error = "training failed";
        return {};
    }
    z->next();
    return grab();
}

} // namespace coart::ui
