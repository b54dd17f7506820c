#include "ui/wizard/ActorPage.h"

#include "ui/Counted.h"
#include "ui/ProjectDocument.h"
#include "ui/StudioPrompts.h"
#include "ui/wizard/TrainingWizard.h"
#include "ui/wizard/WizardSession.h"

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

namespace coart::ui {

ActorPage::ActorPage(TrainingWizard& wizard, const QString& actor) : wizard_(wizard)
{
    setTitle(tr("Who is training?"));
    setSubTitle(tr("A new actor, or one of the project's to retrain or to extend with more gestures."));
    name_ = new QComboBox;
    name_->setObjectName("actorName");
    name_->setEditable(true);
    name_->setInsertPolicy(QComboBox::NoInsert);
    name_->lineEdit()->setPlaceholderText(tr("The actor's name"));
    for (const auto& a : wizard.session().document().project().actors().list())
        name_->addItem(QString::fromStdString(a.name));
    name_->setCurrentText(actor);
    about_ = new QLabel;
    about_->setObjectName("actorAbout");
    about_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Actor:")));
    layout->addWidget(name_);
    layout->addWidget(about_);
    layout->addStretch(1);
    connect(name_, &QComboBox::currentTextChanged, this, [this] {
        const auto& p = wizard_.session().document().project();
        const auto a = p.actors().find(name_->currentText().trimmed().toStdString());
        about_->setText(!a ? tr("A new actor.")
                           : tr("%1 has %2; a new session adds to them (a model of the same name is replaced).")
                                 .arg(name_->currentText(),
                                      counted(static_cast<qint64>(p.models().list(a->id).size()),
                                              tr("%1 trained model"), tr("%1 trained models"))));
        emit completeChanged();
    });
}

void ActorPage::initializePage() { emit name_->currentTextChanged(name_->currentText()); }

bool ActorPage::isComplete() const { return !name_->currentText().trimmed().isEmpty(); }

bool ActorPage::validatePage()
{
    WizardSession& s = wizard_.session();
    const std::string name = name_->currentText().trimmed().toStdString();
    if (s.started() && name != s.actor) { // a session already begun in this wizard keeps its actor
        wizard_.prompts().showError(tr("Actor"), tr("this session's clips are stored for %1: open a new Training "
                                                     "Session for %2").arg(QString::fromStdString(s.actor),
                                                                           QString::fromStdString(name)));
        return false;
    }
    if (s.started())
        return true;
    s.actor = name;
    resumed_ = false;
    const auto& p = s.document().project();
    const auto actor = p.actors().find(name);
    if (!actor)
        return true;
    std::optional<db::WizardSession> open;
    try {
        open = db::unfinishedWizardSession(p, actor->id);
    } catch (const std::exception& e) {
        wizard_.prompts().showError(tr("Cannot resume"), QString::fromStdString(e.what()));
        return true;
    }
    if (!open)
        return true;
    const auto clips = p.clips().list(open->session);
    if (wizard_.prompts().confirm(tr("Resume the session?"),
                                  tr("%1 has an unfinished training session (%2) with %3 stored. Resume it?")
                                      .arg(QString::fromStdString(name), QString::fromStdString(open->name),
                                           counted(static_cast<qint64>(clips.size()), tr("%1 clip"), tr("%1 clips"))))) {
        s.resume(*open);
        resumed_ = true;
    }
    return true;
}

int ActorPage::nextId() const
{
    return resumed_ ? wizard_.firstMissingClipPage() : TrainingWizard::SourcePageId;
}

} // namespace coart::ui
