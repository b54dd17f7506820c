#pragma once
// OscSender — live output of the muscle vector over OSC/UDP (paper, abstract: the muscle vector "may be used to drive
// any similarly parameterized 3D facial model"), one frame at a time, for `coart analyze --osc` and the studio's
// live preview. Two address schemes (docs/live-output.md):
//   vmc   — VMC protocol blendshapes: `/VMC/Ext/Blend/Val s f` (name, value) for every mapped blendshape, then
//           `/VMC/Ext/Blend/Apply`; values from a BlendshapeMapping. What VSeeFace, VirtualMotionCapture,
//           EVMC4U and VMC4B receive.
//   coart — the raw analysis under a prefix (default /coart): `<prefix>/frame i f i` (frame, time, found),
//           `<prefix>/muscle/<muscle> f` per muscle, `<prefix>/muscles f…` (the whole vector),
//           `<prefix>/region/<region> s i f f` (entry, state, level, confidence) per region.
// While the voice drives the mouth (a frame with a mouth cue, issue 25), the frame also carries the cue's visemes
// (core/live/VrmVisemes): vmc gets VRM's `aa ih ou ee oh` and `jawOpen` as blendshape values after the mapped
// ones (a name the mapping drives too takes the larger value), coart gets `<prefix>/mouth s f f f f f f` (the
// shape's letter, aa ih ou ee oh, jawOpen). Without a cue nothing of it is sent: the receiver's own lip sync rules.
// Each frame goes out as OSC bundles (immediate time tag) of at most maxPacketBytes, so one UDP datagram never
// exceeds the Ethernet MTU; a frame that does not fit in one is split in order, VMC's Apply in the last bundle.
// liblo is behind a pimpl: nothing outside OscSender.cpp includes its headers.
#include "core/analyze/Curves.h"
#include "core/live/BlendshapeMapping.h"
#include "core/live/OscEndpoint.h"
#include "core/lipsync/MouthShape.h"
#include "core/model/FaceTemplate.h"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace coart {

enum class OscScheme { Vmc, Coart };
const char* oscSchemeName(OscScheme scheme);            ///< "vmc" / "coart"
OscScheme oscSchemeFromName(const std::string& name); ///< throws coart::Error naming the scheme otherwise

struct OscSenderOptions {
    OscEndpoint endpoint;                              ///< default 127.0.0.1:39539 (VMC's usual port)
    OscScheme scheme = OscScheme::Vmc;
    std::string prefix = "/coart";                     ///< coart scheme: starts with '/', no trailing '/'
    BlendshapeMapping mapping = defaultBlendshapeMapping(); ///< vmc scheme
    std::string mappingSource = "default blendshape mapping"; ///< names the mapping in errors (its file)
    /// coart scheme: entry names per template region (entryNames(model)) for the region messages; empty: the
    /// entry's index as text.
    std::vector<std::vector<std::string>> entryNames;
    std::size_t maxPacketBytes = 1400;                 ///< per UDP datagram; at least 256
};

class OscSender {
public:
    /// Resolves the host and checks the options against the template. Throws coart::Error naming the address
    /// (a host that does not resolve), the prefix or a muscle/region name unusable in an OSC address, or the
    /// mapping's bad entry.
    OscSender(const FaceTemplate& t, OscSenderOptions options);
    ~OscSender();
    OscSender(const OscSender&) = delete;
    OscSender& operator=(const OscSender&) = delete;

    /// Sends one frame (its levels must have one value per template muscle), with its mouth cue's visemes when it
    /// has one. Throws coart::Error naming the address when the network refuses the datagram (no route, host
    /// unreachable…).
    void send(const CurveFrame& frame);
    void send(const FrameAnalysis& analysis, int frame, double time, std::optional<MouthShape> mouth = {});

    /// The blendshapes the vmc scheme sends, in order (empty for the coart scheme).
    std::vector<std::string> blendshapeNames() const;
    /// "HOST:PORT", for messages.
    std::string target() const;
    /// UDP datagrams (bundles) sent so far.
    long long packetsSent() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace coart
