#include "ui/commands/WizardCommands.h"

#include "db/Project.h"
#include "ui/ProjectDocument.h"

namespace coart::ui {

StoreWizardClipCommand::StoreWizardClipCommand(ProjectDocument& document, long long session, std::string actor,
                                               nlohmann::json state, std::string gesture, std::filesystem::path file,
                                               VideoInfo info)
    : DocumentCommand(document, QObject::tr("Store the %1 of %2")
                                    .arg(QString::fromStdString(gesture), QString::fromStdString(actor))),
      session_(session), actor_(std::move(actor)), gesture_(std::move(gesture)), state_(std::move(state)),
      file_(std::move(file)), info_(info)
{
}

void StoreWizardClipCommand::apply()
{
    if (!step_)
        step_ = db::storeWizardClipStep(project(), session_, actor_, state_, gesture_, gesture_, file_, info_);
    else
        db::redoWizardClipStep(project(), *step_);
    // An actor, a session and clips: the tree and every list of actors and clips reload.
    document_.contentsChanged();
}

void StoreWizardClipCommand::revert()
{
    db::undoWizardClipStep(project(), *step_);
    document_.contentsChanged();
}

TrainActorCommand::TrainActorCommand(ProjectDocument& document, long long session, const std::string& actor,
                                     ActorModel model, std::string modelName)
    : DocumentCommand(document, QObject::tr("Train actor %1").arg(QString::fromStdString(actor))), session_(session),
      model_(std::move(model)), modelName_(std::move(modelName))
{
}

void TrainActorCommand::apply()
{
    if (!step_) {
        step_ = db::finishWizardSession(project(), session_, model_, modelName_);
        model_ = ActorModel{};
    } else {
        db::redoWizardTrainStep(project(), *step_);
    }
    // A model added or rewritten, a session finished: every list of actors and models reloads.
    document_.contentsChanged();
}

void TrainActorCommand::revert()
{
    db::undoWizardTrainStep(project(), *step_);
    document_.contentsChanged();
}

SetClipRangeCommand::SetClipRangeCommand(ProjectDocument& document, db::GestureRange range, const QString& text)
    : DocumentCommand(document, text), after_(std::move(range))
{
    for (const db::GestureRange& r : document.project().clips().ranges(after_.clip))
        if (r.kind == db::GestureRange::Kind::Manual && r.gesture == after_.gesture)
            before_ = r;
}

void SetClipRangeCommand::apply()
{
    project().clips().setRange(after_);
    document_.contentsChanged();
}

void SetClipRangeCommand::revert()
{
    if (before_)
        project().clips().setRange(*before_);
    else
        project().clips().removeRange(after_.clip, after_.gesture, db::GestureRange::Kind::Manual);
    document_.contentsChanged();
}

} // namespace coart::ui
