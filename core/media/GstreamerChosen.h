#pragma once
// GstreamerChosen — what an auto element (autoaudiosrc, autoaudiosink) chose inside itself, for the media plugin's
// own .cpp files (GStreamer's headers stay inside the plugin). Without a device they do not fail: autoaudiosrc
// falls back to audiotestsrc playing silence and autoaudiosink to a fake sink, which a user would take for a muted
// microphone or a silent take; the name says which it is.
#include <gst/gst.h>

#include <string>

namespace coart::gstreamer {

/// The factory name ("pulsesrc", "alsasink", "audiotestsrc", "fakesink" …) of the first element inside the bin
/// named `name` in `pipeline`, or "" when there is none yet.
inline std::string chosenElement(GstElement* pipeline, const char* name)
{
    std::string chosen;
    GstElement* bin = gst_bin_get_by_name(GST_BIN(pipeline), name);
    if (!bin)
        return chosen;
    GstIterator* it = gst_bin_iterate_elements(GST_BIN(bin));
    GValue item = G_VALUE_INIT;
    if (gst_iterator_next(it, &item) == GST_ITERATOR_OK) {
        auto* child = GST_ELEMENT(g_value_get_object(&item));
        if (GstElementFactory* f = gst_element_get_factory(child))
            chosen = gst_plugin_feature_get_name(GST_PLUGIN_FEATURE(f));
        g_value_reset(&item);
    }
    g_value_unset(&item);
    gst_iterator_free(it);
    gst_object_unref(bin);
    return chosen;
}

/// Owns a pipeline: stopped and released when it goes.
struct PipelineOwner {
    GstElement* pipeline = nullptr;
    PipelineOwner() = default;
    PipelineOwner(const PipelineOwner&) = delete;
    PipelineOwner& operator=(const PipelineOwner&) = delete;
    ~PipelineOwner()
    {
        if (pipeline) {
            gst_element_set_state(pipeline, GST_STATE_NULL);
            gst_object_unref(pipeline);
        }
    }
};

} // namespace coart::gstreamer
