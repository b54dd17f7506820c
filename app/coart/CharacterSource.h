#pragma once
// Where the character and render commands get a character from. Only this differs between the folder forms
// (`--folder characters/NAME`, here) and the project forms (`PROJECT.coart --character NAME`, with the project
// database): everything after loading is the same core code.
#include "core/render/Character.h"
#include "core/render/CharacterFolder.h"
#include "ui/SvgRasterizer.h"

#include <string>

namespace coart::cli {

inline Character loadCharacterFromFolder(const std::string& folder)
{
    return loadCharacterFolder(folder, ui::svgRasterizer());
}

} // namespace coart::cli
