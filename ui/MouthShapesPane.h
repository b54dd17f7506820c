#pragma once
// MouthShapesPane — the mouth shapes of the character being edited (issue 25; core/render/MouthShapes.h): a row of
// nine slots, Ⓐ–Ⓗ and Ⓧ, each with its drawing's thumbnail and source, or the neutral mouth and what the shape
// falls back to while it is not drawn. A slot takes a PNG or SVG dropped on it or chosen by a click (art of the
// canvas' size is cropped to the mouth area, art of the area's size used as it is, any other size asks whether to
// scale it), its context menu takes a frame of a training clip (ClipFramePicker) or clears it. The title says whether the character talks with its drawings (Ⓐ–Ⓕ
// all drawn) or which basic shapes are still missing. Every change is a SetMouthShapeCommand on the document.
#include "core/lipsync/MouthShape.h"

#include <QWidget>

#include <array>

class QLabel;

namespace coart::ui {

class ClipFramePicker;
class ProjectDocument;
class StateSlot;
struct StudioPrompts;

class MouthShapesPane : public QWidget {
    Q_OBJECT
public:
    MouthShapesPane(ProjectDocument& document, const StudioPrompts* prompts, QWidget* parent = nullptr);

    void setCharacter(long long id);
    StateSlot* slot(MouthShape shape) const { return slots_[static_cast<std::size_t>(shape)]; }
    QLabel* title() const { return title_; }
    /// A drop of `files` (the first is used) on the slot of `shape`; false when nothing changed (refused or
    /// cancelled; a refusal is reported naming the file).
    bool dropFiles(MouthShape shape, const QStringList& files);
    /// Clears the slot of `shape`; false when it was empty.
    bool clear(MouthShape shape);
    /// Opens the clip frame picker for `shape` (the slot's "From a clip frame…"); null when read-only.
    ClipFramePicker* pickFromClip(MouthShape shape);

private:
    void refresh();
    void chooseFile(MouthShape shape);

    ProjectDocument& document_;
    const StudioPrompts* prompts_;
    long long character_ = 0;
    QLabel* title_;
    std::array<StateSlot*, 9> slots_{};
};

} // namespace coart::ui
