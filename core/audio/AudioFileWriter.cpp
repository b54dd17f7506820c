#include "core/audio/AudioFileWriter.h"

#include "core/Error.h"
#include "core/audio/FlacCodec.h"
#include "core/io/TextFile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <string>

namespace coart {

namespace {

void put(std::string& out, std::uint32_t v, int bytes)
{
    for (int i = 0; i < bytes; ++i)
        out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// RIFF/WAVE, one `fmt ` chunk (PCM, mono, 16 bits) and the `data` chunk, little-endian.
std::string wav(const AudioClip& clip)
{
    const auto dataBytes = static_cast<std::uint32_t>(clip.samples.size() * 2);
    const auto rate = static_cast<std::uint32_t>(clip.sampleRate);
    std::string out = "RIFF";
    put(out, 36 + dataBytes, 4);
    out += "WAVEfmt ";
    put(out, 16, 4);
    put(out, 1, 2); // PCM
    put(out, 1, 2); // mono
    put(out, rate, 4);
    put(out, rate * 2, 4); // bytes per second
    put(out, 2, 2);        // bytes per sample frame
    put(out, 16, 2);
    out += "data";
    put(out, dataBytes, 4);
    out.reserve(out.size() + dataBytes);
    for (const float s : clip.samples) {
        const long q = std::clamp(std::lrint(static_cast<double>(std::clamp(s, -1.0f, 1.0f)) * 32768.0), -32768L, 32767L);
        put(out, static_cast<std::uint32_t>(static_cast<std::uint16_t>(static_cast<std::int16_t>(q))), 2);
    }
    return out;
}

} // namespace

void writeAudioFile(const std::filesystem::path& path, const AudioClip& clip)
{
    if (clip.samples.empty() || clip.sampleRate <= 0)
        throw Error(path.string() + ": no sound to write");
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    std::string bytes;
    if (ext == ".wav") {
        bytes = wav(clip);
    } else if (ext == ".flac") {
        const std::vector<std::uint8_t> flac = encodeFlac(clip);
        bytes.assign(flac.begin(), flac.end());
    } else {
        throw Error(path.string() + ": write sound as .wav or .flac");
    }
    writeTextFileAtomic(path, bytes, "sound file");
}

} // namespace coart
