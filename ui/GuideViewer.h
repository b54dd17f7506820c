#pragma once
// GuideViewer — the installed documentation (docDir(): the user guide, the CLI reference, the formats) shown in a
// window of the studio's own, rendered from its Markdown with its pictures; links between the pages follow inside
// it, links to the web go to the desktop's browser. The studio's help must not depend on what the desktop opens a
// .md file with: on a fresh desktop that is a text editor, a terminal program, or nothing (xdg-open: "no method
// available").
#include <QWidget>

class QTextBrowser;

namespace coart::ui {

class GuideViewer : public QWidget {
    Q_OBJECT
public:
    explicit GuideViewer(QWidget* parent = nullptr);

    /// Shows `page` (a Markdown file); false when it cannot be read.
    bool showPage(const QString& page);
    QTextBrowser* browser() const { return browser_; }

private:
    QTextBrowser* browser_;
};

} // namespace coart::ui
