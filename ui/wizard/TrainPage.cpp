#include "ui/wizard/TrainPage.h"

#include "ui/ProgressTask.h"
#include "ui/wizard/TrainingWizard.h"
#include "ui/wizard/WizardSession.h"

#include <QButtonGroup>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <atomic>

namespace coart::ui {

namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }
}

TrainPage::TrainPage(TrainingWizard& wizard) : wizard_(wizard)
{
    setTitle(tr("Train"));
    setSubTitle(tr("Learns every region's muscle signatures from the clips (paper §5). It runs in the background; "
                   "Cancel leaves the project as it was."));
    basis_ = new QButtonGroup(this);
    auto* ica = new QRadioButton(tr("&ICA — independent components (the paper's choice)"));
    ica->setObjectName("basisIca");
    auto* pca = new QRadioButton(tr("&PCA — principal components"));
    pca->setObjectName("basisPca");
    basis_->addButton(ica, static_cast<int>(BasisKind::Ica));
    basis_->addButton(pca, static_cast<int>(BasisKind::Pca));
    ica->setChecked(true);

    advanced_ = new QGroupBox(tr("&Advanced"));
    advanced_->setObjectName("advanced");
    advanced_->setCheckable(true);
    advanced_->setChecked(false);
    auto* inner = new QWidget;
    auto* form = new QFormLayout(inner);
    const BasisOptions defaults;
    folds_ = new QSpinBox;
    folds_->setObjectName("folds");
    folds_->setRange(0, 10);
    folds_->setValue(ActorTrainingOptions{}.crossValidationFolds);
    folds_->setToolTip(tr("Cross-validation folds for the report (every n-th frame of each gesture and of the neutral clip held out in turn; 0: none)"));
    modelName_ = new QLineEdit("default");
    modelName_->setObjectName("modelName");
    variance_ = new QDoubleSpinBox;
    variance_->setObjectName("varianceToKeep");
    variance_->setRange(0.5, 0.999);
    variance_->setSingleStep(0.01);
    variance_->setDecimals(3);
    variance_->setValue(defaults.varianceToKeep);
    gate_ = new QDoubleSpinBox;
    gate_->setObjectName("gateSigmas");
    gate_->setRange(1, 20);
    gate_->setValue(defaults.gateSigmas);
    form->addRow(tr("Model name:"), modelName_);
    form->addRow(tr("Cross-validation folds:"), folds_);
    form->addRow(tr("Variance kept by the basis:"), variance_);
    form->addRow(tr("Neutral gate (σ):"), gate_);
    auto* box = new QVBoxLayout(advanced_);
    box->addWidget(inner);
    inner->setVisible(false);
    connect(advanced_, &QGroupBox::toggled, inner, &QWidget::setVisible);

    train_ = new QPushButton(tr("&Train"));
    train_->setObjectName("train");
    status_ = new QLabel;
    status_->setObjectName("trainStatus");
    status_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(ica);
    layout->addWidget(pca);
    layout->addWidget(advanced_);
    layout->addWidget(train_, 0, Qt::AlignLeft);
    layout->addWidget(status_);
    layout->addStretch(1);
    connect(train_, &QPushButton::clicked, this, [this] { train(); });
}

void TrainPage::initializePage()
{
    const WizardSession& s = wizard_.session();
    status_->setText(s.model() ? tr("Trained.")
                               : tr("%1 clips are ready. Press Train.").arg(s.loadedClips().size()));
    emit completeChanged();
}

bool TrainPage::isComplete() const { return wizard_.session().modelId() > 0 && wizard_.session().model().has_value(); }

bool TrainPage::train()
{
    WizardSession& s = wizard_.session();
    ActorTrainingOptions& o = s.trainingOptions;
    o.basis.kind = static_cast<BasisKind>(basis_->checkedId());
    o.basis.varianceToKeep = variance_->value();
    o.basis.gateSigmas = gate_->value();
    o.crossValidationFolds = folds_->value();
    s.modelName = modelName_->text().trimmed().isEmpty() ? "default" : modelName_->text().trimmed().toStdString();
    std::atomic<bool> cancelled{false};
    ProgressTask task(this, tr("Training %1…").arg(q(s.actor)));
    connect(&task, &ProgressTask::progressed, this, [this](qint64 done, qint64 total, QProgressDialog* dialog) {
        emit trainingProgressed(total > 0 ? double(done) / double(total) : 0.0, dialog);
    });
    const ProgressTask::Result r = task.run([&](const StepProgress& progress) {
        s.train([&](double f, const std::string&) {
            const bool go = progress(static_cast<long long>(f * 1000), 1000);
            cancelled = cancelled || !go;
            return go;
        });
    });
    if (cancelled || r.outcome == ProgressTask::Outcome::Cancelled) {
        status_->setText(tr("Cancelled: nothing was stored."));
        return false;
    }
    if (r.outcome == ProgressTask::Outcome::Failed) {
        status_->setText(QString("<span style='color:#b00'>%1</span>").arg(tr("Training failed: %1").arg(r.error).toHtmlEscaped()));
        return false;
    }
    try {
        s.storeModel();
    } catch (const std::exception& e) {
        status_->setText(QString("<span style='color:#b00'>%1</span>").arg(tr("Cannot store the model: %1").arg(q(e.what())).toHtmlEscaped()));
        return false;
    }
    const auto& summary = s.model()->report["summary"];
    status_->setText(summary.contains("cross_validation")
                         ? tr("Trained and stored as \"%1\": held-out accuracy %2, actuation error %3.")
                               .arg(q(s.modelName))
                               .arg(summary["cross_validation"]["accuracy"].get<double>(), 0, 'f', 2)
                               .arg(summary["cross_validation"]["actuation_mae"].get<double>(), 0, 'f', 2)
                         : tr("Trained and stored as \"%1\".").arg(q(s.modelName)));
    emit completeChanged();
    return true;
}

} // namespace coart::ui
