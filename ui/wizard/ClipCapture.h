#pragma once
// ClipCapture — the "record or mark" part of a training wizard page (issue 15): for the session's source, the
// way to get one clip of one gesture into the project, and the check of it.
//   - a video per gesture / an image folder per gesture: choose it, trim it with the scrubber if needed;
//   - one long video: scrub to the gesture, mark in and out (the marks are saved with the clip);
//   - camera / live stream: the live picture with its face-found indicator (FramingView) while the page is shown,
//     then a countdown and a few seconds recorded.
// "Store" puts the clip into the project at once (a crash loses at most the clip being recorded) and then
// checks it: face found, the expected regions moved (core/train/GestureCheck.h), with a specific warning.
// Doing it again replaces the clip (redo).
#include "core/train/GestureCheck.h"
#include "ui/ProgressTask.h"

#include <QWidget>

#include <optional>
#include <string>

class QLabel;
class QPushButton;
class QDoubleSpinBox;

namespace coart::ui {

class FramingView;
class VideoScrubber;
class WizardSession;
struct StudioPrompts;

class ClipCapture : public QWidget {
    Q_OBJECT
public:
    ClipCapture(WizardSession& session, const StudioPrompts& prompts, const std::string& gesture,
                QWidget* parent = nullptr);

    void setGesture(const std::string& gesture);
    const std::string& gesture() const { return gesture_; }
    /// Shows the controls of the session's source and what is stored for the gesture.
    void refresh();

    /// Videos / image folders: asks for the file or folder and opens it in the scrubber.
    void choose();
    /// Stores the scrubber's marked range (or records, for a live source) and checks the clip. False when
    /// nothing was stored (cancelled, or an error the user was told about).
    bool store();
    /// Recording length, seconds (camera and stream).
    void setRecordSeconds(double seconds);

    VideoScrubber* scrubber() const { return scrubber_; }
    FramingView* framing() const { return framing_; }
    /// The last check of this gesture's clip (unset before one ran).
    const std::optional<GestureCheckResult>& lastCheck() const { return check_; }
    QString status() const;

signals:
    /// A clip of the gesture was stored (and checked).
    void stored(const QString& gesture);

protected:
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    bool live() const;
    /// Camera / stream, while shown and not recording: the live picture runs.
    void updatePicture();
    void runCheck();
    void showError(const QString& text);
    /// Whether the step ran to its end; a failure is shown (a cancel is not an error).
    bool succeeded(const ProgressTask::Result& r);

    WizardSession& session_;
    const StudioPrompts& prompts_;
    std::string gesture_;
    std::optional<GestureCheckResult> check_;
    QPushButton* choose_;
    VideoScrubber* scrubber_;
    FramingView* framing_;
    bool recording_ = false;
    QDoubleSpinBox* seconds_;
    QPushButton* store_;
    QLabel* status_;
    QLabel* check_label_;
};

} // namespace coart::ui
