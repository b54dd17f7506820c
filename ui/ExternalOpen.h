#pragma once
// openExternally — a file in the desktop's program for it, a folder in the file manager, through xdg-open, with
// a word when nothing opened. QDesktopServices::openUrl only says whether xdg-open started: on a desktop with no
// program for the type, xdg-open ends with "no method available" and the studio's Open or Show in Folder button
// did nothing at all, silently.
#include <QString>

#include <functional>

class QObject;

namespace coart::ui {

/// Opens `path`; calls `failed` with a message naming it (and what xdg-open said) when no program could. Does not
/// block: xdg-open's generic mode waits for the program it starts, so it runs as a child of `owner` (a long-lived
/// object: the window) and only its failure is reported. Without xdg-open, QDesktopServices::openUrl.
void openExternally(const QString& path, QObject* owner, std::function<void(const QString& message)> failed);

} // namespace coart::ui
