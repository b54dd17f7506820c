#include "core/media/FfmpegAudio.h"

#include "core/Error.h"

#include "core/media/FfmpegHandles.h"

extern "C" {
#include <libavutil/channel_layout.h>
}

#include <algorithm>
#include <cmath>
#include <string>
#include <system_error>

namespace coart::media {

namespace {

using ffmpeg::errorText;

// Seconds of `ts` in `base`, or NaN when FFmpeg does not know it.
double seconds(int64_t ts, AVRational base)
{
    return ts == AV_NOPTS_VALUE ? std::nan("") : static_cast<double>(ts) * av_q2d(base);
}

// Where the video's frame 0 sits on the container clock: OpenCV's FFmpeg backend (core/io/FrameSource) counts frame
// times from the video stream's start, so that is the 0 the audio must be measured from. Without a video stream,
// the container's own start (0 for WAV, FLAC, ...).
double videoZero(const AVFormatContext* format)
{
    for (unsigned i = 0; i < format->nb_streams; ++i) {
        const AVStream* s = format->streams[i];
        if (s->codecpar->codec_type == AVMEDIA_TYPE_VIDEO && !(s->disposition & AV_DISPOSITION_ATTACHED_PIC)) {
            const double t = seconds(s->start_time, s->time_base);
            if (!std::isnan(t))
                return t;
        }
    }
    return format->start_time == AV_NOPTS_VALUE ? 0.0 : static_cast<double>(format->start_time) / AV_TIME_BASE;
}

class Decoder {
public:
    Decoder(const std::filesystem::path& file, const AudioDecodeOptions& options) : file_(file), options_(options)
    {
        if (options.sampleRate < 8000 || options.sampleRate > 192000)
            fail("sample rate " + std::to_string(options.sampleRate) + " Hz is outside 8000..192000");
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec))
            fail("no such file");
        AVFormatContext* raw = nullptr;
        if (const int r = avformat_open_input(&raw, file.c_str(), nullptr, nullptr); r < 0)
            fail("not a media file FFmpeg can read (" + errorText(r) + ")");
        format_.reset(raw);
        if (const int r = avformat_find_stream_info(format_.get(), nullptr); r < 0)
            fail("cannot read the streams (" + errorText(r) + ")");
        const AVCodec* codec = nullptr;
        stream_ = av_find_best_stream(format_.get(), AVMEDIA_TYPE_AUDIO, -1, -1, &codec, 0);
        if (stream_ == AVERROR_STREAM_NOT_FOUND)
            fail("has no audio stream");
        if (stream_ < 0 || !codec)
            fail("its audio codec cannot be decoded by this FFmpeg (" + errorText(stream_) + ")");
        codec_.reset(avcodec_alloc_context3(codec));
        const AVStream* s = format_->streams[stream_];
        if (!codec_ || avcodec_parameters_to_context(codec_.get(), s->codecpar) < 0 ||
            avcodec_open2(codec_.get(), codec, nullptr) < 0)
            fail(std::string("cannot open the ") + codec->name + " audio decoder");
        zero_ = videoZero(format_.get());
        // A take keeps the source's own rate (no resampling of a 16 or 44.1 kHz track), at most sampleRate.
        clip_.sampleRate = options.sourceRateUpTo && codec_->sample_rate >= 8000
                               ? std::min(codec_->sample_rate, options.sampleRate)
                               : options.sampleRate;
        clip_.source = file.string();
    }

    AudioClip run()
    {
        ffmpeg::Packet packet(av_packet_alloc());
        ffmpeg::Frame frame(av_frame_alloc());
        if (!packet || !frame)
            fail("out of memory");
        int readError = 0;
        while (true) {
            const int r = av_read_frame(format_.get(), packet.get());
            if (r < 0) {
                if (r != AVERROR_EOF)
                    readError = r;
                break;
            }
            if (packet->stream_index == stream_)
                send(packet.get(), frame.get());
            av_packet_unref(packet.get());
        }
        send(nullptr, frame.get()); // drain the decoder
        flushResampler();
        // A damaged tail keeps what came before it; a file that gave no sound at all is refused.
        if (clip_.samples.empty()) {
            if (readError != 0)
                fail("audio stream is damaged (" + errorText(readError) + ")");
            if (decodeErrors_ > 0)
                fail("audio stream is damaged: " + std::to_string(decodeErrors_) + " packets failed to decode");
            fail("audio stream holds no samples");
        }
        if (clip_.start < 0) { // audio before the first video frame: cut it, the clock starts at frame 0
            const auto cut = std::min(clip_.samples.size(),
                                      static_cast<size_t>(std::lround(-clip_.start * clip_.sampleRate)));
            clip_.samples.erase(clip_.samples.begin(), clip_.samples.begin() + static_cast<std::ptrdiff_t>(cut));
            clip_.start = 0;
        }
        return std::move(clip_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw Error(file_.string() + ": " + what); }

    void send(const AVPacket* packet, AVFrame* frame)
    {
        if (avcodec_send_packet(codec_.get(), packet) < 0) {
            ++decodeErrors_; // a damaged packet: skip it, as players do
            return;
        }
        while (true) {
            const int r = avcodec_receive_frame(codec_.get(), frame);
            if (r == AVERROR(EAGAIN) || r == AVERROR_EOF)
                return;
            if (r < 0) {
                ++decodeErrors_;
                return;
            }
            convert(frame);
            av_frame_unref(frame);
        }
    }

    void openResampler(const AVFrame* frame)
    {
        AVChannelLayout mono = AV_CHANNEL_LAYOUT_MONO;
        AVChannelLayout in{};
        if (frame->ch_layout.nb_channels > 0)
            av_channel_layout_copy(&in, &frame->ch_layout);
        else
            av_channel_layout_default(&in, 1);
        SwrContext* raw = nullptr;
        const int r = swr_alloc_set_opts2(&raw, &mono, AV_SAMPLE_FMT_FLT, clip_.sampleRate, &in,
                                          static_cast<AVSampleFormat>(frame->format), frame->sample_rate, 0, nullptr);
        av_channel_layout_uninit(&in);
        swr_.reset(raw);
        if (r < 0 || swr_init(swr_.get()) < 0)
            fail("cannot resample its audio (" + std::to_string(frame->sample_rate) + " Hz, " +
                 std::to_string(frame->ch_layout.nb_channels) + " channels) to mono " +
                 std::to_string(clip_.sampleRate) + " Hz");
        inputRate_ = frame->sample_rate;
    }

    void convert(const AVFrame* frame)
    {
        if (!swr_) {
            openResampler(frame);
            // The first decoded frame's time: the codec's priming samples are already skipped by FFmpeg, so this is
            // the presentation time of the first sample heard.
            const AVStream* s = format_->streams[stream_];
            double t = seconds(frame->best_effort_timestamp, s->time_base);
            if (std::isnan(t))
                t = seconds(s->start_time, s->time_base);
            clip_.start = std::isnan(t) ? 0.0 : t - zero_;
        } else if (frame->sample_rate != inputRate_) {
            fail("its audio changes sample rate mid-stream (" + std::to_string(inputRate_) + " → " +
                 std::to_string(frame->sample_rate) + " Hz)");
        }
        const int room = swr_get_out_samples(swr_.get(), frame->nb_samples);
        if (room <= 0)
            return;
        const size_t at = clip_.samples.size();
        clip_.samples.resize(at + static_cast<size_t>(room));
        auto* out = reinterpret_cast<uint8_t*>(clip_.samples.data() + at);
        const int n = swr_convert(swr_.get(), &out, room, const_cast<const uint8_t**>(frame->extended_data),
                                  frame->nb_samples);
        clip_.samples.resize(at + static_cast<size_t>(std::max(n, 0)));
    }

    void flushResampler()
    {
        if (!swr_)
            return;
        const int room = swr_get_out_samples(swr_.get(), 0);
        if (room <= 0)
            return;
        const size_t at = clip_.samples.size();
        clip_.samples.resize(at + static_cast<size_t>(room));
        auto* out = reinterpret_cast<uint8_t*>(clip_.samples.data() + at);
        const int n = swr_convert(swr_.get(), &out, room, nullptr, 0);
        clip_.samples.resize(at + static_cast<size_t>(std::max(n, 0)));
    }

    std::filesystem::path file_;
    AudioDecodeOptions options_;
    ffmpeg::Input format_;
    ffmpeg::Codec codec_;
    ffmpeg::Resampler swr_;
    int stream_ = -1;
    int inputRate_ = 0;
    int decodeErrors_ = 0;
    double zero_ = 0;
    AudioClip clip_;
};

} // namespace

AudioClip decodeAudioWithFfmpeg(const std::filesystem::path& file, const AudioDecodeOptions& options)
{
    // FFmpeg's own log lines ("Invalid data found", "Header missing") would repeat over several lines what the one
    // Error says.
    av_log_set_level(AV_LOG_QUIET);
    return Decoder(file, options).run();
}

} // namespace coart::media
