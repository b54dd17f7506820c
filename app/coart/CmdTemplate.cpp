// coart template — write the default template as JSON, or check a template file.
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/model/TemplateJson.h"

#include <fstream>
#include <iostream>

namespace coart::cli {

void addTemplateCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("template", "Write the default face template as JSON, or check a template file");
    cmd->require_subcommand(1);

    auto* write = cmd->add_subcommand("default", "Print (or write) the default template: 19 muscles (the paper's 16 and the jaw), 10 gestures, 9 regions");
    static std::string out;
    write->add_option("--out", out, "Output file (default: standard output)");
    write->callback([] {
        const std::string json = writeTemplateJson(defaultTemplate());
        if (out.empty()) {
            std::cout << json << "\n";
            return;
        }
        std::ofstream f(out, std::ios::binary);
        if (!(f << json << "\n"))
            throw Error(out + ": cannot write");
    });

    auto* check = cmd->add_subcommand("check", "Validate a template file and summarise it");
    static std::string file;
    check->add_option("FILE", file, "Template JSON")->required();
    check->callback([] {
        const FaceTemplate t = loadTemplateFile(file);
        std::cout << file << ": template \"" << t.name << "\", " << t.muscles.size() << " muscles, "
                  << t.gestures.size() << " gestures, " << t.regions.size() << " regions, canonical frame "
                  << t.canonicalSize.width << "x" << t.canonicalSize.height << "\n";
    });
}

} // namespace coart::cli
