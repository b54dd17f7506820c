#pragma once
// FramingView — the training wizard's live picture (issue 15): the camera's or stream's picture, continuously,
// with the points the aligner found drawn on the face, a face-found indicator and the framing hints (too dark,
// too far, head turned). Shown on the Source page while a camera or stream is chosen, and on each gesture page
// before and between recordings, so the actor sees themselves the way the recording will.
//
// The work runs in core/pipeline/FramingMonitor (a worker thread, newest frame wins); this widget only shows the
// newest result. A camera is one device: whoever records from it (ClipCapture) stops the view first.
#include "core/pipeline/FramingMonitor.h"

#include <QWidget>

#include <atomic>
#include <mutex>
#include <optional>

class QLabel;

namespace coart::ui {

class FramingView : public QWidget {
    Q_OBJECT
public:
    explicit FramingView(QWidget* parent = nullptr);
    ~FramingView() override;

    /// Starts showing `spec` (openLiveSource's forms) aligned with `aligner` ("markers" or "landmarks"); a view
    /// already showing that source with that aligner keeps going. Errors (no camera…) show in the status line.
    void start(const std::string& spec, const std::string& aligner);
    /// Stops the picture (and frees the camera); the last picture stays.
    void stop();
    bool running() const;

    /// Shows a frame from elsewhere (the recording's frames while ClipCapture records), with no verdict.
    void showFrame(const cv::Mat& frame);

    // What is shown, for the tests.
    long long framesShown() const { return shown_; }
    bool faceFound() const { return faceFound_; }
    QString statusText() const;

signals:
    /// A new picture was shown with its verdict.
    void framed(bool faceFound);
    /// The source ended or failed by itself (`error` empty at the end of a video).
    void ended(const QString& error);

private:
    void drain();
    void showVerdict(const FramingFrame& f);

    std::unique_ptr<FramingMonitor> monitor_;
    std::string spec_, aligner_;
    QLabel* picture_;
    QLabel* badge_;
    QLabel* hints_;
    std::mutex pendingMutex_;
    std::optional<FramingFrame> pending_;
    int pendingGeneration_ = 0;
    std::atomic<bool> posted_{false};
    long long shown_ = 0;
    int generation_ = 0; // one per start(): a result queued by an earlier run is dropped
    bool faceFound_ = false;
};

} // namespace coart::ui
