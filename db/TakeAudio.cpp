#include "db/TakeAudio.h"

#include "core/Error.h"
#include "core/audio/FlacCodec.h"
#include "db/MatrixBlob.h"
#include "db/Sqlite.h"

#include <algorithm>
#include <cmath>

namespace coart::db {

namespace {

constexpr int kMinRate = 8000;
constexpr int kMaxRate = 48000;
constexpr double kReplaceChunkSeconds = 10;

} // namespace

std::string TakeAudioStore::who(long long take) const
{
    Statement s(c_, "SELECT name FROM takes WHERE id = ?1");
    s.bind(1, take);
    if (!s.step())
        throw Error(c_.name() + ": no take #" + std::to_string(take));
    return c_.name() + ": take \"" + s.getText(0) + "\"";
}

void TakeAudioStore::append(long long take, const AudioClip& chunk)
{
    Transaction t(c_);
    const std::string w = who(take);
    if (chunk.samples.empty())
        throw Error(w + ": an empty audio chunk");
    if (chunk.sampleRate < kMinRate || chunk.sampleRate > kMaxRate)
        throw Error(w + ": audio at " + std::to_string(chunk.sampleRate) + " Hz (takes keep " +
                    std::to_string(kMinRate) + ".." + std::to_string(kMaxRate) + " Hz)");
    if (!std::isfinite(chunk.start))
        throw Error(w + ": an audio chunk without a start time");
    // The last chunk only (the UNIQUE (take_id, chunk) index): a long recording appends in constant time.
    long long next = 0;
    Statement last(c_, "SELECT chunk, sample_rate, start + CAST(samples AS REAL) / sample_rate FROM take_audio "
                       "WHERE take_id = ?1 ORDER BY chunk DESC LIMIT 1");
    last.bind(1, take);
    if (last.step()) {
        const int rate = static_cast<int>(last.getInt(1));
        const double end = last.getDouble(2);
        if (rate != chunk.sampleRate)
            throw Error(w + ": an audio chunk at " + std::to_string(chunk.sampleRate) + " Hz after chunks at " +
                        std::to_string(rate) + " Hz");
        if (chunk.start < end - 1.0 / chunk.sampleRate)
            throw Error(w + ": an audio chunk at " + std::to_string(chunk.start) + " s overlaps the sound before it "
                        "(which ends at " + std::to_string(end) + " s)");
        next = last.getInt(0) + 1;
    }
    const std::vector<std::uint8_t> data = encodeFlac(chunk);
    Statement s(c_, "INSERT INTO take_audio (take_id, chunk, start, sample_rate, samples, codec, crc32, data) "
                    "VALUES (?1, ?2, ?3, ?4, ?5, 'flac', ?6, ?7)");
    s.bind(1, take).bind(2, next).bind(3, chunk.start).bind(4, chunk.sampleRate);
    s.bind(5, static_cast<long long>(chunk.samples.size()));
    s.bind(6, static_cast<long long>(crc32(data.data(), data.size())));
    s.bindBlob(7, data).run();
    t.commit();
}

void TakeAudioStore::replace(long long take, const AudioClip& clip)
{
    Transaction t(c_);
    removeAudio(take);
    const auto step = static_cast<std::size_t>(kReplaceChunkSeconds * clip.sampleRate);
    for (std::size_t at = 0; at < clip.samples.size(); at += step) {
        AudioClip part;
        part.sampleRate = clip.sampleRate;
        part.start = clip.start + static_cast<double>(at) / clip.sampleRate;
        const std::size_t n = std::min(step, clip.samples.size() - at);
        part.samples.assign(clip.samples.begin() + static_cast<std::ptrdiff_t>(at),
                            clip.samples.begin() + static_cast<std::ptrdiff_t>(at + n));
        append(take, part);
    }
    t.commit();
}

void TakeAudioStore::removeAudio(long long take)
{
    Statement(c_, "DELETE FROM take_audio WHERE take_id = ?1").bind(1, take).run();
}

std::optional<TakeAudioInfo> TakeAudioStore::info(long long take) const
{
    Statement s(c_, "SELECT count(*), min(sample_rate), coalesce(sum(samples), 0), min(start), "
                    "max(start + CAST(samples AS REAL) / sample_rate), coalesce(sum(length(data)), 0), min(codec) "
                    "FROM take_audio WHERE take_id = ?1");
    s.bind(1, take);
    s.step();
    if (s.getInt(0) == 0)
        return std::nullopt;
    TakeAudioInfo i;
    i.chunks = static_cast<int>(s.getInt(0));
    i.sampleRate = static_cast<int>(s.getInt(1));
    i.samples = s.getInt(2);
    i.start = s.getDouble(3);
    i.end = s.getDouble(4);
    i.bytes = s.getInt(5);
    i.codec = s.getText(6);
    return i;
}

AudioClip TakeAudioStore::load(long long take) const
{
    const std::string w = who(take);
    Statement s(c_, "SELECT chunk, start, sample_rate, samples, codec, crc32, data FROM take_audio WHERE take_id = ?1 "
                    "ORDER BY chunk");
    s.bind(1, take);
    AudioClip clip;
    clip.source = w;
    bool first = true;
    while (s.step()) {
        const std::string chunk = w + " audio chunk " + std::to_string(s.getInt(0));
        const double start = s.getDouble(1);
        const int rate = static_cast<int>(s.getInt(2));
        const long long samples = s.getInt(3);
        if (s.getText(4) != "flac")
            throw Error(chunk + ": unknown codec \"" + s.getText(4) + "\"");
        const std::vector<std::uint8_t> data = s.getBlob(6);
        if (static_cast<long long>(crc32(data.data(), data.size())) != s.getInt(5))
            throw Error(chunk + ": damaged (its CRC-32 does not match the stored bytes)");
        const AudioClip part = decodeFlac(data.data(), data.size(), chunk);
        if (part.sampleRate != rate || static_cast<long long>(part.samples.size()) != samples)
            throw Error(chunk + ": damaged (" + std::to_string(part.samples.size()) + " samples at " +
                        std::to_string(part.sampleRate) + " Hz decoded, " + std::to_string(samples) + " at " +
                        std::to_string(rate) + " Hz stored)");
        if (first) {
            clip.sampleRate = rate;
            clip.start = start;
            first = false;
        } else if (rate != clip.sampleRate) {
            throw Error(chunk + ": at " + std::to_string(rate) + " Hz among chunks at " +
                        std::to_string(clip.sampleRate) + " Hz");
        }
        // Each chunk goes where its start puts it: a gap (a recording that lost a chunk) is silence.
        const auto at = static_cast<std::size_t>(std::max(0LL, std::llround((start - clip.start) * rate)));
        if (clip.samples.size() < at)
            clip.samples.resize(at, 0.0f);
        clip.samples.resize(at);
        clip.samples.insert(clip.samples.end(), part.samples.begin(), part.samples.end());
    }
    if (first)
        throw Error(w + ": has no sound");
    return clip;
}

void TakeAudioStore::setCues(long long take, const MouthCueTrack& cues)
{
    Transaction t(c_);
    const std::string w = who(take);
    double last = -INFINITY;
    for (std::size_t i = 0; i < cues.size(); ++i) {
        if (!std::isfinite(cues[i].start) || !std::isfinite(cues[i].end) || cues[i].end < cues[i].start ||
            cues[i].start < last - 1e-9)
            throw Error(w + ": mouth cue " + std::to_string(i) + " (" + std::to_string(cues[i].start) + ".." +
                        std::to_string(cues[i].end) + " s) ends before it starts or goes back in time");
        last = cues[i].end;
    }
    Statement(c_, "DELETE FROM take_cues WHERE take_id = ?1").bind(1, take).run();
    Statement s(c_, "INSERT INTO take_cues (take_id, idx, start, end, shape) VALUES (?1, ?2, ?3, ?4, ?5)");
    for (std::size_t i = 0; i < cues.size(); ++i) {
        s.reset();
        s.bind(1, take).bind(2, static_cast<long long>(i)).bind(3, cues[i].start).bind(4, cues[i].end);
        s.bind(5, std::string(1, shapeLetter(cues[i].shape))).run();
    }
    t.commit();
}

MouthCueTrack TakeAudioStore::cues(long long take) const
{
    Statement s(c_, "SELECT start, end, shape FROM take_cues WHERE take_id = ?1 ORDER BY idx");
    s.bind(1, take);
    MouthCueTrack cues;
    while (s.step()) {
        const std::string letter = s.getText(2);
        if (letter.size() != 1)
            throw Error(who(take) + ": a mouth cue with shape \"" + letter + "\"");
        cues.push_back({s.getDouble(0), s.getDouble(1), shapeFromLetter(letter[0])});
    }
    return cues;
}

long long TakeAudioStore::cueCount(long long take) const
{
    Statement s(c_, "SELECT count(*) FROM take_cues WHERE take_id = ?1");
    s.bind(1, take);
    s.step();
    return s.getInt(0);
}

} // namespace coart::db
