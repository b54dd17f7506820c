#pragma once
// TrainPage — trains the actor off the UI thread (ui/ProgressTask.h: progress and Cancel), with ICA (the paper's
// choice) or PCA, and the other settings behind "Advanced". The model is stored only once training has finished,
// in one transaction that also closes the session: a cancel or a failure leaves the project as it was.
#include <QWizardPage>

class QButtonGroup;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QProgressDialog;
class QPushButton;
class QSpinBox;

namespace coart::ui {

class TrainingWizard;

class TrainPage : public QWizardPage {
    Q_OBJECT
public:
    explicit TrainPage(TrainingWizard& wizard);
    void initializePage() override;
    bool isComplete() const override;

    /// Trains and stores the model; false when cancelled or failed (the message is shown on the page).
    bool train();

    QSpinBox* folds() const { return folds_; }
    QLineEdit* modelName() const { return modelName_; }

signals:
    /// Each progress report while training (GUI thread): how far, and the dialog (whose Cancel stops it).
    void trainingProgressed(double fraction, QProgressDialog* dialog);

private:
    TrainingWizard& wizard_;
    QButtonGroup* basis_;
    QGroupBox* advanced_;
    QSpinBox* folds_;
    QLineEdit* modelName_;
    QDoubleSpinBox* variance_;
    QDoubleSpinBox* gate_;
    QPushButton* train_;
    QLabel* status_;
};

} // namespace coart::ui
