#include "ui/wizard/ClipPage.h"

#include "core/Error.h"
#include "core/model/SessionBuilder.h"
#include "core/model/SpeechGesture.h"
#include "core/synth/GesturePicture.h"
#include "ui/ImageConvert.h"
#include "ui/wizard/ClipCapture.h"
#include "ui/wizard/TrainingWizard.h"
#include "ui/wizard/WizardSession.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace coart::ui {

namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }
}

ClipPage::ClipPage(TrainingWizard& wizard, const std::string& gesture) : wizard_(wizard), gesture_(gesture)
{
    WizardSession& s = wizard.session();
    const FaceTemplate& t = s.faceTemplate();
    const int g = t.gestureIndex(gesture);
    const int number = g + 1, count = static_cast<int>(t.gestures.size());
    if (gesture == "neutral") {
        setTitle(tr("The neutral face"));
        setSubTitle(tr("Relax the face and hold still for a few seconds, looking into the camera. Every gesture is "
                       "measured against this face."));
    } else if (gesture == kSpeechGesture) {
        // Two of the Harvard sentences (IEEE 1969), phonetically balanced: their sounds come in about the
        // proportions of everyday English, so the lips and the jaw go through their usual shapes in a few seconds.
        setTitle(tr("Read a sentence aloud"));
        setSubTitle(tr("Read aloud at your normal pace, from the neutral face and back to it: \u201cThe birch canoe "
                       "slid on the smooth planks. Glue the sheet to the dark blue background.\u201d Your character "
                       "then talks when you talk, instead of smiling."));
    } else {
        setTitle(tr("Gesture %1 of %2: %3").arg(number).arg(count).arg(q(gesture)));
        const std::string instruction = t.gestures[std::size_t(g)].instruction;
        setSubTitle(tr("%1 Start from the neutral face, go to the peak and hold it.")
                        .arg(instruction.empty() ? tr("Make the gesture shown.") : q(instruction)));
    }
    picture_ = new QLabel;
    picture_->setObjectName("referencePicture");
    picture_->setAlignment(Qt::AlignTop | Qt::AlignHCenter);
    picture_->setToolTip(tr("The synthetic actor at the gesture's peak"));
    try {
        const std::vector<int> muscles = gesture == kSpeechGesture ? speechMuscles(t)
                                         : g >= 0                  ? t.gestures[std::size_t(g)].muscles
                                                                   : std::vector<int>{};
        picture_->setPixmap(QPixmap::fromImage(toQImage(gesturePicture(t, muscles, {180, 225}))));
    } catch (const Error& e) {
        picture_->setText(q(e.what()));
    }
    capture_ = new ClipCapture(s, wizard.prompts(), gesture);
    auto* left = new QVBoxLayout;
    left->addWidget(picture_);
    auto* caption = new QLabel(gesture == "neutral"        ? tr("at rest")
                               : gesture == kSpeechGesture ? tr("the widest opening")
                                                           : tr("at its peak"));
    caption->setAlignment(Qt::AlignHCenter);
    left->addWidget(caption);
    left->addStretch(1);
    auto* layout = new QHBoxLayout(this);
    layout->addLayout(left);
    layout->addWidget(capture_, 1);
    connect(capture_, &ClipCapture::stored, this, &ClipPage::completeChanged);
}

void ClipPage::initializePage() { capture_->refresh(); }

bool ClipPage::isComplete() const { return gesture_ != "neutral" || wizard_.session().hasClip("neutral"); }

} // namespace coart::ui
