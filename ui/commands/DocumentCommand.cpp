#include "ui/commands/DocumentCommand.h"

#include "ui/ProjectDocument.h"

#include <exception>

namespace coart::ui {

int nextGesture()
{
    static int gesture = 0;
    return ++gesture;
}

db::Project& DocumentCommand::project() const { return document_.writable(); }

DocumentCommand::DocumentCommand(ProjectDocument& document, const QString& text) : document_(document)
{
    setText(text);
}

void DocumentCommand::redo()
{
    if (skipRedo_) {
        skipRedo_ = false;
        return;
    }
    const ProjectDocument::Replay replay(document_);
    try {
        apply();
    } catch (const std::exception& e) {
        setObsolete(true);
        document_.reportFailure(QObject::tr("Cannot redo %1").arg(text().toLower()), QString::fromStdString(e.what()));
    }
}

void DocumentCommand::undo()
{
    const ProjectDocument::Replay replay(document_);
    try {
        revert();
    } catch (const std::exception& e) {
        setObsolete(true);
        document_.reportFailure(QObject::tr("Cannot undo %1").arg(text().toLower()), QString::fromStdString(e.what()));
    }
}

} // namespace coart::ui
