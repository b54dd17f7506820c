#include "db/WizardSessions.h"

#include "core/Error.h"
#include "db/Sqlite.h"

namespace coart::db {

std::optional<WizardSession> unfinishedWizardSession(const Project& project, long long actor)
{
    Statement s(project.connection(), "SELECT id, name, wizard_state FROM sessions WHERE actor_id = ?1 AND "
                                      "wizard_state IS NOT NULL ORDER BY id DESC LIMIT 1");
    s.bind(1, actor);
    if (!s.step())
        return std::nullopt;
    WizardSession w{actor, s.getInt(0), s.getText(1), nlohmann::json::object()};
    try {
        w.state = nlohmann::json::parse(s.getText(2));
    } catch (const nlohmann::json::exception&) {
        throw Error(project.path().string() + ": session \"" + w.name + "\": its wizard state is not JSON");
    }
    if (!w.state.is_object())
        throw Error(project.path().string() + ": session \"" + w.name + "\": its wizard state is not a JSON object");
    return w;
}

WizardSession beginWizardSession(Project& project, const std::string& actor, const nlohmann::json& state)
{
    Transaction t(project.connection());
    ActorStore actors = project.actors();
    const auto existing = actors.find(actor);
    WizardSession w;
    w.actor = existing ? existing->id : actors.add(actor);
    for (int n = 1;; ++n) {
        w.name = "wizard-" + std::to_string(n);
        if (!actors.findSession(w.actor, w.name))
            break;
    }
    w.session = actors.addSession(w.actor, w.name);
    w.state = state;
    setWizardState(project, w.session, state);
    t.commit();
    return w;
}

void setWizardState(Project& project, long long session, const nlohmann::json& state)
{
    Transaction t(project.connection());
    project.actors().getSession(session); // throws naming the project when there is no such session
    Statement up(project.connection(), "UPDATE sessions SET wizard_state = ?1 WHERE id = ?2");
    if (state.is_null())
        up.bindNull(1);
    else
        up.bind(1, state.dump());
    up.bind(2, session).run();
    t.commit();
}

long long storeWizardClip(Project& project, long long session, const std::string& name, const std::string& gesture,
                          const std::filesystem::path& file, const VideoInfo& info)
{
    Transaction t(project.connection());
    ClipStore clips = project.clips();
    if (const auto old = clips.find(session, name))
        clips.remove(old->id);
    const long long id = clips.import(session, name, gesture, file, info);
    t.commit();
    return id;
}

WizardClipStep storeWizardClipStep(Project& project, long long session, const std::string& actor,
                                   const nlohmann::json& state, const std::string& name, const std::string& gesture,
                                   const std::filesystem::path& file, const VideoInfo& info)
{
    Transaction t(project.connection());
    WizardClipStep step;
    if (session) {
        const Session s = project.actors().getSession(session);
        step.session = {s.actor, session, s.name, state};
    } else {
        step.createdActor = !project.actors().find(actor);
        step.session = beginWizardSession(project, actor, state);
        step.begunSession = true;
    }
    if (const auto old = project.clips().find(step.session.session, name))
        step.replaced = removeEntity(project, EntityKind::Clip, old->id);
    step.clip = storeWizardClip(project, step.session.session, name, gesture, file, info);
    t.commit();
    return step;
}

void undoWizardClipStep(Project& project, WizardClipStep& step)
{
    Transaction t(project.connection());
    // The actor it created owns the session, which owns the clip: removing the outermost removes the rest.
    if (step.createdActor)
        step.removed = removeEntity(project, EntityKind::Actor, step.session.actor);
    else if (step.begunSession)
        step.removed = removeEntity(project, EntityKind::Session, step.session.session);
    else
        step.removed = removeEntity(project, EntityKind::Clip, step.clip);
    if (step.replaced)
        restoreEntity(project, *step.replaced);
    t.commit();
}

void redoWizardClipStep(Project& project, WizardClipStep& step)
{
    Transaction t(project.connection());
    if (step.replaced)
        step.replaced = removeEntity(project, EntityKind::Clip, step.replaced->id);
    if (step.removed)
        restoreEntity(project, *step.removed);
    step.removed.reset();
    t.commit();
}

namespace {

nlohmann::json storedWizardState(const Project& project, long long session)
{
    Statement s(project.connection(), "SELECT wizard_state FROM sessions WHERE id = ?1");
    s.bind(1, session);
    if (!s.step() || s.isNull(0))
        return nullptr;
    try {
        return nlohmann::json::parse(s.getText(0));
    } catch (const nlohmann::json::exception&) {
        throw Error(project.path().string() + ": session #" + std::to_string(session) +
                    ": its wizard state is not JSON");
    }
}

} // namespace

WizardTrainStep finishWizardSession(Project& project, long long session, const ActorModel& model,
                                    const std::string& modelName)
{
    Transaction t(project.connection());
    WizardTrainStep step;
    step.session = session;
    step.state = storedWizardState(project, session);
    const Session s = project.actors().getSession(session);
    if (const auto old = project.models().find(s.actor, modelName))
        step.replaced = snapshotEntity(project, EntityKind::Model, old->id);
    step.model = project.models().save(s.actor, modelName, model);
    setWizardState(project, session, nullptr);
    t.commit();
    return step;
}

void undoWizardTrainStep(Project& project, WizardTrainStep& step)
{
    Transaction t(project.connection());
    EntitySnapshot trained = removeEntity(project, EntityKind::Model, step.model);
    if (step.replaced)
        restoreEntity(project, *step.replaced);
    setWizardState(project, step.session, step.state);
    t.commit();
    step.trained = std::move(trained);
}

void redoWizardTrainStep(Project& project, WizardTrainStep& step)
{
    if (!step.trained)
        throw Error(project.path().string() + ": the trained model's step was not undone");
    Transaction t(project.connection());
    if (step.replaced)
        removeEntity(project, EntityKind::Model, step.model);
    restoreEntity(project, *step.trained);
    setWizardState(project, step.session, nullptr);
    t.commit();
    step.trained.reset();
}

} // namespace coart::db
