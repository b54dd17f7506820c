#include "core/synth/NaturalMotion.h"

#include "core/synth/SynthRandom.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace coart {

namespace {

using synthrandom::uniform;

constexpr double kEndAtRest = 0.4; // seconds at rest after the last blink or word of a clip
constexpr std::size_t kLidLeft = 6, kLidRight = 7, kLipsLeft = 16, kLipsRight = 17, kJaw = 18;

} // namespace

double Blink::closure(double t) const
{
    const double u = t - start;
    if (u < 0)
        return 0;
    if (u < close)
        return depth * u / close;
    if (u < close + shut)
        return depth;
    if (u < close + shut + open)
        return depth * (1 - (u - close - shut) / open);
    return 0;
}

void drawBlinkShape(std::mt19937_64& rng, double fps, Blink& b)
{
    b.close = uniform(rng, 0.10, 0.15);
    b.shut = uniform(rng, 0.0, 1.0 / fps);
    b.open = uniform(rng, 0.15, 0.25);
    b.depth = 1;
    if (uniform(rng) < 0.2)
        b.depth = uniform(rng, 0.4, 0.7);
}

void SpeechTrack::apply(double t, MuscleLevels& levels) const
{
    double jaw = 0, apart = 0;
    for (const Syllable& y : syllables)
        if (t >= y.start && t < y.start + y.length)
            jaw = std::max(jaw, y.peak * 0.5 * (1 - std::cos(2 * std::numbers::pi * (t - y.start) / y.length)));
    for (const auto& [from, to] : utterances)
        if (t >= from && t < to)
            apart = 0.05;
    if (jaw <= 0 && apart <= 0)
        return;
    jaw = std::max(jaw, apart * 0.5);
    levels[kLipsLeft] = std::max(levels[kLipsLeft], std::min(1.0, lipsLeft * (jaw + apart)));
    levels[kLipsRight] = std::max(levels[kLipsRight], std::min(1.0, lipsRight * (jaw + apart)));
    levels[kJaw] = std::max(levels[kJaw], jaw);
}

SpeechTrack planSpeech(std::mt19937_64& rng, double duration, std::pair<double, double> firstStart,
                       std::pair<double, double> length, std::pair<double, double> gap)
{
    SpeechTrack s;
    s.lipsLeft = uniform(rng, 0.95, 1.05);
    s.lipsRight = uniform(rng, 0.95, 1.05);
    for (double t = uniform(rng, firstStart.first, firstStart.second); t < duration;
         t += uniform(rng, gap.first, gap.second)) {
        const double end = std::min(duration, t + uniform(rng, length.first, length.second));
        s.utterances.emplace_back(t, end);
        while (t < end) {
            const double syllable = 1.0 / uniform(rng, 4.0, 6.0);
            s.syllables.push_back({t, syllable, uniform(rng, 0.2, 0.7)});
            t += syllable;
        }
    }
    return s;
}

NaturalMotion::NaturalMotion(std::uint64_t seed, double seconds, double fps, const NaturalOptions& o)
{
    // Each kind of motion draws from a stream of its own, so turning one off leaves the others as they were.
    std::mt19937_64 blinkRng(synthrandom::mix(seed, 0xB11));
    // A person at rest blinks about 15–20 times a minute (a blink every 2–5 s, here), including while holding an
    // expression; the first one may come at any moment of the clip.
    // A clip ends at rest: the last blink and word are over 0.4 s before its end (a clip cut mid-blink would
    // show the blink as the clip's gesture reaching into the eyes: IncidentalMotion.h).
    if (o.eyes)
        for (double t = uniform(blinkRng, 0.2, 3.5); t < seconds - kEndAtRest; t += uniform(blinkRng, 2.0, 5.0)) {
            Blink b;
            b.start = t;
            drawBlinkShape(blinkRng, fps, b);
            blinks_.push_back(b);
        }
    // Glances: a saccade of 40–60 ms to a point up to 2.5 canonical pixels of iris travel away (a few degrees of
    // gaze), a fixation of 0.3–1.2 s, a saccade back; 0.5–2.5 s between glances.
    std::mt19937_64 glanceRng(synthrandom::mix(seed, 0x6A2E));
    for (double t = uniform(glanceRng, 0.1, 2.0); o.eyes && t < seconds;) {
        Glance g;
        g.start = t;
        g.saccade = uniform(glanceRng, 0.04, 0.06);
        g.hold = uniform(glanceRng, 0.3, 1.2);
        const double x = uniform(glanceRng, 1.0, 2.5);
        g.target = {uniform(glanceRng) < 0.5 ? -x : x, uniform(glanceRng, -0.6, 0.6)};
        glances_.push_back(g);
        t += 2 * g.saccade + g.hold + uniform(glanceRng, 0.5, 2.5);
    }
    // Breathing: the head rises and grows a little with each breath (12–17 a minute).
    std::mt19937_64 breathRng(synthrandom::mix(seed, 0xB4EA));
    breathPeriod_ = uniform(breathRng, 3.5, 5.0);
    breathPhase_ = uniform(breathRng, 0, 2 * std::numbers::pi);
    breathRise_ = uniform(breathRng, 0.4, 0.9);
    breathScale_ = uniform(breathRng, 0.002, 0.004);
    // A few words (to the director, to oneself) in three clips of four: one utterance of 0.6–1.4 s anywhere in the clip.
    std::mt19937_64 talkRng(synthrandom::mix(seed, 0x7A1C));
    if (o.talk && uniform(talkRng) < 0.75)
        speech_ = planSpeech(talkRng, std::max(0.0, seconds - kEndAtRest), {0.0, std::max(0.0, seconds - 1.2)},
                             {0.6, 1.4}, {1e9, 1e9});
}

void NaturalMotion::apply(double t, SynthFrame& f) const
{
    for (const Blink& b : blinks_) {
        const double closed = b.closure(t);
        for (std::size_t lid : {kLidLeft, kLidRight})
            if (b.side < 0 || static_cast<std::size_t>(b.side) == lid)
                f.levels[lid] = std::max(f.levels[lid], closed);
    }
    speech_.apply(t, f.levels);
    f.gaze = {0, 0};
    for (const Glance& g : glances_) {
        const double u = t - g.start;
        if (u < 0 || u >= 2 * g.saccade + g.hold)
            continue;
        const double reach = u < g.saccade ? u / g.saccade : u < g.saccade + g.hold ? 1 : 1 - (u - g.saccade - g.hold) / g.saccade;
        f.gaze = g.target * reach;
    }
    const double breath = std::sin(2 * std::numbers::pi * t / breathPeriod_ + breathPhase_);
    f.pose.dy -= breathRise_ * breath;
    f.pose.scale *= 1 + breathScale_ * breath;
}

} // namespace coart
