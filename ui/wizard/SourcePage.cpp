#include "ui/ProjectDocument.h"
#include "ui/wizard/SourcePage.h"

#include "core/Error.h"
#include "ui/StudioPrompts.h"
#include "ui/wizard/FramingView.h"
#include "ui/wizard/TrainingWizard.h"
#include "ui/wizard/WizardSession.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

namespace coart::ui {

namespace {

using Source = WizardSession::Source;

QString q(const std::string& s) { return QString::fromStdString(s); }

} // namespace

SourcePage::SourcePage(TrainingWizard& wizard) : wizard_(wizard)
{
    setTitle(tr("Where do the clips come from?"));
    setSubTitle(tr("Record each gesture with a camera or a live stream, or use footage you already have."));
    kind_ = new QButtonGroup(this);
    auto* page = new QHBoxLayout(this);
    auto* layout = new QVBoxLayout;
    page->addLayout(layout, 3);
    framing_ = new FramingView;
    framing_->setObjectName("sourcePicture");
    framing_->setMinimumWidth(360);
    framing_->setMaximumHeight(360);
    auto* right = new QVBoxLayout;
    right->addWidget(framing_);
    right->addStretch(1);
    page->addLayout(right, 2);
    const std::pair<Source, QString> kinds[] = {
        {Source::Camera, tr("A &camera (each gesture recorded after a countdown)")},
        {Source::Stream, tr("A &live stream (GStreamer, or a video played in real time)")},
        {Source::Videos, tr("A &video per gesture")},
        {Source::LongVideo, tr("&One long video, each gesture's in and out marked in it")},
        {Source::ImageFolders, tr("A folder of &images per gesture")},
    };
    for (const auto& [kind, text] : kinds) {
        auto* b = new QRadioButton(text);
        b->setObjectName(QString("source_") + WizardSession::sourceName(kind));
        kind_->addButton(b, static_cast<int>(kind));
        layout->addWidget(b);
        if (kind == Source::Stream) {
            live_ = new QLineEdit;
            live_->setObjectName("liveSpec");
            live_->setPlaceholderText("gst:videotestsrc is-live=true ! videoconvert ! video/x-raw,format=BGR ! appsink, or a video file");
            testLive_ = new QPushButton(tr("&Show the picture"));
            testLive_->setObjectName("testLive");
            auto* row = new QGridLayout;
            row->setContentsMargins(24, 0, 0, 0);
            row->addWidget(live_, 0, 0);
            row->addWidget(testLive_, 0, 1);
            layout->addLayout(row);
        }
        if (kind == Source::LongVideo) {
            longVideo_ = new QLineEdit;
            longVideo_->setObjectName("longVideo");
            longVideo_->setPlaceholderText(tr("The long video"));
            chooseLong_ = new QPushButton(tr("C&hoose…"));
            chooseLong_->setObjectName("chooseLongVideo");
            auto* row = new QGridLayout;
            row->setContentsMargins(24, 0, 0, 0);
            row->addWidget(longVideo_, 0, 0);
            row->addWidget(chooseLong_, 0, 1);
            layout->addLayout(row);
        }
    }
    markers_ = new QCheckBox(tr("The actor wears the &head-frame markers (paper §4)"));
    auto* landmarks = new QLabel(tr("Without them, dlib's 68 landmarks find the face."));
    landmarks->setContentsMargins(24, 0, 0, 0);
    landmarks->setStyleSheet("color: #666");
    markers_->setObjectName("markers");
    layout->addSpacing(12);
    layout->addWidget(markers_);
    layout->addWidget(landmarks);
    layout->addStretch(1);
    kind_->button(static_cast<int>(Source::Videos))->setChecked(true);

    connect(kind_, &QButtonGroup::idToggled, this, [this](int, bool on) {
        if (on)
            updateControls();
    });
    connect(longVideo_, &QLineEdit::textChanged, this, &SourcePage::completeChanged);
    connect(live_, &QLineEdit::textChanged, this, &SourcePage::completeChanged);
    connect(chooseLong_, &QPushButton::clicked, this, [this] {
        const QString f = wizard_.prompts().openFile(tr("The long video"),
                                                     tr("Videos (*.mp4 *.mkv *.avi *.mov *.webm);;All files (*)"));
        if (!f.isEmpty())
            longVideo_->setText(f);
    });
    connect(testLive_, &QPushButton::clicked, this, &SourcePage::showLivePicture);
    // The picture follows the choices: another pipeline, or the other aligner.
    connect(live_, &QLineEdit::editingFinished, this, &SourcePage::updateControls);
    connect(markers_, &QCheckBox::toggled, this, &SourcePage::updateControls);
}

void SourcePage::initializePage()
{
    const WizardSession& s = wizard_.session();
    kind_->button(static_cast<int>(s.source))->setChecked(true);
    longVideo_->setText(q(s.longVideo));
    live_->setText(q(s.liveSpec));
    markers_->setChecked(s.markers);
    updateControls();
}

void SourcePage::updateControls()
{
    const auto kind = static_cast<Source>(kind_->checkedId());
    const bool isLive = kind == Source::Camera || kind == Source::Stream;
    longVideo_->setEnabled(kind == Source::LongVideo);
    chooseLong_->setEnabled(kind == Source::LongVideo);
    live_->setEnabled(kind == Source::Stream);
    testLive_->setEnabled(isLive);
    if (kind == Source::Camera && live_->text().isEmpty())
        live_->setPlaceholderText("camera");
    framing_->setVisible(isLive);
    updatePicture();
    emit completeChanged();
}

void SourcePage::updatePicture()
{
    const auto kind = static_cast<Source>(kind_->checkedId());
    if ((kind == Source::Camera || kind == Source::Stream) && isVisible())
        showLivePicture();
    else
        framing_->stop();
}

std::string SourcePage::liveSpec() const
{
    const auto kind = static_cast<Source>(kind_->checkedId());
    if (kind == Source::Camera)
        return live_->text().trimmed().isEmpty() ? std::string("camera") : live_->text().trimmed().toStdString();
    return kind == Source::Stream ? live_->text().trimmed().toStdString() : std::string();
}

void SourcePage::showLivePicture()
{
    const std::string spec = liveSpec();
    if (spec.empty())
        return;
    framing_->start(spec, markers_->isChecked() ? "markers" : "landmarks");
}

void SourcePage::showEvent(QShowEvent* event)
{
    QWizardPage::showEvent(event);
    updatePicture(); // a camera or stream chosen earlier shows its picture again
}

void SourcePage::hideEvent(QHideEvent* event)
{
    framing_->stop(); // the camera is free for the gesture pages' recordings
    QWizardPage::hideEvent(event);
}

bool SourcePage::isComplete() const
{
    const auto kind = static_cast<Source>(kind_->checkedId());
    if (kind == Source::LongVideo)
        return !longVideo_->text().trimmed().isEmpty();
    if (kind == Source::Stream)
        return !live_->text().trimmed().isEmpty();
    return true;
}

bool SourcePage::validatePage()
{
    WizardSession& s = wizard_.session();
    const auto kind = static_cast<Source>(kind_->checkedId());
    if (kind == Source::LongVideo && !QFileInfo(longVideo_->text().trimmed()).isFile()) {
        wizard_.prompts().showError(tr("The long video"), tr("%1: no such video").arg(longVideo_->text().trimmed()));
        return false;
    }
    s.source = kind;
    s.longVideo = kind == Source::LongVideo ? longVideo_->text().trimmed().toStdString() : std::string();
    s.liveSpec = liveSpec();
    s.markers = markers_->isChecked();
    try {
        s.saveState();
    } catch (const std::exception& e) {
        wizard_.prompts().showError(tr("Cannot save the session"), QString::fromStdString(e.what()));
        return false;
    }
    return true;
}

} // namespace coart::ui
