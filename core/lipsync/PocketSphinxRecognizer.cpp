#include "core/lipsync/PocketSphinxRecognizer.h"

#include "core/Error.h"
#include "core/lipsync/PhoneShapes.h"

#include <pocketsphinx.h>
#include <sphinxbase/err.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <system_error>
#include <vector>

namespace coart {

namespace {

constexpr double kFrame = 0.01; // PocketSphinx's frame step
// All-phone decoding with the language weight of CMU's phoneme-recognition tutorial. Its beams (1e-20) cost 1.7 s
// of CPU per second of speech here; 1e-12 costs 0.45 s and gives the same phones — until the best path falls out of
// the beam, after which the rest of the utterance comes out as one long phone (1e-10 did that 0.3 s into a 4 s
// sentence). So: the narrow beam first, and the utterance again with a wider one (1e-15: 0.85 s, and it held that
// sentence) when a phone comes out impossibly long.
constexpr const char* kFastBeam = "1e-12";
constexpr const char* kCarefulBeam = "1e-15";
constexpr double kLongestPhone = 0.45; // s: no spoken phoneme lasts this long; a longer one means a lost path

} // namespace

struct PocketSphinxRecognizer::Decoder {
    cmd_ln_t* config = nullptr;
    ps_decoder_t* ps = nullptr;

    Decoder(const std::filesystem::path& modelDir, const char* beam)
    {
        const std::string hmm = (modelDir / "en-us").string(), phones = (modelDir / "en-us-phone.lm.bin").string();
        config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-allphone", phones.c_str(), "-backtrace",
                             "yes", "-beam", beam, "-pbeam", beam, "-lw", "2.0", "-logfn", "/dev/null", nullptr);
        if (config)
            ps = ps_init(config);
        if (!ps)
            throw Error(modelDir.string() + ": PocketSphinx could not load its model");
    }
    ~Decoder()
    {
        if (ps)
            ps_free(ps);
        if (config)
            cmd_ln_free_r(config);
    }
    Decoder(const Decoder&) = delete;
    Decoder& operator=(const Decoder&) = delete;

    /// The phones of one utterance, `offset` s being its first sample's time; false when the decoder failed.
    bool decode(const std::vector<int16_t>& pcm, double offset, PhoneTrack& out)
    {
        if (ps_start_utt(ps) < 0 || ps_process_raw(ps, pcm.data(), pcm.size(), FALSE, TRUE) < 0 || ps_end_utt(ps) < 0)
            return false;
        for (ps_seg_t* seg = ps_seg_iter(ps); seg; seg = ps_seg_next(seg)) {
            int sf = 0, ef = 0;
            ps_seg_frames(seg, &sf, &ef);
            const char* word = ps_seg_word(seg);
            out.push_back({offset + sf * kFrame, offset + (ef + 1) * kFrame, word ? word : "SIL"});
        }
        return true;
    }
};

PocketSphinxRecognizer::PocketSphinxRecognizer(const std::filesystem::path& modelDir) : modelDir_(modelDir)
{
    std::error_code ec;
    if (!std::filesystem::is_directory(modelDir / "en-us", ec) ||
        !std::filesystem::is_regular_file(modelDir / "en-us-phone.lm.bin", ec))
        throw Error(modelDir.string() + ": PocketSphinx's US-English model (en-us/, en-us-phone.lm.bin) is not "
                                        "there; install the Debian package pocketsphinx-en-us");
    err_set_logfp(nullptr); // its log goes to stderr by default, hundreds of lines per model
    fast_ = std::make_unique<Decoder>(modelDir, kFastBeam);
}

PocketSphinxRecognizer::~PocketSphinxRecognizer() = default;

PhoneTrack PocketSphinxRecognizer::recognize(const SpeechInput& input)
{
    const AudioClip& clip = input.clip;
    if (clip.sampleRate != 16000)
        throw Error(clip.source + ": PocketSphinx needs 16 kHz audio, this clip is " +
                    std::to_string(clip.sampleRate) + " Hz");
    constexpr double kPad = 0.15; // s of context either side of a span: the model wants silence around speech
    PhoneTrack out, heard;
    std::vector<int16_t> pcm;
    for (const VoiceSegment& v : input.voice) {
        const auto n = static_cast<long>(clip.samples.size());
        const long from = std::clamp(std::lround((v.start - kPad - clip.start) * 16000), 0L, n);
        const long to = std::clamp(std::lround((v.end + kPad - clip.start) * 16000), 0L, n);
        if (to - from < 1600) // under 0.1 s: nothing to recognise
            continue;
        pcm.resize(static_cast<size_t>(to - from));
        for (long i = from; i < to; ++i)
            pcm[static_cast<size_t>(i - from)] = static_cast<int16_t>(
                std::lround(std::clamp(clip.samples[static_cast<size_t>(i)], -1.0f, 1.0f) * 32767.0f));
        const double offset = clip.start + static_cast<double>(from) / 16000;
        heard.clear();
        bool ok = fast_->decode(pcm, offset, heard);
        // Within the span, silence longer than the detector's bridge cannot be (it would have split the span), and
        // no phoneme is that long: either means the narrow beam lost the path.
        const bool lost = std::any_of(heard.begin(), heard.end(), [&](const TimedPhone& p) {
            return std::min(p.end, v.end) - std::max(p.start, v.start) > kLongestPhone;
        });
        if (!ok || lost) {
            if (!careful_)
                careful_ = std::make_unique<Decoder>(modelDir_, kCarefulBeam);
            heard.clear();
            ok = careful_->decode(pcm, offset, heard);
        }
        if (!ok)
            throw Error(clip.source + ": PocketSphinx failed to decode the speech at " + std::to_string(v.start) + " s");
        for (TimedPhone& p : heard) {
            // Only inside the voice: the padding is there for the model's sake, and silence stays Ⓧ.
            p.start = std::max(p.start, v.start);
            p.end = std::min(p.end, v.end);
            if (p.end > p.start && !isSilencePhone(p.phone))
                out.push_back(std::move(p));
        }
    }
    return out;
}

} // namespace coart
