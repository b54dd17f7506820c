#include "core/analyze/BehaviourMetrics.h"

#include "core/analyze/Evaluation.h"
#include "core/model/SpeechGesture.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coart {

namespace {

std::vector<std::size_t> gestureMuscles(const FaceTemplate& t, const char* name)
{
    std::vector<std::size_t> out;
    const int g = t.gestureIndex(name);
    if (g >= 0)
        for (int m : t.gestures[static_cast<std::size_t>(g)].muscles)
            out.push_back(static_cast<std::size_t>(m));
    return out;
}

double strongest(const std::vector<double>& levels, const std::vector<std::size_t>& muscles)
{
    double v = 0;
    for (std::size_t m : muscles)
        v = std::max(v, levels[m]);
    return v;
}

double mean(const std::vector<double>& levels, const std::vector<std::size_t>& muscles)
{
    double v = 0;
    for (std::size_t m : muscles)
        v += levels[m];
    return muscles.empty() ? 0 : v / double(muscles.size());
}

} // namespace

double pearsonR(const std::vector<double>& a, const std::vector<double>& b)
{
    if (a.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const double n = double(a.size());
    double ma = 0, mb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        ma += a[i] / n;
        mb += b[i] / n;
    }
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : std::numeric_limits<double>::quiet_NaN();
}

namespace {

// The speech muscles (SpeechGesture.h) of the mouth regions (the lips) and of the chin (the jaw).
struct SpeechMuscles {
    std::vector<std::size_t> lips, jaw, all;
};
SpeechMuscles splitSpeechMuscles(const FaceTemplate& t)
{
    SpeechMuscles m;
    for (int s : speechMuscles(t)) {
        const int r = t.regionOfMuscle(s);
        const bool chin = r >= 0 && t.regions[static_cast<std::size_t>(r)].name == "chin";
        (chin ? m.jaw : m.lips).push_back(static_cast<std::size_t>(s));
        m.all.push_back(static_cast<std::size_t>(s));
    }
    return m;
}

BlinkMetrics blinkMetrics(const std::vector<std::size_t>& lids, const std::vector<std::vector<double>>& predicted,
                          const std::vector<std::vector<double>>& truth)
{
    BlinkMetrics b;
    if (lids.size() < 2)
        return b;
    const std::size_t n = truth.size();
    double closureSum = 0;
    for (std::size_t f = 0; f < n;) {
        // A blink closes every lid (a wink, one lid alone, is not counted).
        auto closing = [&](std::size_t i) {
            return std::all_of(lids.begin(), lids.end(), [&](std::size_t m) { return truth[i][m] > kBlinkLevel; });
        };
        if (!closing(f)) {
            ++f;
            continue;
        }
        std::size_t end = f;
        while (end < n && closing(end))
            ++end;
        std::size_t shut = f;
        for (std::size_t i = f; i < end; ++i)
            if (mean(truth[i], lids) > mean(truth[shut], lids))
                shut = i;
        // The character's lids may close a frame early or late (smoothing, the classifier's gate).
        bool both = false, any = false;
        for (std::size_t i = f > 0 ? f - 1 : 0; i < std::min(n, end + 1); ++i) {
            std::size_t seen = 0;
            for (std::size_t m : lids)
                seen += predicted[i][m] > kPredictedNeutralLevel;
            both = both || seen == lids.size();
            any = any || seen > 0;
        }
        ++b.blinks;
        b.bothEyes += both;
        b.anyEye += any;
        if (mean(truth[shut], lids) >= kFullBlink) {
            ++b.full;
            closureSum += mean(predicted[shut], lids);
        }
        f = end;
    }
    b.levelAtClosure = b.full ? closureSum / b.full : 0;
    return b;
}

} // namespace

BehaviourMetrics evaluateBehaviour(const FaceTemplate& t, const std::vector<std::vector<double>>& predicted,
                                   const std::vector<std::vector<double>>& truth)
{
    BehaviourMetrics m;
    m.blinks = blinkMetrics(gestureMuscles(t, "eye-blink"), predicted, truth);
    const std::vector<std::size_t> smile = gestureMuscles(t, "smile");
    const SpeechMuscles sm = splitSpeechMuscles(t);
    const std::vector<std::size_t>&lips = sm.lips, &jaw = sm.jaw, &speech = sm.all;
    std::vector<double> lipsTrue, lipsPredicted, jawTrue, jawPredicted;
    for (std::size_t f = 0; f < truth.size(); ++f) {
        if (!speech.empty() && strongest(truth[f], speech) >= kTrueNeutralLevel &&
            strongest(truth[f], smile) < kTrueNeutralLevel) {
            const double s = strongest(predicted[f], smile);
            ++m.talking.frames;
            m.talking.smileMean += s;
            m.talking.smileMax = std::max(m.talking.smileMax, s);
            m.talking.smileFrames += s > kPredictedNeutralLevel;
            if (strongest(truth[f], speech) >= kActiveLevel) {
                ++m.talking.open;
                m.talking.openSeen += strongest(predicted[f], speech) > kPredictedNeutralLevel;
            }
        }
        lipsTrue.push_back(mean(truth[f], lips));
        lipsPredicted.push_back(mean(predicted[f], lips));
        jawTrue.push_back(mean(truth[f], jaw));
        jawPredicted.push_back(mean(predicted[f], jaw));
    }
    if (m.talking.frames)
        m.talking.smileMean /= m.talking.frames;
    m.lipsApartR = lips.empty() ? 0 : pearsonR(lipsPredicted, lipsTrue);
    m.jawDropR = jaw.empty() ? 0 : pearsonR(jawPredicted, jawTrue);
    return m;
}

OpeningAgreement lipsAgainstOpening(const FaceTemplate& t, const std::vector<CurveFrame>& frames)
{
    const SpeechMuscles sm = splitSpeechMuscles(t);
    std::vector<double> opening, lips, jaw;
    for (const CurveFrame& f : frames)
        if (std::isfinite(f.mouthOpening) && f.analysis.levels.size() == t.muscles.size()) {
            opening.push_back(f.mouthOpening);
            lips.push_back(mean(f.analysis.levels, sm.lips));
            jaw.push_back(mean(f.analysis.levels, sm.jaw));
        }
    OpeningAgreement a;
    a.frames = static_cast<int>(opening.size());
    a.lipsR = pearsonR(lips, opening);
    a.jawR = pearsonR(jaw, opening);
    return a;
}

nlohmann::json behaviourToJson(const BehaviourMetrics& m)
{
    auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    const BlinkMetrics& b = m.blinks;
    return {{"blinks",
             {{"count", b.blinks},
              {"full", b.full},
              {"both_eyes", b.blinks ? double(b.bothEyes) / b.blinks : 1.0},
              {"any_eye", b.blinks ? double(b.anyEye) / b.blinks : 1.0},
              {"level_at_closure", b.levelAtClosure}}},
            {"talking",
             {{"frames", m.talking.frames},
              {"smile_mean", m.talking.smileMean},
              {"smile_max", m.talking.smileMax},
              {"smile_frames", m.talking.smileFrames},
              {"open_frames", m.talking.open},
              {"open_seen", m.talking.open ? double(m.talking.openSeen) / m.talking.open : 1.0}}},
            {"lips_apart_r", number(m.lipsApartR)},
            {"jaw_drop_r", number(m.jawDropR)}};
}

} // namespace coart
