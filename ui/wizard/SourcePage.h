#pragma once
// SourcePage — where the clips come from: a camera or a live stream (recorded on each page; while it is chosen
// here its picture shows continuously with a face-found indicator and hints: too dark, too far, head turned), or
// footage one has — a video per gesture, one long
// video with marked in/out ranges, or a folder of images per gesture — and whether the actor wears the paper's
// head-frame markers (aligned with them, else with dlib's 68 landmarks).
#include <QWizardPage>

class QButtonGroup;
class QCheckBox;
class QLineEdit;
class QPushButton;

namespace coart::ui {

class FramingView;
class TrainingWizard;

class SourcePage : public QWizardPage {
    Q_OBJECT
public:
    explicit SourcePage(TrainingWizard& wizard);
    void initializePage() override;
    bool isComplete() const override;
    bool validatePage() override;

    /// Camera / stream: (re)starts the live picture on the chosen source and aligner (the "Show the picture"
    /// button: after plugging a camera in or editing the pipeline).
    void showLivePicture();
    FramingView* framing() const { return framing_; }

protected:
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    void updateControls();
    /// The live picture runs while the page is shown with a camera or stream chosen (only starts or stops it).
    void updatePicture();
    std::string liveSpec() const;

    TrainingWizard& wizard_;
    QButtonGroup* kind_;
    QLineEdit* longVideo_;
    QPushButton* chooseLong_;
    QLineEdit* live_;
    QPushButton* testLive_;
    FramingView* framing_;
    QCheckBox* markers_;
};

} // namespace coart::ui
