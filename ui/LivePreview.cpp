#include "ui/LivePreview.h"

#include "core/Error.h"
#include "core/audio/AudioDecoder.h"
#include "core/io/FrameSource.h"
#include "core/io/LiveSource.h"
#include "core/live/OscEndpoint.h"
#include "db/Project.h"
#include "db/TakeRecorder.h"
#include "ui/AlignedPoints.h"
#include "ui/ImageConvert.h"
#include "ui/LivePlot.h"
#include "ui/ProjectDocument.h"
#include "ui/StudioPrompts.h"
#include "ui/commands/EntityCommands.h"

#include <opencv2/imgproc.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPainter>
#include <QPainterPath>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>

namespace coart::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

/// The character boxes' items: the name as the data (what setCharacters finds), the id under this role.
constexpr int kCharacterIdRole = Qt::UserRole + 1;

QPointF mapBack(const cv::Matx23d& toImage, double x, double y)
{
    return {toImage(0, 0) * x + toImage(0, 1) * y + toImage(0, 2), toImage(1, 0) * x + toImage(1, 1) * y + toImage(1, 2)};
}

// The input frame with what alignment found: the landmarks or markers, the canonical box and the template's
// regions mapped back onto the face (through the inverse of the image → canonical transform).
QImage overlay(const LiveFrame& f, const FaceTemplate& t)
{
    QImage image = toQImage(f.input);
    QPainter p(&image);
    drawAlignedPoints(p, f.aligned.points, f.aligned.found, 2.0);
    const QColor colour = alignmentColour(f.aligned.found);
    if (!f.aligned.lost) {
        cv::Matx23d toImage;
        cv::invertAffineTransform(f.aligned.transform, toImage);
        const double w = t.canonicalSize.width, h = t.canonicalSize.height;
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(colour, 1.5));
        p.drawPolygon(QPolygonF{mapBack(toImage, 0, 0), mapBack(toImage, w, 0), mapBack(toImage, w, h),
                                mapBack(toImage, 0, h)});
        p.setPen(QPen(QColor(90, 170, 255, 200), 1.0, Qt::DashLine));
        for (const Region& r : t.regions) {
            QPolygonF outline;
            for (const cv::Point2d& v : r.polygon) // normalised canonical coordinates
                outline << mapBack(toImage, v.x * w, v.y * h);
            if (outline.size() >= 3)
                p.drawPolygon(outline);
        }
    }
    return image;
}

void setPicture(QLabel* label, const QImage& image)
{
    if (!label || image.isNull())
        return;
    label->setPixmap(QPixmap::fromImage(image).scaled(label->size(), Qt::KeepAspectRatio, Qt::SmoothTransformation));
}

QLabel* pictureLabel(const QString& placeholder)
{
    auto* l = new QLabel(placeholder);
    l->setAlignment(Qt::AlignCenter);
    l->setMinimumSize(200, 160);
    l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
    l->setFrameShape(QFrame::StyledPanel);
    return l;
}

} // namespace

LivePreview::LivePreview(ProjectDocument& document, QWidget* parent, const StudioPrompts* prompts)
    : QWidget(parent), document_(document), prompts_(prompts)
{
    if (!prompts_) {
        ownPrompts_ = std::make_unique<StudioPrompts>(StudioPrompts::dialogs(this));
        prompts_ = ownPrompts_.get();
    }
    setWindowTitle(tr("Live Preview — %1").arg(document.path()));
    buildUi();
    // While another thread holds the connection, a take's frames wait in its queue; this writes them once it is
    // free (flushTakes stops it when nothing is left).
    flushTimer_ = new QTimer(this);
    flushTimer_->setInterval(50);
    connect(flushTimer_, &QTimer::timeout, this, &LivePreview::flushTakes);
    // A model trained (the wizard) or a character added or renamed while the preview is open joins the lists.
    connect(&document_, &ProjectDocument::added, this, &LivePreview::refreshLists);
    connect(&document_, &ProjectDocument::renamed, this, &LivePreview::refreshLists);
    connect(&document_, &ProjectDocument::removed, this, &LivePreview::refreshLists);
    connect(&document_, &ProjectDocument::reset, this, &LivePreview::refreshLists);
    const QStringList models = modelLabels();
    if (!models.isEmpty())
        setModel(models.first());
    const QStringList characters = characterNames();
    if (!characters.isEmpty())
        setCharacters({characters.first()});
}

LivePreview::~LivePreview()
{
    if (pipeline_)
        pipeline_->stop();
    if (recorder_)
        endRecording();
    // Closing loses nothing: the stopped takes' last frames are written, waiting for the connection if need be.
    for (auto& take : finishing_) {
        try {
            take->flush(db::TakeRecorder::Wait::Yes);
        } catch (const Error&) {
            // A full disk or a busy connection: the frames written so far stay, and the take is a step as usual.
        }
        if (take->id())
            takeDone(*take);
    }
    finishing_.clear();
    // ~QWidget closes the window after this: the source field losing focus then emitted editingFinished into a
    // lambda of this preview, already destroyed (UBSan). No child's signal reaches it from here on.
    for (QObject* child : findChildren<QObject*>())
        QObject::disconnect(child, nullptr, this, nullptr);
}

void LivePreview::buildUi()
{
    auto* controls = new QGroupBox(tr("Source and analysis"));
    auto* form = new QGridLayout(controls);
    sourceEdit_ = new QLineEdit;
    sourceEdit_->setObjectName("sourceEdit");
    sourceEdit_->setPlaceholderText(tr("video file, image folder, camera:N[@WxH[@FPS]] or gst:PIPELINE"));
    connect(sourceEdit_, &QLineEdit::editingFinished, this, [this] { source_ = sourceEdit_->text(); });
    // The studio's file dialog (StudioPrompts): a native one would read the project's folder behind SQLite and drop
    // its locks (issue 24).
    browseButton_ = new QPushButton(tr("Browse…"));
    browseButton_->setObjectName("browseSource");
    browseButton_->setToolTip(tr("Choose a video file to preview"));
    connect(browseButton_, &QPushButton::clicked, this, [this] {
        if (!prompts_->openFile)
            return;
        const QString file = prompts_->openFile(
            tr("Video for the live preview"),
            tr("Videos (*.mp4 *.mkv *.avi *.mov *.webm *.m4v *.mpg *.mpeg);;All files (*)"));
        if (!file.isEmpty())
            setSource(file);
    });
    realTimeBox_ = new QCheckBox(tr("Real time"));
    connect(realTimeBox_, &QCheckBox::toggled, this, [this](bool on) { realTime_ = on; });
    // The cameras present when the menu opens (one plugged in later shows up), each at the device's own size or
    // one asked of it; without any, the menu says so and the source stays as it was.
    auto* camera = new QPushButton(tr("Camera"));
    camera->setObjectName("cameraButton");
    auto* cameras = new QMenu(camera);
    camera->setMenu(cameras);
    connect(cameras, &QMenu::aboutToShow, this, [this, cameras] {
        cameras->clear();
        const std::vector<std::string> devices = cameraDevices();
        if (devices.empty())
            cameras->addAction(tr("No camera found on this machine"))->setEnabled(false);
        for (const std::string& device : devices) {
            const QString n = q(device).mid(QString("/dev/video").size());
            for (const QString& mode : {QString(), QString("@640x480@30"), QString("@1280x720@30")})
                cameras->addAction(q(device) + (mode.isEmpty() ? tr(" (its own size)") : " " + mode.mid(1)), this,
                                   [this, n, mode] { setSource("camera:" + n + mode); });
        }
    });
    auto* test = new QPushButton(tr("Test stream"));
    connect(test, &QPushButton::clicked, this, [this] {
        setSource("gst:videotestsrc is-live=true ! video/x-raw,width=640,height=480,framerate=30/1 ! videoconvert ! "
                  "video/x-raw,format=BGR ! appsink");
    });
    modelBox_ = new QComboBox;
    modelBox_->setObjectName("modelBox");
    modelBox_->addItems(modelLabels());
    connect(modelBox_, &QComboBox::currentTextChanged, this, [this](const QString& m) { setModel(m); });
    for (int i = 0; i < 2; ++i) {
        characterBox_[i] = new QComboBox;
        characterBox_[i]->setObjectName(QString("characterBox%1").arg(i));
        characterBox_[i]->addItem(i == 0 ? tr("(no character)") : tr("(no second character)"), QString());
        fillCharacters(characterBox_[i]);
        connect(characterBox_[i], &QComboBox::currentIndexChanged, this, [this] {
            setCharacters({characterBox_[0]->currentData().toString(), characterBox_[1]->currentData().toString()});
        });
    }
    blendBox_ = new QComboBox;
    blendBox_->addItem(tr("hard"), int(BlendMode::Hard));
    blendBox_->addItem(tr("linear"), int(BlendMode::Linear));
    crossFadeBox_ = new QSpinBox;
    crossFadeBox_->setRange(0, 30);
    crossFadeBox_->setSuffix(tr(" frames cross-fade"));
    auto blendChanged = [this] { setBlend(BlendMode(blendBox_->currentData().toInt()), crossFadeBox_->value()); };
    connect(blendBox_, &QComboBox::currentIndexChanged, this, blendChanged);
    connect(crossFadeBox_, &QSpinBox::valueChanged, this, blendChanged);
    regionBox_ = new QComboBox;
    for (const Region& r : document_.faceTemplate().regions)
        regionBox_->addItem(q(r.name));
    alphaBox_ = new QDoubleSpinBox;
    alphaBox_->setRange(0.05, 1.0);
    alphaBox_->setSingleStep(0.05);
    alphaBox_->setPrefix(tr("level weight "));
    switchBox_ = new QSpinBox;
    switchBox_->setRange(1, 15);
    switchBox_->setPrefix(tr("switch after "));
    auto showSmoothing = [this] {
        const int r = regionBox_->currentIndex();
        if (r < 0)
            return;
        const RegionSmoothing s = filter_.perRegion.empty()
                                      ? defaultSmoothing(document_.faceTemplate().regions[static_cast<std::size_t>(r)].name)
                                      : filter_.perRegion[static_cast<std::size_t>(r)];
        const QSignalBlocker a(alphaBox_), b(switchBox_);
        alphaBox_->setValue(s.levelAlpha);
        switchBox_->setValue(s.switchFrames);
    };
    connect(regionBox_, &QComboBox::currentIndexChanged, this, showSmoothing);
    auto smoothingChanged = [this] {
        setRegionSmoothing(regionBox_->currentIndex(), {alphaBox_->value(), switchBox_->value()});
    };
    connect(alphaBox_, &QDoubleSpinBox::valueChanged, this, smoothingChanged);
    connect(switchBox_, &QSpinBox::valueChanged, this, smoothingChanged);
    showSmoothing();
    oscBox_ = new QCheckBox(tr("OSC/VMC out"));
    oscEdit_ = new QLineEdit("127.0.0.1:39539");
    connect(oscBox_, &QCheckBox::toggled, this, [this](bool on) {
        if (!setOsc(on, oscEdit_->text())) {
            const QSignalBlocker b(oscBox_);
            oscBox_->setChecked(false);
        }
    });
    // Voice: the items' data is setVoice's spec; "an audio file" takes the file in the edit beside it.
    voiceBox_ = new QComboBox;
    voiceBox_->setObjectName("voiceBox");
    voiceBox_->setToolTip(tr("The voice drives the character's mouth while it speaks; the face drives it in silence"));
    voiceBox_->addItem(tr("Voice: off"), QString());
    voiceBox_->addItem(tr("Voice: the video's sound"), QString("video"));
    voiceBox_->addItem(tr("Voice: an audio file"), QString("file"));
    voiceBox_->addItem(tr("Voice: microphone"), QString("mic"));
    voiceBox_->addItem(tr("Voice: test tone"), QString("test"));
    voiceFileEdit_ = new QLineEdit;
    voiceFileEdit_->setObjectName("voiceFile");
    voiceFileEdit_->setPlaceholderText(tr("audio file, played in real time"));
    voiceFileEdit_->setEnabled(false);
    voiceBrowse_ = new QPushButton(tr("…"));
    voiceBrowse_->setObjectName("browseVoice");
    voiceBrowse_->setToolTip(tr("Choose the audio file the voice comes from"));
    voiceBrowse_->setEnabled(false);
    const auto voiceChosen = [this] {
        const QString kind = voiceBox_->currentData().toString();
        voiceFileEdit_->setEnabled(kind == "file");
        voiceBrowse_->setEnabled(kind == "file");
        voice_ = kind == "file" ? voiceFileEdit_->text() : kind;
    };
    connect(voiceBox_, &QComboBox::currentIndexChanged, this, voiceChosen);
    connect(voiceFileEdit_, &QLineEdit::editingFinished, this, voiceChosen);
    connect(voiceBrowse_, &QPushButton::clicked, this, [this] {
        if (!prompts_->openFile)
            return;
        const QString file = prompts_->openFile(tr("Audio for the voice"),
                                                tr("Audio and video (*.wav *.flac *.ogg *.opus *.mp3 *.m4a *.mp4 *.mkv);;"
                                                   "All files (*)"));
        if (!file.isEmpty())
            setVoice(file);
    });
    normalisedBox_ = new QCheckBox(tr("Normalised face"));
    startButton_ = new QPushButton(tr("Start"));
    connect(startButton_, &QPushButton::clicked, this, [this] {
        if (isRunning())
            stop();
        else
            start();
    });
    pauseButton_ = new QPushButton(tr("Pause"));
    pauseButton_->setObjectName("pauseButton");
    pauseButton_->setCheckable(true);
    pauseButton_->setToolTip(tr("Hold the video at the frame shown (a live source keeps coming)"));
    connect(pauseButton_, &QPushButton::toggled, this, &LivePreview::setPaused);
    stepButton_ = new QPushButton(tr("Step"));
    stepButton_->setObjectName("stepButton");
    stepButton_->setToolTip(tr("While paused: the next frame"));
    connect(stepButton_, &QPushButton::clicked, this, &LivePreview::step);
    scrub_ = new QSlider(Qt::Horizontal);
    scrub_->setObjectName("scrubSlider");
    scrub_->setToolTip(tr("Scrub the video (the smoothing starts afresh where you let go)"));
    scrub_->setEnabled(false);
    connect(scrub_, &QSlider::valueChanged, this, &LivePreview::seek); // only the user's moves: ours are blocked
    auto* reset = new QPushButton(tr("Reset to neutral"));
    connect(reset, &QPushButton::clicked, this, &LivePreview::resetTracking);
    takeEdit_ = new QLineEdit(tr("take-1"));
    takeEdit_->setObjectName("takeName");
    recordButton_ = new QPushButton(tr("Record"));
    recordButton_->setObjectName("recordButton");
    recordButton_->setToolTip(tr("Record a take (starts the preview; a video is recorded whole, from its first frame)"));
    connect(recordButton_, &QPushButton::clicked, this, [this] {
        if (isRecording())
            stopRecording();
        else
            startRecording(takeEdit_->text());
    });
    form->addWidget(new QLabel(tr("Source")), 0, 0);
    auto* sourceRow = new QHBoxLayout;
    sourceRow->addWidget(sourceEdit_, 1);
    sourceRow->addWidget(browseButton_);
    form->addLayout(sourceRow, 0, 1, 1, 3);
    form->addWidget(realTimeBox_, 0, 4);
    form->addWidget(camera, 0, 5);
    form->addWidget(test, 0, 6);
    form->addWidget(new QLabel(tr("Actor")), 1, 0);
    form->addWidget(modelBox_, 1, 1);
    form->addWidget(characterBox_[0], 1, 2);
    form->addWidget(characterBox_[1], 1, 3);
    form->addWidget(blendBox_, 1, 4);
    form->addWidget(crossFadeBox_, 1, 5, 1, 2);
    form->addWidget(new QLabel(tr("Smoothing")), 2, 0);
    form->addWidget(regionBox_, 2, 1);
    form->addWidget(alphaBox_, 2, 2);
    form->addWidget(switchBox_, 2, 3);
    form->addWidget(oscBox_, 2, 4);
    form->addWidget(oscEdit_, 2, 5, 1, 2);
    form->addWidget(new QLabel(tr("Voice")), 5, 0);
    form->addWidget(voiceBox_, 5, 1);
    auto* voiceRow = new QHBoxLayout;
    voiceRow->addWidget(voiceFileEdit_, 1);
    voiceRow->addWidget(voiceBrowse_);
    form->addLayout(voiceRow, 5, 2, 1, 5);
    form->addWidget(startButton_, 3, 0);
    auto* transport = new QHBoxLayout;
    transport->addWidget(pauseButton_);
    transport->addWidget(stepButton_);
    transport->addWidget(scrub_, 1);
    form->addLayout(transport, 4, 0, 1, 7);
    form->addWidget(reset, 3, 1);
    form->addWidget(normalisedBox_, 3, 2);
    form->addWidget(takeEdit_, 3, 3, 1, 2);
    form->addWidget(recordButton_, 3, 5, 1, 2);

    inputView_ = pictureLabel(tr("input"));
    normalisedView_ = pictureLabel(tr("normalised face"));
    normalisedView_->setVisible(false);
    connect(normalisedBox_, &QCheckBox::toggled, normalisedView_, &QWidget::setVisible);
    characterView_[0] = pictureLabel(tr("character"));
    characterView_[1] = pictureLabel(tr("second character"));
    characterView_[1]->setVisible(false);
    auto* pictures = new QSplitter(Qt::Horizontal);
    pictures->addWidget(inputView_);
    pictures->addWidget(normalisedView_);
    pictures->addWidget(characterView_[0]);
    pictures->addWidget(characterView_[1]);

    const FaceTemplate& t = document_.faceTemplate();
    plot_ = new LivePlot;
    std::vector<std::string> names;
    for (const MuscleGroup& m : t.muscles)
        names.push_back(m.name);
    plot_->setMuscles(names);
    plot_->setLegendVisible(false); // the meters are its key: 19 entries do not fit beside a plot this high
    auto* meters = new QWidget;
    auto* grid = new QGridLayout(meters);
    grid->setVerticalSpacing(1);
    for (std::size_t m = 0; m < t.muscles.size(); ++m) {
        const int row = static_cast<int>(m);
        // The muscle's name with its line's key; unticking it hides the line (as the take player's legend does).
        auto* line = new QCheckBox(q(t.muscles[m].name));
        line->setObjectName("plotLine:" + q(t.muscles[m].name));
        line->setIcon(plot_->key(row));
        line->setIconSize(QSize(22, 10));
        line->setChecked(true);
        line->setToolTip(tr("Show this muscle's line in the plot"));
        connect(line, &QCheckBox::toggled, plot_, [this, row](bool on) { plot_->setMuscleVisible(row, on); });
        connect(plot_, &LivePlot::muscleVisibilityChanged, line, [line, row](int muscle, bool on) {
            if (muscle == row)
                line->setChecked(on);
        });
        auto* bar = new QProgressBar;
        bar->setRange(0, 1000);
        bar->setTextVisible(false);
        bar->setMaximumHeight(12);
        auto* info = new QLabel(tr("neutral"));
        grid->addWidget(line, row, 0);
        grid->addWidget(bar, row, 1);
        grid->addWidget(info, row, 2);
        meters_.push_back(bar);
        meterInfo_.push_back(info);
    }
    grid->setColumnStretch(1, 1);
    auto* meterScroll = new QScrollArea;
    meterScroll->setWidget(meters);
    meterScroll->setWidgetResizable(true);
    meterScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    meterScroll->setMinimumWidth(meters->sizeHint().width() + 140); // the info column's "neutral · conf 0.93"
    auto* numbers = new QSplitter(Qt::Horizontal);
    numbers->addWidget(meterScroll);
    numbers->addWidget(plot_);
    numbers->setStretchFactor(1, 2);

    auto* views = new QSplitter(Qt::Vertical);
    views->addWidget(pictures);
    views->addWidget(numbers);
    views->setStretchFactor(0, 3); // the pictures are what the artist watches
    views->setStretchFactor(1, 2);
    views->setSizes({600, 400}); // the same proportion before the first resize
    readoutLabel_ = new QLabel;
    readoutLabel_->setObjectName("readout");
    statusLabel_ = new QLabel;
    statusLabel_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(controls);
    layout->addWidget(views, 1);
    layout->addWidget(readoutLabel_);
    layout->addWidget(statusLabel_);
    resize(1100, 760);
}

QStringList LivePreview::modelLabels() const
{
    QStringList labels;
    const db::Project& p = document_.project();
    for (const auto& m : p.models().list())
        labels << q(p.actors().get(m.actor).name + "/" + m.name);
    return labels;
}

QStringList LivePreview::characterNames() const
{
    QStringList names;
    for (const auto& c : document_.project().characters().list())
        names << q(c.name);
    return names;
}

void LivePreview::refreshLists()
{
    {
        const QSignalBlocker b(modelBox_);
        const QString keep = modelBox_->currentText();
        modelBox_->clear();
        modelBox_->addItems(modelLabels());
        modelBox_->setCurrentIndex(std::max(0, modelBox_->findText(keep)));
    }
    // The chosen characters are kept by id, so a renamed one stays chosen under its new name and a removed one
    // leaves its box at "(no character)"; the preview then drives the characters the boxes show.
    QStringList chosen;
    for (QComboBox* box : characterBox_) {
        const QSignalBlocker b(box);
        const QVariant keep = box->currentData(kCharacterIdRole);
        const QString none = box->itemText(0);
        box->clear();
        box->addItem(none, QString());
        fillCharacters(box);
        box->setCurrentIndex(keep.isValid() ? std::max(0, box->findData(keep, kCharacterIdRole)) : 0);
        chosen << box->currentData().toString();
    }
    setCharacters(chosen);
}

void LivePreview::fillCharacters(QComboBox* box) const
{
    for (const auto& c : document_.project().characters().list()) {
        box->addItem(q(c.name), q(c.name));
        box->setItemData(box->count() - 1, QVariant::fromValue(c.id), kCharacterIdRole);
    }
}

void LivePreview::setSource(const QString& spec)
{
    source_ = spec;
    if (sourceEdit_->text() != spec)
        sourceEdit_->setText(spec);
}

void LivePreview::setRealTime(bool on)
{
    realTime_ = on;
    const QSignalBlocker b(realTimeBox_);
    realTimeBox_->setChecked(on);
}

bool LivePreview::setModel(const QString& label)
{
    const db::Project& p = document_.project();
    for (const auto& m : p.models().list())
        if (q(p.actors().get(m.actor).name + "/" + m.name) == label) {
            model_ = m.id;
            if (modelBox_->findText(label) < 0)
                refreshLists(); // stored since the list was filled
            const QSignalBlocker b(modelBox_);
            modelBox_->setCurrentText(label);
            return true;
        }
    return false;
}

void LivePreview::setCharacters(const QStringList& names)
{
    characterNames_.clear();
    for (const QString& n : names)
        if (!n.isEmpty())
            characterNames_ << n;
    for (int i = 0; i < 2; ++i) {
        const QSignalBlocker b(characterBox_[i]);
        const int index = characterBox_[i]->findData(i < characterNames_.size() ? characterNames_[i] : QString());
        characterBox_[i]->setCurrentIndex(std::max(0, index));
    }
    characterView_[1]->setVisible(characterNames_.size() > 1);
}

void LivePreview::setVoice(const QString& spec)
{
    voice_ = spec;
    const int index = voiceBox_->findData(spec);
    const QSignalBlocker a(voiceBox_), b(voiceFileEdit_);
    voiceBox_->setCurrentIndex(index >= 0 ? index : voiceBox_->findData(QString("file")));
    if (index < 0)
        voiceFileEdit_->setText(spec);
    voiceFileEdit_->setEnabled(index < 0);
    voiceBrowse_->setEnabled(index < 0);
}

std::shared_ptr<LiveVoice> LivePreview::openVoice(const std::string& spec, double fps) const
{
    if (voice_.isEmpty())
        return nullptr;
    LiveVoiceOptions o;
    o.lipSync.cues.fps = fps > 0 ? fps : 30.0; // no shape but a closure shorter than one of the preview's frames
    if (voice_ != "video")
        return std::make_shared<LiveVoice>(voice_.toStdString(), o);
    // The video's own sound: decoded whole on the video's clock, so each cue meets its frame (the header).
    if (spec.empty() || isLiveSpec(spec))
        throw Error("the voice from the video's sound needs a video file as the source (\"" + spec +
                    "\" is live: choose the microphone or an audio file)");
    return std::make_shared<LiveVoice>(decodeAudio(spec), o);
}

bool LivePreview::start() { return startRun(false); }

bool LivePreview::startRun(bool everyFrame)
{
    stop();
    try {
        if (!model_)
            throw Error(document_.path().toStdString() + ": no trained actor to preview with (train one first)");
        loadedModel_ = std::make_unique<ActorModel>(document_.project().models().load(model_));
        characters_.clear();
        LivePipelineOptions o;
        for (const QString& name : characterNames_) {
            const auto info = document_.project().characters().find(name.toStdString());
            if (!info)
                throw Error(document_.path().toStdString() + ": no character \"" + name.toStdString() + "\"");
            characters_.push_back(std::make_unique<Character>(document_.character(info->id)));
            o.characters.push_back(characters_.back().get());
        }
        o.render.blend = blend_;
        o.render.crossFadeFrames = crossFade_;
        o.stream.filter = filter_;
        o.osc = osc_;
        auto pipeline = std::make_unique<LivePipeline>(*loadedModel_, o);
        const std::string spec = source_.toStdString();
        // The voice first: without a microphone nothing opens (and the message says so at once).
        const double fileFps = !spec.empty() && !isLiveSpec(spec) ? openFrameSource(spec)->fps() : 0;
        std::shared_ptr<LiveVoice> voice = openVoice(spec, fileFps);
        std::unique_ptr<FrameSource> source;
        if (isLiveSpec(spec) || (realTime_ && !everyFrame))
            source = openLiveSource(spec);
        else
            source = openFrameSource(spec);
        pipeline->setVoice(voice);
        liveVoice_ = std::move(voice);
        sourceFps_ = source->fps();
        sourceFrames_ = source->isLive() ? 0 : std::max(0, source->frameCount());
        analysed_.clear();
        plot_->clear();
        shownFrame_ = -1;
        pipeline_ = std::move(pipeline);
        pipeline_->setPaused(paused_);
        // The end of this run arrives queued; a stop and a new start may come before it does, so it names its
        // run and the new one ignores it (it stopped the new run).
        const int run = ++run_;
        pipeline_->start(
            std::move(source), [this](LiveFrame&& f) { onFrame(std::move(f)); },
            [this, run](const std::string& error) {
                QMetaObject::invokeMethod(
                    this, [this, run, e = q(error)] { if (run == run_) finish(e); }, Qt::QueuedConnection);
            });
    } catch (const Error& e) {
        reportFailure(tr("Cannot start the live preview"), q(e.what()));
        return false;
    }
    startButton_->setText(tr("Stop"));
    {
        const QSignalBlocker b(scrub_);
        scrub_->setRange(0, std::max(0, sourceFrames_ - 1));
        scrub_->setValue(0);
    }
    scrub_->setEnabled(sourceFrames_ > 1 && !isRecording());
    status_ = tr("Previewing %1").arg(source_);
    statusLabel_->setText(status_);
    return true;
}

void LivePreview::stop()
{
    if (!pipeline_)
        return;
    pipeline_->stop();
    if (liveVoice_)
        liveVoice_->stop(); // its numbers stay
    drain();
    if (recorder_)
        stopRecording();
    startButton_->setText(tr("Start"));
}

bool LivePreview::isRunning() const { return pipeline_ && pipeline_->running(); }

LiveStats LivePreview::stats() const { return pipeline_ ? pipeline_->stats() : LiveStats{}; }

std::optional<LiveVoiceStats> LivePreview::voiceStats() const
{
    return liveVoice_ ? std::optional(liveVoice_->stats()) : std::nullopt;
}

QString LivePreview::voiceReadout(std::optional<MouthShape> cue) const
{
    if (!liveVoice_)
        return {};
    const QString shape = cue ? QString(QChar(shapeLetter(*cue))) : QString("X");
    if (!liveVoice_->live())
        return tr(" · voice %1 (the video's sound)").arg(shape);
    const LiveVoiceStats s = liveVoice_->stats();
    if (!s.error.empty())
        return tr(" · voice stopped: %1").arg(q(s.error));
    return tr(" · voice %1 · cue latency %2 ms (p95 %3)")
        .arg(shape)
        .arg(s.latencyMedian, 0, 'f', 0)
        .arg(s.latency95, 0, 'f', 0);
}

void LivePreview::finish(const QString& error)
{
    if (!pipeline_)
        return;
    pipeline_->stop(); // joins the worker, which has already left its loop
    if (liveVoice_)
        liveVoice_->stop();
    drain();
    QString take; // what stopping the recording said ("Take "x": 300 frames recorded"), kept in the status
    if (recorder_) {
        stopRecording();
        take = " · " + status_;
    }
    startButton_->setText(tr("Start"));
    if (error.isEmpty())
        status_ = tr("%1: the source ended after %2 frames").arg(source_).arg(analysed_.size()) + take;
    else
        reportFailure(tr("The live source failed"), error);
    statusLabel_->setText(status_);
    emit stopped(error);
}

void LivePreview::reportFailure(const QString& title, const QString& text)
{
    status_ = text;
    statusLabel_->setText(text);
    emit failed(title, text);
}

void LivePreview::onFrame(LiveFrame&& frame)
{
    {
        std::lock_guard lock(pendingMutex_);
        pendingCurves_.push_back(frame.curves);
        pendingVoiceTimes_.push_back(liveVoice_ ? liveVoice_->timeOf(frame.stamp) : 0.0);
        pendingLatest_ = std::move(frame);
    }
    // One queued call at a time: a GUI that falls behind gets the newest picture, and every curve, when it comes.
    if (!posted_.exchange(true))
        QMetaObject::invokeMethod(this, &LivePreview::drain, Qt::QueuedConnection);
}

void LivePreview::drain()
{
    posted_ = false;
    std::vector<CurveFrame> curves;
    std::vector<double> voiceTimes;
    std::optional<LiveFrame> latest;
    {
        std::lock_guard lock(pendingMutex_);
        curves.swap(pendingCurves_);
        voiceTimes.swap(pendingVoiceTimes_);
        latest.swap(pendingLatest_);
    }
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const CurveFrame& c = curves[i];
        analysed_.push_back(c);
        if (analysed_.size() > kKeptFrames)
            analysed_.pop_front();
        plot_->append(c);
        if (recorder_) {
            // A take's times count from its own first frame.
            if (!recordFrom_) {
                recordFrom_ = c.time;
                if (voiceTake_)
                    voiceTake_->begin(voiceTimes[i]);
            }
            CurveFrame shifted = c;
            shifted.time -= *recordFrom_;
            recordedUntil_ = shifted.time + 1.0 / (sourceFps_ > 0 ? sourceFps_ : 30.0);
            recorder_->queue(shifted);
        }
    }
    queueTakeVoice(false);
    flushTakes();
    if (latest)
        showFrame(*latest);
}

void LivePreview::flushTakes()
{
    if (recorder_) {
        try {
            recorder_->flush(db::TakeRecorder::Wait::No);
        } catch (const Error& e) {
            // What is recorded so far stays in the file, and is a step on the stack like any other take.
            endRecording();
            reportFailure(tr("Recording stopped"), q(e.what()));
        }
    }
    // The stopped takes in the order they stopped, each a step once its last frame is written.
    while (!finishing_.empty()) {
        db::TakeRecorder& take = *finishing_.front();
        try {
            if (!take.flush(db::TakeRecorder::Wait::No))
                break;
        } catch (const Error& e) {
            reportFailure(tr("Recording stopped"), q(e.what()));
        }
        if (take.id())
            takeDone(take);
        finishing_.erase(finishing_.begin());
    }
    if (unwrittenTakeFrames() > 0 || !finishing_.empty()) {
        if (!flushTimer_->isActive())
            flushTimer_->start();
    } else {
        flushTimer_->stop();
    }
    updateReadout();
}

std::size_t LivePreview::unwrittenTakeFrames() const
{
    std::size_t n = recorder_ ? recorder_->pending() : 0;
    for (const auto& take : finishing_)
        n += take->pending();
    return n;
}

void LivePreview::updateReadout()
{
    QString text = readout_;
    if (isRecording())
        text += tr(" · ● recording");
    if (!finishing_.empty())
        text += tr(" · writing the take (%1 frames wait for the project file)").arg(unwrittenTakeFrames());
    readoutLabel_->setText(text);
}

void LivePreview::showFrame(const LiveFrame& f)
{
    const FaceTemplate& t = loadedModel_ ? loadedModel_->faceTemplate : document_.faceTemplate();
    input_ = overlay(f, t);
    setPicture(inputView_, input_);
    if (normalisedView_->isVisible() && !f.aligned.canonical.empty())
        setPicture(normalisedView_, toQImage(f.aligned.canonical));
    characterImages_.clear();
    for (std::size_t i = 0; i < f.characters.size(); ++i) {
        characterImages_.push_back(toQImage(f.characters[i]));
        if (i < 2)
            setPicture(characterView_[i], characterImages_.back());
    }
    shownLevels_ = f.curves.analysis.levels;
    shownFrame_ = f.curves.frame;
    if (sourceFrames_ > 0 && !scrub_->isSliderDown()) {
        const QSignalBlocker b(scrub_);
        scrub_->setValue(shownFrame_);
    }
    for (std::size_t m = 0; m < meters_.size() && m < shownLevels_.size(); ++m)
        meters_[m]->setValue(static_cast<int>(std::lround(1000 * shownLevels_[m])));
    // Per muscle, the state of its region when it is the region's winning entry; "neutral" when the region is
    // gated neutral; the confidence either way.
    for (std::size_t m = 0; m < meterInfo_.size(); ++m) {
        QString text = tr("neutral");
        for (std::size_t r = 0; r < t.regions.size() && r < f.curves.analysis.regions.size(); ++r) {
            const auto& muscles = t.regions[r].muscles;
            if (std::find(muscles.begin(), muscles.end(), static_cast<int>(m)) == muscles.end())
                continue;
            const RegionState& s = f.curves.analysis.regions[r];
            const bool wins = loadedModel_ && s.entry >= 0 &&
                              static_cast<std::size_t>(s.entry) < loadedModel_->regions[r].entries.size() &&
                              loadedModel_->regions[r].entries[static_cast<std::size_t>(s.entry)].name == t.muscles[m].name;
            // ω: the winning signature (eq. 3), the level's position on the gesture's ramp.
            text = wins ? tr("ω %1 · conf %2").arg(s.state).arg(s.confidence, 0, 'f', 2)
                        : (s.neutral() ? tr("neutral · conf %1").arg(s.confidence, 0, 'f', 2) : QString("—"));
        }
        meterInfo_[m]->setText(text);
    }
    tracking_ = f.aligned.found ? tr("found") : (f.aligned.lost ? tr("lost") : tr("holding"));
    const double display =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f.stamp.captured).count();
    readout_ = tr("%1 · %2 fps · dropped %3 · latency %4 ms capture→display (align %5, classify %6, compose %7 ms)")
                   .arg(tracking_)
                   .arg(f.fps, 0, 'f', 1)
                   .arg(f.dropped)
                   .arg(display, 0, 'f', 0)
                   .arg(f.times.align, 0, 'f', 1)
                   .arg(f.times.classify, 0, 'f', 1)
                   .arg(f.times.compose, 0, 'f', 1) +
               voiceReadout(f.curves.mouthCue);
    updateReadout();
    emit frameShown(shownFrame_);
}

QImage LivePreview::characterImage(int index) const
{
    return index >= 0 && index < static_cast<int>(characterImages_.size()) ? characterImages_[static_cast<std::size_t>(index)]
                                                                           : QImage();
}

QString LivePreview::readout() const { return readout_; }
QString LivePreview::trackingState() const { return tracking_; }
QString LivePreview::status() const { return status_; }

void LivePreview::setBlend(BlendMode mode, int crossFadeFrames)
{
    blend_ = mode;
    crossFade_ = crossFadeFrames;
    if (pipeline_)
        pipeline_->setRenderOptions({mode, crossFadeFrames, {}});
}

void LivePreview::setRegionSmoothing(int region, const RegionSmoothing& smoothing)
{
    const FaceTemplate& t = document_.faceTemplate();
    if (region < 0 || region >= static_cast<int>(t.regions.size()))
        return;
    if (filter_.perRegion.empty())
        for (const Region& r : t.regions)
            filter_.perRegion.push_back(defaultSmoothing(r.name));
    filter_.perRegion[static_cast<std::size_t>(region)] = smoothing;
    applyFilter();
}

void LivePreview::setPaused(bool paused)
{
    paused_ = paused;
    if (pipeline_)
        pipeline_->setPaused(paused);
    const QSignalBlocker b(pauseButton_);
    pauseButton_->setChecked(paused);
}

void LivePreview::step()
{
    if (pipeline_ && paused_)
        pipeline_->step();
}

void LivePreview::seek(int frame)
{
    if (!pipeline_ || sourceFrames_ <= 0)
        return;
    if (isRecording()) {
        reportFailure(tr("Cannot scrub"), tr("stop recording before scrubbing: a take's time only runs forward"));
        return;
    }
    frame = std::clamp(frame, 0, sourceFrames_ - 1);
    plot_->clear(); // its lines run forward in time
    pipeline_->seek(frame);
}

void LivePreview::applyFilter()
{
    if (pipeline_)
        pipeline_->setFilterOptions(filter_);
}

bool LivePreview::setOsc(bool on, const QString& hostPort)
{
    try {
        std::optional<OscSenderOptions> o;
        if (on) {
            o.emplace();
            o->endpoint = parseOscEndpoint(hostPort.toStdString());
            if (loadedModel_)
                o->entryNames = entryNames(*loadedModel_);
        }
        if (pipeline_)
            pipeline_->setOsc(o); // builds the sender here: a host that does not resolve fails now
        osc_ = o;
        return true;
    } catch (const Error& e) {
        reportFailure(tr("Cannot send OSC"), q(e.what()));
        return false;
    }
}

void LivePreview::resetTracking()
{
    if (pipeline_)
        pipeline_->resetTracking();
}

bool LivePreview::startRecording(const QString& name)
{
    if (isRecording())
        return false;
    try {
        if (document_.isReadOnly())
            throw Error(document_.path().toStdString() + ": the project is read-only; takes cannot be recorded");
        db::TakeRecorder::checkName(document_.project(), name.toStdString());
    } catch (const Error& e) {
        reportFailure(tr("Cannot record"), q(e.what()));
        return false;
    }
    // A video file is recorded whole, from its first frame, every frame (see the header): it starts again even
    // when it runs. A live source is recorded from now; it starts when it does not run yet.
    const std::string spec = source_.toStdString();
    const bool file = !spec.empty() && !isLiveSpec(spec);
    if (file || !isRunning()) {
        if (file)
            setPaused(false);
        if (!startRun(file))
            return false; // the reason is reported
    }
    try {
        recorder_ = std::make_unique<db::TakeRecorder>(document_.writable(), name.toStdString(),
                                                       static_cast<int>(loadedModel_->faceTemplate.muscles.size()),
                                                       sourceFps_ > 0 ? sourceFps_ : 30.0, model_);
        recordFrom_.reset();
        recordedUntil_ = 0;
        if (liveVoice_)
            voiceTake_ = std::make_unique<VoiceTake>(*liveVoice_);
    } catch (const Error& e) {
        reportFailure(tr("Cannot record"), q(e.what()));
        return false;
    }
    recordButton_->setText(tr("Stop recording"));
    scrub_->setEnabled(false);
    updateReadout();
    // Said, since a video that was running starts again: the take is the whole file.
    status_ = file ? tr("Recording take \"%1\": every frame of %2, from its first").arg(name, source_)
                   : tr("Recording take \"%1\" from %2").arg(name, source_);
    statusLabel_->setText(status_);
    return true;
}

void LivePreview::queueTakeVoice(bool last)
{
    if (!recorder_ || !voiceTake_)
        return;
    voiceTake_->update();
    recorder_->queueAudio(voiceTake_->takeAudio());
    if (last && voiceTake_->begun())
        recorder_->queueCues(voiceTake_->cues(recordedUntil_));
}

void LivePreview::endRecording()
{
    if (!recorder_)
        return;
    queueTakeVoice(true); // written with the take's last frames
    voiceTake_.reset();
    finishing_.push_back(std::move(recorder_));
    recordButton_->setText(tr("Record"));
    scrub_->setEnabled(isRunning() && sourceFrames_ > 1);
    updateReadout();
}

long long LivePreview::stopRecording()
{
    if (!recorder_)
        return 0;
    db::TakeRecorder* take = recorder_.get();
    endRecording();
    flushTakes();
    const bool written = std::none_of(finishing_.begin(), finishing_.end(), [&](const auto& t) { return t.get() == take; });
    if (!written) {
        status_ = tr("Take \"%1\": writing its last frames as soon as the project file is free").arg(q(take->name()));
        statusLabel_->setText(status_);
    }
    return written ? lastTake_ : 0;
}

void LivePreview::takeDone(const db::TakeRecorder& take)
{
    // The take's frames are in the file already (written as they came, so a crash keeps them); the step that
    // recorded it goes on the stack now: undo removes the take, redo restores it.
    const QString name = q(take.name());
    document_.push(new AddedEntityCommand(document_, db::EntityKind::Take, take.id(), tr("Record take %1").arg(name)));
    lastTake_ = take.id();
    status_ = tr("Take \"%1\": %2 frames recorded").arg(name).arg(take.frames());
    statusLabel_->setText(status_);
    // The next take gets the next free name ("take-1" → "take-2"), so Record works again at once.
    if (takeEdit_->text() == name) {
        static const QRegularExpression numbered("^(.*?)(\\d+)$");
        const QRegularExpressionMatch m = numbered.match(name);
        const QString stem = m.hasMatch() ? m.captured(1) : name + "-";
        for (int n = m.hasMatch() ? m.captured(2).toInt() + 1 : 2;; ++n)
            if (!document_.project().takes().find((stem + QString::number(n)).toStdString())) {
                takeEdit_->setText(stem + QString::number(n));
                break;
            }
    }
    emit takeRecorded(take.id());
}

} // namespace coart::ui
