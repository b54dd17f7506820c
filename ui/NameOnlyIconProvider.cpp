#include "ui/NameOnlyIconProvider.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMimeDatabase>

namespace coart::ui {

namespace {

// By name only: mimeTypesForFileName never opens the file (mimeTypeForFile(info) reads it when the name is not
// enough, MatchExtension aside, which still stats the file for directories — the caller handles those first).
QMimeType typeByName(const QFileInfo& info)
{
    const QList<QMimeType> types = QMimeDatabase().mimeTypesForFileName(info.fileName());
    return types.isEmpty() ? QMimeType() : types.first();
}

} // namespace

QIcon NameOnlyIconProvider::icon(const QFileInfo& info) const
{
    if (info.isDir())
        return QFileIconProvider::icon(QAbstractFileIconProvider::Folder);
    const QMimeType type = typeByName(info);
    if (type.isValid()) {
        const QIcon themed = QIcon::fromTheme(type.iconName(), QIcon::fromTheme(type.genericIconName()));
        if (!themed.isNull())
            return themed;
    }
    return QFileIconProvider::icon(QAbstractFileIconProvider::File);
}

QString NameOnlyIconProvider::type(const QFileInfo& info) const
{
    if (info.isDir())
        return QObject::tr("Folder");
    if (info.suffix().compare("coart", Qt::CaseInsensitive) == 0)
        return QObject::tr("CoArt project");
    const QMimeType type = typeByName(info);
    if (type.isValid() && !type.isDefault())
        return type.comment();
    return info.suffix().isEmpty() ? QObject::tr("File") : QObject::tr("%1 File").arg(info.suffix());
}

void makeFileDialogSafe(QFileDialog& dialog)
{
    // One provider for every dialog of the process; Qt's dialogs do not take ownership of it.
    static NameOnlyIconProvider provider;
    dialog.setOption(QFileDialog::DontUseNativeDialog);
    dialog.setIconProvider(&provider);
}

} // namespace coart::ui
