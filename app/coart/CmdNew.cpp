// coart new — create an empty project file with the default face template or one read from JSON.
#include "app/coart/Commands.h"
#include "core/model/TemplateJson.h"
#include "db/Project.h"

#include <iostream>

namespace coart::cli {

void addNewCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("new", "Create a new project file (*.coart)");
    static std::string project, templateFile;
    cmd->add_option("PROJECT", project, "The project file to create (never overwritten)")->required();
    cmd->add_option("--template", templateFile, "Face template JSON (default: the built-in template)");
    cmd->callback([] {
        const FaceTemplate t = templateFile.empty() ? defaultTemplate() : loadTemplateFile(templateFile);
        const db::Project p = db::Project::create(project, t);
        std::cout << project << ": new project, schema version " << p.schemaVersion() << ", template \"" << t.name
                  << "\" (" << t.muscles.size() << " muscles, " << t.gestures.size() << " gestures, "
                  << t.regions.size() << " regions)\n";
    });
}

} // namespace coart::cli
