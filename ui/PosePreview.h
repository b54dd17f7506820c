#pragma once
// PosePreview — the character driven right there while the artist draws: a slider per muscle (the muscle levels
// an actor's analysis would give), and per region a state picker that forces one state, composited exactly as
// `coart render` composes a frame (characterMix → Compositor, hard or linear blend). Any change of the
// character (a new sample, a moved region) recomposes it; how long that took is shown and kept for the tests.
#include "core/render/Compositor.h"
#include "core/render/StateMapping.h"

#include <QWidget>

#include <map>
#include <memory>
#include <vector>

class QComboBox;
class QLabel;
class QSlider;

namespace coart::ui {

class ProjectDocument;

class PosePreview : public QWidget {
    Q_OBJECT
public:
    explicit PosePreview(ProjectDocument& document, QWidget* parent = nullptr);

    void setCharacter(long long id);
    /// Sets a muscle's slider (level in [0, 1]).
    void setLevel(int muscle, double level);
    /// Forces `region` to (muscle, state); muscle -1 with state 0 forces neutral; state -1 follows the sliders.
    void setRegionState(const QString& region, int muscle, int state);
    void setBlendMode(BlendMode mode);

    /// The last composed frame (BGRA at the canvas size) and how long the last refresh took.
    const cv::Mat& frame() const { return frame_; }
    double lastRefreshMs() const { return lastRefreshMs_; }

signals:
    void refreshed(double milliseconds);

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void rebuildControls();
    void showFrame();
    void recompose(bool characterChanged);
    std::vector<RegionMix> mixes() const;

    ProjectDocument& document_;
    long long character_ = 0;
    std::vector<double> levels_;
    std::map<std::string, std::pair<int, int>> forced_; ///< region → (muscle, state)
    BlendMode mode_ = BlendMode::Hard;
    Character shown_; ///< the character as last stored (the compositor refers to it)
    std::unique_ptr<Compositor> compositor_;
    cv::Mat frame_;
    double lastRefreshMs_ = 0;
    QLabel* image_;
    QLabel* timing_;
    QComboBox* blend_;
    QWidget* controls_;
    std::map<int, QSlider*> sliders_;
    std::map<std::string, QComboBox*> pickers_;
};

} // namespace coart::ui
