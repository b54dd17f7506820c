// The video-file plugin's backend (coart-video-file.so, core/io/VideoFileBackend.h): video files demuxed, decoded
// and converted to BGR with FFmpeg's libavformat, libavcodec and libswscale directly, the same calls with the same
// parameters as OpenCV 4.6's FFmpeg backend (modules/videoio/src/cap_ffmpeg_impl.hpp) makes, so the frames are
// OpenCV's to the pixel (tests/test_videofile.cpp compares them) without loading videoio and the ~110 libraries it
// brings beyond FFmpeg's (GStreamer, libgphoto2, libdc1394, imgcodecs' GDAL …).
//
// What "the same" takes, each checked by the test:
//   - the decoder opened from the stream's parameters, FFmpeg's default threading with one thread per CPU this
//     process may run on (OpenCV's getNumberOfCPUs, at most 16);
//   - frames converted to BGR24 by swscale at the decoder's coded size with SWS_BICUBIC (an unscaled conversion:
//     the flags choose its rounding), with the frame's own YUV coefficients and range when it states them, and
//     the picture cut to the stream's size;
//   - the stream's display matrix applied (a phone clip filmed upright), as cv::rotate does by quarter turns, with
//     the reported width and height swapped for a quarter turn;
//   - frame rate: the stream's average rate, else FFmpeg's guess, else 1 / its time base; frame count: the
//     container's count, else duration × rate rounded (an estimate, as OpenCV's).
#include "core/io/VideoFileBackend.h"
#include "core/media/FfmpegHandles.h"

extern "C" {
#include <libavutil/display.h>
#include <libswscale/swscale.h>
}

#include <opencv2/core.hpp>

#include <sched.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace coart::media {

namespace {

struct ScalerFree {
    void operator()(SwsContext* s) const { sws_freeContext(s); }
};

double rational(AVRational r) { return r.num == 0 || r.den == 0 ? 0.0 : double(r.num) / double(r.den); }

// The CPUs this process may run on, as OpenCV's getNumberOfCPUs counts them (its affinity mask).
int usableCpus()
{
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0)
        return CPU_COUNT(&set);
    return 1;
}

class FfmpegVideoCapture final : public Capture {
public:
    ~FfmpegVideoCapture() override { release(); }

    bool open(const std::string& name, int api) override
    {
        release();
        if (api != cv::CAP_ANY && api != cv::CAP_FFMPEG)
            return false;
        // A damaged file is reported once, by the caller, naming it; FFmpeg's own lines only when asked for with
        // OPENCV_FFMPEG_LOGLEVEL, as for OpenCV's backend (FFmpeg's levels: 16 errors, 24 warnings).
        const char* level = std::getenv("OPENCV_FFMPEG_LOGLEVEL");
        av_log_set_level(level && *level ? std::atoi(level) : AV_LOG_QUIET);
        AVFormatContext* input = nullptr;
        if (avformat_open_input(&input, name.c_str(), nullptr, nullptr) < 0)
            return false;
        input_.reset(input);
        if (avformat_find_stream_info(input_.get(), nullptr) < 0)
            return release(), false;
        for (unsigned i = 0; i < input_->nb_streams && stream_ < 0; ++i)
            if (input_->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_VIDEO)
                if (!openDecoder(static_cast<int>(i)))
                    return release(), false; // as OpenCV: the first video stream or nothing
        if (stream_ < 0)
            return release(), false;
        packet_.reset(av_packet_alloc());
        picture_.reset(av_frame_alloc());
        return packet_ && picture_;
    }
    bool open(int, int) override { return false; } // devices are core/io/LiveSource's, through the media plugin
    bool isOpened() const override { return stream_ >= 0; }

    bool grab() override
    {
        if (!isOpened())
            return false;
        bool valid = decodeNext();
        // After a seek of an intra-only stream (set()), the frames before the target are passed over here.
        while (valid && skipBefore_ > 0 && frameIndex(picture_->best_effort_timestamp) < skipBefore_)
            valid = decodeNext();
        skipBefore_ = 0;
        if (valid) {
            if (firstPts_ == AV_NOPTS_VALUE)
                firstPts_ = picture_->best_effort_timestamp;
            ++framesRead_;
        }
        haveFrame_ = valid;
        return valid;
    }

    bool read(cv::Mat& frame) override
    {
        if (!grab() || !convert(frame)) {
            frame.release();
            return false;
        }
        return true;
    }

    double get(int property) const override
    {
        if (!isOpened())
            return 0;
        const AVStream* st = input_->streams[stream_];
        const bool quarterTurn = rotation_ == 90 || rotation_ == 270;
        switch (property) {
        case cv::CAP_PROP_FPS: return fps();
        case cv::CAP_PROP_FRAME_COUNT: return double(frameCount());
        case cv::CAP_PROP_FRAME_WIDTH: return quarterTurn ? height_ : width_;
        case cv::CAP_PROP_FRAME_HEIGHT: return quarterTurn ? width_ : height_;
        case cv::CAP_PROP_POS_FRAMES: return double(framesRead_);
        case cv::CAP_PROP_ORIENTATION_META: return rotation_;
        case cv::CAP_PROP_FOURCC: {
            // OpenCV 4.6's answer: the container's tag, else the codec's name when it has four letters.
            if (st->codecpar->codec_tag || st->codecpar->codec_id == AV_CODEC_ID_NONE)
                return st->codecpar->codec_tag;
            const char* n = avcodec_get_name(st->codecpar->codec_id);
            if (!n || std::strlen(n) < 4 || std::strcmp(n, "unknown_codec") == 0)
                return 0;
            return fourcc(n[0], n[1], n[2], n[3]);
        }
        default: return 0;
        }
    }

    // CAP_PROP_POS_FRAMES: the next grab() returns frame `value`, counted from the first by its presentation time
    // at the stream's frame rate — exact for a constant-rate stream. Seeks back to the nearest key frame at or
    // before it and decodes forward (an intra-only stream skips the packets before it undecoded).
    bool set(int property, double value) override
    {
        if (!isOpened() || property != cv::CAP_PROP_POS_FRAMES || !(value >= 0) || fps() <= 0)
            return false;
        const auto target = static_cast<long long>(value);
        if (firstPts_ == AV_NOPTS_VALUE && !grab()) // the first frame's time is where counting starts
            return false;
        const AVStream* st = input_->streams[stream_];
        const double seconds = double(target) / fps();
        const auto ts = firstPts_ + static_cast<int64_t>(std::llround(seconds / rational(st->time_base)));
        if (av_seek_frame(input_.get(), stream_, ts, AVSEEK_FLAG_BACKWARD) < 0)
            return false;
        avcodec_flush_buffers(codec_.get());
        draining_ = false;
        skipBefore_ = target;
        framesRead_ = target;
        return true;
    }

    void release() override
    {
        scaler_.reset();
        bgr_.reset();
        picture_.reset();
        packet_.reset();
        codec_.reset();
        input_.reset();
        stream_ = -1;
        firstPts_ = AV_NOPTS_VALUE;
        framesRead_ = 0;
        skipBefore_ = 0;
        haveFrame_ = draining_ = false;
    }

private:
    bool openDecoder(int index)
    {
        const AVCodecParameters* par = input_->streams[index]->codecpar;
        const AVCodec* decoder = avcodec_find_decoder(par->codec_id);
        if (!decoder)
            return false;
        codec_.reset(avcodec_alloc_context3(decoder));
        if (!codec_ || avcodec_parameters_to_context(codec_.get(), par) < 0)
            return false;
        codec_->thread_count = std::min(usableCpus(), 16);
        if (avcodec_open2(codec_.get(), decoder, nullptr) < 0)
            return false;
        // The decoder can change the size the container states (OpenCV keeps the container's).
        if (par->width && codec_->width != par->width)
            codec_->width = par->width;
        if (par->height && codec_->height != par->height)
            codec_->height = par->height;
        stream_ = index;
        width_ = codec_->width;
        height_ = codec_->height;
        intraOnly_ = (avcodec_descriptor_get(par->codec_id) != nullptr) &&
                     (avcodec_descriptor_get(par->codec_id)->props & AV_CODEC_PROP_INTRA_ONLY);
        rotation_ = 0;
        if (const uint8_t* m = av_stream_get_side_data(input_->streams[index], AV_PKT_DATA_DISPLAYMATRIX, nullptr)) {
            rotation_ = static_cast<int>(std::lround(av_display_rotation_get(reinterpret_cast<const int32_t*>(m))));
            if (rotation_ < 0)
                rotation_ += 360;
        }
        return true;
    }

    // The next decoded frame into picture_: packets of other streams passed over, the decoder drained at the end
    // of the file (or of what can be read of it). False when there is none; a frame that does not decode is
    // passed over, up to 64 in a row (OpenCV's limit).
    bool decodeNext()
    {
        if (avcodec_receive_frame(codec_.get(), picture_.get()) >= 0)
            return true;
        int decodeErrors = 0;
        for (;;) {
            av_packet_unref(packet_.get());
            if (!draining_) {
                const int got = av_read_frame(input_.get(), packet_.get());
                if (got == AVERROR(EAGAIN))
                    continue;
                if (got < 0)
                    draining_ = true; // the end, or a damaged tail: what the decoder holds still comes out
                else if (packet_->stream_index != stream_)
                    continue;
                else if (intraOnly_ && skipBefore_ > 0 && packet_->pts != AV_NOPTS_VALUE &&
                         frameIndex(packet_->pts) < skipBefore_)
                    continue; // a seek's frames before its target: every one stands alone, none is decoded
            }
            if (avcodec_send_packet(codec_.get(), draining_ ? nullptr : packet_.get()) < 0)
                return false;
            const int r = avcodec_receive_frame(codec_.get(), picture_.get());
            if (r >= 0)
                return true;
            if (r == AVERROR(EAGAIN))
                continue;
            if (r == AVERROR_EOF || ++decodeErrors > 64)
                return false;
        }
    }

    // The frame a presentation time shows, counted from the first frame at the stream's frame rate.
    long long frameIndex(int64_t pts) const
    {
        if (pts == AV_NOPTS_VALUE || firstPts_ == AV_NOPTS_VALUE)
            return std::numeric_limits<long long>::max(); // unknown: not before the target
        return std::llround(double(pts - firstPts_) * rational(input_->streams[stream_]->time_base) * fps());
    }

    // picture_ as OpenCV's retrieveFrame gives it: BGR24 at the coded size, cut to the stream's, then turned.
    bool convert(cv::Mat& frame)
    {
        if (!haveFrame_ || !picture_->data[0])
            return false;
        const int w = codec_->coded_width, h = codec_->coded_height;
        if (!scaler_) {
            scaler_.reset(sws_getContext(w, h, static_cast<AVPixelFormat>(picture_->format), w, h, AV_PIX_FMT_BGR24,
                                         SWS_BICUBIC, nullptr, nullptr, nullptr));
            bgr_.reset(av_frame_alloc());
            if (!scaler_ || !bgr_)
                return false;
            bgr_->format = AV_PIX_FMT_BGR24;
            bgr_->width = w;
            bgr_->height = h;
            if (av_frame_get_buffer(bgr_.get(), 32) < 0) // OpenCV's alignment: swscale's fast paths depend on it
                return false;
        }
        sws_scale(scaler_.get(), picture_->data, picture_->linesize, 0, picture_->height, bgr_->data, bgr_->linesize);
        const cv::Mat whole(h, w, CV_8UC3, bgr_->data[0], static_cast<std::size_t>(bgr_->linesize[0]));
        const cv::Mat picture = whole(cv::Rect(0, 0, std::min(width_, w), std::min(height_, h)));
        switch (rotation_) {
        case 90: cv::rotate(picture, frame, cv::ROTATE_90_CLOCKWISE); break;
        case 180: cv::rotate(picture, frame, cv::ROTATE_180); break;
        case 270: cv::rotate(picture, frame, cv::ROTATE_90_COUNTERCLOCKWISE); break;
        default: picture.copyTo(frame);
        }
        return true;
    }

    double fps() const
    {
        AVStream* st = input_->streams[stream_];
        double rate = rational(st->avg_frame_rate);
        if (rate < kEpsilon)
            rate = rational(av_guess_frame_rate(input_.get(), st, nullptr));
        if (rate < kEpsilon)
            rate = 1.0 / rational(st->time_base);
        return rate;
    }

    long long frameCount() const
    {
        const AVStream* st = input_->streams[stream_];
        if (st->nb_frames != 0)
            return st->nb_frames;
        double seconds = double(input_->duration) / AV_TIME_BASE;
        if (seconds < kEpsilon)
            seconds = double(st->duration) * rational(st->time_base);
        return static_cast<long long>(std::floor(seconds * fps() + 0.5));
    }

    static constexpr double kEpsilon = 0.000025; // OpenCV's eps_zero
    ffmpeg::Input input_;
    ffmpeg::Codec codec_;
    ffmpeg::Packet packet_;
    ffmpeg::Frame picture_;
    std::unique_ptr<SwsContext, ScalerFree> scaler_;
    ffmpeg::Frame bgr_; // the converted picture, at the coded size
    int stream_ = -1;
    int width_ = 0, height_ = 0;
    int rotation_ = 0; // 0, 90, 180 or 270: clockwise quarter turns that show the picture upright
    bool intraOnly_ = false;
    bool haveFrame_ = false; // picture_ holds the frame the last grab() decoded
    bool draining_ = false;  // the file is read to its end: only the decoder's held frames remain
    int64_t firstPts_ = AV_NOPTS_VALUE;
    long long framesRead_ = 0;
    long long skipBefore_ = 0; // after a seek: the frame the next grab() returns
};

class FfmpegVideoFileBackend final : public VideoFileBackend {
public:
    std::unique_ptr<Capture> capture() const override { return std::make_unique<FfmpegVideoCapture>(); }
};

} // namespace

} // namespace coart::media

extern "C" __attribute__((visibility("default"))) const coart::media::VideoFileBackend* coart_video_file_backend()
{
    static const coart::media::FfmpegVideoFileBackend backend;
    return &backend;
}
