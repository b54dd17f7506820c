#include "db/TakeStore.h"

#include "core/Error.h"
#include "db/MatrixBlob.h"
#include "db/Sqlite.h"

#include <cmath>

namespace coart::db {

namespace {

constexpr int kMaxMuscles = 1024;

constexpr const char* kInfoQuery =
    "SELECT t.id, t.name, coalesce(t.model_id, 0), coalesce(t.character_id, 0), t.muscles, t.fps, t.created_at, "
    "(SELECT count(*) FROM take_frames f WHERE f.take_id = t.id), "
    "coalesce((SELECT max(f.time) FROM take_frames f WHERE f.take_id = t.id), 0) FROM takes t ";

TakeInfo infoRow(const Statement& s)
{
    TakeInfo i;
    i.id = s.getInt(0);
    i.name = s.getText(1);
    i.model = s.getInt(2);
    i.character = s.getInt(3);
    i.muscles = static_cast<int>(s.getInt(4));
    i.fps = s.getDouble(5);
    i.createdAt = s.getText(6);
    i.frames = s.getInt(7);
    i.duration = s.getDouble(8);
    return i;
}

constexpr int kRegionFields = 6; // RegionState: entry, state, level, score, confidence, energy

std::vector<std::uint8_t> encodeRegions(const std::vector<RegionState>& regions)
{
    Eigen::MatrixXd m(static_cast<Eigen::Index>(regions.size()), kRegionFields);
    for (std::size_t r = 0; r < regions.size(); ++r) {
        const RegionState& s = regions[r];
        m.row(static_cast<Eigen::Index>(r)) << s.entry, s.state, s.level, s.score, s.confidence, s.energy;
    }
    return encodeMatrix(m);
}

std::vector<RegionState> decodeRegions(const std::vector<std::uint8_t>& blob, const std::string& what)
{
    const Eigen::MatrixXd m = decodeMatrix(blob, what, {-1, kRegionFields});
    std::vector<RegionState> regions(static_cast<std::size_t>(m.rows()));
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        RegionState& s = regions[static_cast<std::size_t>(r)];
        s.entry = static_cast<int>(m(r, 0));
        s.state = static_cast<int>(m(r, 1));
        s.level = m(r, 2);
        s.score = m(r, 3);
        s.confidence = m(r, 4);
        s.energy = m(r, 5);
    }
    return regions;
}

void checkFrames(const std::string& who, int muscles, double lastTime, const std::vector<TakeFrame>& frames)
{
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const TakeFrame& fr = frames[f];
        if (fr.regions.size() > static_cast<std::size_t>(kMaxMuscles))
            throw Error(who + ": frame " + std::to_string(f) + " has " + std::to_string(fr.regions.size()) + " regions");
        if (static_cast<int>(fr.levels.size()) != muscles)
            throw Error(who + ": frame " + std::to_string(f) + " has " + std::to_string(fr.levels.size()) +
                        " levels for " + std::to_string(muscles) + " muscles");
        if (!std::isfinite(fr.time) || fr.time < lastTime)
            throw Error(who + ": frame " + std::to_string(f) + " goes back in time");
        lastTime = fr.time;
        for (double v : fr.levels)
            if (!std::isfinite(v))
                throw Error(who + ": frame " + std::to_string(f) + " has a non-finite level");
    }
}

void insertFrames(Connection& c, long long take, long long first, const std::vector<TakeFrame>& frames)
{
    Statement s(c, "INSERT INTO take_frames (take_id, frame, time, levels, found, regions) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    for (std::size_t f = 0; f < frames.size(); ++f) {
        s.reset();
        const auto& levels = frames[f].levels;
        s.bind(1, take).bind(2, first + static_cast<long long>(f)).bind(3, frames[f].time);
        s.bindBlob(4, encodeVector(Eigen::Map<const Eigen::VectorXd>(levels.data(), static_cast<Eigen::Index>(levels.size()))));
        s.bind(5, frames[f].found ? 1 : 0);
        if (frames[f].regions.empty())
            s.bindNull(6);
        else
            s.bindBlob(6, encodeRegions(frames[f].regions));
        s.run();
    }
}

} // namespace

TakeFrame takeFrame(const CurveFrame& frame)
{
    return {frame.time, frame.analysis.levels, frame.analysis.found, frame.analysis.regions};
}

std::vector<CurveFrame> takeCurves(const Take& take)
{
    std::vector<CurveFrame> curves;
    curves.reserve(take.frames.size());
    for (std::size_t i = 0; i < take.frames.size(); ++i) {
        const TakeFrame& f = take.frames[i];
        curves.push_back({static_cast<int>(i), f.time, {f.levels, f.regions, f.found}});
    }
    return curves;
}

MuscleCurves takeMuscleCurves(const Take& take)
{
    if (take.frames.empty())
        throw Error("take \"" + take.name + "\" has no frames to render");
    MuscleCurves m;
    for (std::size_t i = 0; i < take.frames.size(); ++i) {
        m.frames.push_back(static_cast<int>(i));
        m.times.push_back(take.frames[i].time);
        m.levels.push_back(take.frames[i].levels);
    }
    return m;
}

long long TakeStore::save(const Take& take)
{
    const std::string who = c_.name() + ": take \"" + take.name + "\"";
    if (take.name.empty())
        throw Error(c_.name() + ": a take needs a name");
    if (take.muscles <= 0 || take.muscles > kMaxMuscles || !std::isfinite(take.fps) || take.fps <= 0)
        throw Error(who + ": needs 1.." + std::to_string(kMaxMuscles) + " muscles and a positive frame rate");
    checkFrames(who, take.muscles, -INFINITY, take.frames);
    Transaction t(c_);
    long long id = 0;
    if (const auto old = find(take.name)) {
        id = old->id;
        Statement(c_, "DELETE FROM take_frames WHERE take_id = ?1").bind(1, id).run();
        Statement up(c_, "UPDATE takes SET model_id = ?1, character_id = ?2, muscles = ?3, fps = ?4 WHERE id = ?5");
        up.bind(5, id);
        (take.model ? up.bind(1, take.model) : up.bindNull(1));
        (take.character ? up.bind(2, take.character) : up.bindNull(2));
        up.bind(3, take.muscles).bind(4, take.fps).run();
    } else {
        Statement ins(c_, "INSERT INTO takes (name, model_id, character_id, muscles, fps, created_at) VALUES "
                          "(?1, ?2, ?3, ?4, ?5, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
        ins.bind(1, take.name);
        (take.model ? ins.bind(2, take.model) : ins.bindNull(2));
        (take.character ? ins.bind(3, take.character) : ins.bindNull(3));
        ins.bind(4, take.muscles).bind(5, take.fps).run();
        id = c_.lastInsertId();
    }
    insertFrames(c_, id, 0, take.frames);
    t.commit();
    return id;
}

void TakeStore::append(long long take, const std::vector<TakeFrame>& frames)
{
    Transaction t(c_);
    const TakeInfo info = get(take);
    checkFrames(c_.name() + ": take \"" + info.name + "\"", info.muscles, info.frames ? info.duration : -INFINITY,
                frames);
    insertFrames(c_, take, info.frames, frames);
    t.commit();
}

Take TakeStore::load(long long id) const
{
    const TakeInfo info = get(id);
    const std::string who = c_.name() + ": take \"" + info.name + "\"";
    if (info.muscles <= 0 || info.muscles > kMaxMuscles)
        throw Error(who + ": implausible muscle count " + std::to_string(info.muscles));
    Take take{info.name, info.model, info.character, info.muscles, info.fps, {}};
    take.frames.reserve(static_cast<std::size_t>(info.frames));
    Statement s(c_, "SELECT frame, time, levels, coalesce(found, 1), regions FROM take_frames WHERE take_id = ?1 "
                    "ORDER BY frame");
    s.bind(1, id);
    while (s.step()) {
        const std::string frame = who + " frame " + std::to_string(s.getInt(0));
        const Eigen::VectorXd v = decodeVector(s.getBlob(2), frame, info.muscles);
        TakeFrame f{s.getDouble(1), std::vector<double>(v.data(), v.data() + v.size()), s.getInt(3) != 0, {}};
        if (!s.isNull(4))
            f.regions = decodeRegions(s.getBlob(4), frame + " regions");
        take.frames.push_back(std::move(f));
    }
    return take;
}

std::vector<TakeInfo> TakeStore::list() const
{
    Statement s(c_, std::string(kInfoQuery) + "ORDER BY t.name");
    return collect(s, infoRow);
}

std::optional<TakeInfo> TakeStore::find(const std::string& name) const
{
    Statement s(c_, std::string(kInfoQuery) + "WHERE t.name = ?1");
    s.bind(1, name);
    return first(s, infoRow);
}

TakeInfo TakeStore::get(long long id) const
{
    Statement s(c_, std::string(kInfoQuery) + "WHERE t.id = ?1");
    s.bind(1, id);
    if (!s.step())
        throw Error(c_.name() + ": no take #" + std::to_string(id));
    return infoRow(s);
}

void TakeStore::remove(long long id)
{
    Transaction t(c_);
    get(id);
    Statement(c_, "DELETE FROM takes WHERE id = ?1").bind(1, id).run();
    t.commit();
}

} // namespace coart::db
