#include "db/CharacterEdits.h"

#include "core/Error.h"
#include "core/render/CharacterEditing.h"
#include "db/ImageBlob.h"
#include "db/Sqlite.h"

#include <nlohmann/json.hpp>

#include <functional>

namespace coart::db {

namespace {

using Change = std::function<void(Character&)>;

long long regionRowId(Connection& c, long long character, const std::string& region)
{
    Statement s(c, "SELECT id FROM character_regions WHERE character_id = ?1 AND name = ?2");
    s.bind(1, character).bind(2, region);
    if (!s.step())
        throw Error(c.name() + ": character #" + std::to_string(character) + " has no region \"" + region + "\"");
    return s.getInt(0);
}

std::string sampleWhat(const Character& ch, const CharacterRegion& r, const StateSample& s)
{
    return "character \"" + ch.name + "\" region \"" + r.name + "\" sample " + std::to_string(s.muscle) + "/" +
           std::to_string(s.state);
}

void insertSample(Connection& c, long long regionId, const Character& ch, const CharacterRegion& r,
                  const StateSample& s)
{
    Statement ins(c, "INSERT OR REPLACE INTO state_samples (region_id, muscle, state, image, source_kind, "
                     "source_file, source_clip, source_frame) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
    ins.bind(1, regionId).bind(2, s.muscle).bind(3, s.state).bindBlob(4, encodePng(s.image, sampleWhat(ch, r, s)));
    ins.bind(5, provenanceKindName(s.provenance.kind)).bind(6, s.provenance.file);
    if (s.provenance.kind == SampleProvenance::Kind::Clip && s.provenance.clip > 0)
        ins.bind(7, s.provenance.clip);
    else
        ins.bindNull(7);
    ins.bind(8, s.provenance.frame).run();
}

/// Rewrites one region's row and all its samples.
void writeRegion(Connection& c, long long character, const Character& ch, const CharacterRegion& r)
{
    const long long id = regionRowId(c, character, r.name);
    Statement up(c, "UPDATE character_regions SET x = ?1, y = ?2, w = ?3, h = ?4, mask = ?5, muscles = ?6, "
                    "states = ?7 WHERE id = ?8");
    up.bind(1, r.placement.x).bind(2, r.placement.y).bind(3, r.placement.width).bind(4, r.placement.height);
    up.bindBlob(5, encodePng(r.mask, "character \"" + ch.name + "\" region \"" + r.name + "\" mask"));
    up.bind(6, nlohmann::json(r.muscles).dump()).bind(7, nlohmann::json(r.states).dump()).bind(8, id).run();
    Statement(c, "DELETE FROM state_samples WHERE region_id = ?1").bind(1, id).run();
    for (const StateSample& s : r.samples)
        insertSample(c, id, ch, r, s);
}

/// Loads, changes and validates the character; `write` then stores what changed, all in one transaction.
Character edit(Project& project, long long character, const Change& change,
               const std::function<void(Connection&, const Character&)>& write)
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
    write(c, ch);
    t.commit();
    return ch;
}

Character editRegion(Project& project, long long character, const std::string& region,
                     const std::function<void(const Character&, CharacterRegion&)>& change)
{
    return edit(
        project, character, [&](Character& ch) { change(ch, regionNamed(ch, region)); },
        [&](Connection& c, const Character& ch) { writeRegion(c, character, ch, regionNamed(ch, region)); });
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
    return edit(
        project, character, [&](Character& ch) { coart::setRegionOrder(ch, order); },
        [&](Connection& c, const Character& ch) {
            // idx is UNIQUE per character: move every row out of the way first, then number them anew.
            Statement(c, "UPDATE character_regions SET idx = -1 - idx WHERE character_id = ?1").bind(1, character).run();
            Statement up(c, "UPDATE character_regions SET idx = ?1 WHERE character_id = ?2 AND name = ?3");
            for (std::size_t i = 0; i < ch.regions.size(); ++i) {
                up.reset();
                up.bind(1, static_cast<long long>(i)).bind(2, character).bind(3, ch.regions[i].name).run();
            }
        });
}

Character setCharacterFeather(Project& project, long long character, int pixels)
{
    return edit(
        project, character, [&](Character& ch) { ch.featherPixels = pixels; },
        [&](Connection& c, const Character& ch) {
            Statement(c, "UPDATE characters SET feather = ?1 WHERE id = ?2").bind(1, ch.featherPixels).bind(2, character).run();
        });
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
    return edit(
        project, character, [&](Character& ch) { coart::setStateSample(regionNamed(ch, region), sample); },
        [&](Connection& c, const Character& ch) {
            const CharacterRegion& r = regionNamed(ch, region);
            insertSample(c, regionRowId(c, character, region), ch, r, *r.sample(sample.muscle, sample.state));
        });
}

Character clearStateSample(Project& project, long long character, const std::string& region, int muscle, int state)
{
    const Character ch = project.characters().load(character);
    return setStateSample(project, character, region, placeholderSample(ch, regionNamed(ch, region), muscle, state));
}

} // namespace coart::db
