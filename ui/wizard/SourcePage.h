#pragma once
// SourcePage — where the clips come from: a camera or a live stream (recorded on each page, with a test of the
// picture: face found, too dark, too far, head turned), or footage one has — a video per gesture, one long
// video with marked in/out ranges, or a folder of images per gesture — and whether the actor wears the paper's
// head-frame markers (aligned with them, else with dlib's 68 landmarks).
#include <QWizardPage>

class QButtonGroup;
class QCheckBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace coart::ui {

class TrainingWizard;

class SourcePage : public QWizardPage {
    Q_OBJECT
public:
    explicit SourcePage(TrainingWizard& wizard);
    void initializePage() override;
    bool isComplete() const override;
    bool validatePage() override;

    /// Camera / stream: grabs a second of the live picture and says whether a face is found, and why not.
    void testLiveSource();

private:
    void updateControls();

    TrainingWizard& wizard_;
    QButtonGroup* kind_;
    QLineEdit* longVideo_;
    QPushButton* chooseLong_;
    QLineEdit* live_;
    QPushButton* testLive_;
    QLabel* liveView_;
    QLabel* liveHint_;
    QCheckBox* markers_;
};

} // namespace coart::ui
