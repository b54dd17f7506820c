// coart character — check a character folder and render its sheet (every state of every region).
#include "app/coart/CharacterSource.h"
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/render/CharacterSheet.h"

#include <opencv2/imgcodecs.hpp>

#include <iostream>

namespace coart::cli {

void addCharacterCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("character", "Check characters and render their sheets");
    cmd->require_subcommand(1);

    auto* sheet = cmd->add_subcommand("sheet", "Render every state of every region of a character in a labelled grid");
    static std::string folder, out;
    sheet->add_option("--folder", folder, "Character folder (with manifest.json)")->required();
    sheet->add_option("--out", out, "Output image (PNG)")->required();
    sheet->callback([] {
        const Character c = loadCharacterFromFolder(folder);
        const cv::Mat image = renderCharacterSheet(c, defaultTemplate());
        if (!cv::imwrite(out, image))
            throw Error(out + ": cannot write the sheet");
        std::cout << out << ": sheet of character \"" << c.name << "\", " << image.cols << "x" << image.rows << "\n";
    });

    auto* check = cmd->add_subcommand("check", "Load and validate a character folder and summarise it");
    static std::string checkFolder;
    check->add_option("FOLDER", checkFolder, "Character folder (with manifest.json)")->required();
    check->callback([] {
        const Character c = loadCharacterFromFolder(checkFolder);
        int states = 0;
        for (const auto& r : c.regions)
            states += static_cast<int>(r.samples.size());
        std::cout << checkFolder << ": character \"" << c.name << "\", " << c.neutral.cols << "x" << c.neutral.rows
                  << ", " << c.regions.size() << " regions, " << states << " states, feather " << c.featherPixels
                  << " px\n";
    });
}

} // namespace coart::cli
