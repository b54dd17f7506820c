#include "core/lipsync/VoiceActivityDetector.h"

#include <algorithm>

namespace coart {

namespace {

double percentile(std::vector<double> v, double p)
{
    if (v.empty())
        return -120;
    const auto k = static_cast<std::ptrdiff_t>(p * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[static_cast<size_t>(k)];
}

} // namespace

double VoiceActivityDetector::threshold(const std::vector<SpeechFrame>& frames) const
{
    std::vector<double> all, loud;
    for (const SpeechFrame& f : frames) {
        all.push_back(f.energyDb);
        if (f.energyDb > options_.floorDb)
            loud.push_back(f.energyDb);
    }
    if (loud.empty())
        return options_.floorDb;
    return std::max({options_.floorDb, percentile(all, 0.10) + options_.noiseMarginDb,
                     percentile(loud, 0.95) - options_.belowPeakDb});
}

std::vector<VoiceSegment> VoiceActivityDetector::detect(const std::vector<SpeechFrame>& frames) const
{
    const double limit = threshold(frames);
    const double half = kSpeechFrameStep / 2;
    std::vector<VoiceSegment> spans;
    for (const SpeechFrame& f : frames) {
        if (f.energyDb <= limit)
            continue;
        if (!spans.empty() && f.time - half - spans.back().end <= options_.bridge)
            spans.back().end = f.time + half; // a short pause stays inside the span
        else
            spans.push_back({f.time - half, f.time + half});
    }
    std::erase_if(spans, [&](const VoiceSegment& s) { return s.end - s.start < options_.minSpeech; });
    return spans;
}

} // namespace coart
