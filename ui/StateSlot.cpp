#include "ui/StateSlot.h"

#include <QContextMenuEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMimeData>
#include <QMouseEvent>
#include <QVBoxLayout>

#include <algorithm>

namespace coart::ui {

namespace {

constexpr int kThumb = 76;

} // namespace

StateSlot::StateSlot(int muscle, int state, QWidget* parent)
    : QFrame(parent), muscle_(muscle), state_(state), label_(QString::number(state)),
      clearText_(tr("Clear (back to neutral)")), picture_(new QLabel(this)), caption_(new QLabel(this))
{
    setObjectName(QString("slot-%1-%2").arg(muscle).arg(state));
    setFrameShape(QFrame::StyledPanel);
    setAcceptDrops(state > 0);
    setToolTip(state > 0 ? tr("State %1: drop a PNG or SVG here, click to choose a file").arg(state)
                         : tr("State 0 is the neutral face"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(3, 3, 3, 3);
    layout->setSpacing(1);
    picture_->setFixedSize(kThumb, kThumb);
    picture_->setAlignment(Qt::AlignCenter);
    picture_->setStyleSheet("background: #808080;");
    caption_->setAlignment(Qt::AlignCenter);
    caption_->setFixedWidth(kThumb);
    QFont small = caption_->font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    caption_->setFont(small);
    layout->addWidget(picture_);
    layout->addWidget(caption_);
}

void StateSlot::setPicture(const QImage& image, const QString& source)
{
    picture_->setPixmap(QPixmap::fromImage(image.scaled(kThumb, kThumb, Qt::KeepAspectRatio, Qt::SmoothTransformation)));
    const QString text = QString("%1 · %2").arg(label_, source);
    caption_->setText(caption_->fontMetrics().elidedText(text, Qt::ElideMiddle, kThumb));
    caption_->setToolTip(text);
}

QString StateSlot::source() const { return caption_->toolTip(); }

void StateSlot::setLabel(const QString& label, const QString& clearText)
{
    label_ = label;
    clearText_ = clearText;
}

QStringList StateSlot::artFiles(const QMimeData* mime)
{
    QStringList files;
    if (!mime || !mime->hasUrls())
        return files;
    for (const QUrl& url : mime->urls())
        if (url.isLocalFile())
            files << url.toLocalFile();
    std::sort(files.begin(), files.end(), [](const QString& a, const QString& b) {
        return QFileInfo(a).fileName().compare(QFileInfo(b).fileName(), Qt::CaseInsensitive) < 0;
    });
    return files;
}

void StateSlot::dragEnterEvent(QDragEnterEvent* event)
{
    if (state_ > 0 && !artFiles(event->mimeData()).isEmpty()) {
        event->acceptProposedAction();
        setStyleSheet("StateSlot { border: 2px solid #3d8ee8; }");
    }
}

void StateSlot::dragLeaveEvent(QDragLeaveEvent*) { setStyleSheet({}); }

void StateSlot::dropEvent(QDropEvent* event)
{
    setStyleSheet({});
    const QStringList files = artFiles(event->mimeData());
    if (files.isEmpty())
        return;
    event->acceptProposedAction();
    emit filesDropped(files);
}

void StateSlot::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton && state_ > 0 && rect().contains(event->position().toPoint()))
        emit chooseRequested();
}

void StateSlot::contextMenuEvent(QContextMenuEvent* event)
{
    if (state_ <= 0)
        return;
    QMenu menu(this);
    menu.addAction(tr("Choose File…"), this, &StateSlot::chooseRequested);
    if (clipFrames_)
        menu.addAction(tr("From a Clip Frame…"), this, &StateSlot::clipFrameRequested);
    menu.addAction(clearText_, this, &StateSlot::clearRequested);
    menu.exec(event->globalPos());
}

} // namespace coart::ui
