// LiveAudioSource's pipeline in the media plugin (core/audio/LiveAudioSource.h for what it does).
#include "core/media/FfmpegAudio.h"

#include "core/Error.h"
#include "core/media/GstreamerChosen.h"

#include <gst/app/gstappsink.h>
#include <gst/gst.h>

#include <filesystem>
#include <system_error>

namespace coart::media {

namespace {

std::string busError(GstElement* pipeline)
{
    GstBus* bus = gst_element_get_bus(pipeline);
    std::string text;
    while (GstMessage* m = gst_bus_pop_filtered(bus, GST_MESSAGE_ERROR)) {
        GError* e = nullptr;
        gst_message_parse_error(m, &e, nullptr);
        if (e && text.empty())
            text = e->message;
        if (e)
            g_error_free(e);
        gst_message_unref(m);
    }
    gst_object_unref(bus);
    return text;
}

struct Pipeline {
    GstElement* pipeline = nullptr;
    GstAppSink* sink = nullptr;
    ~Pipeline()
    {
        if (pipeline) {
            gst_element_set_state(pipeline, GST_STATE_NULL);
            gst_object_unref(pipeline);
        }
        if (sink)
            gst_object_unref(sink);
    }
};

class GstLiveAudioStream final : public LiveAudioStream {
public:
    GstLiveAudioStream(const std::string& spec, int sampleRate, std::chrono::milliseconds startTimeout);
    bool read(std::vector<float>& samples, std::chrono::milliseconds timeout) override;

private:
    std::unique_ptr<Pipeline> p_;
    std::string spec_;
};

GstLiveAudioStream::GstLiveAudioStream(const std::string& spec, int sampleRate, std::chrono::milliseconds startTimeout)
    : p_(std::make_unique<Pipeline>()), spec_(spec)
{
    gst_init(nullptr, nullptr);
    const std::string caps = "audioconvert ! audioresample ! audio/x-raw,format=F32LE,channels=1,rate=" +
                             std::to_string(sampleRate) + " ! appsink name=sink max-buffers=200";
    std::string launch;
    const bool mic = spec == "mic";
    if (mic) {
        launch = "autoaudiosrc name=src ! " + caps + " sync=false";
    } else if (spec == "test") {
        launch = "audiotestsrc is-live=true wave=sine freq=220 volume=0.3 ! " + caps + " sync=false";
    } else {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(spec, ec))
            throw Error(spec + ": no such file (live sources: mic, test, or a file to play in real time)");
        gchar* quoted = g_strescape(spec.c_str(), nullptr);
        // sync=true: the sink takes each buffer at its time on the clock, so the file comes in as fast as it plays.
        launch = std::string("filesrc location=\"") + quoted + "\" ! decodebin ! " + caps + " sync=true";
        g_free(quoted);
    }
    GError* error = nullptr;
    p_->pipeline = gst_parse_launch(launch.c_str(), &error);
    if (error) {
        const std::string what = error->message;
        g_error_free(error);
        throw Error(spec + ": cannot build the GStreamer pipeline (" + what + ")");
    }
    p_->sink = GST_APP_SINK(gst_bin_get_by_name(GST_BIN(p_->pipeline), "sink"));
    const GstStateChangeReturn r = gst_element_set_state(p_->pipeline, GST_STATE_PLAYING);
    GstState state = GST_STATE_NULL;
    const GstStateChangeReturn settled =
        r == GST_STATE_CHANGE_FAILURE
            ? r
            : gst_element_get_state(p_->pipeline, &state, nullptr,
                                    static_cast<GstClockTime>(startTimeout.count()) * GST_MSECOND);
    const std::string message = busError(p_->pipeline);
    if (settled == GST_STATE_CHANGE_FAILURE || !message.empty() ||
        (settled == GST_STATE_CHANGE_ASYNC && state != GST_STATE_PLAYING)) {
        if (mic)
            throw Error("no microphone: the default audio capture device (PulseAudio or ALSA) did not start" +
                        (message.empty() ? std::string() : " (" + message + ")"));
        throw Error(spec + ": cannot play it live (" + (message.empty() ? "it did not start" : message) + ")");
    }
    if (mic) {
        const std::string chosen = gstreamer::chosenElement(p_->pipeline, "src");
        if (chosen.empty() || chosen == "audiotestsrc" || chosen == "fakesrc")
            throw Error("no microphone: GStreamer found no audio capture device (PulseAudio or ALSA); use --live test "
                        "for a test tone, or --live FILE to play a file in real time");
    }
}

bool GstLiveAudioStream::read(std::vector<float>& samples, std::chrono::milliseconds timeout)
{
    GstSample* sample =
        gst_app_sink_try_pull_sample(p_->sink, static_cast<GstClockTime>(timeout.count()) * GST_MSECOND);
    if (!sample) {
        const std::string message = busError(p_->pipeline);
        if (!message.empty())
            throw Error(spec_ + ": " + message);
        if (gst_app_sink_is_eos(p_->sink))
            return false;
        throw Error(spec_ + ": no sound for " + std::to_string(timeout.count()) + " ms");
    }
    GstBuffer* buffer = gst_sample_get_buffer(sample);
    GstMapInfo map;
    if (buffer && gst_buffer_map(buffer, &map, GST_MAP_READ)) {
        const auto* f = reinterpret_cast<const float*>(map.data);
        samples.insert(samples.end(), f, f + map.size / sizeof(float));
        gst_buffer_unmap(buffer, &map);
    }
    gst_sample_unref(sample);
    return true;
}

} // namespace

std::unique_ptr<LiveAudioStream> openGstLiveAudio(const std::string& spec, int sampleRate,
                                                  std::chrono::milliseconds startTimeout)
{
    return std::make_unique<GstLiveAudioStream>(spec, sampleRate, startTimeout);
}

} // namespace coart::media
