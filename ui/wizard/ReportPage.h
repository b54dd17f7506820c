#pragma once
// ReportPage — what training learnt: per muscle (and pseudo-muscle) the cross-validated accuracy and level error
// (core/train/CrossValidation.h: every F-th frame held out in turn and read by a model trained without it, scored
// as `coart eval` scores a performance, so the figures predict how the model does on a new one), each gesture's
// actuation curve under the model, and the weak gestures flagged with a button back to their page to redo them.
// A legend under the table says what each column means. "Open live preview" hands the model over
// (TrainingWizard::openLivePreview).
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
    /// The lines that explain the table's columns.
    QLabel* legend() const { return legend_; }
    ActuationPlot* plot() const { return plot_; }

    /// A gesture is weak when its check warned, or when one of its entries' held-out accuracy is below this.
    /// Measured on the synthetic actor (identity 3, 15 fps, 3 folds, core/train/CrossValidation.h's scoring): good
    /// gestures 0.62 to 1.00; a gesture recorded with no motion, 0.00.
    static constexpr double kWeakAccuracy = 0.2;

private:
    TrainingWizard& wizard_;
    QLabel* summary_;
    QTableWidget* table_;
    QLabel* legend_;
    ActuationPlot* plot_;
    QVBoxLayout* redo_;
    QStringList weak_;
};

} // namespace coart::ui
