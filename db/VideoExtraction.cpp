#include "db/VideoExtraction.h"

#include "core/Error.h"
#include "core/io/FrameSource.h"
#include "core/pipeline/ClipFrames.h"
#include "core/render/CharacterEditing.h"
#include "db/ActorModels.h"

#include <filesystem>
#include <optional>
#include <random>

namespace coart::db {

namespace {

namespace fs = std::filesystem;

std::string inQuotes(const std::string& s) { return "\"" + s + "\""; }

// The clip's media in a temporary file for OpenCV to decode, removed when done.
class MediaFile {
public:
    MediaFile(const Project& project, const Clip& clip)
    {
        std::random_device rd;
        path_ = fs::temp_directory_path() /
                ("coart-extract-" + std::to_string(rd()) + std::to_string(rd()) + fs::path(clip.sourceFile).extension().string());
        project.clips().exportMedia(clip.id, path_);
    }
    ~MediaFile()
    {
        std::error_code ec;
        fs::remove(path_, ec);
    }
    MediaFile(const MediaFile&) = delete;
    MediaFile& operator=(const MediaFile&) = delete;
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

std::vector<CanonicalFrame> analyseClip(const Project& project, const Clip& clip, const ActorModel& model,
                                        const StepProgress& progress)
{
    const MediaFile media(project, clip);
    auto source = openFrameSource(media.path().string());
    try {
        return analyseClipFrames(*source, model, clip.id, progress);
    } catch (const StepCancelled&) {
        throw;
    } catch (const Error& e) {
        throw Error(project.path().string() + ": clip " + inQuotes(clip.name) + ": " + e.what());
    }
}

// The clip named `name` in the actor's latest session that has one, and that session's neutral clip.
struct FoundClip {
    Clip clip;
    std::optional<Clip> neutral;
};

FoundClip findClip(const Project& project, long long actor, const std::string& actorName, const std::string& name)
{
    const auto sessions = project.actors().sessions(actor);
    std::string known;
    for (auto s = sessions.rbegin(); s != sessions.rend(); ++s) {
        const auto clips = project.clips().list(s->id);
        for (const auto& c : clips)
            if (c.name == name) {
                FoundClip f{c, std::nullopt};
                for (const auto& n : clips)
                    if (n.gesture == "neutral") {
                        f.neutral = n;
                        break;
                    }
                return f;
            }
        for (const auto& c : clips)
            known += (known.empty() ? "" : ", ") + c.name;
    }
    throw Error(project.path().string() + ": actor " + inQuotes(actorName) + " has no clip " + inQuotes(name) +
                (known.empty() ? std::string(" (it has no clips)") : " (it has " + known + ")"));
}

} // namespace

std::vector<CanonicalFrame> analyseStoredClip(const Project& project, long long clip, const ActorModel& model,
                                              const StepProgress& progress)
{
    return analyseClip(project, project.clips().get(clip), model, progress);
}

VideoExtraction extractFromClip(const Project& project, const VideoExtractionRequest& request,
                                const StepProgress& progress)
{
    const std::string file = project.path().string();
    const FaceTemplate t = project.faceTemplate();
    const auto actor = project.actors().find(request.actor);
    if (!actor)
        throw Error(file + ": no actor " + inQuotes(request.actor));
    const ActorModel model = loadActorModel(project, request.actor, request.model);
    const FoundClip found = findClip(project, actor->id, request.actor, request.clip);
    const int gesture = t.gestureIndex(found.clip.gesture);
    if (gesture < 0)
        throw Error(file + ": clip " + inQuotes(found.clip.name) + " records " + inQuotes(found.clip.gesture) +
                    ", which actuates no muscle of the template: choose a gesture clip");
    if (request.states < 0)
        throw Error("--states " + std::to_string(request.states) + ": needs at least one state");

    VideoExtraction out;
    out.clip = found.clip;
    out.muscles = t.gestures[static_cast<std::size_t>(gesture)].muscles;
    const std::string name = request.character.empty() ? request.actor + "-video" : request.character;
    if (const auto existing = project.characters().find(name)) {
        out.character = project.characters().load(existing->id);
    } else {
        // A new character on the actor's canonical face: its neutral from the neutral clip when there is one.
        out.created = true;
        const Clip& source = found.neutral ? *found.neutral : found.clip;
        const std::vector<CanonicalFrame> neutral = analyseClip(project, source, model, progress);
        const CanonicalFrame& n = neutral[mostNeutralFrame(neutral)];
        out.neutralClip = n.clip;
        out.neutralFrame = n.frame;
        out.character = newCharacter(name, n.image, n.image.size(), t);
    }

    const std::vector<CanonicalFrame> frames = analyseClip(project, found.clip, model, progress);
    out.framesAnalysed = static_cast<int>(frames.size());
    Character& c = out.character;
    for (int m : out.muscles) {
        const int tr = t.regionOfMuscle(m);
        if (tr < 0)
            throw Error(file + ": muscle " + std::to_string(m) + " is in no region of the template");
        const Region& templateRegion = t.regions[static_cast<std::size_t>(tr)];
        CharacterRegion& region = regionNamed(c, templateRegion.name);
        const int current = region.statesOf(m);
        if (current < 1)
            throw Error(file + ": character " + inQuotes(c.name) + ", region " + inQuotes(region.name) +
                        " has no muscle " + inQuotes(t.muscles[static_cast<std::size_t>(m)].name));
        const int states = request.states > 0 ? request.states : out.created ? 3 : current;
        std::vector<StateSample> samples;
        for (const StateSuggestion& s : suggestStates(frames, templateRegion, m, states)) {
            const CanonicalFrame& f = frames[s.frame];
            samples.push_back(frameSample(f, c, region, templateRegion, m, s.state));
            out.states.push_back({region.name, m, s, f.frame});
        }
        setMuscleSamples(region, m, std::move(samples));
    }
    try {
        validateCharacter(c);
    } catch (const Error& e) {
        throw Error(file + ": " + e.what());
    }
    return out;
}

} // namespace coart::db
