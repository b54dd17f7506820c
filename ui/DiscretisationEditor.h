#pragma once
// DiscretisationEditor — the artist's discretisation of one region (paper §6): per muscle of the region a row of
// state slots, state 0 (the neutral face) then states 1..n, each with its sample's thumbnail and source, and
// buttons to add or remove a state; the number of slots is the discretisation. Samples arrive by drag and drop
// (one file on a slot; several files on a row fill its slots in name order from where they were dropped, adding
// states as needed), by choosing a file, or from a frame of a training clip (ClipFramePicker). Every change is a command pushed on the document.
//
// Art at the canvas size is cropped to the region's placement, art of the placement's size used as it is; any
// other size asks whether to scale it (no: nothing changes). A file that cannot be read as art is reported,
// naming it, and nothing changes.
#include <QScrollArea>

#include <string>

class QGridLayout;
class QLabel;

namespace coart::ui {

class ClipFramePicker;
class ProjectDocument;
class StateSlot;
struct StudioPrompts;

class DiscretisationEditor : public QScrollArea {
    Q_OBJECT
public:
    DiscretisationEditor(ProjectDocument& document, const StudioPrompts* prompts, QWidget* parent = nullptr);

    void setCharacter(long long id);
    void setRegion(const QString& region);
    const QString& region() const { return region_; }

    /// The slot of (template muscle, state), null when not shown.
    StateSlot* slot(int muscle, int state) const;
    /// What a drop of `files` on (muscle, firstState) does; false when nothing changed (refused or cancelled).
    bool dropFiles(int muscle, int firstState, const QStringList& files);
    /// Adds one state to the muscle, or removes its last one.
    bool addState(int muscle);
    bool removeState(int muscle);
    /// Opens the clip frame picker for (muscle, state), window-modal; it deletes itself when closed.
    ClipFramePicker* pickFromClip(int muscle, int state);

private:
    void rebuild();
    void chooseFile(int muscle, int state);
    void clearState(int muscle, int state);
    QString sourceText(long long character, int muscle, int state) const;

    ProjectDocument& document_;
    const StudioPrompts* prompts_;
    long long character_ = 0;
    QString region_;
    QWidget* content_;
    QGridLayout* grid_;
};

} // namespace coart::ui
