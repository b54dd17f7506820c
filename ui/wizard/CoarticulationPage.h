#pragma once
// CoarticulationPage — optional co-articulation gestures (paper §5.1.1): two of the template's gestures made
// together ("smile+cheek-pinch") are trained as one pseudo-muscle of the regions they share. Pick the two, then
// record or mark the clip as on any gesture page; add as many as wanted, or none.
#include <QWizardPage>

class QComboBox;
class QLabel;
class QListWidget;

namespace coart::ui {

class ClipCapture;
class TrainingWizard;

class CoarticulationPage : public QWizardPage {
    Q_OBJECT
public:
    explicit CoarticulationPage(TrainingWizard& wizard);
    void initializePage() override;

    /// Selects the co-articulation gesture "first+second" for the capture below.
    void choose(const QString& first, const QString& second);
    ClipCapture* capture() const { return capture_; }

private:
    void updateList();

    TrainingWizard& wizard_;
    QComboBox* first_;
    QComboBox* second_;
    QListWidget* list_;
    ClipCapture* capture_;
};

} // namespace coart::ui
