#pragma once
// A real OSC receiver for the live-output tests: a liblo server thread on a port liblo chooses, recording every
// message (address, type tags, arguments) and the bundle it came in. liblo 0.31 cannot bind one interface (its
// "ip" argument only serves multicast), so the socket listens on all of them; the senders under test target
// 127.0.0.1.
#include <lo/lo.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <string>
#include <variant>
#include <vector>

namespace coart::test {

struct OscReceived {
    std::string path, types;
    std::vector<std::variant<int, float, std::string>> args;
    int bundle = 0; ///< 1-based number of the bundle it arrived in; 0: outside any bundle
};

class OscReceiver {
public:
    OscReceiver()
    {
        // NULL port: liblo picks a free one.
        thread_ = lo_server_thread_new_with_proto(nullptr, LO_UDP, &OscReceiver::onError);
        if (!thread_)
            return;
        lo_server_thread_add_method(thread_, nullptr, nullptr, &OscReceiver::onMessage, this);
        lo_server_add_bundle_handlers(lo_server_thread_get_server(thread_), &OscReceiver::onBundleStart,
                                      &OscReceiver::onBundleEnd, this);
        lo_server_thread_start(thread_);
    }
    ~OscReceiver()
    {
        if (thread_) {
            lo_server_thread_stop(thread_);
            lo_server_thread_free(thread_);
        }
    }
    OscReceiver(const OscReceiver&) = delete;
    OscReceiver& operator=(const OscReceiver&) = delete;

    bool valid() const { return thread_ != nullptr; }
    int port() const { return thread_ ? lo_server_thread_get_port(thread_) : 0; }

    /// Everything received once at least `count` messages are in, or what arrived within `timeout`.
    std::vector<OscReceived> waitFor(std::size_t count, std::chrono::milliseconds timeout = std::chrono::seconds(10))
    {
        std::unique_lock lock(mutex_);
        arrived_.wait_for(lock, timeout, [&] { return messages_.size() >= count; });
        return messages_;
    }
    /// Everything received so far.
    std::vector<OscReceived> messages()
    {
        std::lock_guard lock(mutex_);
        return messages_;
    }
    int bundles()
    {
        std::lock_guard lock(mutex_);
        return bundles_;
    }

private:
    static void onError(int, const char*, const char*) {}

    static int onBundleStart(lo_timetag, void* self)
    {
        auto* r = static_cast<OscReceiver*>(self);
        std::lock_guard lock(r->mutex_);
        r->current_ = ++r->bundles_;
        return 0;
    }
    static int onBundleEnd(void* self)
    {
        auto* r = static_cast<OscReceiver*>(self);
        std::lock_guard lock(r->mutex_);
        r->current_ = 0;
        return 0;
    }
    static int onMessage(const char* path, const char* types, lo_arg** argv, int argc, lo_message, void* self)
    {
        auto* r = static_cast<OscReceiver*>(self);
        OscReceived m;
        m.path = path;
        m.types = types ? types : "";
        // An argument lies in the message at a 4-byte boundary while lo_arg, a union with 8-byte members, needs 8:
        // `argv[i]->f` is a misaligned member access (UBSan under make sanitize), so the bytes are copied instead.
        const auto value = [&](int i, auto v) {
            std::memcpy(&v, argv[i], sizeof v);
            return v;
        };
        for (int i = 0; i < argc; ++i) {
            switch (m.types[static_cast<std::size_t>(i)]) {
            case LO_INT32: m.args.emplace_back(value(i, std::int32_t{})); break;
            case LO_FLOAT: m.args.emplace_back(value(i, float{})); break;
            case LO_STRING: m.args.emplace_back(std::string(reinterpret_cast<const char*>(argv[i]))); break;
            default: m.args.emplace_back(std::string("<other>")); break;
            }
        }
        {
            std::lock_guard lock(r->mutex_);
            m.bundle = r->current_;
            r->messages_.push_back(std::move(m));
        }
        r->arrived_.notify_all();
        return 0;
    }

    lo_server_thread thread_ = nullptr;
    std::mutex mutex_;
    std::condition_variable arrived_;
    std::vector<OscReceived> messages_;
    int bundles_ = 0, current_ = 0;
};

} // namespace coart::test
