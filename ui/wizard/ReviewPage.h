#pragma once
// ReviewPage — every stored clip aligned as training will align it, and each gesture clip's detected bounded
// range (onset → peak) on a timeline with thumbnails; dragging an end stores it as the clip's manual range
// (db gesture_ranges), which training then uses instead of detecting it. Clips whose check failed say why.
#include <QWizardPage>

#include <vector>

class QLabel;
class QVBoxLayout;

namespace coart::ui {

class RangeTimeline;
class TrainingWizard;

class ReviewPage : public QWizardPage {
    Q_OBJECT
public:
    explicit ReviewPage(TrainingWizard& wizard);
    void initializePage() override;
    bool isComplete() const override;

    /// One timeline per loaded gesture clip, in the session's order (the neutral clip has none: nullptr).
    const std::vector<RangeTimeline*>& timelines() const { return timelines_; }

private:
    TrainingWizard& wizard_;
    QLabel* summary_;
    QVBoxLayout* rows_;
    std::vector<RangeTimeline*> timelines_;
};

} // namespace coart::ui
