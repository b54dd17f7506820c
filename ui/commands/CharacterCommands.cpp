#include "ui/commands/CharacterCommands.h"

#include "core/render/CharacterEditing.h"
#include "db/CharacterEdits.h"
#include "ui/ProjectDocument.h"

namespace coart::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

} // namespace

// --- MoveRegionCommand

namespace {

QString moveText(const CharacterRegion& before, const cv::Rect& placement, PlacementArt art)
{
    if (placement.size() == before.placement.size())
        return QObject::tr("Move region %1").arg(q(before.name));
    return art == PlacementArt::Scale ? QObject::tr("Scale region %1 and its art").arg(q(before.name))
                                      : QObject::tr("Resize region %1").arg(q(before.name));
}

} // namespace

MoveRegionCommand::MoveRegionCommand(ProjectDocument& document, long long character, CharacterRegion before,
                                     const cv::Rect& placement, PlacementArt art, int gesture)
    : DocumentCommand(document, moveText(before, placement, art)), character_(character), before_(std::move(before)),
      placement_(placement), art_(art), gesture_(gesture)
{
}

void MoveRegionCommand::apply()
{
    // From the region as it was before the drag, so a resize cuts or scales the original art once, not step by
    // step (each step of a drag would otherwise resample the previous step's result).
    CharacterRegion after = before_;
    setRegionPlacement(document_.character(character_), after, placement_, art_);
    document_.characterStored(character_, db::setCharacterRegion(project(), character_, after), q(before_.name));
}

void MoveRegionCommand::revert()
{
    document_.characterStored(character_, db::setCharacterRegion(project(), character_, before_),
                              q(before_.name));
}

bool MoveRegionCommand::mergeWith(const QUndoCommand* other)
{
    const auto* o = dynamic_cast<const MoveRegionCommand*>(other);
    if (!o || o->character_ != character_ || o->before_.name != before_.name || o->gesture_ != gesture_)
        return false;
    placement_ = o->placement_;
    art_ = o->art_;
    setText(o->text());
    return true;
}

// --- SetMaskCommand

SetMaskCommand::SetMaskCommand(ProjectDocument& document, long long character, const std::string& region,
                               const cv::Mat1b& mask, int gesture, const QString& text)
    : DocumentCommand(document, text), character_(character), region_(region),
      before_(regionNamed(document.character(character), region).mask.clone()), after_(mask.clone()), gesture_(gesture)
{
}

void SetMaskCommand::apply()
{
    document_.characterStored(character_, db::setRegionMask(project(), character_, region_, after_), q(region_));
}

void SetMaskCommand::revert()
{
    document_.characterStored(character_, db::setRegionMask(project(), character_, region_, before_), q(region_));
}

bool SetMaskCommand::mergeWith(const QUndoCommand* other)
{
    const auto* o = dynamic_cast<const SetMaskCommand*>(other);
    if (!o || o->character_ != character_ || o->region_ != region_ || o->gesture_ != gesture_)
        return false;
    after_ = o->after_;
    return true;
}

// --- SetFeatherCommand

SetFeatherCommand::SetFeatherCommand(ProjectDocument& document, long long character, int pixels)
    : DocumentCommand(document, QObject::tr("Set feather to %1 px").arg(pixels)), character_(character),
      before_(document.character(character).featherPixels), after_(pixels)
{
}

void SetFeatherCommand::apply()
{
    document_.characterStored(character_, db::setCharacterFeather(project(), character_, after_));
}

void SetFeatherCommand::revert()
{
    document_.characterStored(character_, db::setCharacterFeather(project(), character_, before_));
}

bool SetFeatherCommand::mergeWith(const QUndoCommand* other)
{
    const auto* o = dynamic_cast<const SetFeatherCommand*>(other);
    if (!o || o->character_ != character_)
        return false;
    after_ = o->after_;
    setText(QObject::tr("Set feather to %1 px").arg(after_));
    return true;
}

// --- SetRegionOrderCommand

SetRegionOrderCommand::SetRegionOrderCommand(ProjectDocument& document, long long character, std::vector<std::string> order)
    : DocumentCommand(document, QObject::tr("Reorder regions")), character_(character), after_(std::move(order))
{
    for (const auto& r : document.character(character).regions)
        before_.push_back(r.name);
}

void SetRegionOrderCommand::apply()
{
    document_.characterStored(character_, db::setRegionOrder(project(), character_, after_));
}

void SetRegionOrderCommand::revert()
{
    document_.characterStored(character_, db::setRegionOrder(project(), character_, before_));
}

// --- SetMuscleStatesCommand

SetMuscleStatesCommand::SetMuscleStatesCommand(ProjectDocument& document, long long character, const std::string& region,
                                               int muscle, int states)
    : DocumentCommand(document, QObject::tr("Set %1 states of %2")
                                    .arg(states)
                                    .arg(q(muscle >= 0 && muscle < int(document.faceTemplate().muscles.size())
                                               ? document.faceTemplate().muscles[std::size_t(muscle)].name
                                               : std::to_string(muscle)))),
      character_(character), region_(region), muscle_(muscle), states_(states),
      before_(muscleSamples(regionNamed(document.character(character), region), muscle))
{
}

void SetMuscleStatesCommand::apply()
{
    document_.characterStored(character_, db::setMuscleStates(project(), character_, region_, muscle_, states_),
                              q(region_));
}

void SetMuscleStatesCommand::revert()
{
    document_.characterStored(character_,
                              db::setMuscleSamples(project(), character_, region_, muscle_, before_), q(region_));
}

// --- SetMuscleSamplesCommand

SetMuscleSamplesCommand::SetMuscleSamplesCommand(ProjectDocument& document, long long character,
                                                 const std::string& region, int muscle, std::vector<StateSample> samples,
                                                 const QString& text)
    : DocumentCommand(document, text), character_(character), region_(region), muscle_(muscle),
      before_(muscleSamples(regionNamed(document.character(character), region), muscle)), after_(std::move(samples))
{
}

void SetMuscleSamplesCommand::apply()
{
    document_.characterStored(character_, db::setMuscleSamples(project(), character_, region_, muscle_, after_),
                              q(region_));
}

void SetMuscleSamplesCommand::revert()
{
    document_.characterStored(character_,
                              db::setMuscleSamples(project(), character_, region_, muscle_, before_), q(region_));
}

// --- SetSampleCommand

SetSampleCommand::SetSampleCommand(ProjectDocument& document, long long character, const std::string& region,
                                   StateSample sample, const QString& text)
    : DocumentCommand(document, text), character_(character), region_(region), after_(std::move(sample))
{
    const Character& c = document.character(character);
    const CharacterRegion& r = regionNamed(c, region);
    const StateSample* old = r.sample(after_.muscle, after_.state);
    before_ = old ? *old : placeholderSample(c, r, after_.muscle, after_.state);
}

void SetSampleCommand::apply()
{
    document_.characterStored(character_, db::setStateSample(project(), character_, region_, after_), q(region_));
}

void SetSampleCommand::revert()
{
    document_.characterStored(character_, db::setStateSample(project(), character_, region_, before_), q(region_));
}

// --- ReplaceCharacterCommand

ReplaceCharacterCommand::ReplaceCharacterCommand(ProjectDocument& document, long long character, Character after,
                                                 const QString& text)
    : DocumentCommand(document, text), character_(character), before_(document.character(character)),
      after_(std::move(after))
{
    after_.name = before_.name;
}

void ReplaceCharacterCommand::apply()
{
    project().characters().save(after_);
    document_.characterStored(character_, after_);
}

void ReplaceCharacterCommand::revert()
{
    project().characters().save(before_);
    document_.characterStored(character_, before_);
}

} // namespace coart::ui
