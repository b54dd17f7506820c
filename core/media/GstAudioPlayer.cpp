// AudioPlayer's pipeline in the media plugin (core/audio/AudioPlayer.h for what it does): appsrc → audioconvert →
// audioresample → autoaudiosink.
#include "core/media/FfmpegAudio.h"

#include "core/media/GstreamerChosen.h"

#include <gst/app/gstappsrc.h>
#include <gst/gst.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace coart::media {

namespace {

class GstAudioPlayback final : public AudioPlayback {
public:
    gstreamer::PipelineOwner owner;

    double position() const override
    {
        gint64 ns = 0;
        if (!gst_element_query_position(owner.pipeline, GST_FORMAT_TIME, &ns) || ns <= 0)
            return -1;
        return static_cast<double>(ns) / GST_SECOND;
    }
};

} // namespace

std::unique_ptr<AudioPlayback> playWithGst(const AudioClip& clip, double seconds, std::string& problem)
{
    gst_init(nullptr, nullptr);
    GError* error = nullptr;
    auto p = std::make_unique<GstAudioPlayback>();
    p->owner.pipeline = gst_parse_launch("appsrc name=src format=time ! audioconvert ! audioresample ! "
                                         "autoaudiosink name=sink",
                                         &error);
    if (!p->owner.pipeline || error) {
        problem = std::string("no audio output (") + (error ? error->message : "GStreamer cannot play") + ")";
        if (error)
            g_error_free(error);
        return nullptr;
    }
    GstElement* src = gst_bin_get_by_name(GST_BIN(p->owner.pipeline), "src");
    GstCaps* caps = gst_caps_new_simple("audio/x-raw", "format", G_TYPE_STRING, "F32LE", "layout", G_TYPE_STRING,
                                        "interleaved", "channels", G_TYPE_INT, 1, "rate", G_TYPE_INT, clip.sampleRate,
                                        nullptr);
    gst_app_src_set_caps(GST_APP_SRC(src), caps);
    gst_caps_unref(caps);
    // The sound from `seconds`: silence up to the clip's start, then the clip from there.
    const double rate = clip.sampleRate;
    const auto lead = static_cast<std::size_t>(std::lround(std::max(0.0, clip.start - seconds) * rate));
    const auto skip = static_cast<std::size_t>(std::lround(std::max(0.0, seconds - clip.start) * rate));
    const std::size_t rest = skip < clip.samples.size() ? clip.samples.size() - skip : 0;
    const std::size_t bytes = (lead + rest) * sizeof(float);
    if (bytes > 0) {
        GstBuffer* buffer = gst_buffer_new_allocate(nullptr, bytes, nullptr);
        GstMapInfo map;
        gst_buffer_map(buffer, &map, GST_MAP_WRITE);
        std::memset(map.data, 0, lead * sizeof(float));
        if (rest)
            std::memcpy(map.data + lead * sizeof(float), clip.samples.data() + skip, rest * sizeof(float));
        gst_buffer_unmap(buffer, &map);
        GST_BUFFER_PTS(buffer) = 0;
        GST_BUFFER_DURATION(buffer) = gst_util_uint64_scale(lead + rest, GST_SECOND, static_cast<guint64>(rate));
        gst_app_src_push_buffer(GST_APP_SRC(src), buffer); // takes the buffer
    }
    gst_app_src_end_of_stream(GST_APP_SRC(src));
    gst_object_unref(src);
    const GstStateChangeReturn r = gst_element_set_state(p->owner.pipeline, GST_STATE_PLAYING);
    const std::string sink = gstreamer::chosenElement(p->owner.pipeline, "sink");
    if (r == GST_STATE_CHANGE_FAILURE || sink.empty() || sink == "fakesink" || sink == "fakeaudiosink") {
        problem = r == GST_STATE_CHANGE_FAILURE ? "no audio output (the audio sink does not start)"
                                                : "no audio output (no sound card or sound server)";
        return nullptr;
    }
    return p;
}

} // namespace coart::media
