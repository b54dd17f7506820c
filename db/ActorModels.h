#pragma once
// Storing a freshly trained actor as one change, and finding an actor's model by names — what `coart train`,
// `coart analyze`/`eval`/`render --actor` and the studio's training wizard share.
#include "core/model/ActorModel.h"
#include "core/model/SessionManifest.h"
#include "db/Project.h"

#include <string>
#include <vector>

namespace coart::db {

/// In one transaction: the actor (created when new), a session named after the manifest's folder with every clip's
/// video imported into the project, and the model saved as `modelName` (replacing one of that name). On any
/// error nothing is changed. Returns the model's id.
long long storeTrainedActor(Project& project, const std::string& actor, const SessionManifest& manifest,
                            const ActorModel& model, const std::string& modelName = "default");

/// The project's row ids of the clips storeTrainedActor stored for `manifest`, in the manifest's clip order (what
/// a sample extracted from manifest clip i records as its provenance). Throws coart::Error when one is missing.
std::vector<long long> storedClipIds(const Project& project, const std::string& actor, const SessionManifest& manifest);

/// The id of the actor's model called `modelName` (what a take records); throws as loadActorModel does.
long long actorModelId(const Project& project, const std::string& actor, const std::string& modelName = "default");

/// The actor's model called `modelName`; throws coart::Error naming the project, actor and model when absent.
ActorModel loadActorModel(const Project& project, const std::string& actor, const std::string& modelName = "default");

/// What a take's curves are written with: the template and per-region entry names (entryNames) of the model that
/// recorded it while that model is in the project, else the project's template with entries by index.
struct TakeContext {
    FaceTemplate faceTemplate;
    std::vector<std::vector<std::string>> entries;
};
TakeContext takeContext(const Project& project, const TakeInfo& take);

} // namespace coart::db
