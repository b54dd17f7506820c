#pragma once
// NameOnlyIconProvider — file icons and type names for the studio's file dialogs, found from the file's name
// alone. Qt's own provider asks QMimeDatabase for the type of every file a dialog lists, which reads the start of
// each file whose name does not settle it: the open project (*.coart) and its -wal and -shm among them. Closing
// that descriptor cancels every POSIX lock SQLite holds on the file for the whole process (db/FileLocks.h), so
// a dialog on the project's folder silently made the studio invisible to a second program writing the file.
// This provider never opens a file; the studio's dialogs are Qt's own widgets (not a platform dialog, which
// would look files up its own way) with it installed (StudioPrompts::dialogs).
#include <QFileIconProvider>

class QFileDialog;

namespace coart::ui {

class NameOnlyIconProvider : public QFileIconProvider {
public:
    using QFileIconProvider::icon;
    QIcon icon(const QFileInfo& info) const override;
    QString type(const QFileInfo& info) const override;
};

/// Options every studio file dialog uses: Qt's own dialog, with no look-ups that read the listed files.
void makeFileDialogSafe(QFileDialog& dialog);

} // namespace coart::ui
