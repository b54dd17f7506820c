#include "db/ClipStore.h"

#include "core/Error.h"
#include "db/MatrixBlob.h"
#include "db/Sqlite.h"

#include <fstream>

namespace coart::db {

namespace fs = std::filesystem;

namespace {

constexpr const char* kClipColumns = "SELECT id, session_id, name, gesture, source_file, frame_count, fps, width, "
                                     "height, media_bytes, media_crc32, created_at FROM clips ";
constexpr int kChunk = 1 << 20;
// SQLite's default blob limit (SQLITE_MAX_LENGTH) is 1e9 bytes; say so before trying.
constexpr long long kMaxMedia = 1000000000;

Clip clipRow(const Statement& s)
{
    Clip c;
    c.id = s.getInt(0);
    c.session = s.getInt(1);
    c.name = s.getText(2);
    c.gesture = s.getText(3);
    c.sourceFile = s.getText(4);
    c.video.frameCount = static_cast<int>(s.getInt(5));
    c.video.fps = s.getDouble(6);
    c.video.size = {static_cast<int>(s.getInt(7)), static_cast<int>(s.getInt(8))};
    c.mediaBytes = s.getInt(9);
    c.mediaCrc32 = static_cast<std::uint32_t>(s.getInt(10));
    c.createdAt = s.getText(11);
    return c;
}

const char* kindName(GestureRange::Kind k) { return k == GestureRange::Kind::Manual ? "manual" : "auto"; }

std::string who(const Connection& c, const Clip& clip) { return c.name() + ": clip \"" + clip.name + "\""; }

// Streams a clip's blob through `sink` in chunks and checks the length and checksum on the way.
template <typename Sink>
void readMedia(Connection& c, const Clip& clip, Sink sink)
{
    Blob blob(c, "clips", "media", clip.id, false);
    if (blob.size() != clip.mediaBytes)
        throw Error(who(c, clip) + ": stored media is " + std::to_string(blob.size()) + " bytes, the record says " +
                    std::to_string(clip.mediaBytes));
    std::vector<std::uint8_t> buf(static_cast<std::size_t>(std::min<long long>(kChunk, clip.mediaBytes)));
    std::uint32_t crc = 0;
    for (long long at = 0; at < clip.mediaBytes; at += kChunk) {
        const int n = static_cast<int>(std::min<long long>(kChunk, clip.mediaBytes - at));
        blob.read(buf.data(), n, at);
        crc = crc32(buf.data(), static_cast<std::size_t>(n), crc);
        sink(buf.data(), n);
    }
    if (crc != clip.mediaCrc32)
        throw Error(who(c, clip) + ": stored media is damaged (checksum mismatch)");
}

} // namespace

long long ClipStore::import(long long session, const std::string& name, const std::string& gesture,
                            const fs::path& file, const VideoInfo& info)
{
    if (name.empty())
        throw Error(c_.name() + ": a clip name must not be empty");
    if (info.frameCount < 0 || info.fps < 0 || info.size.width < 0 || info.size.height < 0)
        throw Error(c_.name() + ": clip \"" + name + "\": negative frame count, rate or size");
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    if (ec)
        throw Error(file.string() + ": cannot read (" + ec.message() + ")");
    if (static_cast<long long>(size) > kMaxMedia)
        throw Error(file.string() + ": " + std::to_string(size) + " bytes is larger than a clip may be (1 GB)");
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw Error(file.string() + ": cannot open");
    const auto bytes = static_cast<long long>(size);

    Transaction t(c_);
    {
        Statement s(c_, "SELECT 1 FROM sessions WHERE id = ?1");
        if (!s.bind(1, session).step())
            throw Error(c_.name() + ": no session #" + std::to_string(session));
    }
    if (find(session, name))
        throw Error(c_.name() + ": the session already has a clip \"" + name + "\"");
    Statement ins(c_, "INSERT INTO clips (session_id, name, gesture, source_file, frame_count, fps, width, height, "
                      "media_bytes, media_crc32, media, created_at) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, 0, ?10, "
                      "strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
    ins.bind(1, session).bind(2, name).bind(3, gesture).bind(4, file.filename().string()).bind(5, info.frameCount);
    ins.bind(6, info.fps).bind(7, info.size.width).bind(8, info.size.height).bind(9, bytes).bindZeroBlob(10, bytes);
    ins.run(); // reserves the space: a full disk fails here, before any byte is copied
    const long long id = c_.lastInsertId();
    std::uint32_t crc = 0;
    {
        Blob blob(c_, "clips", "media", id, true);
        std::vector<char> buf(static_cast<std::size_t>(std::min<long long>(kChunk, bytes)));
        for (long long at = 0; at < bytes; at += kChunk) {
            const int n = static_cast<int>(std::min<long long>(kChunk, bytes - at));
            if (!in.read(buf.data(), n))
                throw Error(file.string() + ": the file changed or could not be read while importing it");
            crc = crc32(buf.data(), static_cast<std::size_t>(n), crc);
            blob.write(buf.data(), n, at);
        }
    }
    Statement(c_, "UPDATE clips SET media_crc32 = ?1 WHERE id = ?2").bind(1, static_cast<long long>(crc)).bind(2, id).run();
    t.commit();
    return id;
}

std::vector<Clip> ClipStore::list(long long session) const
{
    Statement s(c_, std::string(kClipColumns) + "WHERE session_id = ?1 ORDER BY id");
    s.bind(1, session);
    return collect(s, clipRow);
}

std::vector<Clip> ClipStore::listAll() const
{
    Statement s(c_, std::string(kClipColumns) + "ORDER BY id");
    return collect(s, clipRow);
}

std::optional<Clip> ClipStore::find(long long session, const std::string& name) const
{
    Statement s(c_, std::string(kClipColumns) + "WHERE session_id = ?1 AND name = ?2");
    s.bind(1, session).bind(2, name);
    return first(s, clipRow);
}

Clip ClipStore::get(long long id) const
{
    Statement s(c_, std::string(kClipColumns) + "WHERE id = ?1");
    s.bind(1, id);
    if (!s.step())
        throw Error(c_.name() + ": no clip #" + std::to_string(id));
    return clipRow(s);
}

std::vector<std::uint8_t> ClipStore::media(long long id) const
{
    const Clip clip = get(id);
    std::vector<std::uint8_t> out;
    out.reserve(static_cast<std::size_t>(clip.mediaBytes));
    readMedia(c_, clip, [&](const std::uint8_t* p, int n) { out.insert(out.end(), p, p + n); });
    return out;
}

void ClipStore::exportMedia(long long id, const fs::path& file) const
{
    const Clip clip = get(id);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out)
        throw Error(file.string() + ": cannot write");
    readMedia(c_, clip, [&](const std::uint8_t* p, int n) { out.write(reinterpret_cast<const char*>(p), n); });
    if (!out.flush())
        throw Error(file.string() + ": cannot write (disk full?)");
}

void ClipStore::rename(long long id, const std::string& name)
{
    if (name.empty())
        throw Error(c_.name() + ": a clip name must not be empty");
    Transaction t(c_);
    const Clip clip = get(id);
    const auto other = find(clip.session, name);
    if (other && other->id != id)
        throw Error(c_.name() + ": the session already has a clip \"" + name + "\"");
    Statement(c_, "UPDATE clips SET name = ?1 WHERE id = ?2").bind(1, name).bind(2, id).run();
    t.commit();
}

void ClipStore::remove(long long id)
{
    Transaction t(c_);
    get(id);
    Statement(c_, "DELETE FROM clips WHERE id = ?1").bind(1, id).run();
    t.commit();
}

void ClipStore::setRange(const GestureRange& r)
{
    Transaction t(c_);
    const Clip clip = get(r.clip);
    if (r.firstFrame < 0 || r.peakFrame < r.firstFrame || r.peakFrame >= clip.video.frameCount)
        throw Error(who(c_, clip) + ": gesture range " + std::to_string(r.firstFrame) + ".." +
                    std::to_string(r.peakFrame) + " is not inside its " + std::to_string(clip.video.frameCount) +
                    " frames");
    Statement s(c_, "INSERT INTO gesture_ranges (clip_id, gesture, kind, first_frame, peak_frame) VALUES "
                    "(?1, ?2, ?3, ?4, ?5) ON CONFLICT (clip_id, gesture, kind) DO UPDATE SET first_frame = ?4, "
                    "peak_frame = ?5");
    s.bind(1, r.clip).bind(2, r.gesture).bind(3, kindName(r.kind)).bind(4, r.firstFrame).bind(5, r.peakFrame).run();
    t.commit();
}

void ClipStore::removeRange(long long clip, const std::string& gesture, GestureRange::Kind kind)
{
    Transaction t(c_);
    Statement(c_, "DELETE FROM gesture_ranges WHERE clip_id = ?1 AND gesture = ?2 AND kind = ?3")
        .bind(1, clip)
        .bind(2, gesture)
        .bind(3, kindName(kind))
        .run();
    t.commit();
}

std::vector<GestureRange> ClipStore::ranges(long long clip) const
{
    std::vector<GestureRange> out;
    Statement s(c_, "SELECT gesture, kind, first_frame, peak_frame FROM gesture_ranges WHERE clip_id = ?1 "
                    "ORDER BY gesture, kind");
    s.bind(1, clip);
    while (s.step())
        out.push_back({clip, s.getText(0), s.getText(1) == "manual" ? GestureRange::Kind::Manual
                                                                    : GestureRange::Kind::Automatic,
                       static_cast<int>(s.getInt(2)), static_cast<int>(s.getInt(3))});
    return out;
}

std::optional<GestureRange> ClipStore::effectiveRange(long long clip, const std::string& gesture) const
{
    std::optional<GestureRange> best;
    for (const auto& r : ranges(clip))
        if (r.gesture == gesture && (!best || r.kind == GestureRange::Kind::Manual))
            best = r;
    return best;
}

} // namespace coart::db
