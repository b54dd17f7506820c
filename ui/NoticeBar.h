#pragma once
// NoticeBar — a strip above the studio's editors for what the user must see but need not answer at once: the
// project changed in another program (the views reloaded and the undo history was cleared), the file was removed
// while open. The status bar alone was not enough: it is overwritten by the next status and, at 1280x800 with the
// docks open, was off-screen. The bar stays until dismissed or until the project is closed.
#include <QFrame>

class QLabel;

namespace coart::ui {

class NoticeBar : public QFrame {
    Q_OBJECT
public:
    explicit NoticeBar(QWidget* parent = nullptr);

    /// Shows `text` (replacing an earlier notice).
    void showNotice(const QString& text);
    QString text() const;

private:
    QLabel* text_;
};

} // namespace coart::ui
