#pragma once
// ClipFramePicker — one state's sample from one frame of a training clip, chosen by eye (paper §6's "video
// rewrite" samples, by hand): the artist picks one of the actors' clips, which is analysed once (behind a progress
// dialog: core/pipeline/ClipFrames), scrubs its frames while the region's crop of each is shown with the level
// the actor's model reads for the muscle, and presses "Use this frame for state k". *Suggest* jumps to the frame
// Character ▸ Extract States from Video would pick (suggestStates: the level nearest k/n, other muscles at rest).
// The choice is one undoable SetSampleCommand, with the clip and frame as the sample's provenance.
//
// For a mouth shape (issue 25: a Mouth shapes slot takes a clip frame as the states do) the crop is the mouth
// area's (mouthFrameDrawing), Suggest picks the frame whose mouth opening is nearest the shape's, and the choice is
// a SetMouthShapeCommand.
#include "core/model/FaceTemplate.h"
#include "core/render/VideoSamples.h"

#include <QDialog>
#include <QImage>
#include <QStringList>

#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;

namespace coart::ui {

class ProjectDocument;
struct StudioPrompts;

class ClipFramePicker : public QDialog {
    Q_OBJECT
public:
    /// For state `state` of template muscle `muscle` in region `region` of character `character`.
    ClipFramePicker(ProjectDocument& document, const StudioPrompts* prompts, long long character, const QString& region,
                    int muscle, int state, QWidget* parent = nullptr);
    /// For mouth shape `shape` of character `character`.
    ClipFramePicker(ProjectDocument& document, const StudioPrompts* prompts, long long character, MouthShape shape,
                    QWidget* parent = nullptr);

    /// "actor / clip (gesture)" of every gesture clip of an actor with a trained model.
    QStringList clipLabels() const;
    /// Analyses the clip (progress dialog); false, with the reason through the prompts, on failure or cancel.
    bool chooseClip(const QString& label);
    int frameCount() const { return static_cast<int>(frames_.size()); }
    /// Shows analysed frame `index` (clamped); the slider follows.
    void setFrame(int index);
    int currentFrame() const { return current_; }
    /// The clip frame number (not the index: frames without the face are left out) shown.
    int clipFrame() const;
    /// Jumps to the frame suggestStates picks for this state.
    void suggest();
    /// The crop shown (the sample the state would get), at the placement's size.
    QImage samplePicture() const { return picture_; }
    /// Stores the shown frame as the state's sample (one undoable command) and closes; false when refused.
    bool useFrame();

private:
    void build(const QString& useText, const QString& suggestTip);
    void showCurrent();
    void fail(const QString& title, const QString& text);

    ProjectDocument& document_;
    const StudioPrompts* prompts_;
    long long character_;
    std::string region_;
    int muscle_ = -1, state_ = 0;
    std::optional<MouthShape> shape_; ///< a mouth shape's picker (else a region state's)
    Region templateRegion_;
    std::vector<long long> clipIds_; // per clip label
    std::vector<long long> models_;  // the model that analyses each
    std::vector<CanonicalFrame> frames_;
    QString clipName_;
    int current_ = -1;
    QImage picture_;

    QComboBox* clipBox_ = nullptr;
    QSlider* slider_ = nullptr;
    QLabel* view_ = nullptr;
    QLabel* face_ = nullptr; // the whole canonical frame, the region outlined
    QLabel* info_ = nullptr;
    QPushButton* suggestButton_ = nullptr;
    QPushButton* useButton_ = nullptr;
};

} // namespace coart::ui
