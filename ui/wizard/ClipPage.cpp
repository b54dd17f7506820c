#include "ui/wizard/ClipPage.h"

#include "core/Error.h"
#include "core/model/SessionBuilder.h"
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
        const std::vector<int> muscles = g >= 0 ? t.gestures[std::size_t(g)].muscles : std::vector<int>{};
        picture_->setPixmap(QPixmap::fromImage(toQImage(gesturePicture(t, muscles, {180, 225}))));
    } catch (const Error& e) {
        picture_->setText(q(e.what()));
    }
    capture_ = new ClipCapture(s, wizard.prompts(), gesture);
    auto* left = new QVBoxLayout;
    left->addWidget(picture_);
    auto* caption = new QLabel(gesture == "neutral" ? tr("at rest") : tr("at its peak"));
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
