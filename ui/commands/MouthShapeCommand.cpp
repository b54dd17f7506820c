#include "ui/commands/MouthShapeCommand.h"

#include "db/CharacterEdits.h"
#include "ui/ProjectDocument.h"

namespace coart::ui {

SetMouthShapeCommand::SetMouthShapeCommand(ProjectDocument& document, long long character, MouthShape shape,
                                           MouthDrawing drawing, const QString& text)
    : DocumentCommand(document, text), character_(character), shape_(shape),
      before_(document.character(character).mouth.drawings[static_cast<std::size_t>(shape)]), after_(std::move(drawing))
{
}

void SetMouthShapeCommand::apply() { store(after_); }

void SetMouthShapeCommand::revert() { store(before_); }

void SetMouthShapeCommand::store(const MouthDrawing& d)
{
    document_.characterStored(character_, d.image.empty() ? db::clearMouthDrawing(project(), character_, shape_)
                                                          : db::setMouthDrawing(project(), character_, shape_, d));
}

} // namespace coart::ui
