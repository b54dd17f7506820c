#pragma once
// LiveAudioSource — sound as it comes, through GStreamer (the one live path for the CLI, the studio and the tests):
// "mic" is the default capture device (autoaudiosrc: PulseAudio or ALSA), "test" a live tone (audiotestsrc), and a
// file path plays that file in real time, as a microphone would deliver it. Chunks arrive as mono float at 16 kHz.
// A machine without a microphone gets a clear error within the start-up timeout, never a hang.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace coart {

class LiveAudioSource {
public:
    /// Starts capturing. Throws coart::Error: "no microphone …" when the capture device cannot start, naming the
    /// file when it cannot be played, or GStreamer's message otherwise.
    explicit LiveAudioSource(const std::string& spec, int sampleRate = 16000,
                             std::chrono::milliseconds startTimeout = std::chrono::milliseconds(3000));
    ~LiveAudioSource();
    LiveAudioSource(const LiveAudioSource&) = delete;
    LiveAudioSource& operator=(const LiveAudioSource&) = delete;

    /// Appends the next chunk to `samples`, waiting up to `timeout`; false at the end of the stream (a file played
    /// to its end). Throws coart::Error when the stream fails or stays silent past the timeout.
    bool read(std::vector<float>& samples, std::chrono::milliseconds timeout = std::chrono::milliseconds(2000));
    int sampleRate() const { return rate_; }
    const std::string& description() const { return spec_; }

private:
    struct Pipeline; // GStreamer's objects, kept out of this header
    std::unique_ptr<Pipeline> p_;
    std::string spec_;
    int rate_;
};

} // namespace coart
