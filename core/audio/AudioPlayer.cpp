#include "core/audio/AudioPlayer.h"

#include "core/audio/GstreamerChosen.h"

#include <gst/app/gstappsrc.h>
#include <gst/gst.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace coart {

struct AudioPlayer::Pipeline : gstreamer::PipelineOwner {};

AudioPlayer::AudioPlayer(AudioClip clip) : clip_(std::move(clip))
{
    gst_init(nullptr, nullptr);
    if (clip_.samples.empty() || clip_.sampleRate <= 0) {
        output_ = false;
        problem_ = "no sound to play";
    }
}

AudioPlayer::~AudioPlayer() = default;

void AudioPlayer::stop() { p_.reset(); }

bool AudioPlayer::play(double seconds)
{
    stop();
    if (clip_.samples.empty() || clip_.sampleRate <= 0)
        return false;
    from_ = seconds;
    GError* error = nullptr;
    auto p = std::make_unique<Pipeline>();
    p->pipeline = gst_parse_launch("appsrc name=src format=time ! audioconvert ! audioresample ! "
                                   "autoaudiosink name=sink",
                                   &error);
    if (!p->pipeline || error) {
        problem_ = std::string("no audio output (") + (error ? error->message : "GStreamer cannot play") + ")";
        if (error)
            g_error_free(error);
        output_ = false;
        return false;
    }
    GstElement* src = gst_bin_get_by_name(GST_BIN(p->pipeline), "src");
    GstCaps* caps = gst_caps_new_simple("audio/x-raw", "format", G_TYPE_STRING, "F32LE", "layout", G_TYPE_STRING,
                                        "interleaved", "channels", G_TYPE_INT, 1, "rate", G_TYPE_INT, clip_.sampleRate,
                                        nullptr);
    gst_app_src_set_caps(GST_APP_SRC(src), caps);
    gst_caps_unref(caps);
    // The sound from `seconds`: silence up to the clip's start, then the clip from there.
    const double rate = clip_.sampleRate;
    const auto lead = static_cast<std::size_t>(std::lround(std::max(0.0, clip_.start - seconds) * rate));
    const auto skip = static_cast<std::size_t>(std::lround(std::max(0.0, seconds - clip_.start) * rate));
    const std::size_t rest = skip < clip_.samples.size() ? clip_.samples.size() - skip : 0;
    const std::size_t bytes = (lead + rest) * sizeof(float);
    if (bytes > 0) {
        GstBuffer* buffer = gst_buffer_new_allocate(nullptr, bytes, nullptr);
        GstMapInfo map;
        gst_buffer_map(buffer, &map, GST_MAP_WRITE);
        std::memset(map.data, 0, lead * sizeof(float));
        if (rest)
            std::memcpy(map.data + lead * sizeof(float), clip_.samples.data() + skip, rest * sizeof(float));
        gst_buffer_unmap(buffer, &map);
        GST_BUFFER_PTS(buffer) = 0;
        GST_BUFFER_DURATION(buffer) = gst_util_uint64_scale(lead + rest, GST_SECOND, static_cast<guint64>(rate));
        gst_app_src_push_buffer(GST_APP_SRC(src), buffer); // takes the buffer
    }
    gst_app_src_end_of_stream(GST_APP_SRC(src));
    gst_object_unref(src);
    const GstStateChangeReturn r = gst_element_set_state(p->pipeline, GST_STATE_PLAYING);
    const std::string sink = gstreamer::chosenElement(p->pipeline, "sink");
    if (r == GST_STATE_CHANGE_FAILURE || sink.empty() || sink == "fakesink" || sink == "fakeaudiosink") {
        problem_ = r == GST_STATE_CHANGE_FAILURE ? "no audio output (the audio sink does not start)"
                                                 : "no audio output (no sound card or sound server)";
        output_ = false;
        return false;
    }
    output_ = true;
    problem_.clear();
    p_ = std::move(p);
    return true;
}

double AudioPlayer::position() const
{
    if (!p_)
        return -1;
    gint64 ns = 0;
    if (!gst_element_query_position(p_->pipeline, GST_FORMAT_TIME, &ns) || ns <= 0)
        return -1;
    return from_ + static_cast<double>(ns) / GST_SECOND;
}

} // namespace coart
