#pragma once
// TrainingWizard — takes an actor from nothing to a trained model they can preview (issue 15; DESIGN.md "The
// studio"): Actor → Source → Neutral → one page per gesture of the project's template → optional co-articulation
// gestures → Review (bounded ranges) → Regions (ROI proposal vs template) → Train → Report.
//
// The template is read generically: one page per template gesture, whatever their number. Clips go into the
// project as they are recorded or marked (ui/wizard/WizardSession.h), so cancelling, quitting or crashing loses
// at most the clip in hand and the next wizard for that actor offers to resume; training runs off the UI thread
// and its model is stored only when it is complete. The Report's "Open live preview" emits openLivePreview.
#include <QWizard>

#include <memory>
#include <string>
#include <vector>

namespace coart::ui {

class ProjectDocument;
class WizardSession;
struct StudioPrompts;

class TrainingWizard : public QWizard {
    Q_OBJECT
public:
    enum PageId {
        ActorPageId = 0,
        SourcePageId = 1,
        FirstClipPageId = 10, ///< the neutral page; gesture i of the template is FirstClipPageId + 1 + i
        CoarticulationPageId = 1000,
        ReviewPageId,
        RegionsPageId,
        TrainPageId,
        ReportPageId,
    };

    /// `prompts` must outlive the wizard (the main window's). `actor`: preselected on the Actor page.
    TrainingWizard(ProjectDocument& document, const StudioPrompts& prompts, QWidget* parent = nullptr,
                   const QString& actor = {});
    ~TrainingWizard() override;

    WizardSession& session() const { return *session_; }
    const StudioPrompts& prompts() const { return prompts_; }

    /// "neutral", then the template's gestures in order: one clip page each.
    const std::vector<std::string>& clipGestures() const { return gestures_; }
    /// The page of `gesture` (a clip page, or the co-articulation page for "a+b"); -1 when there is none.
    int clipPageId(const std::string& gesture) const;
    /// The first clip page without a stored clip (the Review when every one has one).
    int firstMissingClipPage() const;
    /// Goes back to page `id` (a page already visited), e.g. to redo a weak gesture from the report.
    void goToPage(int id);

signals:
    /// The Report's "Open live preview": the trained model's id (the main window opens the live preview on it).
    void openLivePreview(long long modelId);

private:
    std::unique_ptr<WizardSession> session_;
    const StudioPrompts& prompts_;
    std::vector<std::string> gestures_;
};

} // namespace coart::ui
