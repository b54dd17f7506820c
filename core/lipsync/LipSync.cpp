#include "core/lipsync/LipSync.h"

#include "core/lipsync/DialogAligner.h"
#include "core/lipsync/PocketSphinxRecognizer.h"

namespace coart {

LipSyncResult lipSync(const AudioClip& clip, const LipSyncOptions& options)
{
    const auto recognizer = makePhoneRecognizer(options.recognizer);
    return lipSync(clip, *recognizer, options);
}

LipSyncResult lipSync(const AudioClip& clip, PhoneRecognizer& recognizer, const LipSyncOptions& options)
{
    LipSyncResult r;
    const std::vector<SpeechFrame> frames = speechFrames(clip);
    r.voice = VoiceActivityDetector(options.voice).detect(frames);
    r.phones = recognizer.recognize({clip, frames, r.voice});
    if (!options.dialog.empty()) {
        const DialogAligner aligner(kPocketSphinxModelDir / "cmudict-en-us.dict");
        r.unknownWords = aligner.unknownWords(options.dialog);
        r.phones = aligner.align(r.phones, options.dialog, frames);
    }
    r.duration = clip.end();
    r.cues = MouthCueBuilder(options.cues).build(r.phones, 0.0, r.duration);
    return r;
}

} // namespace coart
