#include "ui/StudioPrompts.h"

#include <QFileDialog>
#include <QInputDialog>
#include <QLineEdit>
#include <QMessageBox>

namespace coart::ui {

StudioPrompts StudioPrompts::dialogs(QWidget* parent)
{
    StudioPrompts p;
    p.openFile = [parent](const QString& title, const QString& filter) {
        return QFileDialog::getOpenFileName(parent, title, QString(), filter);
    };
    p.saveFile = [parent](const QString& title, const QString& filter, const QString& suggested) {
        return QFileDialog::getSaveFileName(parent, title, suggested, filter);
    };
    p.chooseFolder = [parent](const QString& title) { return QFileDialog::getExistingDirectory(parent, title); };
    p.chooseItem = [parent](const QString& title, const QString& label, const QStringList& items) {
        bool ok = false;
        const QString item = QInputDialog::getItem(parent, title, label, items, 0, false, &ok);
        return ok ? item : QString();
    };
    p.confirm = [parent](const QString& title, const QString& text) {
        return QMessageBox::question(parent, title, text, QMessageBox::Yes | QMessageBox::No, QMessageBox::No) ==
               QMessageBox::Yes;
    };
    p.askText = [parent](const QString& title, const QString& label, const QString& initial) {
        bool ok = false;
        const QString text = QInputDialog::getText(parent, title, label, QLineEdit::Normal, initial, &ok);
        return ok ? text.trimmed() : QString();
    };
    p.showError = [parent](const QString& title, const QString& text) {
        auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, parent);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();
    };
    return p;
}

} // namespace coart::ui
