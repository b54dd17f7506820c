#pragma once
// TakeSoundTrack — under a take's curves in the take player: the waveform of the take's sound and its mouth cues as
// a row of boxes (Rhubarb's letters), on the same seconds as the curves, with the cursor at the frame shown. An
// artist fixes a cue by hand: its context menu gives it another shape, and the boundary between two cues can be
// dragged. The track changes nothing itself: it says what was asked (shapeRequested, boundaryRequested) and the
// take player pushes the undoable command (ui/commands/SetTakeCuesCommand).
#include "core/audio/AudioClip.h"
#include "core/lipsync/MouthCue.h"

#include <QWidget>

#include <optional>
#include <vector>

namespace coart::ui {

class TakeSoundTrack : public QWidget {
    Q_OBJECT
public:
    explicit TakeSoundTrack(QWidget* parent = nullptr);

    /// The sound (none: "no sound" is drawn) and the cues to show, over seconds `from`..`to`.
    void setTrack(const std::optional<AudioClip>& sound, const MouthCueTrack& cues, double from, double to);
    void setCues(const MouthCueTrack& cues);
    const MouthCueTrack& cues() const { return cues_; }
    /// The cursor (seconds).
    void setMarker(double seconds);
    /// Left and right margins in pixels, so the seconds line up with the curves' plot area above.
    void setMargins(int left, int right);

    /// Pixel column of `seconds`, and back.
    double xOf(double seconds) const;
    double secondsAt(double x) const;
    /// The cue under pixel column `x`, or -1.
    int cueAt(double x) const;
    /// The cue whose start lies within a few pixels of `x` (a draggable boundary: never the first cue), or -1.
    int boundaryAt(double x) const;

    QSize sizeHint() const override { return {400, 90}; }

signals:
    void shapeRequested(int cue, coart::MouthShape shape);
    /// A boundary dragged: the start of `cue` (and the end of the one before) to `seconds`.
    void boundaryRequested(int cue, double seconds);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void contextMenuEvent(QContextMenuEvent* e) override;

private:
    void rebuildPeaks();
    QRectF waveRect() const;
    QRectF cueRect() const;

    std::optional<AudioClip> sound_;
    MouthCueTrack cues_;
    double from_ = 0, to_ = 1, marker_ = -1;
    int left_ = 0, right_ = 0;
    std::vector<std::pair<float, float>> peaks_; // per pixel column: min, max of the samples under it
    int peaksWidth_ = -1;
    int dragging_ = -1;    // the cue whose start is being dragged
    double dragTo_ = 0;    // where, while dragging
};

} // namespace coart::ui
