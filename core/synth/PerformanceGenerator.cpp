#include "core/synth/PerformanceGenerator.h"

#include "core/Error.h"
#include "core/io/TextFile.h"
#include "core/io/VideoWriter.h"
#include "core/model/FaceTemplate.h"
#include "core/synth/SessionGenerator.h"
#include "core/synth/SmoothMotion.h"
#include "core/synth/SynthRandom.h"

#include <algorithm>
#include <cmath>
#include <numbers>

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
    // Blinks every 2–6 s, as people blink (Kwon et al., "High-speed camera characterization of voluntary eye
    // blinking kinematics", J R Soc Interface 2013: the lid closes in ≈100 ms and reopens more slowly): both lids
    // close together in 100–150 ms, stay shut for up to one frame and reopen in 150–250 ms; one blink in five is a
    // half blink (the lids stop at 40–70 % closure), and now and then a single lid closes (a wink). Their shapes are
    // drawn from a stream of their own, so the expression events and the head motion stay what they were.
    struct Blink {
        double start;
        int side; // -1 both, 6 or 7 one lid
        double close, shut, open, depth;
    };
    std::vector<Blink> blinks;
    std::mt19937_64 blinkRng(synthrandom::mix(o.seed, 0xB1E4));
    for (double t = uniform(rng, 0.5, 3.0); t < duration; t += uniform(rng, 2.0, 6.0)) {
        Blink b{t, uniform(rng) < 0.1 ? (uniform(rng) < 0.5 ? 6 : 7) : -1, 0, 0, 0, 1};
        b.close = uniform(blinkRng, 0.10, 0.15);
        b.shut = uniform(blinkRng, 0.0, 1.0 / o.fps);
        b.open = uniform(blinkRng, 0.15, 0.25);
        if (uniform(blinkRng) < 0.2)
            b.depth = uniform(blinkRng, 0.4, 0.7);
        blinks.push_back(b);
    }

    // Speech: utterances separated by pauses; in each, syllables at 4–6 Hz, the jaw opening to 0.2–0.7 on each one
    // (a raised-cosine bump) and nearly closing between them; the lips stay a little apart through an utterance
    // and follow the jaw, each side a few percent off the other.
    struct Syllable {
        double start, length, peak;
    };
    std::vector<Syllable> syllables;
    std::vector<std::pair<double, double>> utterances; // [start, end)
    double lipsLeft = 1, lipsRight = 1;
    if (o.talk) {
        std::mt19937_64 talkRng(synthrandom::mix(o.seed, 0x7A1C));
        lipsLeft = uniform(talkRng, 0.95, 1.05);
        lipsRight = uniform(talkRng, 0.95, 1.05);
        for (double t = uniform(talkRng, 0.3, 1.5); t < duration; t += uniform(talkRng, 1.0, 3.0)) {
            const double end = std::min(duration, t + uniform(talkRng, 1.5, 4.0));
            utterances.emplace_back(t, end);
            while (t < end) {
                const double length = 1.0 / uniform(talkRng, 4.0, 6.0);
                syllables.push_back({t, length, uniform(talkRng, 0.2, 0.7)});
                t += length;
            }
        }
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
            const double u = t - b.start;
            const double closed = b.depth * (u < 0                   ? 0
                                             : u < b.close          ? u / b.close
                                             : u < b.close + b.shut ? 1
                                             : u < b.close + b.shut + b.open
                                                 ? 1 - (u - b.close - b.shut) / b.open
                                                 : 0);
            for (int lid : {6, 7})
                if (b.side < 0 || b.side == lid)
                    s.levels[static_cast<std::size_t>(lid)] = std::max(s.levels[static_cast<std::size_t>(lid)], closed);
        }
        if (o.talk) {
            double jaw = 0, apart = 0;
            for (const Syllable& y : syllables)
                if (t >= y.start && t < y.start + y.length)
                    jaw = std::max(jaw, y.peak * 0.5 * (1 - std::cos(2 * std::numbers::pi * (t - y.start) / y.length)));
            for (const auto& [from, to] : utterances)
                if (t >= from && t < to)
                    apart = 0.05;
            jaw = std::max(jaw, apart * 0.5);
            s.levels[16] = std::max(s.levels[16], std::min(1.0, lipsLeft * (jaw + apart)));
            s.levels[17] = std::max(s.levels[17], std::min(1.0, lipsRight * (jaw + apart)));
            s.levels[18] = std::max(s.levels[18], jaw);
        }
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
