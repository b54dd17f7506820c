#include "ui/GuideViewer.h"

#include <QDesktopServices>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QPushButton>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QUrl>
#include <QVBoxLayout>

namespace coart::ui {

namespace {

/// The anchor GitHub gives a heading, which the pages' links use ("#live-preview-and-takes"): lower case, letters,
/// digits, hyphens and underscores kept, spaces made hyphens, the rest dropped.
QString headingSlug(const QString& heading)
{
    QString slug;
    for (const QChar c : heading.trimmed().toLower())
        if (c.isLetterOrNumber() || c == '-' || c == '_')
            slug += c;
        else if (c == ' ')
            slug += '-';
    return slug;
}

/// Qt's Markdown reader names no heading: each gets its slug as an anchor, so that links to a section scroll there.
void nameHeadings(QTextDocument& document)
{
    for (QTextBlock b = document.begin(); b.isValid(); b = b.next()) {
        if (b.blockFormat().headingLevel() == 0 || b.length() <= 1)
            continue;
        QTextCursor c(b);
        c.setPosition(b.position());
        c.setPosition(b.position() + b.length() - 1, QTextCursor::KeepAnchor);
        QTextCharFormat f;
        f.setAnchor(true);
        f.setAnchorNames({headingSlug(b.text())});
        c.mergeCharFormat(f);
    }
}

} // namespace

GuideViewer::GuideViewer(QWidget* parent) : QWidget(parent, Qt::Window), browser_(new QTextBrowser(this))
{
    setObjectName("guideViewer");
    setWindowTitle(tr("CoArt Studio — User Guide"));
    resize(960, 760);
    browser_->setObjectName("guideBrowser");
    // Relative links (other pages, their sections, the pictures) resolve against the page's folder and follow
    // here; a Markdown page is loaded as Markdown from its suffix. Anything else (http, mailto) is the desktop's.
    browser_->setOpenLinks(false);
    connect(browser_, &QTextBrowser::anchorClicked, this, [this](const QUrl& link) {
        const QUrl url = browser_->source().resolved(link);
        if (url.isLocalFile() || url.scheme().isEmpty())
            browser_->setSource(url);
        else
            QDesktopServices::openUrl(url);
    });
    connect(browser_, &QTextBrowser::sourceChanged, this, [this](const QUrl& url) {
        nameHeadings(*browser_->document());
        if (url.hasFragment())
            browser_->scrollToAnchor(url.fragment());
    });
    auto* back = new QPushButton(tr("Back"), this);
    back->setObjectName("guideBack");
    back->setEnabled(false);
    connect(back, &QPushButton::clicked, browser_, &QTextBrowser::backward);
    connect(browser_, &QTextBrowser::backwardAvailable, back, &QPushButton::setEnabled);
    auto* home = new QPushButton(tr("Contents"), this);
    connect(home, &QPushButton::clicked, browser_, &QTextBrowser::home);
    auto* bar = new QHBoxLayout;
    bar->addWidget(back);
    bar->addWidget(home);
    bar->addStretch();
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(bar);
    layout->addWidget(browser_, 1);
}

bool GuideViewer::showPage(const QString& page)
{
    const QFileInfo info(page);
    if (!info.isReadable())
        return false;
    browser_->setSource(QUrl::fromLocalFile(info.absoluteFilePath()), QTextDocument::MarkdownResource);
    return !browser_->document()->isEmpty();
}

} // namespace coart::ui
