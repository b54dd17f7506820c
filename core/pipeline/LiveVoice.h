#pragma once
// LiveVoice — the performer's voice beside the live video (issue 25): the studio's live preview (its Voice option)
// and `coart lipsync --live` share it. Sound comes in through core/audio/LiveAudioSource (a microphone, a test tone
// or a file played in real time) on a thread of its own; every `updateSeconds` of new sound the mouth cues are made
// again with the lip-sync chain (core/lipsync/LipSync: voice activity → phonemes → cues), and a frame asks which
// mouth shape it shows.
//
// Incremental decoding: an update analyses only the last `windowSeconds` of sound, never the whole take, so its
// cost stays flat however long the performer talks. The first `settleSeconds` of that window are context only —
// the cues before them were settled by earlier updates (their sound was already in the middle of a window) and are
// kept as they are; the cues after are replaced. The cues of a long silence or a long take cost nothing more.
//
// One clock with the video (its frames' FrameStamp): the steady clock on which LiveSource stamps a frame's capture.
// Sample i of the sound was heard at origin + i / rate; the origin is the earliest of every chunk's arrival minus
// the sound heard until then (a chunk is never early, only late: the least late chunk tells the clock best) — a
// device's chunk arrives after its last sample, a file played in real time when its first sample is due. A
// frame captured at steady time T shows the voice at T − origin. A frame newer than the analysed sound (the
// analysis runs a few tens of ms behind) shows the newest cue: that is the latency compensation — the mouth
// answers the voice as soon as its cue exists, and the cue builder's lead (core/lipsync/MouthCueBuilder) draws a
// shape a little before its sound anyway. What each update waited for is measured (latencyMedian/latency95).
//
// A recorded voice (a video file's own sound, `LiveVoice(const AudioClip&)`) needs no listening: its cues are made
// once for the whole track, on the media clock the video's frames use (FrameStamp::time: container timestamps, a
// track that starts late included), so a cue at t lands on the frame shown at t whether the video plays in real
// time or frame by frame.
#include "core/audio/AudioClip.h"
#include "core/io/FrameSource.h"
#include "core/lipsync/LipSync.h"
#include "core/lipsync/MouthCue.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace coart {

class LiveAudioSource;

/// `into` up to `from`, then `newer` from `from` on (both contiguous cue tracks; shapes that meet are joined): how a
/// newer analysis of the last seconds replaces the older one.
void spliceCues(MouthCueTrack& into, const MouthCueTrack& newer, double from);
class PhoneRecognizer;

/// The lip-sync options of live listening: the phonetic recogniser, fast enough to run many times a second.
inline LipSyncOptions liveLipSyncOptions()
{
    LipSyncOptions o;
    o.recognizer = "phonetic";
    return o;
}

struct LiveVoiceOptions {
    LipSyncOptions lipSync = liveLipSyncOptions();
    double updateSeconds = 0.05; ///< cues made again after this much new sound
    double windowSeconds = 4.0;  ///< sound each update analyses (the newest)
    double settleSeconds = 1.0;  ///< the window's first seconds: context, their cues kept from before
    double keepSeconds = 60.0;   ///< cues kept for frames to look up (older ones are dropped: a stream runs for hours)
    /// GStreamer's start-up time allowed for a device (then "no microphone …").
    std::chrono::milliseconds startTimeout{3000};
};

/// Since the voice started. Latencies in ms; cpu in s of this voice's thread (reading and analysis; GStreamer's
/// own threads are not counted) per s of sound.
struct LiveVoiceStats {
    long long updates = 0;
    double heard = 0;                         ///< s of sound received
    double latencyMedian = 0, latency95 = 0;  ///< per update: the newest chunk + its wait + the analysis
    double cpuPerSecond = 0;
    bool ended = false;      ///< the source ended (a file played to its end) or failed
    std::string error;       ///< why it failed, naming the source; "" otherwise
};

class LiveVoice {
public:
    /// How many updates the latency median and 95th percentile are taken over (ten minutes at 0.1 s).
    static constexpr std::size_t kLatencyWindow = 6000;

    /// Listens to `spec` ("mic", "test" or a file played in real time: LiveAudioSource) on its own thread. Throws
    /// coart::Error before anything runs: "no microphone: …" within the start-up timeout, a file that cannot be
    /// played, naming it.
    explicit LiveVoice(const std::string& spec, LiveVoiceOptions options = {});
    /// A recorded voice: the cues of the whole `clip` at once, on the media clock (see the header comment). Kept, it
    /// hands over the whole clip at once (keepAudio, takeAudio).
    explicit LiveVoice(const AudioClip& clip, LiveVoiceOptions options = {});
    /// Stops listening and joins the thread.
    ~LiveVoice();
    LiveVoice(const LiveVoice&) = delete;
    LiveVoice& operator=(const LiveVoice&) = delete;

    /// The voice's time (s, 0 = its first sample) of a frame: its capture on the steady clock when listening, its
    /// media time for a recorded voice.
    double timeOf(const FrameStamp& stamp) const;
    /// The mouth shape a frame shown for `frameSeconds` draws (shapeForFrame at timeOf(stamp); the newest cue when
    /// the frame is newer than the analysed sound; Ⓧ before the voice and after its end). Thread-safe.
    MouthShape shapeFor(const FrameStamp& stamp, double frameSeconds) const;

    /// The cues of the last keepSeconds (all of them for a recorded voice), on the voice's clock.
    MouthCueTrack cues() const;
    /// Seconds of sound analysed into cues so far.
    double analysedUntil() const;
    LiveVoiceStats stats() const;
    /// Until the thread has ended (the source's end or error) or `timeout` passed; true when it ended.
    bool waitForEnd(std::chrono::milliseconds timeout) const;
    /// Listening to a live source (else a recorded voice).
    bool live() const { return live_; }
    const std::string& description() const { return description_; }

    /// Keeps the sound as it comes from now on (a take records it, `coart lipsync --live` writes its cues), or
    /// stops keeping it (what was kept and not taken is dropped).
    void keepAudio(bool on);
    /// The sound kept since the last call, `start` on the voice's clock (empty: nothing new).
    AudioClip takeAudio();

    /// Stops listening (no more sound, the cues stay); joins the thread.
    void stop();

private:
    void run();
    /// Makes the cues of the newest window and merges them into cues_ (the thread, holding no lock while analysing).
    void update(const std::vector<float>& window, double windowStart, double end);

    LiveVoiceOptions options_;
    std::string description_;
    std::unique_ptr<LiveAudioSource> source_;
    std::unique_ptr<PhoneRecognizer> recognizer_;
    bool live_ = false;
    int rate_ = 16000;
    std::thread thread_;
    std::atomic<bool> stopping_{false};

    mutable std::mutex mutex_;
    mutable std::condition_variable endedChanged_;
    MouthCueTrack cues_;       // contiguous from cuesFrom_ (older ones dropped) to analysed_
    double analysed_ = 0;      // s of sound the cues cover
    std::chrono::steady_clock::time_point origin_; // steady time of sample 0 (listening)
    bool hasOrigin_ = false;
    bool ended_ = false;
    std::string error_;
    long long updates_ = 0;
    double heard_ = 0, cpu_ = 0;
    std::deque<double> latencies_;
    bool keeping_ = false;
    AudioClip kept_;
    AudioClip recorded_; // a recorded voice's sound
};

} // namespace coart
