#include "db/ActorModels.h"

#include "core/Error.h"
#include "core/analyze/Curves.h"
#include "db/ActorStore.h"
#include "db/ClipStore.h"
#include "db/ModelStore.h"
#include "db/Sqlite.h"
#include "core/io/VideoProbe.h"

namespace coart::db {

namespace {

// The session a manifest is stored as: named after its folder.
std::string sessionNameOf(const SessionManifest& manifest)
{
    const std::string name = manifest.directory.filename().string();
    return name.empty() ? "session" : name;
}

} // namespace

long long storeTrainedActor(Project& project, const std::string& actor, const SessionManifest& manifest,
                            const ActorModel& model, const std::string& modelName)
{
    Transaction t(project.connection());
    ActorStore actors = project.actors();
    const auto existing = actors.find(actor);
    const long long actorId = existing ? existing->id : actors.add(actor);
    const std::string sessionName = sessionNameOf(manifest);
    // A retrained session replaces the stored one of the same name.
    if (const auto old = actors.findSession(actorId, sessionName))
        actors.removeSession(old->id);
    const long long session = actors.addSession(actorId, sessionName);
    ClipStore clips = project.clips();
    for (const auto& c : manifest.clips) {
        const auto path = manifest.clipPath(c);
        clips.import(session, c.name, c.gesture, path, probeVideo(path));
    }
    const long long id = project.models().save(actorId, modelName, model);
    t.commit();
    return id;
}

std::vector<long long> storedClipIds(const Project& project, const std::string& actor, const SessionManifest& manifest)
{
    const std::string where = project.path().string() + ": actor \"" + actor + "\"";
    const auto a = project.actors().find(actor);
    if (!a)
        throw Error(project.path().string() + ": no actor \"" + actor + "\"");
    const auto session = project.actors().findSession(a->id, sessionNameOf(manifest));
    if (!session)
        throw Error(where + " has no session \"" + sessionNameOf(manifest) + "\"");
    std::vector<long long> ids;
    for (const auto& c : manifest.clips) {
        const auto clip = project.clips().find(session->id, c.name);
        if (!clip)
            throw Error(where + ", session \"" + session->name + "\" has no clip \"" + c.name + "\"");
        ids.push_back(clip->id);
    }
    return ids;
}

long long actorModelId(const Project& project, const std::string& actor, const std::string& modelName)
{
    const auto a = project.actors().find(actor);
    if (!a)
        throw Error(project.path().string() + ": no actor \"" + actor + "\" (train one with coart train)");
    const auto m = project.models().find(a->id, modelName);
    if (!m)
        throw Error(project.path().string() + ": actor \"" + actor + "\" has no model \"" + modelName + "\"");
    return m->id;
}

ActorModel loadActorModel(const Project& project, const std::string& actor, const std::string& modelName)
{
    return project.models().load(actorModelId(project, actor, modelName));
}

TakeContext takeContext(const Project& project, const TakeInfo& take)
{
    for (const auto& m : project.models().list())
        if (m.id == take.model) {
            const ActorModel model = project.models().load(m.id);
            return {model.faceTemplate, entryNames(model)};
        }
    return {project.faceTemplate(), {}};
}

} // namespace coart::db
