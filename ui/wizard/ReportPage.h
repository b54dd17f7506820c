#pragma once
// ReportPage — what training learnt: per muscle (and pseudo-muscle) the cross-validated accuracy and level error
// (folds are contiguous blocks of each gesture, so neighbouring frames never sit on both sides), each gesture's
// actuation curve under the model, and the weak gestures flagged with a button back to their page to redo them.
// "Open live preview" hands the model over (TrainingWizard::openLivePreview).
#include <QStringList>
#include <QWizardPage>

class QLabel;
class QTableWidget;
class QVBoxLayout;

namespace coart::ui {

class ActuationPlot;
class TrainingWizard;

class ReportPage : public QWizardPage {
    Q_OBJECT
public:
    explicit ReportPage(TrainingWizard& wizard);
    void initializePage() override;

    /// The gestures flagged weak, with why (one line each).
    const QStringList& weakGestures() const { return weak_; }
    QTableWidget* table() const { return table_; }
    ActuationPlot* plot() const { return plot_; }

    /// A gesture is weak when its check warned, or when one of its entries' held-out accuracy is below this.
    /// Measured on the synthetic actor (identity 3, 15 fps, 3 folds): good gestures 0.27 (eye-blink, whose
    /// closure holds few states) to 1.00; a gesture recorded with no motion, 0.00.
    static constexpr double kWeakAccuracy = 0.2;

private:
    TrainingWizard& wizard_;
    QLabel* summary_;
    QTableWidget* table_;
    ActuationPlot* plot_;
    QVBoxLayout* redo_;
    QStringList weak_;
};

} // namespace coart::ui
