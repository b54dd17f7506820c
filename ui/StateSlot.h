#pragma once
// StateSlot — one state of one muscle in the discretisation editor: a thumbnail of its sample, the state's
// number and where the sample came from (a file's name, a clip and frame, or "neutral" for a placeholder). It
// accepts PNG and SVG files dropped from a file manager (real file URLs); a click asks for a file; its context
// menu also takes a frame of a training clip (ClipFramePicker) or clears it. State 0 is the neutral face and takes no drops.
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
    QLabel* picture_;
    QLabel* caption_;
};

} // namespace coart::ui
