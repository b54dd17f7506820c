#include "core/synth/SessionGenerator.h"

#include "core/Error.h"
#include "core/io/TextFile.h"
#include "core/io/VideoWriter.h"
#include "core/model/FaceTemplate.h"
#include "core/model/SpeechGesture.h"
#include "core/synth/NaturalMotion.h"
#include "core/synth/SmoothMotion.h"
#include "core/synth/SynthRandom.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace coart {

namespace {

using synthrandom::uniform;

constexpr std::size_t kPaperGestures = 9; // Fig. 3

// Ease-in-out (smootherstep): starts and ends with zero velocity, as a real contraction does.
double easeCurve(double t)
{
    t = std::clamp(t, 0.0, 1.0);
    return t * t * t * (t * (6 * t - 15) + 10);
}

int frames(double seconds, double fps) { return std::max(1, static_cast<int>(std::lround(seconds * fps))); }

// What a natural clip of `g` carries besides the gesture: no blinks or glances while the eyes are trained, no
// words while the mouth or the chin is (the incidental motion lands in the regions the gesture does not train).
NaturalOptions naturalOptions(const SessionGesture& g)
{
    const FaceTemplate t = defaultTemplate();
    auto touches = [&](const std::vector<std::string>& regions) {
        for (const std::string& name : regions) {
            const Region& r = t.regions[static_cast<std::size_t>(t.regionIndex(name))];
            for (int m : g.muscles)
                if (std::find(r.muscles.begin(), r.muscles.end(), m) != r.muscles.end())
                    return true;
        }
        return false;
    };
    NaturalOptions n;
    n.eyes = !touches({"eye-left", "eye-right"});
    n.talk = !g.muscles.empty() && !touches({"mouth-left", "mouth-right", "chin"});
    return n;
}

// Frame f of clip number `clip` at rest: the pose and light drift from t0 on, the sensor noise.
SynthFrame restFrame(const SmoothMotion& motion, double t0, int f, int clip, const SessionOptions& o)
{
    SynthFrame s;
    const double time = t0 + f / o.fps;
    s.pose = motion.pose(time);
    s.light = motion.light(time);
    s.noise = o.noise;
    s.markers = o.markers;
    s.noiseSeed = synthrandom::mix(o.seed, (static_cast<std::uint64_t>(clip) << 20) + static_cast<std::uint64_t>(f));
    return s;
}

// The natural session's speech clip (gesture "speech", FaceTemplate.h): half a second at rest, a sentence of
// 2.5–3.5 s read aloud (SpeechTrack), half a second at rest; the actor blinks and glances as in any clip.
PlannedClip planSpeechClip(int clip, const SessionOptions& o)
{
    std::mt19937_64 rng(synthrandom::mix(o.seed, 1000 + static_cast<std::uint64_t>(clip)));
    PlannedClip p;
    p.gesture = {kSpeechGesture, speechMuscles(defaultTemplate())};
    const SmoothMotion motion(rng(), MotionAmplitude{});
    const double t0 = uniform(rng, 0, 100);
    const SpeechTrack speech = planSpeech(rng, 1e9, {0.5, 0.5}, {2.5, 3.5}, {1e9, 1e9});
    const int total = frames(speech.utterances.front().second + 0.5, o.fps);
    const NaturalMotion natural(synthrandom::mix(o.seed, 6000 + static_cast<std::uint64_t>(clip)), total / o.fps, o.fps,
                                naturalOptions(p.gesture));
    for (int f = 0; f < total; ++f) {
        SynthFrame s = restFrame(motion, t0, f, clip, o);
        speech.apply(f / o.fps, s.levels);
        natural.apply(f / o.fps, s);
        p.frames.push_back(s);
    }
    return p;
}

PlannedClip planGesture(const SessionGesture& g, int clip, const SessionOptions& o)
{
    std::mt19937_64 rng(synthrandom::mix(o.seed, 1000 + static_cast<std::uint64_t>(clip)));
    PlannedClip p;
    p.gesture = g;
    const SmoothMotion motion(rng(), MotionAmplitude{});
    const bool neutral = g.muscles.empty();
    const int lead = frames(uniform(rng, 0.15, 0.3), o.fps);
    const int ramp = frames(uniform(rng, 0.6, 0.9), o.fps);
    const int hold = frames(uniform(rng, 0.3, 0.6), o.fps);
    const int release = uniform(rng) < 0.6 ? frames(uniform(rng, 0.3, 0.5), o.fps) : 0;
    const int gestureFrames = neutral ? frames(1.5, o.fps) : lead + ramp + hold + release;
    // A natural clip: the camera runs a little before the actor starts and after the gesture (between gestures),
    // and the neutral clip is longer, as a user records one.
    std::mt19937_64 naturalRng(synthrandom::mix(o.seed, 5000 + static_cast<std::uint64_t>(clip)));
    const int before = o.natural && !neutral ? frames(uniform(naturalRng, 0.4, 1.0), o.fps) : 0;
    const int after = o.natural && !neutral ? frames(uniform(naturalRng, 0.3, 0.8), o.fps) : 0;
    const int total = o.natural && neutral ? frames(3.0, o.fps) : before + gestureFrames + after;
    std::optional<NaturalMotion> natural;
    if (o.natural)
        natural.emplace(synthrandom::mix(o.seed, 6000 + static_cast<std::uint64_t>(clip)), total / o.fps, o.fps,
                        naturalOptions(g));
    // Each muscle of the gesture peaks a little differently and may start a frame or two late (left and right
    // are never perfectly in step), but all reach their peak by the end of the ramp.
    struct Drive {
        int muscle;
        double peak;
        int delay;
    };
    std::vector<Drive> drives;
    for (int m : g.muscles)
        drives.push_back({m, uniform(rng, 0.85, 1.0), static_cast<int>(uniform(rng, 0, 2.99))});
    const double t0 = uniform(rng, 0, 100); // where in the drift this clip starts
    for (int f = 0; f < total; ++f) {
        SynthFrame s = restFrame(motion, t0, f, clip, o);
        // Frame of the gesture itself: before it the actor is at rest, after it the gesture's last level stays.
        const int gf = std::clamp(f - before, 0, gestureFrames - 1);
        for (const Drive& d : drives) {
            double level;
            if (f < before || gf < lead + d.delay)
                level = 0;
            else if (gf < lead + ramp)
                level = easeCurve((gf - lead - d.delay + 1.0) / (ramp - d.delay));
            else if (gf < lead + ramp + hold)
                level = 1;
            else
                level = 1 - easeCurve((gf - lead - ramp - hold + 1.0) / (release + 1.0)) * 0.9;
            s.levels[static_cast<std::size_t>(d.muscle)] = std::clamp(level * d.peak, 0.0, 1.0);
        }
        if (natural)
            natural->apply(f / o.fps, s);
        p.frames.push_back(s);
    }
    if (!neutral) {
        // True bounded range: first frame with any gesture muscle above 0 → first frame of maximum actuation.
        auto actuation = [&](const SynthFrame& s) {
            double a = 0;
            for (int m : g.muscles)
                a += s.levels[static_cast<std::size_t>(m)];
            return a;
        };
        int first = -1, peak = 0;
        double best = -1;
        for (int f = 0; f < total; ++f) {
            const double a = actuation(p.frames[static_cast<std::size_t>(f)]);
            if (first < 0 && a > 0)
                first = f;
            if (a > best + 1e-12) {
                best = a;
                peak = f;
            }
        }
        p.bounded = {std::max(0, first), peak};
    } else {
        p.bounded = {0, 0};
    }
    return p;
}

} // namespace

void validateSynthOutput(cv::Size size, double fps, double noise)
{
    if (size.width <= 0 || size.height <= 0 || size.width > 4096 || size.height > 4096)
        throw Error("--size " + std::to_string(size.width) + "x" + std::to_string(size.height) + " is invalid (each side must be 1..4096)");
    if (size.width < 32 || size.height < 32)
        throw Error("--size " + std::to_string(size.width) + "x" + std::to_string(size.height) + " is too small for a face (at least 32x32)");
    if (!(fps > 0 && fps <= 240))
        throw Error("--fps " + std::to_string(fps) + " is outside (0, 240]");
    if (!(noise >= 0 && noise <= 64))
        throw Error("noise " + std::to_string(noise) + " is outside [0, 64]");
}

std::vector<SessionGesture> sessionGestures(bool coarticulation)
{
    const FaceTemplate t = defaultTemplate();
    std::vector<SessionGesture> out;
    for (const auto& g : t.gestures)
        out.push_back({g.name, g.muscles});
    if (coarticulation) {
        // Muscles of one region acting together (the paper's "sad": centre frontalis + corrugator), which the
        // classifier must resolve into its single-muscle signatures.
        out.push_back({"sad", {1, 3}});
        out.push_back({"wince", {4, 5, 6, 7}});
        out.push_back({"smile-pinch", {9, 10, 11, 12}});
        out.push_back({"grimace", {9, 10, 13, 14}});
    }
    return out;
}

std::vector<PlannedClip> planSession(const SessionOptions& o)
{
    validateSynthOutput(o.size, o.fps, o.noise);
    std::vector<PlannedClip> clips;
    clips.push_back(planGesture({"neutral", {}}, 0, o));
    // A clip's random stream is seeded by its number. The paper's nine gestures and the co-articulation ones keep
    // the numbers they had before the template grew (1–9, then 10…), so a session of the same seed replays them
    // exactly; the gestures added beyond the paper (mouth-open) draw from numbers of their own (100…).
    const std::vector<SessionGesture> gestures = sessionGestures(o.coarticulation);
    const std::size_t templateGestures = defaultTemplate().gestures.size();
    int extra = 0;
    for (std::size_t i = 0; i < gestures.size(); ++i) {
        int number;
        if (i < kPaperGestures)
            number = static_cast<int>(i) + 1;
        else if (i < templateGestures)
            number = 100 + static_cast<int>(i - kPaperGestures);
        else
            number = static_cast<int>(kPaperGestures) + 1 + extra++;
        clips.push_back(planGesture(gestures[i], number, o));
    }
    if (o.natural)
        clips.push_back(planSpeechClip(200, o));
    return clips;
}

SessionManifest generateSession(const SessionOptions& o, const std::filesystem::path& dir)
{
    const std::vector<PlannedClip> plan = planSession(o);
    ensureFolder(dir);
    const FaceTemplate t = defaultTemplate();
    const FaceRenderer renderer(makeIdentity(o.identity), o.size, o.colour);
    SessionManifest m;
    m.actor = "synth-identity-" + std::to_string(o.identity);
    m.source = "synth";
    m.identity = o.identity;
    m.seed = o.seed;
    m.markers = o.markers;
    m.natural = o.natural;
    for (const auto& mg : t.muscles)
        m.muscles.push_back(mg.name);
    for (const PlannedClip& p : plan) {
        SessionClip c;
        c.name = p.gesture.name;
        c.gesture = p.gesture.name;
        for (int mi : p.gesture.muscles)
            c.muscles.push_back(m.muscles[static_cast<std::size_t>(mi)]);
        c.file = c.name + ".mkv";
        c.frames = static_cast<int>(p.frames.size());
        c.fps = o.fps;
        c.size = o.size;
        if (!p.gesture.muscles.empty() && p.gesture.name != kSpeechGesture)
            c.bounded = p.bounded; // speech is no bounded gesture (SpeechSamples.h)
        VideoWriter video(dir / c.file, o.size, o.fps, o.colour);
        for (const SynthFrame& f : p.frames) {
            video.write(renderer.render(f));
            c.levels.emplace_back(f.levels.begin(), f.levels.end());
            c.pose.push_back(f.pose);
            c.transform.push_back(renderer.transform(f.pose));
            if (o.natural)
                c.gaze.push_back(f.gaze);
        }
        video.close();
        m.clips.push_back(std::move(c));
    }
    saveSessionManifest(m, dir / "manifest.json");
    m.directory = dir;
    return m;
}

} // namespace coart
