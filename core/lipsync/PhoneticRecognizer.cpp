#include "core/lipsync/PhoneticRecognizer.h"

#include <algorithm>
#include <array>
#include <string_view>

namespace coart {

namespace {

// The gesture of one voiced frame; `rel` is its loudness against the clip's loud speech (dB, ≤ 0 mostly). The
// thresholds were searched on espeak-ng's speech against its own phoneme timing (tests/lipsync_eval.cpp, on its 20
// sentences: frame accuracy 39 % → 57 %, openness r 0.53), so they are tuned to a clean voice.
std::string_view gesture(const SpeechFrame& f, double rel)
{
    const double lowOverMid = f.lowDb - f.midDb;
    if (rel < -43 || (lowOverMid > 31 && rel < -25))
        return "M"; // lips shut: a stop's closure, or a nasal hum through the nose
    if (f.highDb > f.lowDb - 7.5 && f.zeroCrossings > 0.02)
        return "S"; // hiss between the teeth
    if (lowOverMid > 35 && f.centroidHz < 1150)
        return rel > -6 ? "AO" : "UW"; // weak F2: rounded lips
    if (rel > -1.7)
        return "AA"; // only the loudest vowels open wide
    return rel > -8.5 ? "EH" : "IH";
}

double loudSpeech(const SpeechInput& input)
{
    std::vector<double> voiced;
    size_t span = 0;
    for (const SpeechFrame& f : input.frames) {
        while (span < input.voice.size() && input.voice[span].end <= f.time)
            ++span;
        if (span < input.voice.size() && input.voice[span].start <= f.time)
            voiced.push_back(f.energyDb);
    }
    if (voiced.empty())
        return 0;
    const auto k = static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(voiced.size() - 1));
    std::nth_element(voiced.begin(), voiced.begin() + k, voiced.end());
    return voiced[static_cast<size_t>(k)];
}

} // namespace

PhoneTrack PhoneticRecognizer::recognize(const SpeechInput& input)
{
    const double peak = loudSpeech(input);
    const double half = kSpeechFrameStep / 2;
    PhoneTrack out;
    size_t span = 0;
    std::vector<std::string_view> labels;
    std::vector<double> times;
    // Label the frames of each span, smooth each label by the majority of its 5 neighbours (a 50 ms gesture is the
    // shortest a mouth makes), then runs of one label become one phone.
    const auto flush = [&] {
        for (size_t i = 0; i < labels.size(); ++i) {
            std::array<std::string_view, 5> window{};
            size_t n = 0;
            for (size_t j = i >= 2 ? i - 2 : 0; j <= std::min(labels.size() - 1, i + 2); ++j)
                window[n++] = labels[j];
            std::string_view best = labels[i];
            long bestCount = 0;
            for (size_t j = 0; j < n; ++j) {
                const long c = std::count(window.begin(), window.begin() + static_cast<std::ptrdiff_t>(n), window[j]);
                if (c > bestCount || (c == bestCount && window[j] == labels[i])) {
                    best = window[j];
                    bestCount = c;
                }
            }
            if (!out.empty() && out.back().phone == best && out.back().end >= times[i] - half - 1e-9)
                out.back().end = times[i] + half;
            else
                out.push_back({times[i] - half, times[i] + half, std::string(best)});
        }
        labels.clear();
        times.clear();
    };
    for (const SpeechFrame& f : input.frames) {
        while (span < input.voice.size() && input.voice[span].end <= f.time) {
            flush();
            ++span;
        }
        if (span == input.voice.size())
            break;
        if (f.time < input.voice[span].start)
            continue;
        labels.push_back(gesture(f, f.energyDb - peak));
        times.push_back(f.time);
    }
    flush();
    return out;
}

} // namespace coart
