#include "ui/StudioPrompts.h"

#include "ui/ExternalOpen.h"
#include "ui/NameOnlyIconProvider.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QInputDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QTreeView>

namespace coart::ui {

namespace {

// A file dialog that never reads the files it lists (ui/NameOnlyIconProvider.h says why); QFileDialog's static
// functions would make a native dialog or Qt's with its default provider.
QString runFileDialog(QWidget* parent, const QString& title, const QString& start, const QString& filter,
                      QFileDialog::FileMode mode, QFileDialog::AcceptMode accept)
{
    // Every dialog starts where the last one was left (the art, the footage and the projects of one job sit
    // together), at first in the home folder — not in whatever folder the program was started from.
    QSettings settings;
    const QString last = settings.value("dialogs/folder", QDir::homePath()).toString();
    // A suggested name without a folder ("untitled.coart") is suggested in that folder.
    const QString folder = start.isEmpty()                      ? last
                           : QFileInfo(start).path() == "." ? QDir(last).filePath(start)
                                                                : start;
    QFileDialog dialog(parent, title, folder, filter);
    makeFileDialogSafe(dialog);
    dialog.setFileMode(mode);
    dialog.setAcceptMode(accept);
    if (mode == QFileDialog::Directory)
        dialog.setOption(QFileDialog::ShowDirsOnly);
    // Wide enough, and columns wide enough, that sizes, types and dates are not cut to "39....KiB", "PN...ge".
    dialog.resize(900, 540);
    if (auto* details = dialog.findChild<QTreeView*>("treeView")) {
        details->header()->setSectionResizeMode(0, QHeaderView::Stretch);
        for (const auto& [column, width] : {std::pair(1, 90), std::pair(2, 140), std::pair(3, 150)})
            details->header()->resizeSection(column, width);
    }
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty())
        return {};
    const QString chosen = dialog.selectedFiles().first();
    settings.setValue("dialogs/folder", mode == QFileDialog::Directory ? chosen : QFileInfo(chosen).absolutePath());
    return chosen;
}

} // namespace

StudioPrompts StudioPrompts::dialogs(QWidget* parent)
{
    StudioPrompts p;
    p.openFile = [parent](const QString& title, const QString& filter) {
        return runFileDialog(parent, title, QString(), filter, QFileDialog::ExistingFile, QFileDialog::AcceptOpen);
    };
    p.saveFile = [parent](const QString& title, const QString& filter, const QString& suggested) {
        return runFileDialog(parent, title, suggested, filter, QFileDialog::AnyFile, QFileDialog::AcceptSave);
    };
    p.chooseFolder = [parent](const QString& title) {
        return runFileDialog(parent, title, QString(), QString(), QFileDialog::Directory, QFileDialog::AcceptOpen);
    };
    p.chooseItem = [parent](const QString& title, const QString& label, const QStringList& items) {
        bool ok = false;
        const QString item = QInputDialog::getItem(parent, title, label, items, 0, false, &ok);
        return ok ? item : QString();
    };
    p.confirm = [parent](const QString& title, const QString& text) {
        return QMessageBox::question(parent, title, text, QMessageBox::Yes | QMessageBox::No, QMessageBox::No) ==
               QMessageBox::Yes;
    };
    p.choose = [parent](const QString& title, const QString& text, const QStringList& choices) {
        QMessageBox box(QMessageBox::Question, title, text, QMessageBox::Cancel, parent);
        QList<QAbstractButton*> buttons;
        for (const QString& c : choices)
            buttons << box.addButton(c, QMessageBox::AcceptRole);
        if (!buttons.isEmpty())
            box.setDefaultButton(qobject_cast<QPushButton*>(buttons.first()));
        box.exec();
        const int i = static_cast<int>(buttons.indexOf(box.clickedButton()));
        return i >= 0 ? choices[i] : QString();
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
    p.showWritten = [parent, showError = p.showError](const QString& title, const QString& text, const QString& path) {
        auto* box = new QMessageBox(QMessageBox::Information, title, text, QMessageBox::Close, parent);
        box->setObjectName("writtenMessage");
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->setTextInteractionFlags(Qt::TextSelectableByMouse); // the path can be copied, whatever opens it
        const QFileInfo written(path);
        // xdg-open runs as the window's child: the box may be closed before it ends, and it reports a failure.
        const auto open = [parent, title, showError](const QString& what) {
            openExternally(what, parent, [title, showError](const QString& message) { showError(title, message); });
        };
        // A folder (PNG frames) opens as itself; a file opens in its program, and its folder shows it.
        auto* openButton = box->addButton(written.isDir() ? QObject::tr("Open Folder") : QObject::tr("Open"),
                                          QMessageBox::AcceptRole);
        openButton->setObjectName("openWritten");
        QObject::connect(openButton, &QPushButton::clicked, box, [open, path] { open(path); });
        if (!written.isDir()) {
            auto* folder = box->addButton(QObject::tr("Show in Folder"), QMessageBox::ActionRole);
            folder->setObjectName("showWrittenFolder");
            QObject::connect(folder, &QPushButton::clicked, box, [open, written] { open(written.absolutePath()); });
        }
        box->open();
    };
    return p;
}

} // namespace coart::ui
