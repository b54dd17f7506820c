#pragma once
// WizardSessions — the training sessions the studio's wizard fills (issue 15). A wizard session is an ordinary
// session (db/ActorStore.h) whose clips are stored as they are recorded or marked, plus the wizard's state (JSON,
// schema version 4: `sessions.wizard_state`) while it is unfinished, so the next time the wizard opens for that
// actor it can offer to resume. Storing the trained model clears the state in the same transaction: a session is
// either unfinished (state, no model from it yet) or finished, never half-trained.
#include "core/io/VideoProbe.h"
#include "core/model/ActorModel.h"
#include "db/Project.h"
#include "db/ProjectEntities.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace coart::db {

struct WizardSession {
    long long actor = 0;
    long long session = 0;
    std::string name;
    nlohmann::json state;
};

/// The actor's newest unfinished wizard session, if any.
std::optional<WizardSession> unfinishedWizardSession(const Project& project, long long actor);

/// In one transaction: the actor (created when there is none of that name) and a new session "wizard-N" with
/// `state`. Throws coart::Error for an empty actor name.
WizardSession beginWizardSession(Project& project, const std::string& actor, const nlohmann::json& state);

/// Replaces the session's wizard state (one transaction); null clears it, as a finished session has none.
void setWizardState(Project& project, long long session, const nlohmann::json& state);

/// Stores `file` as the session's clip `name` (recording `gesture`), replacing a clip of that name, in one
/// transaction: a failure (an unreadable file, a full disk) leaves the session as it was. Returns the clip id.
long long storeWizardClip(Project& project, long long session, const std::string& name, const std::string& gesture,
                          const std::filesystem::path& file, const VideoInfo& info);

/// One stored wizard clip as an undoable step (ui/commands/WizardCommands.h): what storeWizardClipStep did, and
/// what its undo removed, so redo can put it back with the same ids.
struct WizardClipStep {
    WizardSession session;          ///< the session the clip went into
    long long clip = 0;
    bool begunSession = false;      ///< this step began the session (its first clip) …
    bool createdActor = false;      ///< … and created the actor
    std::optional<EntitySnapshot> replaced; ///< the session's clip of that name it replaced, while applied
    std::optional<EntitySnapshot> removed;  ///< while undone: the clip, or the session or actor it began
};

/// In one transaction: the session begun when `session` is 0 (beginWizardSession with `actor` and `state`), the
/// session's clip `name` removed (kept in the step) and `file` stored as storeWizardClip does.
WizardClipStep storeWizardClipStep(Project& project, long long session, const std::string& actor,
                                   const nlohmann::json& state, const std::string& name, const std::string& gesture,
                                   const std::filesystem::path& file, const VideoInfo& info);
/// Undo, in one transaction: the clip removed (and the session, or the actor, the step began), the clip it replaced
/// restored.
void undoWizardClipStep(Project& project, WizardClipStep& step);
/// Redo, in one transaction: what undo removed restored with its ids, the replaced clip removed again.
void redoWizardClipStep(Project& project, WizardClipStep& step);

/// The trained model stored by the wizard as an undoable step (ui/commands/WizardCommands.h). Undo must give back
/// what the step replaced: the actor's model of that name as it was (a model trained again keeps its id, and the
/// takes that refer to it) or none, and the session's state, so the wizard can resume the session again.
struct WizardTrainStep {
    long long session = 0;
    long long model = 0;                    ///< the stored model's id
    nlohmann::json state;                   ///< the session's wizard state before the step
    std::optional<EntitySnapshot> replaced; ///< the model of that name the step rewrote, if there was one
    std::optional<EntitySnapshot> trained;  ///< while undone: the trained model's rows
};

/// In one transaction: `model` saved as the actor's model `modelName` (replacing one of that name in place, kept in
/// the step) and the session's wizard state cleared.
WizardTrainStep finishWizardSession(Project& project, long long session, const ActorModel& model,
                                    const std::string& modelName);
/// Undo, in one transaction: the trained model removed, the model it replaced restored, the session's state back.
void undoWizardTrainStep(Project& project, WizardTrainStep& step);
/// Redo, in one transaction: the trained model back with its id (over the replaced one), the state cleared again.
void redoWizardTrainStep(Project& project, WizardTrainStep& step);

} // namespace coart::db
