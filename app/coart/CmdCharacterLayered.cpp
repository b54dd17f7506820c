// coart character import-layered — a layered drawing (OpenRaster or PSD) as a new character or into an existing
// one, by the layer naming convention of docs/layered-art.md (core/art). Prints what each layer became and lists
// the layers that fit no rule, for the artist to assign by hand.
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/art/LayerMapping.h"
#include "db/CharacterTransfer.h"
#include "db/Project.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace coart::cli {

namespace {

std::string targetText(const LayerTarget& t, const FaceTemplate& ft)
{
    if (t.kind == LayerTarget::Kind::Neutral)
        return "neutral";
    if (t.kind == LayerTarget::Kind::Mouth)
        return std::string("mouth/") + shapeLetter(t.shape);
    return t.region + "/" + ft.muscles[static_cast<std::size_t>(t.muscle)].name + "/" + std::to_string(t.state);
}

} // namespace

void addCharacterImportLayered(CLI::App* cmd)
{
    auto* sub = cmd->add_subcommand("import-layered",
                                    "Import an OpenRaster (.ora) or PSD drawing as a character by its layer names");
    static std::string project, file, name;
    static bool asJson = false;
    sub->add_option("PROJECT", project, "The project file (*.coart)")->required();
    sub->add_option("FILE", file, "The layered drawing (.ora or .psd, recognised by content)")->required();
    sub->add_option("--name", name, "The character: made when the project has none of this name, else filled")
        ->required();
    sub->add_flag("--json", asJson, "Print JSON");
    sub->callback([] {
        // Read and mapped completely before the one save: a bad file leaves the project as it was.
        const LayeredImage art = readLayeredFile(file);
        db::Project p = db::Project::open(project);
        const FaceTemplate t = p.faceTemplate();
        const auto existing = p.characters().find(name);
        const LayeredImport result = existing ? importLayeredInto(art, p.characters().load(existing->id), t)
                                              : importLayeredAsNew(art, name, t);
        const db::StoredCharacter stored = db::storeCharacter(p, result.character);
        if (!result.neutralStandIn.empty()) // not a refusal, but the artist should know
            std::cerr << "coart character import-layered: " << result.neutralStandIn << "\n";
        if (asJson) {
            nlohmann::json j = {{"project", project},      {"file", file},
                                {"character", stored.name}, {"id", stored.id},
                                {"created", result.created}, {"canvas", {art.canvas.width, art.canvas.height}},
                                {"layers", art.layers.size()}, {"regions", stored.regions},
                                {"states", stored.states}};
            j["neutral_stand_in"] = result.neutralStandIn.empty() ? nlohmann::json() : nlohmann::json(result.neutralStandIn);
            j["mapped"] = nlohmann::json::array();
            for (const auto& m : result.mapped)
                j["mapped"].push_back({{"layer", m.layer}, {"target", targetText(m.target, t)}});
            j["unmatched"] = nlohmann::json::array();
            for (const auto& u : result.unmatched)
                j["unmatched"].push_back({{"layer", u.layer}, {"reason", u.reason}});
            j["placeholders"] = nlohmann::json::array();
            for (const auto& ph : result.placeholders)
                j["placeholders"].push_back(targetText(ph, t));
            std::cout << j.dump(2) << "\n";
            return;
        }
        std::cout << project << ": " << (result.created ? "new" : "updated") << " character \"" << stored.name
                  << "\" (#" << stored.id << ") from " << file << " (" << art.canvas.width << "x"
                  << art.canvas.height << ", " << art.layers.size() << " layers): " << result.mapped.size()
                  << " mapped, " << result.unmatched.size() << " unmatched\n";
        for (const auto& m : result.mapped)
            std::cout << "  " << m.layer << " -> " << targetText(m.target, t) << "\n";
        for (const auto& ph : result.placeholders)
            std::cout << "  (no layer) -> " << targetText(ph, t) << ": neutral placeholder\n";
        if (!result.unmatched.empty()) {
            std::cout << "unmatched layers (assign them by hand in the studio's discretisation editor):\n";
            for (const auto& u : result.unmatched)
                std::cout << "  " << u.layer << ": " << u.reason << "\n";
        }
    });
}

} // namespace coart::cli
