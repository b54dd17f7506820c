#include "ui/wizard/RegionsPage.h"

#include "core/model/RegionMask.h"
#include "core/train/ActorTrainer.h"
#include "ui/ImageConvert.h"
#include "ui/wizard/TrainingWizard.h"
#include "ui/wizard/WizardSession.h"

#include <QButtonGroup>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QRadioButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <opencv2/imgproc.hpp>

namespace coart::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

// The neutral face with every region's mask tinted in its own colour and outlined, scaled up 2x.
QImage regionPicture(const cv::Mat& face, const FaceTemplate& t)
{
    cv::Mat bgr;
    if (face.empty())
        bgr = cv::Mat(t.canonicalSize, CV_8UC3, cv::Scalar(60, 60, 60));
    else
        cv::cvtColor(face, bgr, cv::COLOR_GRAY2BGR);
    cv::Mat tint = bgr.clone();
    for (std::size_t j = 0; j < t.regions.size(); ++j) {
        const cv::Scalar colour = cv::Scalar(((j * 97) % 200) + 55, ((j * 57 + 90) % 200) + 55, ((j * 131 + 30) % 200) + 55);
        const cv::Mat1b mask = regionMask(t.regions[j], t.canonicalSize);
        tint.setTo(colour, mask);
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
        cv::drawContours(bgr, contours, -1, colour, 1);
    }
    cv::addWeighted(bgr, 0.6, tint, 0.4, 0, bgr);
    cv::resize(bgr, bgr, {}, 2, 2, cv::INTER_NEAREST);
    return toQImage(bgr);
}

double iou(const cv::Mat1b& a, const cv::Mat1b& b)
{
    const int both = cv::countNonZero(a & b), either = cv::countNonZero(a | b);
    return either ? double(both) / either : 1.0;
}

} // namespace

RegionsPage::RegionsPage(TrainingWizard& wizard) : wizard_(wizard)
{
    setTitle(tr("Regions"));
    setSubTitle(tr("Left: the template's co-articulation regions. Right: where this actor's face moved in the "
                   "gestures (§3). Train on either, or on their union."));
    templateView_ = new QLabel;
    templateView_->setObjectName("templateRegions");
    proposalView_ = new QLabel;
    proposalView_->setObjectName("proposedRegions");
    overlap_ = new QTableWidget(0, 2);
    overlap_->setObjectName("regionOverlap");
    overlap_->setHorizontalHeaderLabels({tr("region"), tr("overlap (IoU)")});
    overlap_->horizontalHeader()->setStretchLastSection(true);
    overlap_->verticalHeader()->hide();
    choice_ = new QButtonGroup(this);
    auto* grid = new QGridLayout;
    grid->addWidget(new QLabel(tr("Template")), 0, 0);
    grid->addWidget(new QLabel(tr("Proposal")), 0, 1);
    grid->addWidget(templateView_, 1, 0);
    grid->addWidget(proposalView_, 1, 1);
    grid->addWidget(overlap_, 0, 2, 2, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(grid, 1);
    const std::pair<Choice, QString> choices[] = {{Choice::Template, tr("Use the &template's regions")},
                                                  {Choice::Proposal, tr("Use the &proposal")},
                                                  {Choice::Merge, tr("&Merge: each region the union of both")}};
    const char* names[] = {"regionsTemplate", "regionsProposal", "regionsMerge"};
    for (const auto& [c, text] : choices) {
        auto* b = new QRadioButton(text);
        b->setObjectName(names[static_cast<int>(c)]);
        choice_->addButton(b, static_cast<int>(c));
        layout->addWidget(b);
    }
    choice_->button(0)->setChecked(true);
}

FaceTemplate RegionsPage::merged(const FaceTemplate& t, const FaceTemplate& proposal)
{
    FaceTemplate out = t;
    for (std::size_t j = 0; j < out.regions.size() && j < proposal.regions.size(); ++j)
        out.regions[j].mask = regionMask(t.regions[j], t.canonicalSize) | regionMask(proposal.regions[j], t.canonicalSize);
    return out;
}

void RegionsPage::initializePage()
{
    WizardSession& s = wizard_.session();
    const FaceTemplate& t = s.faceTemplate();
    haveProposal_ = false;
    templateView_->setPixmap(QPixmap::fromImage(regionPicture(s.neutralFace(), t)));
    try {
        proposal_ = applyProposal(t, proposeRegionsFromClips(t, s.loadedClips()));
        haveProposal_ = true;
        proposalView_->setPixmap(QPixmap::fromImage(regionPicture(s.neutralFace(), proposal_)));
    } catch (const std::exception& e) {
        proposalView_->setText(tr("No proposal: %1").arg(q(e.what())));
    }
    overlap_->setRowCount(static_cast<int>(t.regions.size()));
    for (std::size_t j = 0; j < t.regions.size(); ++j) {
        overlap_->setItem(int(j), 0, new QTableWidgetItem(q(t.regions[j].name)));
        overlap_->setItem(int(j), 1, new QTableWidgetItem(
                                         haveProposal_ ? QString::number(iou(regionMask(t.regions[j], t.canonicalSize),
                                                                             regionMask(proposal_.regions[j], t.canonicalSize)),
                                                                         'f', 2)
                                                       : QString("—")));
    }
    for (int c : {1, 2})
        choice_->button(c)->setEnabled(haveProposal_);
    if (!haveProposal_)
        choice_->button(0)->setChecked(true);
}

void RegionsPage::setChoice(Choice c) { choice_->button(static_cast<int>(c))->setChecked(true); }

bool RegionsPage::validatePage()
{
    WizardSession& s = wizard_.session();
    const auto c = static_cast<Choice>(choice_->checkedId());
    const FaceTemplate chosen = !haveProposal_ || c == Choice::Template ? s.faceTemplate()
                                : c == Choice::Proposal                ? proposal_
                                                                       : merged(s.faceTemplate(), proposal_);
    s.trainingTemplate = chosen;
    return true;
}

} // namespace coart::ui
