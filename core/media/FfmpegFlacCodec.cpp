// FlacCodec's work in the media plugin (core/audio/FlacCodec.h for what it does).
#include "core/media/FfmpegAudio.h"

#include "core/Error.h"
#include "core/media/FfmpegHandles.h"

extern "C" {
#include <libavutil/channel_layout.h>
#include <libavutil/mem.h>
}

#include <algorithm>
#include <cmath>
#include <cstring>

namespace coart::media {

namespace {

using ffmpeg::errorText;

constexpr std::size_t kStreamInfoBytes = 34; // the FLAC format's STREAMINFO block, the encoder's extradata

// The 16-bit step as decoders read it back (x / 32768), so a round trip is exact to half a step; +1.0 clips to
// the largest step.
std::int16_t toS16(float v)
{
    const long q = std::lrint(static_cast<double>(std::clamp(v, -1.0f, 1.0f)) * 32768.0);
    return static_cast<std::int16_t>(std::clamp(q, -32768L, 32767L));
}

// The stream: the "fLaC" marker, STREAMINFO as the last (only) metadata block, then the frames.
std::vector<std::uint8_t> flacStream(const std::vector<std::uint8_t>& streamInfo, const std::vector<std::uint8_t>& frames)
{
    const std::uint8_t head[] = {'f', 'L', 'a', 'C', 0x80, 0x00, 0x00, static_cast<std::uint8_t>(kStreamInfoBytes)};
    std::vector<std::uint8_t> out(sizeof head + kStreamInfoBytes + frames.size());
    std::memcpy(out.data(), head, sizeof head);
    std::memcpy(out.data() + sizeof head, streamInfo.data(), kStreamInfoBytes);
    if (!frames.empty())
        std::memcpy(out.data() + sizeof head + kStreamInfoBytes, frames.data(), frames.size());
    return out;
}

// Reads the stream from memory for libavformat's FLAC demuxer.
struct MemoryReader {
    const std::uint8_t* data;
    std::size_t size;
    std::size_t at = 0;

    static int read(void* opaque, std::uint8_t* buf, int want)
    {
        auto* m = static_cast<MemoryReader*>(opaque);
        const std::size_t n = std::min(static_cast<std::size_t>(want), m->size - m->at);
        if (n == 0)
            return AVERROR_EOF;
        std::memcpy(buf, m->data + m->at, n);
        m->at += n;
        return static_cast<int>(n);
    }
};

struct IoFree {
    void operator()(AVIOContext* io) const
    {
        if (io)
            av_freep(&io->buffer);
        avio_context_free(&io);
    }
};

} // namespace

std::vector<std::uint8_t> encodeFlacWithFfmpeg(const AudioClip& clip)
{
    if (clip.samples.empty() || clip.sampleRate <= 0)
        throw Error("FLAC: no sound to encode (the clip is empty)");
    av_log_set_level(AV_LOG_QUIET);
    const AVCodec* flac = avcodec_find_encoder(AV_CODEC_ID_FLAC);
    if (!flac)
        throw Error("this FFmpeg has no FLAC encoder");
    ffmpeg::Codec encoder(avcodec_alloc_context3(flac));
    AVCodecContext* c = encoder.get();
    c->sample_fmt = AV_SAMPLE_FMT_S16;
    c->sample_rate = clip.sampleRate;
    av_channel_layout_default(&c->ch_layout, 1);
    c->time_base = AVRational{1, clip.sampleRate};
    if (const int r = avcodec_open2(c, flac, nullptr); r < 0)
        throw Error("FLAC: cannot encode at " + std::to_string(clip.sampleRate) + " Hz (" + errorText(r) + ")");
    if (!c->extradata || static_cast<std::size_t>(c->extradata_size) < kStreamInfoBytes)
        throw Error("FLAC: the encoder gave no STREAMINFO");
    std::vector<std::uint8_t> streamInfo(c->extradata, c->extradata + kStreamInfoBytes);

    std::vector<std::uint8_t> frames;
    ffmpeg::Packet packet(av_packet_alloc());
    ffmpeg::Frame frame(av_frame_alloc());
    const auto drain = [&] {
        while (true) {
            const int r = avcodec_receive_packet(c, packet.get());
            if (r == AVERROR(EAGAIN) || r == AVERROR_EOF)
                return;
            if (r < 0)
                throw Error("FLAC: encoding failed (" + errorText(r) + ")");
            // The last packet carries the final STREAMINFO (with the sample count and MD5): keep that one.
            std::size_t size = 0;
            if (const std::uint8_t* info = av_packet_get_side_data(packet.get(), AV_PKT_DATA_NEW_EXTRADATA, &size);
                info && size >= kStreamInfoBytes)
                streamInfo.assign(info, info + kStreamInfoBytes);
            frames.insert(frames.end(), packet->data, packet->data + packet->size);
            av_packet_unref(packet.get());
        }
    };
    const std::size_t block = c->frame_size > 0 ? static_cast<std::size_t>(c->frame_size) : 4096;
    for (std::size_t at = 0; at < clip.samples.size(); at += block) {
        const std::size_t n = std::min(block, clip.samples.size() - at);
        av_frame_unref(frame.get());
        frame->nb_samples = static_cast<int>(n);
        frame->format = c->sample_fmt;
        frame->sample_rate = c->sample_rate;
        av_channel_layout_copy(&frame->ch_layout, &c->ch_layout);
        if (av_frame_get_buffer(frame.get(), 0) < 0)
            throw Error("FLAC: out of memory");
        auto* out = reinterpret_cast<std::int16_t*>(frame->data[0]);
        for (std::size_t i = 0; i < n; ++i)
            out[i] = toS16(clip.samples[at + i]);
        frame->pts = static_cast<std::int64_t>(at);
        if (const int r = avcodec_send_frame(c, frame.get()); r < 0)
            throw Error("FLAC: encoding failed (" + errorText(r) + ")");
        drain();
    }
    avcodec_send_frame(c, nullptr);
    drain();

    return flacStream(streamInfo, frames);
}

AudioClip decodeFlacWithFfmpeg(const std::uint8_t* data, std::size_t size, const std::string& what)
{
    const auto fail = [&](const std::string& why) -> Error { return Error(what + ": " + why); };
    if (size < 8 + kStreamInfoBytes || std::memcmp(data, "fLaC", 4) != 0)
        throw fail("not FLAC audio (no \"fLaC\" header)");
    av_log_set_level(AV_LOG_QUIET);
    MemoryReader reader{data, size};
    constexpr int kBuffer = 32768;
    auto* buffer = static_cast<unsigned char*>(av_malloc(kBuffer));
    std::unique_ptr<AVIOContext, IoFree> io(
        avio_alloc_context(buffer, kBuffer, 0, &reader, &MemoryReader::read, nullptr, nullptr));
    if (!io) {
        av_free(buffer);
        throw fail("out of memory");
    }
    AVFormatContext* raw = avformat_alloc_context();
    if (!raw)
        throw fail("out of memory");
    raw->pb = io.get();
    raw->flags |= AVFMT_FLAG_CUSTOM_IO;
    if (const int r = avformat_open_input(&raw, nullptr, av_find_input_format("flac"), nullptr); r < 0)
        throw fail("damaged FLAC audio (" + errorText(r) + ")");
    ffmpeg::Input format(raw);
    if (format->nb_streams < 1 || format->streams[0]->codecpar->codec_id != AV_CODEC_ID_FLAC)
        throw fail("damaged FLAC audio (no stream)");
    const AVCodec* flac = avcodec_find_decoder(AV_CODEC_ID_FLAC);
    ffmpeg::Codec decoder(avcodec_alloc_context3(flac));
    if (!decoder || avcodec_parameters_to_context(decoder.get(), format->streams[0]->codecpar) < 0)
        throw fail("cannot open the FLAC decoder");
    // A frame whose CRC does not match is an error, never sound made up from damaged bits.
    decoder->err_recognition = AV_EF_CRCCHECK | AV_EF_BITSTREAM | AV_EF_EXPLODE;
    if (avcodec_open2(decoder.get(), flac, nullptr) < 0)
        throw fail("cannot open the FLAC decoder");

    AudioClip clip;
    clip.sampleRate = decoder->sample_rate;
    ffmpeg::Packet packet(av_packet_alloc());
    ffmpeg::Frame frame(av_frame_alloc());
    const auto drain = [&] {
        while (true) {
            const int r = avcodec_receive_frame(decoder.get(), frame.get());
            if (r == AVERROR(EAGAIN) || r == AVERROR_EOF)
                return;
            if (r < 0)
                throw fail("damaged FLAC audio (" + errorText(r) + ")");
            const int channels = std::max(1, frame->ch_layout.nb_channels);
            const auto fmt = static_cast<AVSampleFormat>(frame->format);
            const bool planar = av_sample_fmt_is_planar(fmt) != 0;
            const bool wide = av_get_bytes_per_sample(fmt) == 4;
            const double scale = wide ? 2147483648.0 : 32768.0;
            for (int i = 0; i < frame->nb_samples; ++i) {
                double sum = 0;
                for (int ch = 0; ch < channels; ++ch) {
                    const int plane = planar ? ch : 0;
                    const int index = planar ? i : i * channels + ch;
                    sum += wide ? reinterpret_cast<const std::int32_t*>(frame->data[plane])[index]
                                : reinterpret_cast<const std::int16_t*>(frame->data[plane])[index];
                }
                clip.samples.push_back(static_cast<float>(sum / channels / scale));
            }
            av_frame_unref(frame.get());
        }
    };
    while (true) {
        const int r = av_read_frame(format.get(), packet.get());
        if (r == AVERROR_EOF)
            break;
        if (r < 0)
            throw fail("damaged FLAC audio (" + errorText(r) + ")");
        const int s = avcodec_send_packet(decoder.get(), packet.get());
        av_packet_unref(packet.get());
        if (s < 0)
            throw fail("damaged FLAC audio (" + errorText(s) + ")");
        drain();
    }
    avcodec_send_packet(decoder.get(), nullptr);
    drain();
    if (clip.samples.empty())
        throw fail("damaged FLAC audio (no samples)");
    return clip;
}

} // namespace coart::media
