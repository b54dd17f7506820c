// coart info — what a project file holds, and whether it is intact; each trained model with the settings analysis
// repeats. Opens the file read-only.
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "db/Project.h"
#include "db/Schema.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <map>

namespace coart::cli {

void addInfoCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("info", "Show a project's schema version, contents, sizes and integrity");
    static std::string project;
    static bool asJson = false;
    cmd->add_option("PROJECT", project, "The project file (*.coart)")->required();
    cmd->add_flag("--json", asJson, "Print JSON");
    cmd->callback([] {
        const db::Project p = db::Project::open(project, db::Project::Access::ReadOnly);
        const db::ProjectInfo i = p.info();
        std::map<long long, std::string> actorNames;
        for (const auto& a : p.actors().list())
            actorNames[a.id] = a.name;
        nlohmann::json models = nlohmann::json::array();
        for (const auto& m : p.models().list()) {
            nlohmann::json normalisation = db::normalisationToJson(m.normalisation);
            normalisation["neutral_reference"] = m.hasReference;
            models.push_back({{"actor", actorNames[m.actor]}, {"name", m.name}, {"basis", basisKindName(m.basis)},
                              {"regions", m.regions}, {"bytes", m.bytes}, {"created_at", m.createdAt},
                              {"normalisation", normalisation}});
        }
        if (asJson) {
            const nlohmann::json j = {
                {"path", i.path}, {"schema_version", i.schemaVersion}, {"template", i.templateName},
                {"created_at", i.createdAt}, {"created_by", i.createdBy}, {"actors", i.actors},
                {"sessions", i.sessions}, {"clips", i.clips}, {"models", i.models}, {"characters", i.characters},
                {"takes", i.takes}, {"take_frames", i.takeFrames},
                {"sizes",
                 {{"file_bytes", i.fileBytes}, {"media_bytes", i.mediaBytes}, {"model_bytes", i.modelBytes},
                  {"image_bytes", i.imageBytes}, {"page_size", i.pageSize}, {"page_count", i.pageCount},
                  {"free_pages", i.freePages}}},
                {"integrity", i.integrity}, {"trained_models", models}};
            std::cout << j.dump(2) << "\n";
        } else {
            std::cout << i.path << ": CoArt project, schema version " << i.schemaVersion;
            if (i.schemaVersion < db::currentSchemaVersion())
                std::cout << " (older than this build's " << db::currentSchemaVersion()
                          << ": read through an upgraded copy in memory; opening it read-write upgrades the file)";
            std::cout << ", template \""
                      << i.templateName << "\", created " << i.createdAt << "\n"
                      << "  " << i.actors << " actors, " << i.sessions << " sessions, " << i.clips << " clips, "
                      << i.models << " models, " << i.characters << " characters, " << i.takes << " takes\n"
                      << "  " << i.fileBytes << " bytes (media " << i.mediaBytes << ", models " << i.modelBytes
                      << ", art " << i.imageBytes << ")\n"
                      << "  integrity: " << i.integrity << "\n";
            for (const auto& m : models) {
                const auto& n = m["normalisation"];
                std::cout << "  model " << m["actor"].get<std::string>() << "/" << m["name"].get<std::string>()
                          << ": " << m["basis"].get<std::string>() << ", " << m["regions"] << " regions, "
                          << n["aligner"].get<std::string>() << " aligner";
                if (n["aligner"] == "markers")
                    std::cout << " (" << n["marker_transform"].get<std::string>() << ")";
                if (n["neutral_reference"].get<bool>())
                    std::cout << " registered onto the neutral face";
                std::cout << ", " << n["lighting"].get<std::string>() << " lighting, transform smoothing "
                          << n["transform_smoothing"].get<std::string>() << ", trained "
                          << m["created_at"].get<std::string>() << "\n";
            }
        }
        if (i.integrity != "ok")
            throw Error(project + ": integrity check failed: " + i.integrity);
    });
}

} // namespace coart::cli
