#pragma once
// SetMouthShapeCommand — one mouth shape's drawing of a character set or cleared (the studio's Mouth shapes pane,
// ui/MouthShapesPane.h): stores the drawing before and after and writes each through db/CharacterEdits
// (setMouthDrawing, clearMouthDrawing), one transaction per redo and undo. The first drawing gives the character
// its mouth area and clearing the last takes it away (core/render/MouthShapes.h), so undoing the first drop leaves
// the character exactly as it was.
//
// MoveMouthAreaCommand — the mouth area moved or resized on the canvas (the region view's Mouth area tool): the
// mask and the drawings move with it, and a new size keeps or scales them as a region's does (core setMouthArea).
#include "core/render/Character.h"
#include "core/render/CharacterEditing.h"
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

class MoveMouthAreaCommand : public DocumentCommand {
public:
    /// `before` is the mouth as it was when the drag began (each step cuts or scales the original drawings once);
    /// `gesture` identifies one drag: its steps merge.
    MoveMouthAreaCommand(ProjectDocument& document, long long character, MouthShapes before, const cv::Rect& area,
                         PlacementArt art, int gesture);
    void apply() override;
    void revert() override;
    int id() const override { return int(MergeId::MoveMouthArea); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    long long character_;
    MouthShapes before_;
    cv::Rect area_;
    PlacementArt art_;
    int gesture_;
};

} // namespace coart::ui
