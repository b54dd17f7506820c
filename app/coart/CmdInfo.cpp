// coart info — what a project file holds, and whether it is intact. Opens the file read-only.
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "db/Project.h"

#include <nlohmann/json.hpp>

#include <iostream>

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
                {"integrity", i.integrity}};
            std::cout << j.dump(2) << "\n";
        } else {
            std::cout << i.path << ": CoArt project, schema version " << i.schemaVersion << ", template \""
                      << i.templateName << "\", created " << i.createdAt << "\n"
                      << "  " << i.actors << " actors, " << i.sessions << " sessions, " << i.clips << " clips, "
                      << i.models << " models, " << i.characters << " characters, " << i.takes << " takes\n"
                      << "  " << i.fileBytes << " bytes (media " << i.mediaBytes << ", models " << i.modelBytes
                      << ", art " << i.imageBytes << ")\n"
                      << "  integrity: " << i.integrity << "\n";
        }
        if (i.integrity != "ok")
            throw Error(project + ": integrity check failed: " + i.integrity);
    });
}

} // namespace coart::cli
