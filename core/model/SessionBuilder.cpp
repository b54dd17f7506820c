#include "core/model/SessionBuilder.h"

#include "core/Error.h"
#include "core/io/VideoProbe.h"
#include "core/model/SpeechGesture.h"

#include <algorithm>
#include <fstream>
#include <iterator>

namespace coart {

namespace {

namespace fs = std::filesystem;

fs::path manifestPath(const fs::path& dir) { return dir / "manifest.json"; }

std::string rangeText(const FrameRange& r) { return std::to_string(r.first) + ":" + std::to_string(r.last); }

// Ranges against the video's frame count; `who` names the video (add) or the clip (check).
void checkRanges(const std::string& who, int frames, const std::optional<FrameRange>& range,
                 const std::optional<FrameRange>& bounded)
{
    const std::string within = "the video's " + std::to_string(frames) + " frames (0:" + std::to_string(frames - 1) + ")";
    if (range && (!range->valid() || range->last >= frames))
        throw Error(who + ": range " + rangeText(*range) + (range->valid() ? " is not within " + within
                                                                           : " must be FIRST:LAST with 0 <= FIRST <= LAST"));
    if (bounded) {
        const FrameRange outer = range.value_or(FrameRange{0, frames - 1});
        if (!bounded->valid() || bounded->first < outer.first || bounded->last > outer.last)
            throw Error(who + ": bounded " + rangeText(*bounded) + " must be ONSET:PEAK with ONSET <= PEAK, within " +
                        (range ? "the range " + rangeText(*range) : within));
    }
}

bool sameBytes(const fs::path& a, const fs::path& b)
{
    std::error_code ec;
    if (fs::equivalent(a, b, ec))
        return true;
    if (fs::file_size(a, ec) != fs::file_size(b, ec) || ec)
        return false;
    std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
    return std::equal(std::istreambuf_iterator<char>(fa), std::istreambuf_iterator<char>(),
                      std::istreambuf_iterator<char>(fb), std::istreambuf_iterator<char>());
}

// The video's path relative to `dir`: itself when inside it, else a hard link (or a copy) placed there under its
// own name, or a numbered one when another file has that name.
std::string placeVideo(const fs::path& dir, const fs::path& video)
{
    std::error_code ec;
    const fs::path root = fs::weakly_canonical(dir, ec), file = fs::weakly_canonical(video, ec);
    const fs::path relative = file.lexically_relative(root);
    if (!relative.empty() && *relative.begin() != "..")
        return relative.generic_string();
    for (int n = 1;; ++n) {
        const std::string name = n == 1 ? video.filename().string()
                                        : video.stem().string() + "-" + std::to_string(n) + video.extension().string();
        const fs::path target = dir / name;
        if (fs::exists(target, ec)) {
            if (sameBytes(target, video))
                return name;
            continue;
        }
        fs::create_hard_link(video, target, ec);
        if (ec) { // another file system, or no links there: copy through a temporary name
            const fs::path partial = dir / ("." + name + ".partial");
            fs::copy_file(video, partial, fs::copy_options::overwrite_existing, ec);
            if (!ec)
                fs::rename(partial, target, ec);
            if (ec) {
                fs::remove(partial);
                throw Error(video.string() + ": cannot be copied into the session folder " + dir.string() + " (" +
                            ec.message() + ")");
            }
        }
        return name;
    }
}

VideoInfo probeClip(const fs::path& video)
{
    const VideoInfo info = probeVideo(video);
    if (!(info.fps > 0 && info.fps <= 1000))
        throw Error(video.string() + ": the video does not state a usable frame rate");
    return info;
}

} // namespace

std::vector<std::string> sessionGestureMuscles(const FaceTemplate& t, const std::string& gesture)
{
    if (gesture == "neutral")
        return {};
    std::vector<int> muscles;
    std::size_t start = 0;
    if (gesture == kSpeechGesture) {
        muscles = speechMuscles(t);
        if (muscles.empty())
            throw Error("gesture \"speech\" drives the muscles of the template's mouth-open gesture; template \"" + t.name +
                        "\" has none");
        start = std::string::npos;
    }
    while (start != std::string::npos) {
        const std::size_t plus = gesture.find('+', start);
        const std::string part = gesture.substr(start, plus == std::string::npos ? std::string::npos : plus - start);
        const int g = t.gestureIndex(part);
        if (g < 0) {
            std::string known = speechMuscles(t).empty() ? "neutral" : std::string("neutral, ") + kSpeechGesture;
            for (const Gesture& k : t.gestures)
                known += ", " + k.name;
            throw Error("unknown gesture \"" + part + "\" (template \"" + t.name + "\" has " + known +
                        "; join gestures with + for a co-articulation gesture)");
        }
        for (int m : t.gestures[static_cast<std::size_t>(g)].muscles)
            if (std::find(muscles.begin(), muscles.end(), m) == muscles.end())
                muscles.push_back(m);
        start = plus == std::string::npos ? plus : plus + 1;
    }
    std::sort(muscles.begin(), muscles.end());
    std::vector<std::string> names;
    for (int m : muscles)
        names.push_back(t.muscles[static_cast<std::size_t>(m)].name);
    return names;
}

SessionManifest createSession(const fs::path& dir, const std::string& actor, const FaceTemplate& t, bool markers)
{
    if (actor.empty())
        throw Error("a session needs the actor's name (--actor NAME)");
    std::error_code ec;
    if (fs::exists(manifestPath(dir), ec))
        throw Error(manifestPath(dir).string() + ": a session is already there (add clips with coart session add)");
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
        throw Error(dir.string() + ": exists and is not a folder");
    fs::create_directories(dir, ec);
    if (ec)
        throw Error(dir.string() + ": cannot create the session folder (" + ec.message() + ")");
    SessionManifest m;
    m.actor = actor;
    m.source = "recorded";
    m.templateName = t.name;
    m.canonicalSize = t.canonicalSize;
    m.markers = markers;
    for (const MuscleGroup& g : t.muscles)
        m.muscles.push_back(g.name);
    m.directory = dir;
    saveSessionManifest(m, manifestPath(dir));
    return m;
}

SessionClip addSessionClip(const fs::path& dir, const SessionClipRequest& request, const FaceTemplate& t)
{
    SessionManifest m = loadSessionManifest(manifestPath(dir));
    SessionClip clip;
    clip.gesture = request.gesture;
    clip.muscles = sessionGestureMuscles(t, request.gesture);
    for (const std::string& name : clip.muscles)
        if (std::find(m.muscles.begin(), m.muscles.end(), name) == m.muscles.end())
            throw Error(manifestPath(dir).string() + ": the session has no muscle \"" + name + "\" (another template)");
    std::error_code ec;
    if (!fs::is_regular_file(request.video, ec))
        throw Error(request.video.string() + ": no such video");
    const VideoInfo info = probeClip(request.video);
    checkRanges(request.video.string(), info.frameCount, request.range, request.bounded);
    clip.frames = info.frameCount;
    clip.fps = info.fps;
    clip.size = info.size;
    clip.range = request.range;
    clip.bounded = request.bounded;
    clip.name = request.gesture;
    for (int n = 2; m.clipIndex(clip.name) >= 0; ++n)
        clip.name = request.gesture + "-" + std::to_string(n);
    clip.file = placeVideo(dir, request.video);
    m.clips.push_back(clip);
    saveSessionManifest(m, manifestPath(dir));
    return clip;
}

SessionCheckReport checkSession(const fs::path& dir, const FaceTemplate& t)
{
    SessionCheckReport report;
    SessionManifest& m = report.manifest;
    m = loadSessionManifest(manifestPath(dir));
    const std::string who = manifestPath(dir).string();
    bool neutral = false, gesture = false;
    int updated = 0;
    for (SessionClip& c : m.clips) {
        const std::string owner = who + ": clip \"" + c.name + "\"";
        if (c.gesture != "neutral") {
            try {
                sessionGestureMuscles(t, c.gesture);
            } catch (const Error& e) {
                throw Error(owner + ": " + e.what());
            }
        }
        const fs::path video = m.clipPath(c);
        std::error_code ec;
        if (!fs::is_regular_file(video, ec))
            throw Error(owner + ": its video " + video.string() + " is missing");
        VideoInfo info;
        try {
            info = probeClip(video);
        } catch (const Error& e) {
            throw Error(owner + ": " + e.what());
        }
        checkRanges(owner, info.frameCount, c.range, c.bounded);
        if (c.frames != info.frameCount || c.fps != info.fps || c.size != info.size)
            ++updated;
        c.frames = info.frameCount;
        c.fps = info.fps;
        c.size = info.size;
        neutral |= c.gesture == "neutral";
        gesture |= c.gesture != "neutral";
        const FrameRange used = c.range.value_or(FrameRange{0, c.frames - 1});
        report.notes.push_back(c.name + ": " + c.gesture + ", frames " + rangeText(used) + " of " + c.file + " (" +
                               std::to_string(c.frames) + " frames, " + std::to_string(c.size.width) + "x" +
                               std::to_string(c.size.height) + ")" +
                               (c.bounded ? ", bounded " + rangeText(*c.bounded) : ", bounded range detected in training"));
    }
    if (!neutral)
        throw Error(who + ": the session has no neutral clip (coart session add DIR --gesture neutral --video FILE)");
    if (!gesture)
        throw Error(who + ": the session has no gesture clip (coart session add DIR --gesture GESTURE --video FILE)");
    saveSessionManifest(m, manifestPath(dir));
    report.notes.push_back(std::to_string(m.clips.size()) + " clips checked, " + std::to_string(updated) +
                           " updated from their videos");
    return report;
}

} // namespace coart
