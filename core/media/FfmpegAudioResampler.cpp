// AudioResampler's work in the media plugin (core/audio/AudioResampler.h for what it does).
#include "core/media/FfmpegAudio.h"

#include "core/Error.h"
#include "core/media/FfmpegHandles.h"

extern "C" {
#include <libavutil/channel_layout.h>
}

#include <string>

namespace coart::media {

AudioClip resampleWithFfmpeg(const AudioClip& clip, int rate)
{
    AVChannelLayout mono = AV_CHANNEL_LAYOUT_MONO;
    SwrContext* raw = nullptr;
    const int r = swr_alloc_set_opts2(&raw, &mono, AV_SAMPLE_FMT_FLT, rate, &mono, AV_SAMPLE_FMT_FLT, clip.sampleRate,
                                      0, nullptr);
    ffmpeg::Resampler swr(raw);
    if (r < 0 || swr_init(swr.get()) < 0)
        throw Error(clip.source + ": cannot resample " + std::to_string(clip.sampleRate) + " Hz to " +
                    std::to_string(rate) + " Hz");
    AudioClip out{{}, rate, clip.start, clip.source};
    const int inCount = static_cast<int>(clip.samples.size());
    out.samples.resize(static_cast<std::size_t>(swr_get_out_samples(swr.get(), inCount)) + 64);
    const auto* in = reinterpret_cast<const std::uint8_t*>(clip.samples.data());
    auto* o = reinterpret_cast<std::uint8_t*>(out.samples.data());
    int made = swr_convert(swr.get(), &o, static_cast<int>(out.samples.size()), &in, inCount);
    if (made < 0)
        throw Error(clip.source + ": resampling failed (" + ffmpeg::errorText(made) + ")");
    // The resampler's delay: flush what it still holds.
    auto* tail = reinterpret_cast<std::uint8_t*>(out.samples.data() + made);
    const int more = swr_convert(swr.get(), &tail, static_cast<int>(out.samples.size()) - made, nullptr, 0);
    if (more > 0)
        made += more;
    out.samples.resize(static_cast<std::size_t>(made));
    return out;
}

} // namespace coart::media
