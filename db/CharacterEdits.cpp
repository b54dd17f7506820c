#include "db/CharacterEdits.h"

#include "core/Error.h"
#include "core/render/CharacterEditing.h"
#include "core/render/CharacterCodec.h"
#include "core/render/MouthShapes.h"
#include "db/Sqlite.h"

#include <functional>

namespace coart::db {

namespace {

using Change = std::function<void(Character&)>;
using Rewrite = std::function<bool(const std::string& blob)>;

/// Loads, changes and validates the character, then stores it with only the images `rewrite` selects encoded
/// and written anew (CharacterStore::save), all in one transaction. The project's template is read once for the
/// load, `rewrite` (which may name a muscle) and the save.
Character edit(Project& project, long long character, const Change& change,
               const std::function<Rewrite(const FaceTemplate&)>& rewriteFor)
{
    Connection& c = project.connection();
    Transaction t(c);
    CharacterStore store = project.characters();
    const FaceTemplate faceTemplate = store.projectTemplate();
    Character ch = store.load(character, faceTemplate);
    try {
        change(ch);
        validateCharacter(ch);
    } catch (const Error& e) {
        throw Error(c.name() + ": " + e.what());
    }
    store.save(ch, faceTemplate, rewriteFor(faceTemplate));
    t.commit();
    return ch;
}

Character edit(Project& project, long long character, const Change& change, const Rewrite& rewrite)
{
    return edit(project, character, change, [&](const FaceTemplate&) { return rewrite; });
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

/// A change of one state rewrites that state's image only. An unknown muscle is refused by the change; the
/// rewrite then selects every image, as for a new character.
Character editState(Project& project, long long character, const std::string& region, int muscle, int state,
                    const Change& change)
{
    return edit(project, character, change, [&](const FaceTemplate& t) -> Rewrite {
        if (muscle < 0 || static_cast<std::size_t>(muscle) >= t.muscles.size())
            return [](const std::string&) { return true; };
        return [image = characterSampleBlob(region, t.muscles[static_cast<std::size_t>(muscle)].name, state)](
                   const std::string& blob) { return blob == image; };
    });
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
    return editState(project, character, region, sample.muscle, sample.state,
                     [&](Character& ch) { coart::setStateSample(regionNamed(ch, region), sample); });
}

Character clearStateSample(Project& project, long long character, const std::string& region, int muscle, int state)
{
    return editState(project, character, region, muscle, state, [&](Character& ch) {
        CharacterRegion& r = regionNamed(ch, region);
        coart::setStateSample(r, placeholderSample(ch, r, muscle, state));
    });
}

Character setMouthDrawing(Project& project, long long character, MouthShape shape, const MouthDrawing& drawing)
{
    // The drawing and, for the first one, the mouth area's mask.
    return edit(
        project, character, [&](Character& ch) { setMouthDrawing(ch, shape, drawing); },
        [image = characterMouthBlob(shape)](const std::string& blob) {
            return blob == image || blob == characterMouthMaskBlob();
        });
}

Character setMouthShapes(Project& project, long long character, const MouthShapes& mouth)
{
    return edit(
        project, character, [&](Character& ch) { ch.mouth = mouth; },
        [](const std::string& blob) {
            for (const MouthShape s : kMouthShapes)
                if (blob == characterMouthBlob(s))
                    return true;
            return blob == characterMouthMaskBlob();
        });
}

Character clearMouthDrawing(Project& project, long long character, MouthShape shape)
{
    return edit(project, character, [&](Character& ch) { clearMouthDrawing(ch, shape); }, kNoImage);
}

} // namespace coart::db
