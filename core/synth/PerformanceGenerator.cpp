#include "core/synth/PerformanceGenerator.h"

#include "core/Error.h"
#include "core/io/TextFile.h"
#include "core/io/VideoWriter.h"
#include "core/model/FaceTemplate.h"
#include "core/synth/NaturalMotion.h"
#include "core/synth/SessionGenerator.h"
#include "core/synth/SmoothMotion.h"
#include "core/synth/SynthRandom.h"

#include <algorithm>
#include <cmath>

namespace coart {

namespace {

using synthrandom::uniform;

// Expressions the performer makes; several are co-articulations within one region, some are one-sided.
struct Action {
    std::vector<int> muscles;
    double weight; // how often it is chosen
};
const std::vector<Action>& actions()
{
    static const std::vector<Action> a = {
        {{0, 1, 2}, 1.0},       // brows up
        {{3}, 0.8},             // frown (brow)
        {{1, 3}, 0.8},          // sad brow
        {{4, 5}, 0.7},          // squint
        {{4}, 0.3},             // one-eyed squint
        {{9, 10}, 1.4},         // smile
        {{9}, 0.4},             // half smile (left)
        {{10}, 0.4},            // half smile (right)
        {{9, 10, 4, 5}, 0.6},   // Duchenne smile
        {{11, 12}, 0.7},        // cheek pinch
        {{9, 10, 11, 12}, 0.5}, // tight smile
        {{13, 14}, 0.8},        // mouth frown
        {{13, 14, 15}, 0.5},    // pout
        {{15}, 0.6},            // chin up
        {{8}, 0.6},             // snarl
        {{8, 3}, 0.4},          // disgust
    };
    return a;
}

struct Event {
    std::vector<int> muscles;
    std::vector<double> peaks;
    double start, attack, hold, release;
    double envelope(double t) const
    {
        const double u = t - start;
        auto ease = [](double x) { x = std::clamp(x, 0.0, 1.0); return x * x * (3 - 2 * x); };
        if (u <= 0)
            return 0;
        if (u < attack)
            return ease(u / attack);
        if (u < attack + hold)
            return 1;
        return 1 - ease((u - attack - hold) / release);
    }
};

} // namespace

std::vector<SynthFrame> planPerformance(const PerformanceOptions& o)
{
    validateSynthOutput(o.size, o.fps, o.noise);
    if (!(o.seconds > 0 && o.seconds <= 3600))
        throw Error("--seconds " + std::to_string(o.seconds) + " is outside (0, 3600]");
    std::mt19937_64 rng(synthrandom::mix(o.seed, 0x9E5F));
    const int n = std::max(1, static_cast<int>(std::lround(o.seconds * o.fps)));
    const double duration = n / o.fps;

    // Expression events: a new one every 0.4–1.6 s, each lasting 0.8–3 s, so two or three overlap.
    std::vector<Event> events;
    double total = 0;
    for (const auto& a : actions())
        total += a.weight;
    for (double t = uniform(rng, 0.2, 0.8); t < duration; t += uniform(rng, 0.4, 1.6)) {
        double pick = uniform(rng) * total;
        std::size_t i = 0;
        while (i + 1 < actions().size() && pick > actions()[i].weight) {
            pick -= actions()[i].weight;
            ++i;
        }
        Event e;
        e.muscles = actions()[i].muscles;
        const double amplitude = uniform(rng, 0.35, 1.0);
        for (std::size_t m = 0; m < e.muscles.size(); ++m)
            e.peaks.push_back(amplitude * uniform(rng, 0.8, 1.0));
        e.start = t;
        e.attack = uniform(rng, 0.25, 0.7);
        e.hold = uniform(rng, 0.1, 1.5);
        e.release = uniform(rng, 0.3, 0.8);
        events.push_back(std::move(e));
    }
    // Blinks every 2–6 s (NaturalMotion.h: drawBlinkShape, after Kwon et al. 2013): both lids close together in
    // 100–150 ms, stay shut for up to one frame and reopen in 150–250 ms; one blink in five is a half blink, and
    // now and then a single lid closes (a wink). Their shapes are drawn from a stream of their own, so the
    // expression events and the head motion stay what they were.
    std::vector<Blink> blinks;
    std::mt19937_64 blinkRng(synthrandom::mix(o.seed, 0xB1E4));
    for (double t = uniform(rng, 0.5, 3.0); t < duration; t += uniform(rng, 2.0, 6.0)) {
        Blink b;
        b.start = t;
        b.side = uniform(rng) < 0.1 ? (uniform(rng) < 0.5 ? 6 : 7) : -1;
        drawBlinkShape(blinkRng, o.fps, b);
        blinks.push_back(b);
    }

    // Speech (NaturalMotion.h: SpeechTrack): utterances of 1.5–4 s separated by pauses of 1–3 s.
    SpeechTrack speech;
    if (o.talk) {
        std::mt19937_64 talkRng(synthrandom::mix(o.seed, 0x7A1C));
        speech = planSpeech(talkRng, duration, {0.3, 1.5}, {1.5, 4.0}, {1.0, 3.0});
    }

    MotionAmplitude amplitude;
    amplitude.dx = 12;
    amplitude.dy = 6;
    amplitude.roll = 5;
    amplitude.scale = 0.04;
    amplitude.yaw = 10;
    amplitude.pitch = 6;
    amplitude.gain = 0.08;
    amplitude.gradient = 0.15;
    const SmoothMotion motion(rng(), amplitude);

    std::vector<SynthFrame> frames(static_cast<std::size_t>(n));
    for (int f = 0; f < n; ++f) {
        const double t = f / o.fps;
        SynthFrame& s = frames[static_cast<std::size_t>(f)];
        for (const Event& e : events) {
            const double env = e.envelope(t);
            if (env <= 0)
                continue;
            for (std::size_t m = 0; m < e.muscles.size(); ++m) {
                double& level = s.levels[static_cast<std::size_t>(e.muscles[m])];
                // Overlapping drives of one muscle saturate rather than add up past full contraction.
                level = 1 - (1 - level) * (1 - env * e.peaks[m]);
            }
        }
        for (const Blink& b : blinks) {
            const double closed = b.closure(t);
            for (int lid : {6, 7})
                if (b.side < 0 || b.side == lid)
                    s.levels[static_cast<std::size_t>(lid)] = std::max(s.levels[static_cast<std::size_t>(lid)], closed);
        }
        speech.apply(t, s.levels);
        for (double& v : s.levels)
            v = std::clamp(v, 0.0, 1.0);
        s.pose = motion.pose(t);
        s.light = motion.light(t);
        s.noise = o.noise;
        s.markers = o.markers;
        s.noiseSeed = synthrandom::mix(o.seed, 0x7000000ull + static_cast<std::uint64_t>(f));
    }
    return frames;
}

TruthTable performanceTruth(const std::vector<SynthFrame>& frames, double fps)
{
    TruthTable t;
    for (const auto& m : defaultTemplate().muscles)
        t.muscles.push_back(m.name);
    for (std::size_t f = 0; f < frames.size(); ++f)
        t.rows.push_back({static_cast<int>(f), static_cast<double>(f) / fps,
                          std::vector<double>(frames[f].levels.begin(), frames[f].levels.end()), frames[f].pose});
    return t;
}

TruthTable generatePerformance(const PerformanceOptions& o, const std::filesystem::path& dir)
{
    const std::vector<SynthFrame> frames = planPerformance(o);
    ensureFolder(dir);
    const FaceRenderer renderer(makeIdentity(o.identity), o.size, o.colour);
    VideoWriter video(dir / "performance.mkv", o.size, o.fps, o.colour);
    for (const SynthFrame& f : frames)
        video.write(renderer.render(f));
    video.close();
    const TruthTable truth = performanceTruth(frames, o.fps);
    saveTruthCsv(truth, dir / "truth.csv");
    return truth;
}

} // namespace coart
