#include "core/live/OscSender.h"

#include "core/Error.h"
#include "core/io/EnumNames.h"
#include "core/live/VrmVisemes.h"

#include <lo/lo.h>
#include <netdb.h>
#include <sys/socket.h>

#include <algorithm>
#include <optional>
#include <string_view>
#include <utility>

namespace coart {

namespace {

constexpr std::size_t kMinPacketBytes = 256;
constexpr std::size_t kBundleHeaderBytes = 16; // "#bundle\0" + time tag
constexpr std::size_t kElementSizeBytes = 4;   // each bundle element's length prefix

// OSC 1.0 address parts: printable ASCII except space and # * , / ? [ ] { } (they are pattern syntax).
bool isOscAddressPart(const std::string& s)
{
    if (s.empty())
        return false;
    for (unsigned char c : s)
        if (c <= ' ' || c >= 127 || std::string_view("#*,/?[]{}").find(static_cast<char>(c)) != std::string_view::npos)
            return false;
    return true;
}

void requireAddressPart(const std::string& name, const std::string& what)
{
    if (!isOscAddressPart(name))
        throw Error("OSC coart scheme: " + what + " \"" + name +
                    "\" cannot be part of an OSC address (no spaces or any of # * , / ? [ ] { })");
}

std::string checkedPrefix(const std::string& prefix)
{
    const std::string quoted = "OSC prefix \"" + prefix + "\"";
    if (prefix.size() < 2 || prefix.front() != '/')
        throw Error(quoted + ": must start with '/' and name something, e.g. /coart");
    if (prefix.back() == '/')
        throw Error(quoted + ": must not end with '/'");
    std::size_t start = 1;
    while (start <= prefix.size()) {
        const auto slash = prefix.find('/', start);
        const std::string part = prefix.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
        if (!isOscAddressPart(part))
            throw Error(quoted + ": \"" + part + "\" is not a valid OSC address part (empty, or has a space or "
                        "one of # * , ? [ ] { })");
        if (slash == std::string::npos)
            break;
        start = slash + 1;
    }
    return prefix;
}

// liblo resolves lazily at the first send; resolving here turns a typo into an error before any analysis.
// IPv4 only: Debian's liblo 0.31 is built without IPv6 (it fails every send to an IPv6 address).
void requireResolvable(const OscEndpoint& e)
{
    const std::string quoted = "OSC address \"" + formatOscEndpoint(e) + "\"";
    if (e.host.find(':') != std::string::npos)
        throw Error(quoted + ": IPv6 is not supported by this build of liblo; use an IPv4 address or host name");
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    hints.ai_flags = AI_NUMERICSERV;
    addrinfo* result = nullptr;
    const std::string port = std::to_string(e.port);
    const int rc = getaddrinfo(e.host.c_str(), port.c_str(), &hints, &result);
    if (rc != 0)
        throw Error(quoted + ": cannot resolve host \"" + e.host + "\" to an IPv4 address (" + gai_strerror(rc) +
                    ")");
    freeaddrinfo(result);
}

// One frame's messages in order; owns them until they are handed to a bundle.
class MessageList {
public:
    MessageList() = default;
    MessageList(const MessageList&) = delete;
    MessageList& operator=(const MessageList&) = delete;
    ~MessageList()
    {
        for (auto& item : items_)
            if (item.second)
                lo_message_free(item.second);
    }
    lo_message add(const std::string* path)
    {
        items_.emplace_back(path, lo_message_new());
        return items_.back().second;
    }
    // Hands the messages to bundles of at most `maxBytes` and passes each bundle to `send`.
    template <typename Send>
    void sendAsBundles(std::size_t maxBytes, Send&& send)
    {
        std::size_t i = 0;
        while (i < items_.size()) {
            lo_bundle b = lo_bundle_new(LO_TT_IMMEDIATE);
            std::size_t bytes = kBundleHeaderBytes;
            std::size_t count = 0;
            while (i < items_.size()) {
                const auto& [path, m] = items_[i];
                const std::size_t size = kElementSizeBytes + lo_message_length(m, path->c_str());
                if (count > 0 && bytes + size > maxBytes)
                    break;
                // The bundle takes ownership (liblo 0.31 does not add a reference; lo_bundle_free_recursive
                // frees the message) and copies the path.
                lo_bundle_add_message(b, path->c_str(), m);
                items_[i].second = nullptr;
                bytes += size;
                ++count;
                ++i;
            }
            const bool ok = send(b);
            lo_bundle_free_recursive(b);
            if (!ok) {
                items_.erase(items_.begin(), items_.begin() + static_cast<std::ptrdiff_t>(i));
                return;
            }
        }
        items_.clear();
    }

private:
    std::vector<std::pair<const std::string*, lo_message>> items_;
};

} // namespace

namespace {
constexpr EnumNames<OscScheme, 2> kSchemes{{{OscScheme::Vmc, "vmc"}, {OscScheme::Coart, "coart"}}};
} // namespace

const char* oscSchemeName(OscScheme scheme) { return enumName(kSchemes, scheme); }

OscScheme oscSchemeFromName(const std::string& name) { return enumFromName(kSchemes, name, "OSC scheme"); }

struct OscSender::Impl {
    OscSenderOptions options;
    std::size_t muscleCount = 0;
    lo_address address = nullptr;
    long long packets = 0;
    // vmc
    std::optional<BlendshapeEvaluator> evaluator;
    // Addresses are built once; messages point at these strings until they are sent.
    std::string valPath = "/VMC/Ext/Blend/Val", applyPath = "/VMC/Ext/Blend/Apply";
    // coart
    std::string framePath, vectorPath, mouthPath;
    std::vector<std::string> musclePaths, regionPaths;

    ~Impl()
    {
        if (address)
            lo_address_free(address);
    }

    std::string entryName(std::size_t region, const RegionState& s) const
    {
        if (s.neutral())
            return "neutral";
        const auto& names = options.entryNames;
        if (region < names.size() && s.entry < static_cast<int>(names[region].size()))
            return names[region][static_cast<std::size_t>(s.entry)];
        return std::to_string(s.entry);
    }

    void buildVmc(const FrameAnalysis& a, std::optional<MouthShape> mouth, MessageList& list) const
    {
        std::vector<double> values = evaluator->evaluate(a.levels);
        std::vector<std::string> names = evaluator->names();
        if (mouth) {
            // The visemes after the mapped shapes; a shape both name (the default mapping's jawOpen, from jaw-drop)
            // is sent once, with the larger value: the face's jaw when it opens wider than the voice's.
            const VrmVisemeWeights w = vrmVisemes(*mouth);
            const auto put = [&](const char* name, double value) {
                const auto it = std::find(names.begin(), names.end(), name);
                if (it == names.end()) {
                    names.emplace_back(name);
                    values.push_back(value);
                } else {
                    double& v = values[static_cast<std::size_t>(it - names.begin())];
                    v = std::max(v, value);
                }
            };
            for (std::size_t i = 0; i < kVrmVowels.size(); ++i)
                put(kVrmVowels[i], w.vowels[i]);
            put(kJawOpen, w.jawOpen);
        }
        for (std::size_t b = 0; b < names.size(); ++b) {
            lo_message m = list.add(&valPath);
            lo_message_add_string(m, names[b].c_str());
            lo_message_add_float(m, static_cast<float>(values[b]));
        }
        list.add(&applyPath);
    }

    void buildCoart(const FrameAnalysis& a, int frame, double time, std::optional<MouthShape> mouth,
                    MessageList& list) const
    {
        lo_message head = list.add(&framePath);
        lo_message_add_int32(head, frame);
        lo_message_add_float(head, static_cast<float>(time));
        lo_message_add_int32(head, a.found ? 1 : 0);
        for (std::size_t i = 0; i < musclePaths.size(); ++i)
            lo_message_add_float(list.add(&musclePaths[i]), static_cast<float>(a.levels[i]));
        lo_message all = list.add(&vectorPath);
        for (double level : a.levels)
            lo_message_add_float(all, static_cast<float>(level));
        for (std::size_t r = 0; r < regionPaths.size() && r < a.regions.size(); ++r) {
            const RegionState& s = a.regions[r];
            lo_message m = list.add(&regionPaths[r]);
            lo_message_add_string(m, entryName(r, s).c_str());
            lo_message_add_int32(m, s.state);
            lo_message_add_float(m, static_cast<float>(s.level));
            lo_message_add_float(m, static_cast<float>(s.confidence));
        }
        if (mouth) {
            const VrmVisemeWeights w = vrmVisemes(*mouth);
            lo_message m = list.add(&mouthPath);
            lo_message_add_string(m, std::string(1, shapeLetter(*mouth)).c_str());
            for (double v : w.vowels)
                lo_message_add_float(m, static_cast<float>(v));
            lo_message_add_float(m, static_cast<float>(w.jawOpen));
        }
    }
};

OscSender::OscSender(const FaceTemplate& t, OscSenderOptions options) : impl_(std::make_unique<Impl>())
{
    Impl& d = *impl_;
    d.options = std::move(options);
    d.muscleCount = t.muscles.size();
    const OscEndpoint& e = d.options.endpoint;
    if (e.port < 1 || e.port > 65535)
        throw Error("OSC address \"" + formatOscEndpoint(e) + "\": the port is outside 1..65535");
    if (d.options.maxPacketBytes < kMinPacketBytes)
        throw Error("OSC: maximum packet size " + std::to_string(d.options.maxPacketBytes) + " is below " +
                    std::to_string(kMinPacketBytes) + " bytes");
    if (d.options.scheme == OscScheme::Vmc) {
        d.evaluator.emplace(d.options.mapping, t, d.options.mappingSource);
    } else {
        const std::string prefix = checkedPrefix(d.options.prefix);
        d.framePath = prefix + "/frame";
        d.vectorPath = prefix + "/muscles";
        d.mouthPath = prefix + "/mouth";
        for (const auto& m : t.muscles) {
            requireAddressPart(m.name, "muscle");
            d.musclePaths.push_back(prefix + "/muscle/" + m.name);
        }
        for (const auto& r : t.regions) {
            requireAddressPart(r.name, "region");
            d.regionPaths.push_back(prefix + "/region/" + r.name);
        }
    }
    requireResolvable(e);
    d.address = lo_address_new(e.host.c_str(), std::to_string(e.port).c_str());
    if (!d.address)
        throw Error("OSC address \"" + formatOscEndpoint(e) + "\": liblo cannot create it");
}

OscSender::~OscSender() = default;

void OscSender::send(const CurveFrame& frame) { send(frame.analysis, frame.frame, frame.time, frame.mouthCue); }

void OscSender::send(const FrameAnalysis& analysis, int frame, double time, std::optional<MouthShape> mouth)
{
    Impl& d = *impl_;
    if (analysis.levels.size() != d.muscleCount)
        throw Error("OSC: frame " + std::to_string(frame) + " has " + std::to_string(analysis.levels.size()) +
                    " muscle levels, the template has " + std::to_string(d.muscleCount));
    MessageList list;
    if (d.options.scheme == OscScheme::Vmc)
        d.buildVmc(analysis, mouth, list);
    else
        d.buildCoart(analysis, frame, time, mouth, list);
    std::string failure;
    list.sendAsBundles(d.options.maxPacketBytes, [&](lo_bundle b) {
        if (lo_send_bundle(d.address, b) < 0) {
            const char* why = lo_address_errstr(d.address);
            failure = why ? why : "unknown error";
            return false;
        }
        ++d.packets;
        return true;
    });
    if (!failure.empty())
        throw Error("OSC to " + target() + ": cannot send frame " + std::to_string(frame) + " (" + failure + ")");
}

std::vector<std::string> OscSender::blendshapeNames() const
{
    return impl_->evaluator ? impl_->evaluator->names() : std::vector<std::string>{};
}

std::string OscSender::target() const { return formatOscEndpoint(impl_->options.endpoint); }

long long OscSender::packetsSent() const { return impl_->packets; }

} // namespace coart
