#include "ui/wizard/TrainingWizard.h"

#include "core/model/SpeechGesture.h"
#include "ui/ProjectDocument.h"
#include "ui/wizard/ActorPage.h"
#include "ui/wizard/ClipPage.h"
#include "ui/wizard/CoarticulationPage.h"
#include "ui/wizard/RegionsPage.h"
#include "ui/wizard/ReportPage.h"
#include "ui/wizard/ReviewPage.h"
#include "ui/wizard/SourcePage.h"
#include "ui/wizard/TrainPage.h"
#include "ui/wizard/WizardSession.h"

#include <algorithm>

namespace coart::ui {

TrainingWizard::TrainingWizard(ProjectDocument& document, const StudioPrompts& prompts, QWidget* parent,
                               const QString& actor)
    : QWizard(parent), session_(std::make_unique<WizardSession>(document)), prompts_(prompts)
{
    setObjectName("trainingWizard");
    setWindowTitle(tr("Training Session"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnStartPage);
    setMinimumSize(760, 620);
    gestures_.push_back("neutral");
    for (const Gesture& g : document.faceTemplate().gestures)
        gestures_.push_back(g.name);
    // Reading a sentence aloud (issue 28): the mouth learns talking as talking, never as a smile. Last, because it
    // is the one clip that is not a single gesture, and optional like the gestures.
    if (!speechMuscles(document.faceTemplate()).empty())
        gestures_.push_back(kSpeechGesture);

    setPage(ActorPageId, new ActorPage(*this, actor));
    setPage(SourcePageId, new SourcePage(*this));
    for (std::size_t i = 0; i < gestures_.size(); ++i)
        setPage(FirstClipPageId + static_cast<int>(i), new ClipPage(*this, gestures_[i]));
    setPage(CoarticulationPageId, new CoarticulationPage(*this));
    setPage(ReviewPageId, new ReviewPage(*this));
    setPage(RegionsPageId, new RegionsPage(*this));
    setPage(TrainPageId, new TrainPage(*this));
    setPage(ReportPageId, new ReportPage(*this));
    setStartId(ActorPageId);
}

TrainingWizard::~TrainingWizard() = default;

int TrainingWizard::clipPageId(const std::string& gesture) const
{
    const auto it = std::find(gestures_.begin(), gestures_.end(), gesture);
    if (it != gestures_.end())
        return FirstClipPageId + static_cast<int>(it - gestures_.begin());
    return gesture.find('+') != std::string::npos ? CoarticulationPageId : -1;
}

int TrainingWizard::firstMissingClipPage() const
{
    const auto clips = session_->clips();
    for (const std::string& g : gestures_)
        if (!clips.count(g))
            return clipPageId(g);
    return ReviewPageId;
}

void TrainingWizard::goToPage(int id)
{
    const QList<int> visited = visitedIds();
    if (!visited.contains(id))
        return;
    while (currentId() != id && currentId() != -1 && visitedIds().size() > 1)
        back();
}

} // namespace coart::ui
