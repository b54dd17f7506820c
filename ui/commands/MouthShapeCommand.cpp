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

namespace {

QString moveAreaText(const cv::Rect& from, const cv::Rect& to, PlacementArt art)
{
    if (from.size() == to.size())
        return QObject::tr("Move the mouth area");
    return art == PlacementArt::Scale ? QObject::tr("Resize the mouth area and scale its drawings")
                                      : QObject::tr("Resize the mouth area");
}

} // namespace

MoveMouthAreaCommand::MoveMouthAreaCommand(ProjectDocument& document, long long character, MouthShapes before,
                                           const cv::Rect& area, PlacementArt art, int gesture)
    : DocumentCommand(document, moveAreaText(before.area, area, art)), character_(character),
      before_(std::move(before)), area_(area), art_(art), gesture_(gesture)
{
}

void MoveMouthAreaCommand::apply()
{
    MouthShapes after = before_;
    setMouthArea(document_.character(character_), after, area_, art_);
    document_.characterStored(character_, db::setMouthShapes(project(), character_, after));
}

void MoveMouthAreaCommand::revert()
{
    document_.characterStored(character_, db::setMouthShapes(project(), character_, before_));
}

bool MoveMouthAreaCommand::mergeWith(const QUndoCommand* other)
{
    const auto* o = dynamic_cast<const MoveMouthAreaCommand*>(other);
    if (!o || o->character_ != character_ || o->gesture_ != gesture_)
        return false;
    area_ = o->area_;
    art_ = o->art_;
    setText(o->text());
    return true;
}

} // namespace coart::ui
