#pragma once
// SetMouthShapeCommand — one mouth shape's drawing of a character set or cleared (the studio's Mouth shapes pane,
// ui/MouthShapesPane.h): stores the drawing before and after and writes each through db/CharacterEdits
// (setMouthDrawing, clearMouthDrawing), one transaction per redo and undo. The first drawing gives the character
// its mouth area and clearing the last takes it away (core/render/MouthShapes.h), so undoing the first drop leaves
// the character exactly as it was.
#include "core/render/Character.h"
#include "ui/commands/DocumentCommand.h"

#include <QString>

namespace coart::ui {

class SetMouthShapeCommand : public DocumentCommand {
public:
    /// `drawing` with an empty image clears the slot.
    SetMouthShapeCommand(ProjectDocument& document, long long character, MouthShape shape, MouthDrawing drawing,
                         const QString& text);
    void apply() override;
    void revert() override;

private:
    void store(const MouthDrawing& drawing);

    long long character_;
    MouthShape shape_;
    MouthDrawing before_, after_;
};

} // namespace coart::ui
