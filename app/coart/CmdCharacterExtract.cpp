// coart character extract — samples of a character from one of an actor's stored clips (paper §6, "video
// rewrite"): the headless twin of the studio's "extract from video ▸ Suggest" (db/VideoExtraction.h).
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "db/CharacterTransfer.h"
#include "db/VideoExtraction.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace coart::cli {

void addCharacterExtract(CLI::App* cmd)
{
    auto* sub = cmd->add_subcommand("extract", "Fill the states of a clip's muscles with frames of the clip (Suggest)");
    static std::string project;
    static db::VideoExtractionRequest request;
    static bool asJson = false;
    sub->add_option("PROJECT", project, "The project file (*.coart)")->required();
    sub->add_option("--actor", request.actor, "The trained actor")->required();
    sub->add_option("--clip", request.clip, "One of the actor's clips (a gesture clip)")->required();
    sub->add_option("--character", request.character, "The character to fill (made when absent; default ACTOR-video)");
    sub->add_option("--states", request.states, "States per muscle (default: the character's, 3 for a new one)")
        ->check(CLI::Range(1, 64));
    sub->add_option("--model", request.model, "The actor's model")->capture_default_str();
    sub->add_flag("--json", asJson, "Print JSON");
    sub->callback([] {
        db::Project p = db::Project::open(project);
        const db::VideoExtraction x = db::extractFromClip(p, request);
        const db::StoredCharacter stored = db::storeCharacter(p, x.character);
        const FaceTemplate t = p.faceTemplate();
        auto muscleName = [&](int m) { return t.muscles[static_cast<std::size_t>(m)].name; };
        if (asJson) {
            nlohmann::json j = {{"project", project},        {"character", stored.name},
                                {"id", stored.id},           {"created", x.created},
                                {"clip", x.clip.name},       {"clip_id", x.clip.id},
                                {"frames", x.framesAnalysed}, {"states", nlohmann::json::array()}};
            if (x.created)
                j["neutral"] = {{"clip_id", x.neutralClip}, {"frame", x.neutralFrame}};
            for (const auto& s : x.states)
                j["states"].push_back({{"region", s.region}, {"muscle", muscleName(s.muscle)},
                                       {"state", s.suggestion.state}, {"target", s.suggestion.target},
                                       {"frame", s.frame}, {"level", s.suggestion.level},
                                       {"others", s.suggestion.others}});
            std::cout << j.dump(2) << "\n";
            return;
        }
        std::cout << project << ": " << (x.created ? "new" : "updated") << " character \"" << stored.name << "\" (#"
                  << stored.id << ") from clip \"" << x.clip.name << "\" (#" << x.clip.id << ", " << x.framesAnalysed
                  << " frames with the face)";
        if (x.created)
            std::cout << ", neutral from clip #" << x.neutralClip << " frame " << x.neutralFrame;
        std::cout << "\n";
        for (const auto& s : x.states)
            std::cout << "  " << s.region << "/" << muscleName(s.muscle) << "/" << s.suggestion.state << " <- frame "
                      << s.frame << " (level " << s.suggestion.level << " for " << s.suggestion.target
                      << ", other muscles " << s.suggestion.others << ")\n";
    });
}

} // namespace coart::cli
