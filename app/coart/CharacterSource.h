#pragma once
// Where the character and render commands get a character from. Only this differs between the folder forms
// (`--folder characters/NAME`) and the project forms (`PROJECT.coart --character NAME`, from the project
// database): everything after loading is the same core code, driven by the template the character was made for
// (the project's, or the default one for a folder).
#include "core/Error.h"
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"
#include "core/render/CharacterFolder.h"
#include "core/svg/SvgRasterizer.h"
#include "db/CharacterTransfer.h"
#include "db/Project.h"

#include <CLI/CLI.hpp>

#include <string>

namespace coart::cli {

inline Character loadCharacterFromFolder(const std::string& folder, const FaceTemplate& t = defaultTemplate())
{
    return loadCharacterFolder(folder, ui::svgRasterizer(), t);
}

// Shared with the studio's File menu (db/CharacterTransfer.h).
using db::characterNames;
using db::loadProjectCharacter;

struct LoadedCharacter {
    Character character;
    FaceTemplate faceTemplate;
};

/// The options that say where the character comes from: `PROJECT --character NAME` or `--folder DIR`.
struct CharacterSource {
    std::string project, character, folder;

    void addOptions(CLI::App* cmd)
    {
        auto* p = cmd->add_option("PROJECT", project, "The project file (*.coart)");
        auto* c = cmd->add_option("--character", character, "Character NAME in the project")->needs(p);
        cmd->add_option("--folder", folder, "Character folder (with manifest.json) instead of a project")
            ->excludes(p)
            ->excludes(c);
    }

    LoadedCharacter load() const
    {
        if (!folder.empty())
            return {loadCharacterFromFolder(folder), defaultTemplate()};
        if (project.empty())
            throw Error("give PROJECT.coart --character NAME, or --folder characters/NAME");
        const db::Project p = db::Project::open(project, db::Project::Access::ReadOnly);
        if (character.empty())
            throw Error(project + ": --character NAME is required (the project has " + characterNames(p) + ")");
        return {loadProjectCharacter(p, character), p.faceTemplate()};
    }
};

} // namespace coart::cli
