#pragma once
// VideoScrubber — a video (or a folder of images) to scrub through and mark: the frame under the slider, "Mark in"
// and "Mark out" with a thumbnail of each mark, and the marked range. The training wizard marks each gesture's
// range in one long video with it (issue 15), or trims a clip of its own.
#include "core/io/FrameSource.h"
#include "core/model/FrameRange.h"

#include <QWidget>

#include <memory>

class QLabel;
class QPushButton;
class QSlider;

namespace coart::ui {

class VideoScrubber : public QWidget {
    Q_OBJECT
public:
    explicit VideoScrubber(QWidget* parent = nullptr);
    ~VideoScrubber() override;

    /// Opens `path` (a video or an image folder: core/io/FrameSource.h); the marks span all of it. Throws
    /// coart::Error naming the path when it cannot be read or seeked.
    void open(const QString& path);
    void close();
    bool isOpen() const { return source_ != nullptr; }
    const QString& path() const { return path_; }
    int frameCount() const { return frames_; }

    /// Shows frame `index` (the slider follows).
    void showFrame(int index);
    int currentFrame() const;
    void markIn();
    void markOut();
    /// Sets both marks (clamped to the video, in <= out).
    void setRange(const FrameRange& range);
    FrameRange range() const { return range_; }

    QSlider* slider() const { return slider_; }

signals:
    void rangeChanged(coart::FrameRange range);

private:
    QImage frameImage(int index, int height);
    void updateMarks();

    QString path_;
    std::unique_ptr<FrameSource> source_;
    int frames_ = 0;
    FrameRange range_;
    QLabel* view_;
    QSlider* slider_;
    QLabel* position_;
    QLabel* inThumb_;
    QLabel* outThumb_;
    QLabel* marks_;
    QPushButton* markIn_;
    QPushButton* markOut_;
};

} // namespace coart::ui
