#include "ui/wizard/ReportPage.h"

#include "core/train/GatedEntries.h"
#include "core/train/GestureCheck.h"
#include "ui/Counted.h"
#include "ui/wizard/ActuationPlot.h"
#include "ui/wizard/TrainingWizard.h"
#include "ui/wizard/WizardSession.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QTableWidget>
#include <QVBoxLayout>

#include <map>

namespace coart::ui {

namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }
}

ReportPage::ReportPage(TrainingWizard& wizard) : wizard_(wizard)
{
    setTitle(tr("Report"));
    setSubTitle(tr("How well the new model reads each muscle on frames it was not trained on, and each gesture's "
                   "actuation under it."));
    setFinalPage(true);
    summary_ = new QLabel;
    summary_->setObjectName("reportSummary");
    summary_->setWordWrap(true);
    table_ = new QTableWidget(0, 5);
    table_->setObjectName("reportTable");
    table_->setHorizontalHeaderLabels({tr("region"), tr("muscle"), tr("accuracy"), tr("level error"), tr("held out")});
    const QStringList tips{
        tr("The face region the muscle acts on"), tr("The muscle (or a pseudo-muscle such as lips-apart)"),
        tr("Of the held-out frames where this muscle acts (level 0.2 or more), the share read as this muscle"),
        tr("Mean difference between the level read and the frame's true level on its gesture (0 to 1)"),
        tr("How many of the gesture's frames were held out and tested (of them, where the muscle acts)")};
    for (int c = 0; c < tips.size(); ++c)
        table_->horizontalHeaderItem(c)->setToolTip(tips[c]);
    table_->setMinimumHeight(120);
    legend_ = new QLabel(
        tr("<small><b>held out</b>: training was repeated without every n-th frame of each gesture and of the neutral "
           "face, and those frames were read by the model that never saw them, as a new performance would be. "
           "<b>accuracy</b>: of those where the muscle acts (level ≥ 0.2), the share read as the right muscle "
           "(<i>coart eval</i>'s active-muscle accuracy). <b>level error</b>: how far the level read is from the "
           "frame's level on its gesture, 0 to 1. <b>held out</b> column: frames tested (acting ones in "
           "brackets).</small>"));
    legend_->setObjectName("reportLegend");
    legend_->setWordWrap(true);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    plot_ = new ActuationPlot;
    plot_->setObjectName("actuationPlot");
    redo_ = new QVBoxLayout;
    auto* preview = new QPushButton(tr("Open &live preview"));
    preview->setObjectName("openLivePreview");
    connect(preview, &QPushButton::clicked, this, [this] {
        if (wizard_.session().modelId() > 0)
            emit wizard_.openLivePreview(wizard_.session().modelId());
    });
    auto* top = new QHBoxLayout;
    top->addWidget(summary_, 1);
    top->addWidget(preview, 0, Qt::AlignTop);
    // The warnings (what to do) above the curves, both in a scroll area: the plot is as tall as its lanes, and in a
    // page too small for all of it a layout squeezed below its widgets' minimum sizes drew the warning rows over
    // the curves (issue 27).
    auto* lower = new QWidget;
    auto* lowerLayout = new QVBoxLayout(lower);
    lowerLayout->setContentsMargins(0, 0, 0, 0);
    lowerLayout->addLayout(redo_);
    lowerLayout->addWidget(plot_);
    lowerLayout->addStretch(1);
    auto* scroll = new QScrollArea;
    scroll->setObjectName("reportScroll");
    scroll->setWidget(lower);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(table_, 2);
    layout->addWidget(legend_);
    layout->addWidget(scroll, 3);
}

void ReportPage::initializePage()
{
    const WizardSession& s = wizard_.session();
    weak_.clear();
    while (QLayoutItem* item = redo_->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    table_->setRowCount(0);
    if (!s.model())
        return;
    const nlohmann::json& report = s.model()->report;
    // Entry → the clip (gesture) it was trained from, and the worst held-out accuracy of each gesture.
    std::map<std::string, double> worst;
    // Clip → the region whose neutral gate holds one of its muscles for good: not a lips-apart or jaw-drop clip
    // whose muscles the calibrated mouth opening reads anyway (redoing it fuller would change nothing the preview
    // shows).
    std::map<std::string, std::string> gated;
    for (const GatedEntry& g : gatedEntries(*s.model()))
        if (!g.measured)
            gated.emplace(g.clip, g.region);
    for (const auto& r : report["regions"]) {
        std::map<std::string, std::string> clipOf;
        for (const auto& e : r.value("entries", nlohmann::json::array()))
            clipOf[e["entry"].get<std::string>()] = e["clip"].get<std::string>();
        if (!r.contains("cross_validation"))
            continue;
        for (const auto& [entry, cv] : r["cross_validation"]["per_entry"].items()) {
            const int row = table_->rowCount();
            table_->insertRow(row);
            const double accuracy = cv["accuracy"].get<double>();
            const QStringList cells{q(r["region"].get<std::string>()), q(entry), QString::number(accuracy, 'f', 2),
                                    QString::number(cv["actuation_mae"].get<double>(), 'f', 3),
                                    tr("%1 (%2)").arg(cv["held_out"].get<int>()).arg(cv.value("active", 0))};
            for (int c = 0; c < cells.size(); ++c) {
                auto* item = new QTableWidgetItem(cells[c]);
                if (accuracy < kWeakAccuracy)
                    item->setForeground(QColor(190, 90, 0));
                table_->setItem(row, c, item);
            }
            const std::string clip = clipOf.count(entry) ? clipOf[entry] : entry;
            worst[clip] = worst.count(clip) ? std::min(worst[clip], accuracy) : accuracy;
        }
    }
    std::vector<ActuationPlot::Lane> lanes;
    const auto& clips = s.loadedClips();
    for (std::size_t i = 0; i < clips.size(); ++i) {
        const TrainingClip& c = clips[i];
        if (c.gesture == "neutral")
            continue;
        QString why;
        if (!s.checks()[i].ok())
            why = q(s.checks()[i].warning);
        else if (gated.count(c.name))
            why = tr("its strongest frame stays below the %1's neutral gate: the live preview would never show it "
                     "(record it fuller, or the neutral face stiller)")
                      .arg(q(gated[c.name]));
        else if (worst.count(c.name) && worst[c.name] < kWeakAccuracy)
            why = tr("held-out accuracy only %1").arg(worst[c.name], 0, 'f', 2);
        ActuationPlot::Lane lane{q(c.gesture), actuationCurve(*s.model(), c), c.range ? c.range : s.checks()[i].bounded,
                                 !why.isEmpty()};
        lanes.push_back(std::move(lane));
        if (why.isEmpty())
            continue;
        weak_ << q(c.gesture) + ": " + why;
        const int page = wizard_.clipPageId(c.gesture);
        auto* row = new QHBoxLayout;
        auto* label = new QLabel(QString("<span style='color:#b60'>⚠ <b>%1</b>: %2</span>").arg(q(c.gesture), why.toHtmlEscaped()));
        label->setWordWrap(true);
        auto* redo = new QPushButton(tr("Redo the %1").arg(q(c.gesture)));
        redo->setObjectName(QString("redo_%1").arg(q(c.gesture)));
        connect(redo, &QPushButton::clicked, this, [this, page] { wizard_.goToPage(page); });
        row->addWidget(label, 1);
        row->addWidget(redo);
        auto* holder = new QWidget;
        holder->setLayout(row);
        redo_->addWidget(holder);
    }
    plot_->setLanes(std::move(lanes));
    const auto& summary = report["summary"];
    const nlohmann::json& cv = summary.value("cross_validation", nlohmann::json::object());
    QString text = !cv.empty()
                       ? tr("<b>%1</b>, model \"%2\", on %3 held-out frames (below): the right muscle on %4 of those "
                            "where one acts, rest read as rest on %5 of the neutral ones, level error %6 — what to "
                            "expect on a new performance of yours.")
                             .arg(q(s.actor), q(s.modelName))
                             .arg(cv["held_out"].get<double>() + cv.value("neutral_held_out", 0.0), 0, 'f', 0)
                             .arg(cv["accuracy"].get<double>(), 0, 'f', 2)
                             .arg(cv.value("neutral_accuracy", 1.0), 0, 'f', 2)
                             .arg(cv["actuation_mae"].get<double>(), 0, 'f', 3)
                       : tr("<b>%1</b>, model \"%2\" (no cross-validation).").arg(q(s.actor), q(s.modelName));
    if (!report["untrained_regions"].empty())
        text += tr(" Untrained regions (no gesture recorded for them): %1.")
                    .arg(q(report["untrained_regions"].dump()).remove('"').remove('[').remove(']'));
    text += weak_.isEmpty() ? tr(" No weak gesture.") : counted(weak_.size(), tr(" %1 weak gesture: redo it below."), tr(" %1 weak gestures: redo them below."));
    summary_->setText(text);
}

} // namespace coart::ui
