#pragma once
// CharacterImports — the Character menu's two ways of bringing art in besides drawing it slot by slot: a layered
// file (OpenRaster or PSD, core/art: layers named by docs/layered-art.md's convention), as a new character or
// into an existing one; and states extracted from one of a trained actor's clips (paper §6's "video rewrite",
// db/VideoExtraction.h). The long part (reading the file, analysing the clip) runs behind a progress dialog with
// Cancel; the result is one command on the document's undo stack (a new character, or the whole character
// replaced), so a cancel or a failure leaves the project as it was, and undo takes the import back.
#include "core/render/Character.h"

#include <QString>

namespace coart::ui {

class MainWindow;

/// Stores `character` as one command on the document's stack: a new one, or in place of the character of id
/// `existing` (same id and name). Every way a whole character comes in (layered art, a pack, a folder, states
/// from video) goes through here, so undo takes the import back and no older step can write over it.
bool storeAsCommand(MainWindow& window, Character character, long long existing, const QString& text);

/// Asks for the file and the target; lists the layers that matched no region or state in the log.
void importLayeredArt(MainWindow& window);
/// Asks for the actor, the clip and the target character.
void extractStatesFromVideo(MainWindow& window);

} // namespace coart::ui
