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
    Statement(project.connection(), "UPDATE sessions SET wizard_state = ?1 WHERE id = ?2")
        .bind(1, state.dump())
        .bind(2, session)
        .run();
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

long long finishWizardSession(Project& project, long long session, const ActorModel& model,
                              const std::string& modelName)
{
    Transaction t(project.connection());
    const Session s = project.actors().getSession(session);
    const long long id = project.models().save(s.actor, modelName, model);
    Statement(project.connection(), "UPDATE sessions SET wizard_state = NULL WHERE id = ?1").bind(1, session).run();
    t.commit();
    return id;
}

} // namespace coart::db
