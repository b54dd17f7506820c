#pragma once
// The undoable changes of a character (ui/commands/DocumentCommand.h): each stores the value before and after
// the change and writes it through one db/CharacterEdits operation. Drags (moving a region, dragging a mask
// vertex, a paint stroke, the feather slider) merge into the command before them while the same thing is
// being edited, so a drag is one step of the undo history.
#include "core/render/Character.h"
#include "core/render/CharacterEditing.h"
#include "ui/commands/DocumentCommand.h"

#include <QString>

#include <string>
#include <vector>

namespace coart::ui {

/// Moves or resizes a region's placement; a resize keeps the art where it is on the canvas or scales it with
/// the box, as `art` says (core setRegionPlacement). Undo restores the region exactly.
class MoveRegionCommand : public DocumentCommand {
public:
    /// `gesture` identifies one drag: moves of the same region and gesture merge.
    /// `before` is the region as it was when the drag began, so every step cuts or scales the original art once.
    MoveRegionCommand(ProjectDocument& document, long long character, CharacterRegion before, const cv::Rect& placement,
                      PlacementArt art, int gesture);
    void apply() override;
    void revert() override;
    int id() const override { return int(MergeId::MoveRegion); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    long long character_;
    CharacterRegion before_;
    cv::Rect placement_;
    PlacementArt art_;
    int gesture_;
};

/// Replaces a region's mask (a polygon edit, a paint or erase stroke).
class SetMaskCommand : public DocumentCommand {
public:
    /// `gesture` identifies one drag: edits of the same region and gesture merge.
    SetMaskCommand(ProjectDocument& document, long long character, const std::string& region, const cv::Mat1b& mask,
                   int gesture, const QString& text);
    void apply() override;
    void revert() override;
    int id() const override { return int(MergeId::EditMask); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    long long character_;
    std::string region_;
    cv::Mat1b before_, after_;
    int gesture_;
};

/// The character's feather width (paper §6's alpha ramp), merged while the slider moves.
class SetFeatherCommand : public DocumentCommand {
public:
    SetFeatherCommand(ProjectDocument& document, long long character, int pixels);
    void apply() override;
    void revert() override;
    int id() const override { return int(MergeId::Feather); }
    bool mergeWith(const QUndoCommand* other) override;

private:
    long long character_;
    int before_, after_;
};

/// The compositing order of the regions (bottom first).
class SetRegionOrderCommand : public DocumentCommand {
public:
    SetRegionOrderCommand(ProjectDocument& document, long long character, std::vector<std::string> order);
    void apply() override;
    void revert() override;

private:
    long long character_;
    std::vector<std::string> before_, after_;
};

/// The number of states of one muscle (undo puts back the samples a removal dropped).
class SetMuscleStatesCommand : public DocumentCommand {
public:
    SetMuscleStatesCommand(ProjectDocument& document, long long character, const std::string& region, int muscle, int states);
    void apply() override;
    void revert() override;

private:
    long long character_;
    std::string region_;
    int muscle_, states_;
    std::vector<StateSample> before_;
};

/// Every sample of one muscle at once (several files dropped on a row; states suggested from video).
class SetMuscleSamplesCommand : public DocumentCommand {
public:
    SetMuscleSamplesCommand(ProjectDocument& document, long long character, const std::string& region, int muscle,
                            std::vector<StateSample> samples, const QString& text);
    void apply() override;
    void revert() override;

private:
    long long character_;
    std::string region_;
    int muscle_;
    std::vector<StateSample> before_, after_;
};

/// One state's sample: a dropped or chosen file, a frame of video, or the placeholder (clear).
class SetSampleCommand : public DocumentCommand {
public:
    SetSampleCommand(ProjectDocument& document, long long character, const std::string& region, StateSample sample,
                     const QString& text);
    void apply() override;
    void revert() override;

private:
    long long character_;
    std::string region_;
    StateSample before_, after_;
};

/// Replaces a whole character (same name and id): a layered file imported into an existing character.
class ReplaceCharacterCommand : public DocumentCommand {
public:
    ReplaceCharacterCommand(ProjectDocument& document, long long character, Character after, const QString& text);
    void apply() override;
    void revert() override;

private:
    long long character_;
    Character before_, after_;
};

} // namespace coart::ui
