#pragma once
// The training wizard's writes as undoable steps (issue 24: every write is a document step). Each clip the wizard
// stores is one step — its first also begins the session, and creates the actor when the project has none of that
// name — and so is each bounded range dragged on the review. Undo takes back exactly what the step did (the clip,
// the clip it replaced put back, the session and actor it began) and redo restores it with the same ids, so an
// undo after the wizard never overwrites or resurrects anything, and no older command can be undone over a clip.
// The trained model is a step too (TrainActorCommand): its undo puts back the model it replaced and the session's
// state, so the session can be resumed and trained again.
//
// The wizard's state (sessions.wizard_state, what Resume needs) stays outside the stack: it is the wizard's own
// progress, read only by the wizard, and no command writes that column. A session's state comes back with its
// session when an undo of the session's first clip is redone, and it cannot be written while undone (the session
// is gone), so the two never meet.
#include "core/io/VideoProbe.h"
#include "db/ClipStore.h"
#include "db/WizardSessions.h"
#include "ui/commands/DocumentCommand.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace coart::ui {

/// Stores `file` as the clip of `gesture` in wizard session `session` (0: begins one for `actor` with `state`).
class StoreWizardClipCommand : public DocumentCommand {
public:
    StoreWizardClipCommand(ProjectDocument& document, long long session, std::string actor, nlohmann::json state,
                           std::string gesture, std::filesystem::path file, VideoInfo info);
    void apply() override;
    void revert() override;
    /// What the step stored (its session, clip id) once applied.
    const db::WizardClipStep& step() const { return *step_; }

private:
    long long session_;
    std::string actor_, gesture_;
    nlohmann::json state_;
    std::filesystem::path file_;
    VideoInfo info_;
    std::optional<db::WizardClipStep> step_;
};

/// Stores `model` as the actor's model `modelName` from wizard session `session`, finishing the session. Undo
/// restores the model of that name the step rewrote (or none) and the session's wizard state.
class TrainActorCommand : public DocumentCommand {
public:
    TrainActorCommand(ProjectDocument& document, long long session, const std::string& actor, ActorModel model,
                      std::string modelName);
    void apply() override;
    void revert() override;
    /// The stored model's id once applied.
    long long model() const { return step_ ? step_->model : 0; }

private:
    long long session_;
    ActorModel model_; ///< until the first apply; the step's snapshots hold it after
    std::string modelName_;
    std::optional<db::WizardTrainStep> step_;
};

/// Sets the manual bounded range `range` of a wizard clip; undo puts back the manual range it had, or none.
class SetClipRangeCommand : public DocumentCommand {
public:
    SetClipRangeCommand(ProjectDocument& document, db::GestureRange range, const QString& text);
    void apply() override;
    void revert() override;

private:
    db::GestureRange after_;
    std::optional<db::GestureRange> before_;
};

} // namespace coart::ui
