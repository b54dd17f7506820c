#include "ui/CharacterEditor.h"

#include "core/Error.h"
#include "ui/DiscretisationEditor.h"
#include "ui/MouthShapesPane.h"
#include "ui/PosePreview.h"
#include "ui/ProjectDocument.h"
#include "ui/RegionEditor.h"
#include "ui/RegionView.h"

#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>

namespace coart::ui {

CharacterEditor::CharacterEditor(ProjectDocument& document, const StudioPrompts* prompts, QWidget* parent)
    : QWidget(parent), document_(document), title_(new QLabel(this)), split_(new QSplitter(Qt::Horizontal, this)),
      regions_(new RegionEditor(document, split_)), states_(new DiscretisationEditor(document, prompts)),
      mouth_(new MouthShapesPane(document, prompts)), preview_(new PosePreview(document, split_)),
      statesTitle_(new QLabel)
{
    setObjectName("characterEditor");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    title_->setObjectName("characterTitle");
    layout->addWidget(title_);
    auto* statesPane = new QWidget(split_);
    auto* sl = new QVBoxLayout(statesPane);
    sl->setContentsMargins(0, 0, 0, 0);
    sl->addWidget(statesTitle_);
    sl->addWidget(states_, 1);
    sl->addWidget(mouth_); // the voice's drawings, below the region's states (issue 25)
    split_->addWidget(regions_);
    split_->addWidget(statesPane);
    split_->addWidget(preview_);
    // The canvas gets the most room: at 480 of 980 pixels the face was drawn at a third of its size.
    split_->setStretchFactor(0, 6);
    split_->setStretchFactor(1, 4);
    split_->setStretchFactor(2, 3);
    split_->setSizes({560, 380, 280});
    layout->addWidget(split_, 1);
    statesTitle_->setText(tr("<b>States</b> — select a region"));
    connect(regions_, &RegionEditor::regionSelected, this, [this](const QString& region) {
        states_->setRegion(region);
        statesTitle_->setText(region.isEmpty() ? tr("<b>States</b> — select a region")
                                               : tr("<b>States of %1</b> — drop PNG or SVG art on a slot").arg(region));
    });
    connect(&document_, &ProjectDocument::characterChanged, this, [this](long long id, const QString& region) {
        if (id == character_ && region.isEmpty())
            updateTitle();
    });
}

void CharacterEditor::setCharacter(long long id)
{
    character_ = id;
    regions_->setCharacter(id);
    states_->setCharacter(id);
    states_->setRegion({});
    mouth_->setCharacter(id);
    preview_->setCharacter(id);
    updateTitle();
}

void CharacterEditor::updateTitle()
{
    if (character_ <= 0) {
        title_->clear();
        return;
    }
    try {
        const Character& c = document_.character(character_);
        title_->setText(tr("<b>%1</b> — %2x%3 canvas, %4 regions%5")
                            .arg(QString::fromStdString(c.name))
                            .arg(c.canvas().width)
                            .arg(c.canvas().height)
                            .arg(c.regions.size())
                            .arg(document_.isReadOnly() ? tr(" (read-only)") : QString()));
    } catch (const Error&) {
        title_->clear();
    }
}

} // namespace coart::ui
