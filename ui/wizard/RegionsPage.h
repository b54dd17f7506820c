#pragma once
// RegionsPage — the ROI proposal of paper §3 over the actor's own neutral face, beside the template's regions:
// where the actor's skin actually moved in each gesture. Accept the template, the proposal, or a merge (each
// region the union of both). Training then uses the regions chosen.
#include "core/model/FaceTemplate.h"

#include <QWizardPage>

class QButtonGroup;
class QLabel;
class QTableWidget;

namespace coart::ui {

class TrainingWizard;

class RegionsPage : public QWizardPage {
    Q_OBJECT
public:
    enum class Choice { Template, Proposal, Merge };
    explicit RegionsPage(TrainingWizard& wizard);
    void initializePage() override;
    bool validatePage() override;
    void setChoice(Choice c);
    /// The ROI proposal of §3 from this session's clips (when hasProposal()).
    const FaceTemplate& proposal() const { return proposal_; }
    bool hasProposal() const { return haveProposal_; }

    /// Each region's mask the union of the template's and the proposal's.
    static FaceTemplate merged(const FaceTemplate& t, const FaceTemplate& proposal);

private:
    TrainingWizard& wizard_;
    QLabel* templateView_;
    QLabel* proposalView_;
    QTableWidget* overlap_;
    QButtonGroup* choice_;
    FaceTemplate proposal_;
    bool haveProposal_ = false;
};

} // namespace coart::ui
