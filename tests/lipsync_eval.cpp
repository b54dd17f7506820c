// lipsync_eval — the lip-sync figures of docs/lipsync.md: espeak-ng speaks English sentences with known phoneme
// timing; each recogniser's cues are compared with the cues of the true phonemes (the same MouthCueBuilder rules):
// shape accuracy per frame at --fps, the correlation of the frames' openness (the table below) with the truth's, the
// boundary error (ms from each true shape change to the nearest recognised
// one), and speed (seconds of audio per second of processing, one thread, on a clip of --seconds).
//
//   lipsync_eval [--fps 24] [--seconds 60] [--recognizer phonetic|pocketsphinx|both|baseline] [--lead S]
//                [--dialog] [--confusion] [--keep DIR]
//   lipsync_eval --video CLIP.mp4 [--recognizer ...]
// The second form measures against a real talking face: the correlation of the cues' openness per frame (X/A 0,
// B 0.25, C 0.6, D 1, E 0.5, F 0.3, G 0.2, H 0.45) with the inner-lip distance of dlib's 68 landmarks (over the
// eye distance), at lag 0 and at the best lag within ±0.4 s (positive: the lips lead the cues).
#include "core/audio/AudioDecoder.h"
#include "core/face/FaceLandmarker.h"
#include "core/io/FrameSource.h"
#include "core/lipsync/LipSync.h"
#include "tests/support/EspeakSpeech.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <unistd.h>

using namespace coart;

namespace {

// Harvard sentences (IEEE 1969), phonetically balanced, as speech tests use them.
const std::vector<std::string> kSentences{
    "The birch canoe slid on the smooth planks.",
    "Glue the sheet to the dark blue background.",
    "It's easy to tell the depth of a well.",
    "These days a chicken leg is a rare dish.",
    "Rice is often served in round bowls.",
    "The juice of lemons makes fine punch.",
    "The box was thrown beside the parked truck.",
    "The hogs were fed chopped corn and garbage.",
    "Four hours of steady work faced us.",
    "A large size in stockings is hard to sell.",
    "The boy was there when the sun rose.",
    "A rod is used to catch pink salmon.",
    "The source of the huge river is the clear spring.",
    "Kick the ball straight and follow through.",
    "Help the woman get back to her feet.",
    "A pot of tea helps to pass the evening.",
    "Smoky fires lack flame and heat.",
    "The soft cushion broke the man's fall.",
    "The salt breeze came across from the sea.",
    "The girl at the booth sold fifty bonds.",
};

// The floor any recogniser must beat: the voice activity alone, every voiced span one Ⓑ (teeth together, the most
// frequent shape), silence Ⓧ.
class VoiceOnlyBaseline : public PhoneRecognizer {
public:
    PhoneTrack recognize(const SpeechInput& input) override
    {
        PhoneTrack out;
        for (const VoiceSegment& v : input.voice)
            out.push_back({v.start, v.end, "IH"});
        return out;
    }
    std::string name() const override { return "voice-only"; }
};

struct Score {
    double frames = 0, correct = 0;
    double confusion[9][9] = {}; ///< [true][recognised] frames
    std::vector<double> trueOpen, heardOpen; ///< per frame, shapeOpenness
    std::vector<double> boundaryMs;
    double audio = 0, seconds = 0;
};

std::vector<double> boundaries(const MouthCueTrack& cues)
{
    std::vector<double> b;
    for (size_t i = 1; i < cues.size(); ++i)
        b.push_back(cues[i].start);
    return b;
}

void compare(const MouthCueTrack& truth, const MouthCueTrack& heard, double fps, Score& s)
{
    const double end = truth.empty() ? 0 : truth.back().end;
    for (double t = 0.5 / fps; t < end; t += 1 / fps) {
        const MouthShape want = shapeForFrame(truth, t, 1 / fps), got = shapeForFrame(heard, t, 1 / fps);
        s.frames += 1;
        s.correct += want == got;
        s.confusion[static_cast<int>(want)][static_cast<int>(got)] += 1;
        s.trueOpen.push_back(shapeOpenness(want));
        s.heardOpen.push_back(shapeOpenness(got));
    }
    const std::vector<double> mine = boundaries(heard);
    for (const double b : boundaries(truth)) {
        double best = 1e9;
        for (const double m : mine)
            best = std::min(best, std::abs(m - b));
        if (!mine.empty())
            s.boundaryMs.push_back(best * 1000);
    }
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

double pearson(const std::vector<double>& a, const std::vector<double>& b)
{
    const size_t n = std::min(a.size(), b.size());
    double ma = 0, mb = 0;
    for (size_t i = 0; i < n; ++i) {
        ma += a[i];
        mb += b[i];
    }
    ma /= static_cast<double>(n);
    mb /= static_cast<double>(n);
    double ab = 0, aa = 0, bb = 0;
    for (size_t i = 0; i < n; ++i) {
        ab += (a[i] - ma) * (b[i] - mb);
        aa += (a[i] - ma) * (a[i] - ma);
        bb += (b[i] - mb) * (b[i] - mb);
    }
    return aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0.0;
}

// The inner-lip opening of each frame over the eye distance (NaN where no face was found).
std::vector<double> lipOpening(const std::string& video, double& fps)
{
    auto source = openFrameSource(video);
    fps = source->fps() > 0 ? source->fps() : 25;
    FaceLandmarker landmarker;
    std::vector<double> out;
    cv::Mat frame, grey;
    while (source->read(frame)) {
        cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
        const auto faces = landmarker.detect(grey);
        if (faces.empty()) {
            out.push_back(std::nan(""));
            continue;
        }
        const auto p = landmarker.fit(grey, faces.front().box);
        const double eyes = cv::norm((p[36] + p[39]) * 0.5 - (p[42] + p[45]) * 0.5);
        // Inner lips: 61-63 on top, 67-65 below.
        const double open = (cv::norm(p[61] - p[67]) + cv::norm(p[62] - p[66]) + cv::norm(p[63] - p[65])) / 3;
        out.push_back(eyes > 0 ? open / eyes : std::nan(""));
    }
    return out;
}

int correlateWithVideo(const std::string& video, const std::vector<std::string>& names, double lead)
{
    double fps = 25;
    const std::vector<double> lips = lipOpening(video, fps);
    const AudioClip clip = decodeAudio(video);
    std::printf("%s: %zu frames at %.2f fps, %.2f s of audio starting at %.3f s\n", video.c_str(), lips.size(), fps,
                clip.duration(), clip.start);
    for (const std::string& name : names) {
        LipSyncOptions o;
        o.recognizer = name;
        o.cues.fps = fps;
        o.cues.lead = lead;
        const LipSyncResult r = lipSync(clip, o);
        std::vector<double> open(lips.size());
        for (size_t i = 0; i < lips.size(); ++i)
            open[i] = shapeOpenness(shapeForFrame(r.cues, static_cast<double>(i) / fps, 1 / fps));
        double best = -2;
        int bestLag = 0;
        double atZero = 0;
        const int maxLag = static_cast<int>(0.4 * fps);
        for (int lag = -maxLag; lag <= maxLag; ++lag) {
            std::vector<double> a, b; // lips at frame i, cues at frame i + lag
            for (size_t i = 0; i < lips.size(); ++i) {
                const long j = static_cast<long>(i) + lag;
                if (j >= 0 && j < static_cast<long>(open.size()) && !std::isnan(lips[i])) {
                    a.push_back(lips[i]);
                    b.push_back(open[static_cast<size_t>(j)]);
                }
            }
            const double c = pearson(a, b);
            if (lag == 0)
                atZero = c;
            if (c > best) {
                best = c;
                bestLag = lag;
            }
        }
        std::printf("%-12s lead %.2f s: r at lag 0 %.2f; best r %.2f at lag %+d frames (%+.0f ms); %zu cues\n",
                    name.c_str(), lead, atZero, best, bestLag, 1000.0 * bestLag / fps, r.cues.size());
    }
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    double fps = 24, seconds = 60;
    std::string which = "both", keep, video;
    double lead = MouthCueOptions{}.lead;
    bool useDialog = false, confusion = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto value = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
        if (a == "--fps")
            fps = std::stod(value());
        else if (a == "--seconds")
            seconds = std::stod(value());
        else if (a == "--recognizer")
            which = value();
        else if (a == "--dialog")
            useDialog = true;
        else if (a == "--confusion")
            confusion = true;
        else if (a == "--video")
            video = value();
        else if (a == "--lead")
            lead = std::stod(value());
        else if (a == "--keep")
            keep = value();
        else {
            std::cerr << "usage: lipsync_eval [--fps 24] [--seconds 60] [--recognizer phonetic|pocketsphinx|both|baseline] "
                         "[--lead S] [--dialog] [--confusion] [--keep DIR] [--video CLIP]\n";
            return 2;
        }
    }
    try {
        std::vector<std::string> names;
        if (which == "both" || which == "phonetic")
            names.push_back("phonetic");
        if (which == "both" || which == "pocketsphinx")
            names.push_back("pocketsphinx");
        if (which == "baseline")
            names.push_back("voice-only");
        if (!video.empty())
            return correlateWithVideo(video, names, lead);
        const std::filesystem::path dir =
            keep.empty() ? std::filesystem::temp_directory_path() / ("lipsync_eval_" + std::to_string(getpid()))
                         : std::filesystem::path(keep);
        std::filesystem::create_directories(dir);
        LipSyncOptions options;
        options.cues.fps = fps;
        options.cues.lead = lead;
        const MouthCueBuilder builder(options.cues);
        // Accuracy: each sentence on its own, with half a second of silence before it.
        std::vector<std::pair<test::Speech, AudioClip>> speech;
        for (size_t i = 0; i < kSentences.size(); ++i) {
            const auto wav = dir / ("sentence" + std::to_string(i) + ".wav");
            test::Speech s = test::speakToWav(kSentences[i], wav, 160, 0.5);
            speech.emplace_back(std::move(s), decodeAudio(wav));
        }
        // Speed: the sentences one after another up to --seconds.
        std::string longText;
        while (longText.size() < seconds * 15) // ~15 characters a second at 160 words a minute
            for (const std::string& s : kSentences)
                longText += s + " ";
        const auto longWav = dir / "long.wav";
        test::speakToWav(longText, longWav, 160);
        AudioClip longClip = decodeAudio(longWav);
        longClip.samples.resize(std::min(longClip.samples.size(), static_cast<size_t>(seconds * longClip.sampleRate)));
        std::printf("%zu sentences, %.1f s of speech; speed on a %.1f s clip; frames at %.0f fps\n", speech.size(),
                    [&] {
                        double d = 0;
                        for (const auto& [s, c] : speech)
                            d += c.duration();
                        return d;
                    }(),
                    longClip.duration(), fps);
        for (const std::string& name : names) {
            options.recognizer = name;
            const auto load = std::chrono::steady_clock::now();
            const std::unique_ptr<PhoneRecognizer> recognizer =
                name == "voice-only" ? std::make_unique<VoiceOnlyBaseline>() : makePhoneRecognizer(name);
            const double loadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - load).count();
            Score score;
            for (size_t i = 0; i < speech.size(); ++i) {
                const auto& [s, clip] = speech[i];
                options.dialog = useDialog ? kSentences[i] : std::string();
                const LipSyncResult r = lipSync(clip, *recognizer, options);
                compare(builder.build(s.phones, 0, r.duration), r.cues, fps, score);
            }
            options.dialog.clear();
            // Speed in CPU time of this (single-threaded) process, so other work on a shared machine does not count.
            const std::clock_t cpu = std::clock();
            const auto begin = std::chrono::steady_clock::now();
            lipSync(longClip, *recognizer, options);
            const double run = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            const double cpuSeconds = static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
            std::printf("%-12s shape accuracy %.1f %% of %.0f frames; openness r %.2f; boundary error median %.0f ms; "
                        "speed %.1fx real time on one core (%.2f s CPU, %.2f s wall for %.1f s; model load %.2f s)\n",
                        name.c_str(), 100 * score.correct / std::max(1.0, score.frames), score.frames,
                        pearson(score.trueOpen, score.heardOpen), median(score.boundaryMs), longClip.duration() / std::max(cpuSeconds, 1e-6), cpuSeconds, run,
                        longClip.duration(), loadSeconds);
            if (confusion) {
                std::printf("  true \\ recognised  A    B    C    D    E    F    G    H    X\n");
                for (int t = 0; t < 9; ++t) {
                    std::printf("  %c                ", shapeLetter(kMouthShapes[static_cast<size_t>(t)]));
                    for (int g = 0; g < 9; ++g)
                        std::printf("%5.0f", score.confusion[t][g]);
                    std::printf("\n");
                }
            }
        }
        if (keep.empty())
            std::filesystem::remove_all(dir);
    } catch (const std::exception& e) {
        std::cerr << "lipsync_eval: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
