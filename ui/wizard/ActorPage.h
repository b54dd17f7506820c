#pragma once
// ActorPage — the training wizard's first page: a new actor, or one of the project's to retrain or extend. An
// actor with an unfinished wizard session is offered a resume (db/WizardSessions.h).
#include <QWizardPage>

class QComboBox;
class QLabel;

namespace coart::ui {

class TrainingWizard;

class ActorPage : public QWizardPage {
    Q_OBJECT
public:
    ActorPage(TrainingWizard& wizard, const QString& actor);
    void initializePage() override;
    bool isComplete() const override;
    bool validatePage() override;
    int nextId() const override;

private:
    TrainingWizard& wizard_;
    QComboBox* name_;
    QLabel* about_;
    bool resumed_ = false;
};

} // namespace coart::ui
