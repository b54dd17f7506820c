#pragma once
// ClipPage — one page of the training wizard per clip to record or mark: the neutral face, each gesture of the
// project's template, then a sentence read aloud (speech, core/model/SpeechGesture.h). The instruction (the
// template's), a reference picture of the gesture at its peak rendered by the synthetic actor, and the
// ClipCapture that records or marks it, checks it and redoes it.
#include <QWizardPage>

#include <string>

class QLabel;

namespace coart::ui {

class ClipCapture;
class TrainingWizard;

class ClipPage : public QWizardPage {
    Q_OBJECT
public:
    ClipPage(TrainingWizard& wizard, const std::string& gesture);
    void initializePage() override;
    /// The neutral page needs its clip; a gesture may be left out (its regions then stay untrained).
    bool isComplete() const override;

    const std::string& gesture() const { return gesture_; }
    ClipCapture* capture() const { return capture_; }

private:
    TrainingWizard& wizard_;
    std::string gesture_;
    QLabel* picture_;
    ClipCapture* capture_;
};

} // namespace coart::ui
