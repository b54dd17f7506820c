#include "ui/OpenWithArt.h"

#include "ui/MainWindow.h"

#include <QAction>
#include <QFile>
#include <QFileInfo>
#include <QObject>

namespace coart::ui {

ArtKind artKindOf(const QString& file)
{
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        return ArtKind::None;
    const QByteArray head = f.read(1024);
    if (head.startsWith("\x89PNG\r\n\x1a\n"))
        return ArtKind::Flat;
    if (head.startsWith("8BPS") || (head.startsWith("PK\x03\x04") && head.contains("image/openraster")))
        return ArtKind::Layered;
    // An SVG is XML whose root element is <svg>; its first kilobyte has it after the prolog and comments.
    if (head.contains("<svg"))
        return ArtKind::Flat;
    return ArtKind::None;
}

bool openArtFile(MainWindow& window, const QString& file)
{
    const ArtKind kind = artKindOf(file);
    const QString title = QObject::tr("Open %1").arg(QFileInfo(file).fileName());
    if (kind == ArtKind::None) {
        window.prompts().showError(title, QObject::tr("%1: not a PNG, SVG, OpenRaster or PSD drawing").arg(file));
        return false;
    }
    if (!window.project() || window.isReadOnly()) {
        window.prompts().showError(title, QObject::tr("%1: open or create a project first (File ▸ Open Project, File ▸ "
                                                      "New Project), then open the drawing again to make a character "
                                                      "of it").arg(file));
        return false;
    }
    auto* action = window.findChild<QAction*>(kind == ArtKind::Flat ? "actionNewCharacter" : "actionImportLayered");
    if (!action)
        return false;
    // The action asks for its file first; it gets this one, and every later question goes to the user as usual.
    const StudioPrompts usual = window.prompts();
    StudioPrompts withFile = usual;
    withFile.openFile = [&, asked = false](const QString& t, const QString& filter) mutable {
        if (asked)
            return usual.openFile(t, filter);
        asked = true;
        return file;
    };
    window.setPrompts(withFile);
    action->trigger();
    window.setPrompts(usual);
    return true;
}

} // namespace coart::ui
