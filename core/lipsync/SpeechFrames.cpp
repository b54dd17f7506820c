#include "core/lipsync/SpeechFrames.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>

namespace coart {

namespace {

double toDb(double power) { return 10.0 * std::log10(power + 1e-12); }

} // namespace

std::vector<SpeechFrame> speechFrames(const AudioClip& clip)
{
    std::vector<SpeechFrame> out;
    if (clip.samples.empty() || clip.sampleRate <= 0)
        return out;
    const int rate = clip.sampleRate;
    const int hop = std::max(1, static_cast<int>(std::lround(kSpeechFrameStep * rate)));
    const int window = static_cast<int>(std::lround(0.032 * rate));
    const int fftSize = cv::getOptimalDFTSize(window);
    std::vector<float> hann(static_cast<size_t>(window));
    for (int i = 0; i < window; ++i)
        hann[static_cast<size_t>(i)] = static_cast<float>(0.5 - 0.5 * std::cos(2 * CV_PI * i / (window - 1)));
    const double binHz = static_cast<double>(rate) / fftSize;
    const auto bin = [&](double hz) { return std::clamp(static_cast<int>(hz / binHz), 0, fftSize / 2); };
    const int b100 = bin(100), b900 = bin(900), b2500 = bin(2500), b8000 = bin(8000);
    const auto n = static_cast<int>(clip.samples.size());
    cv::Mat in(1, fftSize, CV_32F), spectrum;
    for (int centre = hop / 2; centre < n; centre += hop) {
        SpeechFrame f;
        f.time = clip.start + static_cast<double>(centre) / rate;
        in.setTo(0);
        auto* x = in.ptr<float>();
        double power = 0;
        int crossings = 0;
        float previous = 0;
        for (int i = 0; i < window; ++i) {
            const int at = centre - window / 2 + i;
            const float v = at >= 0 && at < n ? clip.samples[static_cast<size_t>(at)] : 0.0f;
            power += static_cast<double>(v) * v;
            crossings += (v >= 0) != (previous >= 0);
            previous = v;
            x[i] = v * hann[static_cast<size_t>(i)];
        }
        f.energyDb = std::max(-120.0, toDb(power / window));
        f.zeroCrossings = static_cast<double>(crossings) / window;
        cv::dft(in, spectrum, cv::DFT_COMPLEX_OUTPUT);
        const auto* c = spectrum.ptr<cv::Vec2f>();
        double low = 0, mid = 0, high = 0, total = 0, weighted = 0;
        for (int k = b100; k < b8000; ++k) {
            const double p = static_cast<double>(c[k][0]) * c[k][0] + static_cast<double>(c[k][1]) * c[k][1];
            (k < b900 ? low : k < b2500 ? mid : high) += p;
            total += p;
            weighted += p * k * binHz;
        }
        const double norm = 1.0 / (static_cast<double>(fftSize) * window); // per-sample power, like energyDb
        f.lowDb = toDb(low * norm);
        f.midDb = toDb(mid * norm);
        f.highDb = toDb(high * norm);
        f.centroidHz = total > 0 ? weighted / total : 0;
        out.push_back(f);
    }
    return out;
}

} // namespace coart
