#include "db/CharacterEdits.h"

#include "core/Error.h"
#include "core/render/CharacterEditing.h"
#include "core/render/CharacterCodec.h"
#include "db/Sqlite.h"

#include <functional>

namespace coart::db {

namespace {

using Change = std::function<void(Character&)>;
using Rewrite = std::function<bool(const std::string& blob)>;

/// Loads, changes and validates the character, then stores it with only the images `rewrite` selects encoded
/// and written anew (CharacterStore::save), all in one transaction.
Character edit(Project& project, long long character, const Change& change, const Rewrite& rewrite)
{
    Connection& c = project.connection();
    Transaction t(c);
    Character ch = project.characters().load(character);
    try {
        change(ch);
        validateCharacter(ch);
    } catch (const Error& e) {
        throw Error(c.name() + ": " + e.what());
    }
    project.characters().save(ch, rewrite);
    t.commit();
    return ch;
}

const Rewrite kNoImage = [](const std::string&) { return false; };

/// A change of one region rewrites its mask and its samples.
Character editRegion(Project& project, long long character, const std::string& region,
                     const std::function<void(const Character&, CharacterRegion&)>& change)
{
    const std::string mask = characterMaskBlob(region), states = characterStatesPrefix(region);
    return edit(
        project, character, [&](Character& ch) { change(ch, regionNamed(ch, region)); },
        [&](const std::string& blob) { return blob == mask || blob.starts_with(states); });
}

} // namespace

Character setCharacterRegion(Project& project, long long character, const CharacterRegion& region)
{
    return editRegion(project, character, region.name, [&](const Character& ch, CharacterRegion& r) {
        if (r.muscles != region.muscles)
            throw Error("character \"" + ch.name + "\" region \"" + r.name + "\": its muscles cannot change");
        r = region;
    });
}

Character setRegionPlacement(Project& project, long long character, const std::string& region, const cv::Rect& placement)
{
    return editRegion(project, character, region,
                      [&](const Character&, CharacterRegion& r) { coart::setRegionPlacement(r, placement); });
}

Character setRegionMask(Project& project, long long character, const std::string& region, const cv::Mat1b& mask)
{
    return editRegion(project, character, region, [&](const Character&, CharacterRegion& r) { r.mask = mask.clone(); });
}

Character setRegionOrder(Project& project, long long character, const std::vector<std::string>& order)
{
    return edit(project, character, [&](Character& ch) { coart::setRegionOrder(ch, order); }, kNoImage);
}

Character setCharacterFeather(Project& project, long long character, int pixels)
{
    return edit(project, character, [&](Character& ch) { ch.featherPixels = pixels; }, kNoImage);
}

Character setMuscleStates(Project& project, long long character, const std::string& region, int muscle, int states)
{
    return editRegion(project, character, region, [&](const Character& ch, CharacterRegion& r) {
        setMuscleStateCount(ch, r, muscle, states);
    });
}

Character setMuscleSamples(Project& project, long long character, const std::string& region, int muscle,
                           const std::vector<StateSample>& samples)
{
    return editRegion(project, character, region,
                      [&](const Character&, CharacterRegion& r) { coart::setMuscleSamples(r, muscle, samples); });
}

Character setStateSample(Project& project, long long character, const std::string& region, const StateSample& sample)
{
    // Only that state's image is encoded and written.
    const FaceTemplate t = project.faceTemplate();
    const bool known = sample.muscle >= 0 && static_cast<std::size_t>(sample.muscle) < t.muscles.size();
    const std::string image =
        known ? characterSampleBlob(region, t.muscles[static_cast<std::size_t>(sample.muscle)].name, sample.state) : "";
    return edit(
        project, character, [&](Character& ch) { coart::setStateSample(regionNamed(ch, region), sample); },
        [&](const std::string& blob) { return !known || blob == image; });
}

Character clearStateSample(Project& project, long long character, const std::string& region, int muscle, int state)
{
    const Character ch = project.characters().load(character);
    return setStateSample(project, character, region, placeholderSample(ch, regionNamed(ch, region), muscle, state));
}

} // namespace coart::db
