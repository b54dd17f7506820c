#include "ui/NoticeBar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>

namespace coart::ui {

NoticeBar::NoticeBar(QWidget* parent) : QFrame(parent), text_(new QLabel(this))
{
    setObjectName("noticeBar");
    setFrameShape(QFrame::StyledPanel);
    // A pale yellow any theme leaves readable: dark text is set with it.
    setStyleSheet("#noticeBar { background: #fff4c2; border: 1px solid #d9b84a; } #noticeBar QLabel { color: #3a3000; }");
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 4, 4);
    text_->setObjectName("noticeText");
    text_->setWordWrap(true);
    text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(text_, 1);
    auto* dismiss = new QToolButton(this);
    dismiss->setObjectName("noticeDismiss");
    dismiss->setText(tr("Dismiss"));
    connect(dismiss, &QToolButton::clicked, this, &QWidget::hide);
    layout->addWidget(dismiss);
    hide();
}

void NoticeBar::showNotice(const QString& text)
{
    text_->setText(text);
    show();
}

QString NoticeBar::text() const { return text_->text(); }

} // namespace coart::ui
