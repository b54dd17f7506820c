#include "core/lipsync/MouthCueBuilder.h"

#include "core/lipsync/PhoneShapes.h"

#include <algorithm>
#include <cmath>

namespace coart {

namespace {

using S = MouthShape;

void mergeEqualNeighbours(MouthCueTrack& cues)
{
    MouthCueTrack out;
    for (const MouthCue& c : cues) {
        if (c.end <= c.start)
            continue;
        if (!out.empty() && out.back().shape == c.shape)
            out.back().end = c.end;
        else
            out.push_back(c);
    }
    cues = std::move(out);
}

// Each phone's drawing(s), with Ⓧ where no phone is.
MouthCueTrack rawCues(const PhoneTrack& phones, double start, double end)
{
    MouthCueTrack cues;
    double t = start;
    for (const TimedPhone& p : phones) {
        const double from = std::max(p.start, t), to = std::min(p.end, end);
        if (to <= from)
            continue;
        if (from > t)
            cues.push_back({t, from, S::X});
        const auto [first, second] = shapesOfPhone(p.phone);
        if (second) {
            const double turn = from + 0.6 * (to - from); // the glide's second target comes late
            cues.push_back({from, turn, first});
            cues.push_back({turn, to, *second});
        } else {
            cues.push_back({from, to, first});
        }
        t = to;
    }
    if (t < end)
        cues.push_back({t, end, S::X});
    mergeEqualNeighbours(cues);
    return cues;
}

} // namespace

MouthCueTrack MouthCueBuilder::build(const PhoneTrack& phones, double start, double end) const
{
    if (end <= start)
        return {};
    MouthCueTrack cues = rawCues(phones, start, end);
    // Short pauses inside speech: hold the shape before, or close early for a closure after.
    for (size_t i = 1; i + 1 < cues.size(); ++i)
        if (cues[i].shape == S::X && cues[i].end - cues[i].start < options_.bridge)
            cues[i].shape = cues[i + 1].shape == S::A ? S::A : cues[i - 1].shape;
    mergeEqualNeighbours(cues);
    // Anticipation: every boundary earlier, a closure's more; never before the boundary before it.
    for (size_t i = 1; i < cues.size(); ++i) {
        const double shift = options_.lead + (cues[i].shape == S::A ? options_.closureLead : 0.0);
        const double b = std::max(cues[i - 1].start, cues[i].start - shift);
        cues[i - 1].end = cues[i].start = b;
    }
    mergeEqualNeighbours(cues);
    // The shortest shape is one frame; closures are exempt. The shortest offender goes first, into the longer of
    // its neighbours that is not a closure (a closure keeps its own length).
    const double frame = options_.fps > 0 ? 1.0 / options_.fps : 0.0;
    while (cues.size() > 1) {
        size_t worst = cues.size();
        for (size_t i = 0; i < cues.size(); ++i)
            if (cues[i].shape != S::A && cues[i].end - cues[i].start < frame - 1e-9 &&
                (worst == cues.size() || cues[i].end - cues[i].start < cues[worst].end - cues[worst].start))
                worst = i;
        if (worst == cues.size())
            break;
        const auto length = [&](size_t i) { return cues[i].shape == S::A ? -1.0 : cues[i].end - cues[i].start; };
        const bool hasPrev = worst > 0, hasNext = worst + 1 < cues.size();
        const bool intoPrev = hasPrev && (!hasNext || length(worst - 1) >= length(worst + 1));
        if (intoPrev ? length(worst - 1) < 0 : length(worst + 1) < 0) {
            // Closures on both sides: the gap between them becomes closure too (the lips stay shut).
            cues[worst].shape = S::A;
        } else if (intoPrev) {
            cues[worst - 1].end = cues[worst].end;
            cues.erase(cues.begin() + static_cast<std::ptrdiff_t>(worst));
        } else {
            cues[worst + 1].start = cues[worst].start;
            cues.erase(cues.begin() + static_cast<std::ptrdiff_t>(worst));
        }
        mergeEqualNeighbours(cues);
    }
    for (MouthCue& c : cues) {
        c.shape = options_.shapes.map(c.shape);
        c.start = std::round(c.start * 100) / 100;
        c.end = std::round(c.end * 100) / 100;
    }
    cues.front().start = std::round(start * 100) / 100;
    mergeEqualNeighbours(cues);
    return cues;
}

} // namespace coart
