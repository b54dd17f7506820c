#pragma once
// TakePlayer — the studio's view of a recorded take (issue 14), shown in the centre when the project tree selects
// a take: a character animated from the take's stored curves, a slider to scrub and Play to play it at its own
// rate, every muscle's curve over the whole take with a cursor at the frame shown, and the two ways out of the
// studio — Render (MP4 or PNG frames, behind a progress dialog with Cancel: core/pipeline/CharacterVideo, the
// code of `coart take render`) and Export Curves (CSV or JSON, coart or OpenFace columns: the writers of
// `coart take export`, so the file is the one `coart analyze --out` wrote for the same analysis).
//
// The character is composed exactly as the renderer composes a frame (characterMix + Compositor); cross-fades are
// left to Render, since they depend on the frames before, which scrubbing skips.
#include "core/render/Character.h"
#include "core/render/StateMapping.h"
#include "db/TakeStore.h"
#include "ui/StudioPrompts.h"

#include <QImage>
#include <QWidget>

#include <memory>

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;

namespace coart {
class Compositor;
}

namespace coart::ui {

class LivePlot;
class ProjectDocument;

class TakePlayer : public QWidget {
    Q_OBJECT
public:
    TakePlayer(ProjectDocument& document, const StudioPrompts* prompts, QWidget* parent = nullptr);
    ~TakePlayer() override;

    /// Shows take `id` (0: none) from its first frame.
    void setTake(long long id);
    long long take() const { return take_; }
    /// The character the take drives, by name; false when the project has none of that name.
    bool setCharacter(const QString& name);
    void setBlend(BlendMode mode);

    int frameCount() const { return static_cast<int>(loaded_.frames.size()); }
    /// Shows frame `frame` (clamped): the slider, the character and the plot's cursor follow.
    void seek(int frame);
    int currentFrame() const { return frame_; }
    void play(bool on);
    bool isPlaying() const;
    /// The character as shown at the current frame (canvas size), or null with no character.
    QImage characterImage() const { return picture_; }
    LivePlot* plot() const { return plot_; }

    /// Renders the take with the current character and blend to `out` (.mp4 or a folder), behind a progress
    /// dialog; false (and the reason through the prompts) on failure or cancel, the output left as it was. Done,
    /// the prompts say where it went and offer to open it.
    bool renderTo(const QString& out);
    /// Writes the take's curves to `out` (.csv or .json); `openFace` writes OpenFace 2.x columns (CSV only). Done,
    /// the prompts say where it went.
    bool exportTo(const QString& out, bool openFace);

signals:
    void frameShown(int frame);

private:
    void buildUi();
    void reloadCharacters();
    void showFrame();
    void fail(const QString& title, const QString& text);
    /// Says what was written where (StudioPrompts::showWritten: Open, Show in Folder).
    void written(const QString& title, const QString& text, const QString& path);

    ProjectDocument& document_;
    const StudioPrompts* prompts_;
    long long take_ = 0;
    db::Take loaded_;
    long long character_ = 0;
    bool noneChosen_ = false; ///< the user chose "(no character)": a reload keeps it
    BlendMode blend_ = BlendMode::Hard;
    std::unique_ptr<Character> characterCopy_; // the compositor keeps a reference: a copy the document cannot replace
    std::unique_ptr<Compositor> compositor_;
    int frame_ = 0;
    QImage picture_;

    QLabel* title_ = nullptr;
    QComboBox* characterBox_ = nullptr;
    QComboBox* blendBox_ = nullptr;
    QLabel* view_ = nullptr;
    QSlider* slider_ = nullptr;
    QPushButton* playButton_ = nullptr;
    QLabel* frameLabel_ = nullptr;
    LivePlot* plot_ = nullptr;
    QTimer* timer_ = nullptr;
};

} // namespace coart::ui
