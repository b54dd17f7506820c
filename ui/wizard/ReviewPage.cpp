#include "ui/ProjectDocument.h"
#include "ui/wizard/ReviewPage.h"

#include "core/model/SpeechGesture.h"
#include "ui/Counted.h"
#include "ui/ImageConvert.h"
#include "ui/ProgressTask.h"
#include "ui/StudioPrompts.h"
#include "ui/wizard/RangeTimeline.h"
#include "ui/wizard/TrainingWizard.h"
#include "ui/wizard/WizardSession.h"

#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>

namespace coart::ui {

namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }
}

ReviewPage::ReviewPage(TrainingWizard& wizard) : wizard_(wizard)
{
    setTitle(tr("Review the clips"));
    setSubTitle(tr("Each gesture is used from its first non-neutral frame (onset) to its first frame at the peak. "
                   "Drag an end to correct it."));
    summary_ = new QLabel;
    summary_->setObjectName("reviewSummary");
    summary_->setWordWrap(true);
    auto* inner = new QWidget;
    rows_ = new QVBoxLayout(inner);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setWidget(inner);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(summary_);
    layout->addWidget(scroll, 1);
}

void ReviewPage::initializePage()
{
    WizardSession& s = wizard_.session();
    while (QLayoutItem* item = rows_->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    timelines_.clear();
    if (!s.loaded()) {
        QString error;
        try {
            const SessionManifest manifest = s.exportSession();
            ProgressTask task(this, tr("Aligning every clip…"));
            const ProgressTask::Result r = task.run([&](const StepProgress& progress) {
                s.load(manifest, [&](double f, const std::string&) { return progress(static_cast<long long>(f * 1000), 1000); });
            });
            if (r.outcome != ProgressTask::Outcome::Done)
                error = r.outcome == ProgressTask::Outcome::Failed ? r.error : tr("cancelled");
        } catch (const std::exception& e) {
            error = q(e.what());
        }
        if (!error.isEmpty()) {
            summary_->setText(QString("<span style='color:#b00'>%1</span>").arg(tr("The session cannot be loaded: %1").arg(error).toHtmlEscaped()));
            emit completeChanged();
            return;
        }
    }
    const auto& clips = s.loadedClips();
    int gestures = 0, warnings = 0;
    for (std::size_t i = 0; i < clips.size(); ++i) {
        const TrainingClip& c = clips[i];
        const ClipLoadReport& rep = s.loadReport()[i];
        if (c.gesture == "neutral") {
            timelines_.push_back(nullptr);
            rows_->addWidget(new QLabel(tr("<b>neutral</b>: %1 frames, face found in %2").arg(rep.frames).arg(rep.found)));
            continue;
        }
        ++gestures;
        const GestureCheckResult& check = s.checks()[i];
        QString head = tr("<b>%1</b>: %2 frames, face found in %3").arg(q(c.gesture)).arg(rep.frames).arg(rep.found);
        if (!check.ok()) {
            ++warnings;
            head += QString(" — <span style='color:#b60'>⚠ %1</span>").arg(q(check.warning).toHtmlEscaped());
        }
        auto* label = new QLabel(head);
        label->setWordWrap(true);
        rows_->addWidget(label);
        auto* timeline = new RangeTimeline;
        timeline->setObjectName(QString("timeline_%1").arg(q(c.gesture)));
        std::vector<QImage> thumbs;
        for (const cv::Mat& m : c.canonical)
            thumbs.push_back(m.empty() ? QImage() : toQImage(m).scaledToHeight(72));
        timeline->setClip(check.energy, thumbs);
        rows_->addWidget(timeline);
        timelines_.push_back(timeline);
        if (c.gesture == kSpeechGesture) {
            // Speech is not one gesture with an onset and a peak: every frame in which a region stands out of
            // its neutral noise is a sample (core/train/SpeechSamples.h), so there is no range to drag.
            label->setText(head + tr(" — every frame in which the mouth moves is used"));
            timeline->setWholeClip(true);
            continue;
        }
        const auto range = c.range ? c.range : check.bounded;
        if (range)
            timeline->setRange(*range);
        connect(timeline, &RangeTimeline::rangeEdited, this, [this, i](FrameRange r) {
            try {
                wizard_.session().setManualRange(i, r);
            } catch (const std::exception& e) {
                wizard_.prompts().showError(tr("Cannot set the range"), q(e.what()));
            }
        });
    }
    rows_->addStretch(1);
    summary_->setText(gestures == 0 ? tr("No gesture is stored yet: go back and record or mark at least one.")
                      : warnings == 0
                          ? counted(gestures, tr("%1 gesture clip, good."), tr("%1 gesture clips, all good."))
                          : tr("%1; %2 with a warning (go back to redo, or train anyway).")
                                .arg(counted(gestures, tr("%1 gesture clip"), tr("%1 gesture clips")))
                                .arg(warnings));
    emit completeChanged();
}

bool ReviewPage::isComplete() const
{
    const WizardSession& s = wizard_.session();
    if (!s.loaded())
        return false;
    for (const TrainingClip& c : s.loadedClips())
        if (c.gesture != "neutral")
            return true;
    return false;
}

} // namespace coart::ui
