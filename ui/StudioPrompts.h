#pragma once
// StudioPrompts — every question the studio asks the user (which file, which folder, which actor) and
// how it tells them a step failed, as replaceable functions. The window uses real dialogs; tests install their own
// functions, since native file dialogs cannot be driven and a modal message box would block a test.
#include <QString>
#include <QStringList>

#include <functional>

class QWidget;

namespace coart::ui {

struct StudioPrompts {
    /// An existing file to read (`filter` as QFileDialog takes it); empty when the user cancels.
    std::function<QString(const QString& title, const QString& filter)> openFile;
    /// A file to write, starting at `suggested`; the dialog confirms replacing a file. Empty on cancel.
    std::function<QString(const QString& title, const QString& filter, const QString& suggested)> saveFile;
    /// An existing folder; empty on cancel.
    std::function<QString(const QString& title)> chooseFolder;
    /// One of `items` (never empty when called); empty on cancel.
    std::function<QString(const QString& title, const QString& label, const QStringList& items)> chooseItem;
    /// A question answered by one of `choices` (the dialog's buttons, first the default), e.g. "Replace them" /
    /// "Fill only the empty states"; empty on cancel.
    std::function<QString(const QString& title, const QString& text, const QStringList& choices)> choose;
    /// A yes/no question (deleting, scaling art of another size); true for yes.
    std::function<bool(const QString& title, const QString& text)> confirm;
    /// A line of text, starting at `initial` (a name, a size); empty on cancel.
    std::function<QString(const QString& title, const QString& label, const QString& initial)> askText;
    /// Tells the user that a step failed; `text` names the file and what is wrong. Must not block.
    std::function<void(const QString& title, const QString& text)> showError;
    /// Tells the user that a step wrote `path` (a file or a folder), offering to open it or show it in its folder.
    /// Must not block.
    std::function<void(const QString& title, const QString& text, const QString& path)> showWritten;

    /// The real dialogs, parented to `parent`. Errors show in a window-modal message box that does not block the
    /// caller (QMessageBox::open), so a failed step returns at once and leaves the window as it was; so does the
    /// message that a file was written, whose Open and Show in Folder buttons go through xdg-open (ui/ExternalOpen.h)
    /// and say so when nothing opened.
    static StudioPrompts dialogs(QWidget* parent);
};

} // namespace coart::ui
