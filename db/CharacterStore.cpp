#include "db/CharacterStore.h"

#include "core/Error.h"
#include "db/ImageBlob.h"
#include "db/Sqlite.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace coart::db {

namespace {

using nlohmann::json;

constexpr const char* kInfoQuery =
    "SELECT c.id, c.name, c.width, c.height, c.created_at, "
    "(SELECT count(*) FROM character_regions r WHERE r.character_id = c.id), "
    "(SELECT count(*) FROM state_samples s JOIN character_regions r ON s.region_id = r.id WHERE r.character_id = c.id), "
    "length(c.neutral) + (SELECT coalesce(sum(length(r.mask)), 0) FROM character_regions r WHERE r.character_id = c.id) + "
    "(SELECT coalesce(sum(length(s.image)), 0) FROM state_samples s JOIN character_regions r ON s.region_id = r.id "
    "WHERE r.character_id = c.id) FROM characters c ";

CharacterInfo infoRow(const Statement& s)
{
    CharacterInfo i;
    i.id = s.getInt(0);
    i.name = s.getText(1);
    i.size = {static_cast<int>(s.getInt(2)), static_cast<int>(s.getInt(3))};
    i.createdAt = s.getText(4);
    i.regions = static_cast<int>(s.getInt(5));
    i.samples = static_cast<int>(s.getInt(6));
    i.bytes = s.getInt(7);
    return i;
}

std::vector<int> intList(const std::string& text, const std::string& what)
{
    try {
        return json::parse(text).get<std::vector<int>>();
    } catch (const json::exception&) {
        throw Error(what + ": must be a list of integers");
    }
}

void insertParts(Connection& c, long long id, const Character& ch)
{
    Statement reg(c, "INSERT INTO character_regions (character_id, idx, name, x, y, w, h, mask, muscles, states) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
    Statement smp(c, "INSERT INTO state_samples (region_id, muscle, state, image, source_kind, source_file, "
                     "source_clip, source_frame) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
    for (std::size_t r = 0; r < ch.regions.size(); ++r) {
        const CharacterRegion& cr = ch.regions[r];
        const std::string who = "character \"" + ch.name + "\" region \"" + cr.name + "\"";
        reg.reset();
        reg.bind(1, id).bind(2, static_cast<long long>(r)).bind(3, cr.name).bind(4, cr.placement.x);
        reg.bind(5, cr.placement.y).bind(6, cr.placement.width).bind(7, cr.placement.height);
        reg.bindBlob(8, encodePng(cr.mask, who + " mask")).bind(9, json(cr.muscles).dump()).bind(10, json(cr.states).dump());
        reg.run();
        const long long regionId = c.lastInsertId();
        for (const StateSample& s : cr.samples) {
            smp.reset();
            smp.bind(1, regionId).bind(2, s.muscle).bind(3, s.state);
            smp.bindBlob(4, encodePng(s.image, who + " sample " + std::to_string(s.muscle) + "/" + std::to_string(s.state)));
            smp.bind(5, provenanceKindName(s.provenance.kind)).bind(6, s.provenance.file);
            if (s.provenance.kind == SampleProvenance::Kind::Clip && s.provenance.clip > 0)
                smp.bind(7, s.provenance.clip);
            else
                smp.bindNull(7);
            smp.bind(8, s.provenance.frame).run();
        }
    }
}

} // namespace

long long CharacterStore::save(const Character& ch)
{
    try {
        validateCharacter(ch);
    } catch (const Error& e) {
        throw Error(c_.name() + ": " + e.what());
    }
    const auto neutral = encodePng(ch.neutral, "character \"" + ch.name + "\" neutral");
    Transaction t(c_);
    long long id = 0;
    if (const auto old = find(ch.name)) {
        id = old->id;
        Statement(c_, "DELETE FROM character_regions WHERE character_id = ?1").bind(1, id).run();
        Statement up(c_, "UPDATE characters SET width = ?1, height = ?2, feather = ?3, neutral = ?4 WHERE id = ?5");
        up.bind(1, ch.neutral.cols).bind(2, ch.neutral.rows).bind(3, ch.featherPixels).bindBlob(4, neutral).bind(5, id).run();
    } else {
        Statement ins(c_, "INSERT INTO characters (name, width, height, feather, neutral, created_at) VALUES "
                          "(?1, ?2, ?3, ?4, ?5, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
        ins.bind(1, ch.name).bind(2, ch.neutral.cols).bind(3, ch.neutral.rows).bind(4, ch.featherPixels);
        ins.bindBlob(5, neutral).run();
        id = c_.lastInsertId();
    }
    insertParts(c_, id, ch);
    t.commit();
    return id;
}

Character CharacterStore::load(long long id) const
{
    const CharacterInfo info = get(id);
    const std::string who = c_.name() + ": character \"" + info.name + "\"";
    Character ch;
    ch.name = info.name;
    {
        Statement s(c_, "SELECT feather, neutral FROM characters WHERE id = ?1");
        s.bind(1, id).step();
        ch.featherPixels = static_cast<int>(s.getInt(0));
        ch.neutral = decodeBgraPng(s.getBlob(1), who + " neutral image", info.size);
    }
    Statement reg(c_, "SELECT id, name, x, y, w, h, mask, muscles, states FROM character_regions "
                      "WHERE character_id = ?1 ORDER BY idx");
    Statement smp(c_, "SELECT muscle, state, image, source_kind, source_file, source_clip, source_frame "
                      "FROM state_samples WHERE region_id = ?1 ORDER BY muscle, state");
    reg.bind(1, id);
    while (reg.step()) {
        CharacterRegion r;
        r.name = reg.getText(1);
        const std::string rwho = who + " region \"" + r.name + "\"";
        r.placement = {static_cast<int>(reg.getInt(2)), static_cast<int>(reg.getInt(3)),
                       static_cast<int>(reg.getInt(4)), static_cast<int>(reg.getInt(5))};
        if (r.placement.area() <= 0 || (r.placement & cv::Rect({0, 0}, info.size)) != r.placement)
            throw Error(rwho + ": placement is empty or outside the neutral image");
        r.mask = decodeMaskPng(reg.getBlob(6), rwho + " mask", r.placement.size());
        r.muscles = intList(reg.getText(7), rwho + " muscles");
        r.states = intList(reg.getText(8), rwho + " states");
        smp.reset();
        smp.bind(1, reg.getInt(0));
        while (smp.step()) {
            StateSample s;
            s.muscle = static_cast<int>(smp.getInt(0));
            s.state = static_cast<int>(smp.getInt(1));
            s.image = decodeBgraPng(smp.getBlob(2), rwho + " sample " + std::to_string(s.muscle) + "/" +
                                                        std::to_string(s.state), r.placement.size());
            if (!provenanceKindFromName(smp.getText(3), s.provenance.kind))
                s.provenance.kind = SampleProvenance::Kind::File; // an unknown kind from an untrusted file
            s.provenance.file = smp.getText(4);
            s.provenance.clip = smp.isNull(5) ? 0 : smp.getInt(5);
            s.provenance.frame = static_cast<int>(smp.getInt(6));
            r.samples.push_back(std::move(s));
        }
        ch.regions.push_back(std::move(r));
    }
    try {
        validateCharacter(ch);
    } catch (const Error& e) {
        throw Error(c_.name() + ": " + e.what());
    }
    return ch;
}

std::vector<CharacterInfo> CharacterStore::list() const
{
    Statement s(c_, std::string(kInfoQuery) + "ORDER BY c.name");
    return collect(s, infoRow);
}

std::optional<CharacterInfo> CharacterStore::find(const std::string& name) const
{
    Statement s(c_, std::string(kInfoQuery) + "WHERE c.name = ?1");
    s.bind(1, name);
    return first(s, infoRow);
}

CharacterInfo CharacterStore::get(long long id) const
{
    Statement s(c_, std::string(kInfoQuery) + "WHERE c.id = ?1");
    s.bind(1, id);
    if (!s.step())
        throw Error(c_.name() + ": no character #" + std::to_string(id));
    return infoRow(s);
}

void CharacterStore::remove(long long id)
{
    Transaction t(c_);
    get(id);
    Statement(c_, "DELETE FROM characters WHERE id = ?1").bind(1, id).run();
    t.commit();
}

} // namespace coart::db
