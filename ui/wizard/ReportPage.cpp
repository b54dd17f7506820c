#include "ui/wizard/ReportPage.h"

#include "core/train/GestureCheck.h"
#include "ui/wizard/ActuationPlot.h"
#include "ui/wizard/TrainingWizard.h"
#include "ui/wizard/WizardSession.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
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
    setSubTitle(tr("Held-out accuracy (the right muscle found) and level error per muscle, and each gesture's "
                   "actuation under the new model."));
    setFinalPage(true);
    summary_ = new QLabel;
    summary_->setObjectName("reportSummary");
    summary_->setWordWrap(true);
    table_ = new QTableWidget(0, 5);
    table_->setObjectName("reportTable");
    table_->setHorizontalHeaderLabels({tr("region"), tr("muscle"), tr("accuracy"), tr("level error"), tr("held out")});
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
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(table_, 2);
    layout->addWidget(plot_, 1);
    layout->addLayout(redo_);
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
    std::map<std::string, std::string> gated; // clip → the region whose neutral gate holds one of its muscles
    for (const auto& r : report["regions"]) {
        std::map<std::string, std::string> clipOf;
        for (const auto& e : r.value("entries", nlohmann::json::array())) {
            clipOf[e["entry"].get<std::string>()] = e["clip"].get<std::string>();
            if (e.value("peak_over_gate", 2.0) <= 1.0)
                gated.emplace(e["clip"].get<std::string>(), r["region"].get<std::string>());
        }
        if (!r.contains("cross_validation"))
            continue;
        for (const auto& [entry, cv] : r["cross_validation"]["per_entry"].items()) {
            const int row = table_->rowCount();
            table_->insertRow(row);
            const double accuracy = cv["accuracy"].get<double>();
            const QStringList cells{q(r["region"].get<std::string>()), q(entry), QString::number(accuracy, 'f', 2),
                                    QString::number(cv["actuation_mae"].get<double>(), 'f', 3),
                                    QString::number(cv["held_out"].get<int>())};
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
    QString text = summary.contains("cross_validation")
                       ? tr("<b>%1</b>, model \"%2\": held-out accuracy %3, actuation error %4 over %5 frames.")
                             .arg(q(s.actor), q(s.modelName))
                             .arg(summary["cross_validation"]["accuracy"].get<double>(), 0, 'f', 2)
                             .arg(summary["cross_validation"]["actuation_mae"].get<double>(), 0, 'f', 3)
                             .arg(summary["cross_validation"]["held_out"].get<double>(), 0, 'f', 0)
                       : tr("<b>%1</b>, model \"%2\" (no cross-validation).").arg(q(s.actor), q(s.modelName));
    if (!report["untrained_regions"].empty())
        text += tr(" Untrained regions (no gesture recorded for them): %1.")
                    .arg(q(report["untrained_regions"].dump()).remove('"').remove('[').remove(']'));
    text += weak_.isEmpty() ? tr(" No weak gesture.") : tr(" %1 weak gesture(s): redo them below.").arg(weak_.size());
    summary_->setText(text);
}

} // namespace coart::ui
