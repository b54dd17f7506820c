#include "ui/wizard/CoarticulationPage.h"

#include "ui/wizard/ClipCapture.h"
#include "ui/wizard/TrainingWizard.h"
#include "ui/wizard/WizardSession.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>

namespace coart::ui {

CoarticulationPage::CoarticulationPage(TrainingWizard& wizard) : wizard_(wizard)
{
    setTitle(tr("Co-articulation gestures (optional)"));
    setSubTitle(tr("Two gestures made together that the regions should learn as one (e.g. a smile with a cheek pinch). "
                   "Skip this page if you have none."));
    first_ = new QComboBox;
    first_->setObjectName("coarticulationFirst");
    second_ = new QComboBox;
    second_->setObjectName("coarticulationSecond");
    for (const Gesture& g : wizard.session().faceTemplate().gestures) {
        first_->addItem(QString::fromStdString(g.name));
        second_->addItem(QString::fromStdString(g.name));
    }
    if (second_->count() > 1)
        second_->setCurrentIndex(1);
    list_ = new QListWidget;
    list_->setObjectName("coarticulationList");
    list_->setMaximumHeight(70);
    capture_ = new ClipCapture(wizard.session(), wizard.prompts(), "");
    auto* pick = new QHBoxLayout;
    pick->addWidget(first_);
    pick->addWidget(new QLabel("+"));
    pick->addWidget(second_);
    pick->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(pick);
    layout->addWidget(capture_, 1);
    layout->addWidget(new QLabel(tr("Stored co-articulation gestures:")));
    layout->addWidget(list_);
    const auto pickChanged = [this] { choose(first_->currentText(), second_->currentText()); };
    connect(first_, &QComboBox::currentTextChanged, this, pickChanged);
    connect(second_, &QComboBox::currentTextChanged, this, pickChanged);
    connect(capture_, &ClipCapture::stored, this, &CoarticulationPage::updateList);
}

void CoarticulationPage::initializePage()
{
    choose(first_->currentText(), second_->currentText());
    updateList();
}

void CoarticulationPage::choose(const QString& first, const QString& second)
{
    first_->setCurrentText(first);
    second_->setCurrentText(second);
    capture_->setGesture(first == second ? std::string() : (first + "+" + second).toStdString());
    capture_->setEnabled(first != second);
}

void CoarticulationPage::updateList()
{
    list_->clear();
    for (const auto& [gesture, id] : wizard_.session().clips())
        if (gesture.find('+') != std::string::npos)
            list_->addItem(QString::fromStdString(gesture));
}

} // namespace coart::ui
