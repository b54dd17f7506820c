#include "core/face/PredictorCache.h"

#include <dlib/image_processing/shape_predictor.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <type_traits>
#include <vector>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

// dlib keeps the predictor's members private and gives no way to set them but its own slow parser. An explicit
// instantiation may name private members ([temp.spec.general]/6: the usual access checking rules do not apply to
// names in explicit instantiations), so these yield pointers to the four members deserialize() fills, and nothing
// else.
namespace coart::face_detail {
namespace {

template <typename Tag, typename Tag::type Member>
struct MemberAccess {
    friend typename Tag::type memberOf(Tag) { return Member; }
};
struct InitialShape {
    using type = dlib::matrix<float, 0, 1> dlib::shape_predictor::*;
    friend type memberOf(InitialShape);
};
struct Forests {
    using type = std::vector<std::vector<dlib::impl::regression_tree>> dlib::shape_predictor::*;
    friend type memberOf(Forests);
};
struct AnchorIdx {
    using type = std::vector<std::vector<unsigned long>> dlib::shape_predictor::*;
    friend type memberOf(AnchorIdx);
};
struct Deltas {
    using type = std::vector<std::vector<dlib::vector<float, 2>>> dlib::shape_predictor::*;
    friend type memberOf(Deltas);
};

template struct MemberAccess<InitialShape, &dlib::shape_predictor::initial_shape>;
template struct MemberAccess<Forests, &dlib::shape_predictor::forests>;
template struct MemberAccess<AnchorIdx, &dlib::shape_predictor::anchor_idx>;
template struct MemberAccess<Deltas, &dlib::shape_predictor::deltas>;


namespace fs = std::filesystem;

// The file: magic, format version, the key (path length + path, size, mtime), then the members as counts and raw
// little-endian arrays (this machine's float and integer layout: a cache never leaves the machine that made it),
// and an end marker that a truncated file lacks.
constexpr char kMagic[8] = {'C', 'O', 'A', 'R', 'T', 'S', 'P', '\0'};
constexpr std::uint32_t kFormat = 1;
constexpr std::uint64_t kEnd = 0x2E444E452E505343ULL; // any value: a file cut short does not end with it

class Writer {
public:
    template <typename T>
    void put(const T& v)
    {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    void putFloats(const float* p, std::size_t n) { bytes_.append(reinterpret_cast<const char*>(p), n * sizeof(float)); }
    const std::string& bytes() const { return bytes_; }

private:
    std::string bytes_;
};

// Reads from the file's bytes, refusing to run past their end; every count is checked against what is left, so a
// damaged cache fails the read instead of allocating without bound.
class Reader {
public:
    Reader(const char* data, std::size_t length) : p_(data), end_(data + length) {}
    template <typename T>
    bool get(T& v)
    {
        if (static_cast<std::size_t>(end_ - p_) < sizeof v)
            return false;
        std::memcpy(&v, p_, sizeof v);
        p_ += sizeof v;
        return true;
    }
    bool count(std::uint64_t& n, std::size_t itemBytes)
    {
        return get(n) && itemBytes > 0 && n <= static_cast<std::uint64_t>(end_ - p_) / itemBytes;
    }
    bool getFloats(float* out, std::size_t n)
    {
        if (static_cast<std::size_t>(end_ - p_) / sizeof(float) < n)
            return false;
        std::memcpy(out, p_, n * sizeof(float));
        p_ += n * sizeof(float);
        return true;
    }
    bool atEnd() const { return p_ == end_; }

private:
    const char* p_;
    const char* end_;
};

void putKey(Writer& w, const PredictorKey& key)
{
    w.put(static_cast<std::uint64_t>(key.path.size()));
    for (char c : key.path)
        w.put(c);
    w.put(static_cast<std::uint64_t>(key.size));
    w.put(static_cast<std::int64_t>(key.mtimeNs));
}

bool keyMatches(Reader& r, const PredictorKey& key)
{
    std::uint64_t n = 0;
    if (!r.count(n, 1) || n != key.path.size())
        return false;
    std::string path(n, '\0');
    for (char& c : path)
        if (!r.get(c))
            return false;
    std::uint64_t size = 0;
    std::int64_t mtime = 0;
    return r.get(size) && r.get(mtime) && path == key.path && size == key.size && mtime == key.mtimeNs;
}

bool readMatrix(Reader& r, dlib::matrix<float, 0, 1>& m)
{
    std::uint64_t n = 0;
    if (!r.count(n, sizeof(float)))
        return false;
    m.set_size(static_cast<long>(n));
    return n == 0 || r.getFloats(&m(0), n);
}

void putMatrix(Writer& w, const dlib::matrix<float, 0, 1>& m)
{
    w.put(static_cast<std::uint64_t>(m.size()));
    if (m.size() > 0)
        w.putFloats(&m(0), static_cast<std::size_t>(m.size()));
}

// What dlib's fit relies on without checking it (Debian builds dlib without asserts): every split reads two of its
// cascade's feature pixels, every leaf is a whole shape, a tree of n splits has n + 1 leaves, every anchor is a
// landmark. A cache damaged in a way that keeps its structure fails here instead of reading out of bounds.
bool consistent(const dlib::matrix<float, 0, 1>& initial,
                const std::vector<std::vector<dlib::impl::regression_tree>>& forests,
                const std::vector<std::vector<unsigned long>>& anchors,
                const std::vector<std::vector<dlib::vector<float, 2>>>& deltas)
{
    const unsigned long parts = static_cast<unsigned long>(initial.size() / 2);
    if (parts == 0 || initial.size() % 2 != 0)
        return false;
    for (std::size_t c = 0; c < forests.size(); ++c) {
        const std::size_t features = anchors[c].size();
        if (deltas[c].size() != features)
            return false;
        for (unsigned long a : anchors[c])
            if (a >= parts)
                return false;
        for (const auto& tree : forests[c]) {
            if (tree.leaf_values.size() != tree.splits.size() + 1)
                return false;
            for (const auto& s : tree.splits)
                if (s.idx1 >= features || s.idx2 >= features)
                    return false;
            for (const auto& leaf : tree.leaf_values)
                if (leaf.size() != initial.size())
                    return false;
        }
    }
    return true;
}

bool readMapped(const char* data, std::size_t length, const PredictorKey& key, dlib::shape_predictor& out);

} // namespace

PredictorKey predictorKey(const fs::path& model)
{
    PredictorKey key;
    key.path = fs::canonical(model).string();
    key.size = fs::file_size(key.path);
    key.mtimeNs = std::chrono::duration_cast<std::chrono::nanoseconds>(fs::last_write_time(key.path).time_since_epoch()).count();
    return key;
}

fs::path predictorCacheFile(const fs::path& cacheDir, const PredictorKey& key)
{
    std::ostringstream name;
    name << "shape_predictor-" << std::hex << std::hash<std::string>{}(key.path) << ".v" << kFormat << ".bin";
    return cacheDir / name.str();
}

bool readPredictorCache(const fs::path& file, const PredictorKey& key, dlib::shape_predictor& out)
{
    // Mapped, not read: the numbers are copied once, from the page cache into dlib's matrices, with no 68 MB buffer
    // to allocate and zero first (measured: that buffer's page faults cost as much as the copy).
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return false;
    struct stat st {};
    void* map = ::fstat(fd, &st) == 0 && st.st_size > 0
                    ? ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0)
                    : MAP_FAILED;
    ::close(fd);
    if (map == MAP_FAILED)
        return false;
    const std::size_t length = static_cast<std::size_t>(st.st_size);
    const bool read = readMapped(static_cast<const char*>(map), length, key, out);
    ::munmap(map, length);
    return read;
}

namespace {

bool readMapped(const char* data, std::size_t length, const PredictorKey& key, dlib::shape_predictor& out)
{
    Reader r(data, length);
    char magic[sizeof kMagic];
    std::uint32_t format = 0;
    for (char& c : magic)
        r.get(c);
    if (std::memcmp(magic, kMagic, sizeof kMagic) != 0 || !r.get(format) || format != kFormat || !keyMatches(r, key))
        return false;

    dlib::matrix<float, 0, 1> initial;
    std::vector<std::vector<dlib::impl::regression_tree>> forests;
    std::vector<std::vector<unsigned long>> anchors;
    std::vector<std::vector<dlib::vector<float, 2>>> deltas;
    std::uint64_t cascades = 0;
    if (!readMatrix(r, initial) || !r.count(cascades, sizeof(std::uint64_t)))
        return false;
    forests.resize(cascades);
    for (auto& forest : forests) {
        std::uint64_t trees = 0;
        if (!r.count(trees, 2 * sizeof(std::uint64_t)))
            return false;
        forest.resize(trees);
        for (auto& tree : forest) {
            std::uint64_t splits = 0, leaves = 0;
            if (!r.count(splits, 2 * sizeof(std::uint64_t) + sizeof(float)))
                return false;
            tree.splits.resize(splits);
            for (auto& s : tree.splits) {
                std::uint64_t a = 0, b = 0;
                if (!r.get(a) || !r.get(b) || !r.get(s.thresh))
                    return false;
                s.idx1 = a;
                s.idx2 = b;
            }
            if (!r.count(leaves, sizeof(std::uint64_t)))
                return false;
            tree.leaf_values.resize(leaves);
            for (auto& leaf : tree.leaf_values)
                if (!readMatrix(r, leaf))
                    return false;
        }
    }
    anchors.resize(cascades);
    for (auto& level : anchors) {
        std::uint64_t n = 0;
        if (!r.count(n, sizeof(std::uint64_t)))
            return false;
        level.resize(n);
        for (auto& a : level) {
            std::uint64_t v = 0;
            r.get(v); // count() checked that the bytes are there
            a = v;
        }
    }
    deltas.resize(cascades);
    for (auto& level : deltas) {
        std::uint64_t n = 0;
        if (!r.count(n, 2 * sizeof(float)))
            return false;
        level.resize(n);
        for (auto& d : level) {
            float x = 0, y = 0;
            r.get(x);
            r.get(y);
            d = dlib::vector<float, 2>(x, y);
        }
    }
    std::uint64_t end = 0;
    if (!r.get(end) || end != kEnd || !r.atEnd() || !consistent(initial, forests, anchors, deltas))
        return false;
    out.*memberOf(InitialShape{}) = std::move(initial);
    out.*memberOf(Forests{}) = std::move(forests);
    out.*memberOf(AnchorIdx{}) = std::move(anchors);
    out.*memberOf(Deltas{}) = std::move(deltas);
    return true;
}

} // namespace

bool writePredictorCache(const fs::path& file, const PredictorKey& key, const dlib::shape_predictor& predictor)
{
    Writer w;
    for (char c : kMagic)
        w.put(c);
    w.put(kFormat);
    putKey(w, key);
    const auto& forests = predictor.*memberOf(Forests{});
    putMatrix(w, predictor.*memberOf(InitialShape{}));
    w.put(static_cast<std::uint64_t>(forests.size()));
    for (const auto& forest : forests) {
        w.put(static_cast<std::uint64_t>(forest.size()));
        for (const auto& tree : forest) {
            w.put(static_cast<std::uint64_t>(tree.splits.size()));
            for (const auto& s : tree.splits) {
                w.put(static_cast<std::uint64_t>(s.idx1));
                w.put(static_cast<std::uint64_t>(s.idx2));
                w.put(s.thresh);
            }
            w.put(static_cast<std::uint64_t>(tree.leaf_values.size()));
            for (const auto& leaf : tree.leaf_values)
                putMatrix(w, leaf);
        }
    }
    for (const auto& level : predictor.*memberOf(AnchorIdx{})) {
        w.put(static_cast<std::uint64_t>(level.size()));
        for (unsigned long a : level)
            w.put(static_cast<std::uint64_t>(a));
    }
    for (const auto& level : predictor.*memberOf(Deltas{})) {
        w.put(static_cast<std::uint64_t>(level.size()));
        for (const auto& d : level) {
            w.put(d.x());
            w.put(d.y());
        }
    }
    w.put(kEnd);

    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    const fs::path part = file.string() + "." + std::to_string(::getpid()) + ".part";
    {
        std::ofstream out(part, std::ios::binary);
        if (!out.write(w.bytes().data(), static_cast<std::streamsize>(w.bytes().size())) || !out.flush()) {
            out.close();
            fs::remove(part, ec);
            return false;
        }
    }
    fs::rename(part, file, ec);
    if (ec)
        fs::remove(part, ec);
    return !ec;
}

} // namespace coart::face_detail
