#pragma once
// CharacterEditor — the central editor of a character: the region editor (placement, mask, feather, compositing
// order), the discretisation editor of the selected region (state slots that take drops) and the pose preview
// (the character composited as `coart render` does, from sliders), side by side so an artist sees each change
// as it is made. All three mirror the document; every change they make is a command on its undo stack.
#include <QWidget>

class QLabel;
class QSplitter;

namespace coart::ui {

class DiscretisationEditor;
class MouthShapesPane;
class PosePreview;
class ProjectDocument;
class RegionEditor;
struct StudioPrompts;

class CharacterEditor : public QWidget {
    Q_OBJECT
public:
    CharacterEditor(ProjectDocument& document, const StudioPrompts* prompts, QWidget* parent = nullptr);

    void setCharacter(long long id);
    long long character() const { return character_; }

    RegionEditor* regionEditor() const { return regions_; }
    DiscretisationEditor* discretisationEditor() const { return states_; }
    MouthShapesPane* mouthShapesPane() const { return mouth_; }
    PosePreview* posePreview() const { return preview_; }
    QSplitter* splitter() const { return split_; }

private:
    void updateTitle();

    ProjectDocument& document_;
    long long character_ = 0;
    QLabel* title_;
    QSplitter* split_;
    RegionEditor* regions_;
    DiscretisationEditor* states_;
    MouthShapesPane* mouth_;
    PosePreview* preview_;
    QLabel* statesTitle_;
};

} // namespace coart::ui
