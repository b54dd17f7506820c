#include "core/train/OpeningCalibration.h"

#include "core/model/SpeechGesture.h"

#include <algorithm>
#include <cmath>

namespace coart {

namespace {

// An opening is the inner-lip gap over the eye distance: dlib's points on a still face move it by about 0.005, so
// a neutral clip that is stiller than that (a synthetic one, a photograph) still gets this much noise.
constexpr double kNoiseFloor = 0.005;
constexpr int kMinNeutralFrames = 3;

double median(std::vector<double> v)
{
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

double quantile(std::vector<double> v, double q)
{
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
}

bool usable(const TrainingClip& c, std::size_t f)
{
    return f < c.mouthOpening.size() && std::isfinite(c.mouthOpening[f]) && (c.found.empty() || c.found[f]);
}

// The widest opening over a bounded range, each frame the median of itself and its neighbours in the range.
double widestOver(const TrainingClip& c, FrameRange r)
{
    double widest = -1;
    for (int f = r.first; f <= r.last; ++f) {
        std::vector<double> near;
        for (int g = std::max(r.first, f - 1); g <= std::min(r.last, f + 1); ++g)
            if (usable(c, static_cast<std::size_t>(g)))
                near.push_back(c.mouthOpening[static_cast<std::size_t>(g)]);
        if (!near.empty())
            widest = std::max(widest, median(near));
    }
    return widest;
}

} // namespace

bool opensTheMouth(const FaceTemplate& t, int m)
{
    const std::string& name = t.muscles[static_cast<std::size_t>(m)].name;
    return isLipsApartMuscle(name) || isJawDropMuscle(name);
}

double clipOpening(const TrainingClip& c, std::size_t f)
{
    return usable(c, f) ? c.mouthOpening[f] : std::numeric_limits<double>::quiet_NaN();
}

OpeningRest openingAtRest(const std::vector<TrainingClip>& clips)
{
    std::vector<double> rest;
    for (const TrainingClip& c : clips)
        if (c.gesture == "neutral")
            for (std::size_t f = 0; f < c.frames.size(); ++f)
                if (usable(c, f))
                    rest.push_back(c.mouthOpening[f]);
    OpeningRest out;
    if (rest.size() < static_cast<std::size_t>(kMinNeutralFrames))
        return out;
    out.rest = median(rest);
    std::vector<double> deviation;
    for (double o : rest)
        deviation.push_back(std::abs(o - out.rest));
    out.noise = std::max(kNoiseFloor, 1.4826 * median(deviation));
    return out;
}

OpeningCalibrationResult calibrateOpening(const FaceTemplate& t, const std::vector<TrainingClip>& clips,
                                          const std::vector<TrainedFrames>& trained)
{
    OpeningCalibrationResult out;
    const OpeningRest lips = openingAtRest(clips);
    if (!lips.measured()) {
        bool any = false;
        for (const TrainingClip& c : clips)
            for (std::size_t f = 0; c.gesture == "neutral" && f < c.frames.size(); ++f)
                any = any || usable(c, f);
        out.report = {{"not_calibrated", !any ? "the aligner gives no landmarks to measure the lips on"
                                              : "fewer than 3 neutral frames with landmarks"}};
        return out;
    }
    MouthCalibration& cal = out.calibration;
    cal.rest = lips.rest;
    cal.noise = lips.noise;
    const double closed = lips.closed();
    nlohmann::json muscles = nlohmann::json::array(), skipped = nlohmann::json::array(),
                   explained = nlohmann::json::array();
    // The regions of the lips and the jaw: only their other muscles explain an opening, by co-articulating with
    // them (paper §5.1.1). A gesture elsewhere (a brow raise) leaves the lips alone, and the words a natural clip
    // of it carries (issue 28) would otherwise be taken for what the brows do to the mouth.
    std::vector<int> mouthRegions;
    for (int m = 0; m < static_cast<int>(t.muscles.size()); ++m)
        if (opensTheMouth(t, m))
            mouthRegions.push_back(t.regionOfMuscle(m));
    for (int m = 0; m < static_cast<int>(t.muscles.size()); ++m) {
        if (!opensTheMouth(t, m)) {
            if (std::find(mouthRegions.begin(), mouthRegions.end(), t.regionOfMuscle(m)) == mouthRegions.end())
                continue;
            // What another gesture does to the inner lips at its full actuation (a smile stretches them apart).
            double widest = -1;
            std::string from;
            for (const TrainedFrames& e : trained)
                if (e.clip < clips.size() && std::find(e.muscles.begin(), e.muscles.end(), m) != e.muscles.end())
                    if (const double w = widestOver(clips[e.clip], e.range); w > widest) {
                        widest = w;
                        from = clips[e.clip].name;
                    }
            if (widest > closed) {
                cal.explained.push_back({m, widest});
                explained.push_back({{"muscle", t.muscles[static_cast<std::size_t>(m)].name}, {"full", widest}, {"clip", from}});
            }
            continue;
        }
        double full = -1, speech = -1;
        std::string from;
        for (const TrainedFrames& e : trained) {
            if (std::find(e.muscles.begin(), e.muscles.end(), m) == e.muscles.end() || e.clip >= clips.size())
                continue;
            const TrainingClip& c = clips[e.clip];
            if (c.gesture == kSpeechGesture) {
                std::vector<double> o;
                for (std::size_t f = 0; f < c.frames.size(); ++f)
                    if (usable(c, f))
                        o.push_back(c.mouthOpening[f]);
                if (!o.empty() && quantile(o, 0.95) > speech)
                    speech = quantile(o, 0.95);
            } else if (const double w = widestOver(c, e.range); w > full) {
                full = w;
                from = c.name;
            }
        }
        if (full < 0 && speech >= 0) {
            full = speech;
            from = kSpeechGesture;
        }
        const std::string& name = t.muscles[static_cast<std::size_t>(m)].name;
        if (full < 0)
            continue; // the session does not train it
        if (!(full > closed)) {
            skipped.push_back({{"muscle", name}, {"full", full},
                               {"reason", "its widest trained frame does not open the lips past their rest"}});
            continue;
        }
        cal.muscles.push_back({m, full});
        muscles.push_back({{"muscle", name}, {"full", full}, {"clip", from}});
    }
    out.report = {{"rest", cal.rest}, {"noise", cal.noise}, {"muscles", muscles}, {"explained", explained}};
    if (!skipped.empty())
        out.report["skipped"] = skipped;
    if (!cal.calibrated()) {
        out.report["not_calibrated"] = "no trained gesture opens the mouth past its rest";
        cal = MouthCalibration{};
    }
    return out;
}

} // namespace coart
