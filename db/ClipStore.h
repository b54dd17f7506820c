#pragma once
// ClipStore — a session's clips with their media stored INSIDE the project (the encoded video file's bytes, so a
// project is complete when passed on), and the bounded-gesture ranges found in them (paper §4: the first
// non-neutral frame to the first frame of maximum actuation), automatic and manual.
//
// Media is streamed in and out with incremental blob I/O; a CRC-32 of the bytes is kept so an export detects
// damaged media. An import is one transaction: a failure (a full disk, an unreadable file) leaves no clip behind.
#include "core/io/VideoProbe.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace coart::db {

class Connection;

struct Clip {
    long long id = 0;
    long long session = 0;
    std::string name;       ///< unique within the session, e.g. "smile"
    std::string gesture;    ///< the template gesture it records, or "neutral"
    std::string sourceFile; ///< the imported file's name (without its folder)
    VideoInfo video;
    long long mediaBytes = 0;
    std::uint32_t mediaCrc32 = 0;
    std::string createdAt;
};

struct GestureRange {
    enum class Kind { Automatic, Manual };
    long long clip = 0;
    std::string gesture;
    Kind kind = Kind::Automatic;
    int firstFrame = 0; ///< first non-neutral frame
    int peakFrame = 0;  ///< first frame of maximum actuation
};

class ClipStore {
public:
    explicit ClipStore(Connection& c) : c_(c) {}

    /// Imports a video file, storing its bytes; `info` is what probeVideo(file) says (or what the caller knows,
    /// e.g. a recorder that wrote the file). Returns the clip id.
    long long import(long long session, const std::string& name, const std::string& gesture,
                     const std::filesystem::path& file, const VideoInfo& info);

    std::vector<Clip> list(long long session) const;
    std::vector<Clip> listAll() const;
    std::optional<Clip> find(long long session, const std::string& name) const;
    Clip get(long long id) const; ///< throws coart::Error when there is no such clip

    /// The stored bytes, verified against the checksum.
    std::vector<std::uint8_t> media(long long id) const;
    /// Writes the stored bytes to `file` (e.g. for OpenCV to decode), verified against the checksum.
    void exportMedia(long long id, const std::filesystem::path& file) const;

    void rename(long long id, const std::string& name);
    /// Deletes the clip and its ranges; samples extracted from it keep their images but lose the reference.
    void remove(long long id);

    /// Sets (replaces) the range of `r.kind` for `r.gesture` in `r.clip`.
    void setRange(const GestureRange& r);
    void removeRange(long long clip, const std::string& gesture, GestureRange::Kind kind);
    std::vector<GestureRange> ranges(long long clip) const;
    /// The range training uses: the manual one when the artist set one, else the automatic one.
    std::optional<GestureRange> effectiveRange(long long clip, const std::string& gesture) const;

private:
    Connection& c_;
};

} // namespace coart::db
