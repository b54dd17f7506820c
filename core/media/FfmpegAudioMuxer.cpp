#include "core/media/FfmpegAudio.h"

#include "core/Error.h"
#include "core/media/FfmpegHandles.h"

extern "C" {
#include <libavutil/channel_layout.h>
}

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace coart::media {

namespace {

using ffmpeg::errorText;

struct OutputCloser {
    void operator()(AVFormatContext* c) const
    {
        if (c && c->pb && !(c->oformat->flags & AVFMT_NOFILE))
            avio_closep(&c->pb);
        avformat_free_context(c);
    }
};

// The clip's samples on the video's clock: silence for a late start, then the clip, cut or padded to `length`.
std::vector<float> onVideoClock(const AudioClip& audio, double videoSeconds)
{
    const auto rate = static_cast<double>(audio.sampleRate);
    const auto length = static_cast<size_t>(std::llround(videoSeconds * rate));
    const auto lead = static_cast<size_t>(std::llround(std::max(0.0, audio.start) * rate));
    std::vector<float> out(length, 0.0f);
    for (size_t i = lead; i < length && i - lead < audio.samples.size(); ++i)
        out[i] = audio.samples[i - lead];
    return out;
}

class Muxer {
public:
    Muxer(const std::filesystem::path& video, const AudioClip& audio, const std::filesystem::path& out)
        : video_(video), out_(out)
    {
        if (audio.samples.empty() || audio.sampleRate <= 0)
            throw Error(out.string() + ": no audio to add (the clip is empty)");
        AVFormatContext* raw = nullptr;
        if (const int r = avformat_open_input(&raw, video.c_str(), nullptr, nullptr); r < 0)
            throw Error(video.string() + ": cannot read the video to add sound to (" + errorText(r) + ")");
        in_.reset(raw);
        if (avformat_find_stream_info(in_.get(), nullptr) < 0 ||
            (videoIndex_ = av_find_best_stream(in_.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0)) < 0)
            throw Error(video.string() + ": has no video stream to add sound to");
        const AVStream* vs = in_->streams[videoIndex_];
        double seconds = vs->duration != AV_NOPTS_VALUE ? static_cast<double>(vs->duration) * av_q2d(vs->time_base)
                                                        : static_cast<double>(in_->duration) / AV_TIME_BASE;
        if (!(seconds > 0) && vs->nb_frames > 0 && vs->avg_frame_rate.num > 0)
            seconds = static_cast<double>(vs->nb_frames) / av_q2d(vs->avg_frame_rate);
        samples_ = onVideoClock(audio, seconds);

        AVFormatContext* o = nullptr;
        if (avformat_alloc_output_context2(&o, nullptr, "mp4", out.c_str()) < 0 || !o)
            fail("cannot create an MP4");
        out_ctx_.reset(o);
        AVStream* ov = avformat_new_stream(o, nullptr);
        if (!ov || avcodec_parameters_copy(ov->codecpar, vs->codecpar) < 0)
            fail("cannot copy the video stream");
        ov->codecpar->codec_tag = 0;
        ov->time_base = vs->time_base;
        openEncoder(audio.sampleRate);
        if (const int r = avio_open(&o->pb, out.c_str(), AVIO_FLAG_WRITE); r < 0)
            fail("cannot open for writing (" + errorText(r) + ")");
        if (const int r = avformat_write_header(o, nullptr); r < 0)
            fail("cannot write the MP4 header (" + errorText(r) + ")");
    }

    void run()
    {
        std::vector<ffmpeg::Packet> audio = encodeAudio();
        // Interleave by time: the audio packets go in before the first video packet that comes after them.
        ffmpeg::Packet packet(av_packet_alloc());
        AVStream* ov = out_ctx_->streams[0];
        AVStream* oa = out_ctx_->streams[1];
        size_t next = 0;
        const auto writeAudioUntil = [&](double seconds) {
            for (; next < audio.size(); ++next) {
                AVPacket* a = audio[next].get();
                if (static_cast<double>(a->pts) * av_q2d(oa->time_base) > seconds)
                    break;
                write(a);
            }
        };
        while (av_read_frame(in_.get(), packet.get()) >= 0) {
            if (packet->stream_index == videoIndex_) {
                const AVRational from = in_->streams[videoIndex_]->time_base;
                const int64_t ts = packet->dts != AV_NOPTS_VALUE ? packet->dts : packet->pts;
                writeAudioUntil(ts == AV_NOPTS_VALUE ? 0.0 : static_cast<double>(ts) * av_q2d(from));
                av_packet_rescale_ts(packet.get(), from, ov->time_base);
                packet->stream_index = 0;
                packet->pos = -1;
                write(packet.get());
            }
            av_packet_unref(packet.get());
        }
        writeAudioUntil(1e300);
        if (const int r = av_write_trailer(out_ctx_.get()); r < 0)
            fail("cannot finish the MP4 (" + errorText(r) + ")");
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw Error(out_.string() + ": " + what); }

    void openEncoder(int rate)
    {
        const AVCodec* aac = avcodec_find_encoder(AV_CODEC_ID_AAC);
        if (!aac)
            fail("this FFmpeg has no AAC encoder");
        encoder_.reset(avcodec_alloc_context3(aac));
        AVCodecContext* c = encoder_.get();
        c->sample_fmt = AV_SAMPLE_FMT_FLTP; // the native encoder's only format; mono planar is the clip's floats
        c->sample_rate = rate;
        av_channel_layout_default(&c->ch_layout, 1);
        c->bit_rate = 96000;
        c->time_base = AVRational{1, rate};
        if (out_ctx_->oformat->flags & AVFMT_GLOBALHEADER)
            c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
        if (const int r = avcodec_open2(c, aac, nullptr); r < 0)
            fail("cannot open the AAC encoder at " + std::to_string(rate) + " Hz (" + errorText(r) + ")");
        AVStream* oa = avformat_new_stream(out_ctx_.get(), nullptr);
        if (!oa || avcodec_parameters_from_context(oa->codecpar, c) < 0)
            fail("cannot add the audio stream");
        oa->time_base = c->time_base;
    }

    std::vector<ffmpeg::Packet> encodeAudio()
    {
        AVCodecContext* c = encoder_.get();
        const AVStream* oa = out_ctx_->streams[1];
        std::vector<ffmpeg::Packet> packets;
        ffmpeg::Frame frame(av_frame_alloc());
        const int size = c->frame_size > 0 ? c->frame_size : 1024;
        const auto drain = [&] {
            while (true) {
                ffmpeg::Packet p(av_packet_alloc());
                const int r = avcodec_receive_packet(c, p.get());
                if (r == AVERROR(EAGAIN) || r == AVERROR_EOF)
                    return;
                if (r < 0)
                    fail("AAC encoding failed (" + errorText(r) + ")");
                av_packet_rescale_ts(p.get(), c->time_base, oa->time_base);
                p->stream_index = 1;
                packets.push_back(std::move(p));
            }
        };
        for (size_t at = 0; at < samples_.size(); at += static_cast<size_t>(size)) {
            const int n = static_cast<int>(std::min(samples_.size() - at, static_cast<size_t>(size)));
            av_frame_unref(frame.get());
            frame->nb_samples = n;
            frame->format = c->sample_fmt;
            frame->sample_rate = c->sample_rate;
            av_channel_layout_copy(&frame->ch_layout, &c->ch_layout);
            if (av_frame_get_buffer(frame.get(), 0) < 0)
                fail("out of memory");
            std::copy_n(samples_.data() + at, n, reinterpret_cast<float*>(frame->data[0]));
            frame->pts = static_cast<int64_t>(at);
            if (avcodec_send_frame(c, frame.get()) < 0)
                fail("AAC encoding failed");
            drain();
        }
        avcodec_send_frame(c, nullptr);
        drain();
        return packets;
    }

    void write(AVPacket* p)
    {
        if (const int r = av_interleaved_write_frame(out_ctx_.get(), p); r < 0)
            fail("cannot write (" + errorText(r) + ")");
    }

    std::filesystem::path video_, out_;
    ffmpeg::Input in_;
    std::unique_ptr<AVFormatContext, OutputCloser> out_ctx_;
    ffmpeg::Codec encoder_;
    int videoIndex_ = -1;
    std::vector<float> samples_;
};

} // namespace

void muxAudioWithFfmpeg(const std::filesystem::path& video, const AudioClip& audio, const std::filesystem::path& out)
{
    av_log_set_level(AV_LOG_QUIET); // FFmpeg's log lines would repeat the one Error over several lines
    Muxer(video, audio, out).run();
}

} // namespace coart::media
