#pragma once
// OpenWithArt — what the studio does when the desktop hands it a drawing (the .desktop entry's "Open With" for
// PNG, SVG, OpenRaster and PSD): in the open project, a flat drawing becomes the neutral face of a new character
// (Character ▸ New Character…) and a layered one is imported (Character ▸ Import Layered Art…), the menu's own
// actions run with the file already chosen. The file is recognised by its content, not its name.
#include <QString>

namespace coart::ui {

class MainWindow;

enum class ArtKind {
    None,    ///< not a drawing the studio reads (a project, say)
    Flat,    ///< PNG or SVG
    Layered, ///< OpenRaster or PSD
};

/// What `file` is, from its first bytes: PNG's or PSD's signature, a zip (OpenRaster), or an SVG's <svg element.
ArtKind artKindOf(const QString& file);

/// Runs the Character menu's action for `file` on `window`'s project. With no project, or a read-only one, says
/// so through the window's prompts (the drawing needs a project to go into) and returns false.
bool openArtFile(MainWindow& window, const QString& file);

} // namespace coart::ui
