#pragma once
// StateSlot — one state of one muscle in the discretisation editor: a thumbnail of its sample, the state's
// number and where the sample came from (a file's name, a clip and frame, or "neutral" for a placeholder). It
// accepts PNG and SVG files dropped from a file manager (real file URLs); a click asks for a file; its context
// menu also takes a frame of a training clip (ClipFramePicker) or clears it. State 0 is the neutral face and takes no drops.
// The mouth shapes pane (MouthShapesPane) reuses it with a shape's letter for the state's number and without clip frames.
#include <QFrame>
#include <QStringList>

class QLabel;
class QMimeData;

namespace coart::ui {

class StateSlot : public QFrame {
    Q_OBJECT
public:
    StateSlot(int muscle, int state, QWidget* parent = nullptr);

    int muscle() const { return muscle_; }
    int state() const { return state_; }
    void setPicture(const QImage& image, const QString& source);
    QString source() const;
    /// What the caption shows before the source (the state's number unless set), and the clear action's text.
    void setLabel(const QString& label, const QString& clearText);
    /// Whether the context menu offers a frame of a training clip (default true).
    void setClipFramesOffered(bool offered) { clipFrames_ = offered; }

    /// The local files of a drop that the studio reads as art (PNG, SVG), in name order.
    static QStringList artFiles(const QMimeData* mime);

signals:
    void filesDropped(const QStringList& files);
    void chooseRequested();
    void clipFrameRequested();
    void clearRequested();

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dragLeaveEvent(QDragLeaveEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    int muscle_, state_;
    QString label_, clearText_;
    bool clipFrames_ = true;
    QLabel* picture_;
    QLabel* caption_;
};

} // namespace coart::ui
