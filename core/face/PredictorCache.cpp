#include "core/face/PredictorCache.h"

#include <chrono>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace coart::face_detail {
namespace {

namespace fs = std::filesystem;

// dlib keeps the predictor's members private and gives no way to read them but its serializer. An explicit
// instantiation may name private members ([temp.spec.general]/6: the usual access checking rules do not apply to
// names in explicit instantiations), so these yield pointers to the four members serialize() writes, and nothing
// else. Only the cache's writer reads them.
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

// The file (this machine's byte order and float layout: a cache never leaves the machine that made it):
//   "COARTSP\0", u32 format, u32 path length, the path, zero padding to 8 bytes, u64 size, i64 mtime   (the key)
//   u32 n (coordinates: 2 per landmark), cascades C, trees per cascade T, splits per tree S, features F, 0
//   float initial[n]
//   u32 idx1[C][T][S], u32 idx2[C][T][S], float thresh[C][T][S]
//   float leaves[C][T][S + 1][n]
//   u32 anchors[C][F], float deltas[C][F][2]
//   u64 end marker
// Every array starts 4-byte aligned (the key is padded), so the evaluator reads them in place.
constexpr char kMagic[8] = {'C', 'O', 'A', 'R', 'T', 'S', 'P', '\0'};
constexpr std::uint32_t kFormat = 2;
constexpr std::uint64_t kEnd = 0x2E444E452E505343ULL; // any value: a file cut short does not end with it

std::size_t keyBytes(const PredictorKey& key)
{
    const std::size_t head = sizeof kMagic + 2 * sizeof(std::uint32_t) + key.path.size();
    return (head + 7) / 8 * 8 + 2 * sizeof(std::uint64_t);
}

struct Shape {
    std::uint32_t n = 0, cascades = 0, trees = 0, splits = 0, features = 0;
    std::size_t nodes() const { return std::size_t(cascades) * trees * splits; }
    std::size_t leafFloats() const { return std::size_t(cascades) * trees * (splits + 1) * n; }
    /// The bytes after the key, from the header of counts to the end marker.
    std::size_t bodyBytes() const
    {
        return 6 * sizeof(std::uint32_t) + n * sizeof(float) + 3 * nodes() * 4 + leafFloats() * sizeof(float) +
               std::size_t(cascades) * features * 3 * 4 + sizeof kEnd;
    }
};

template <typename T>
void put(std::string& out, const T& v)
{
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <typename T>
T get(const char*& p)
{
    T v;
    std::memcpy(&v, p, sizeof v);
    p += sizeof v;
    return v;
}

} // namespace

PredictorKey predictorKey(const fs::path& model)
{
    PredictorKey key;
    key.path = fs::canonical(model).string();
    key.size = fs::file_size(key.path);
    key.mtimeNs =
        std::chrono::duration_cast<std::chrono::nanoseconds>(fs::last_write_time(key.path).time_since_epoch()).count();
    return key;
}

fs::path predictorCacheFile(const fs::path& cacheDir, const PredictorKey& key)
{
    std::ostringstream name;
    name << "shape_predictor-" << std::hex << std::hash<std::string>{}(key.path) << ".v" << kFormat << ".bin";
    return cacheDir / name.str();
}

bool writePredictorCache(const fs::path& file, const PredictorKey& key, const dlib::shape_predictor& predictor)
{
    const auto& initial = predictor.*memberOf(InitialShape{});
    const auto& forests = predictor.*memberOf(Forests{});
    const auto& anchors = predictor.*memberOf(AnchorIdx{});
    const auto& deltas = predictor.*memberOf(Deltas{});
    Shape s;
    s.n = static_cast<std::uint32_t>(initial.size());
    s.cascades = static_cast<std::uint32_t>(forests.size());
    if (s.n == 0 || forests.empty() || forests[0].empty() || anchors.size() != forests.size() ||
        deltas.size() != forests.size())
        return false;
    s.trees = static_cast<std::uint32_t>(forests[0].size());
    s.splits = static_cast<std::uint32_t>(forests[0][0].splits.size());
    s.features = static_cast<std::uint32_t>(anchors[0].size());
    for (std::size_t c = 0; c < forests.size(); ++c) {
        if (forests[c].size() != s.trees || anchors[c].size() != s.features || deltas[c].size() != s.features)
            return false;
        for (const auto& tree : forests[c]) {
            if (tree.splits.size() != s.splits || tree.leaf_values.size() != s.splits + 1)
                return false;
            for (const auto& leaf : tree.leaf_values)
                if (leaf.size() != initial.size())
                    return false;
        }
    }

    std::string out;
    out.reserve(keyBytes(key) + s.bodyBytes());
    out.append(kMagic, sizeof kMagic);
    put(out, kFormat);
    put(out, static_cast<std::uint32_t>(key.path.size()));
    out += key.path;
    out.resize((out.size() + 7) / 8 * 8, '\0');
    put(out, static_cast<std::uint64_t>(key.size));
    put(out, static_cast<std::int64_t>(key.mtimeNs));
    for (std::uint32_t v : {s.n, s.cascades, s.trees, s.splits, s.features, std::uint32_t(0)})
        put(out, v);
    out.append(reinterpret_cast<const char*>(&initial(0)), s.n * sizeof(float));
    for (int field = 0; field < 3; ++field)
        for (const auto& forest : forests)
            for (const auto& tree : forest)
                for (const auto& split : tree.splits) {
                    if (field == 0)
                        put(out, static_cast<std::uint32_t>(split.idx1));
                    else if (field == 1)
                        put(out, static_cast<std::uint32_t>(split.idx2));
                    else
                        put(out, split.thresh);
                }
    for (const auto& forest : forests)
        for (const auto& tree : forest)
            for (const auto& leaf : tree.leaf_values)
                out.append(reinterpret_cast<const char*>(&leaf(0)), s.n * sizeof(float));
    for (const auto& level : anchors)
        for (unsigned long a : level)
            put(out, static_cast<std::uint32_t>(a));
    for (const auto& level : deltas)
        for (const auto& d : level) {
            put(out, d.x());
            put(out, d.y());
        }
    put(out, kEnd);

    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    const fs::path part = file.string() + "." + std::to_string(::getpid()) + ".part";
    {
        std::ofstream f(part, std::ios::binary);
        if (!f.write(out.data(), static_cast<std::streamsize>(out.size())) || !f.flush()) {
            f.close();
            fs::remove(part, ec);
            return false;
        }
    }
    fs::rename(part, file, ec);
    if (ec)
        fs::remove(part, ec);
    return !ec;
}

std::unique_ptr<MappedShapePredictor> MappedShapePredictor::open(const fs::path& file, const PredictorKey& key)
{
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return nullptr;
    struct stat st {};
    const bool sized = ::fstat(fd, &st) == 0 && static_cast<std::size_t>(st.st_size) > keyBytes(key) + 6 * 4;
    // Populated now, so the first frames pay no page faults (a live preview's latency); the pages are the page
    // cache's, shared with every other process that maps the cache.
    void* map = sized ? ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0)
                      : MAP_FAILED;
    ::close(fd);
    if (map == MAP_FAILED)
        return nullptr;
    std::unique_ptr<MappedShapePredictor> m(new MappedShapePredictor);
    m->map_ = map;
    m->length_ = static_cast<std::size_t>(st.st_size);

    // The key, then the counts: the file's length must be exactly what they say.
    const char* base = static_cast<const char*>(map);
    const char* p = base;
    if (std::memcmp(p, kMagic, sizeof kMagic) != 0)
        return nullptr;
    p += sizeof kMagic;
    if (get<std::uint32_t>(p) != kFormat || get<std::uint32_t>(p) != key.path.size() ||
        std::memcmp(p, key.path.data(), key.path.size()) != 0)
        return nullptr;
    p = base + keyBytes(key) - 2 * sizeof(std::uint64_t);
    if (get<std::uint64_t>(p) != key.size || get<std::int64_t>(p) != key.mtimeNs)
        return nullptr;
    Shape s;
    s.n = get<std::uint32_t>(p);
    s.cascades = get<std::uint32_t>(p);
    s.trees = get<std::uint32_t>(p);
    s.splits = get<std::uint32_t>(p);
    s.features = get<std::uint32_t>(p);
    (void)get<std::uint32_t>(p);
    // Bounds on the counts before they are multiplied: far above the 68-point model's (136, 15, 500, 15, 500).
    if (s.n == 0 || s.n % 2 != 0 || s.n > 4096 || s.cascades > 64 || s.trees > 4096 || s.splits > 1023 ||
        s.features > 65536 || m->length_ != keyBytes(key) + s.bodyBytes())
        return nullptr;

    m->cascades_ = s.cascades;
    m->trees_ = s.trees;
    m->splits_ = s.splits;
    m->initial_.set_size(s.n);
    std::memcpy(&m->initial_(0), p, s.n * sizeof(float));
    p += s.n * sizeof(float);
    m->idx1_ = reinterpret_cast<const std::uint32_t*>(p);
    m->idx2_ = m->idx1_ + s.nodes();
    m->thresh_ = reinterpret_cast<const float*>(m->idx2_ + s.nodes());
    m->leaves_ = m->thresh_ + s.nodes();
    p = reinterpret_cast<const char*>(m->leaves_ + s.leafFloats());
    m->anchors_.assign(s.cascades, std::vector<unsigned long>(s.features));
    m->deltas_.assign(s.cascades, std::vector<dlib::vector<float, 2>>(s.features));
    for (auto& level : m->anchors_)
        for (auto& a : level)
            a = get<std::uint32_t>(p);
    for (auto& level : m->deltas_)
        for (auto& d : level) {
            const float x = get<float>(p);
            const float y = get<float>(p);
            d = dlib::vector<float, 2>(x, y);
        }
    if (get<std::uint64_t>(p) != kEnd)
        return nullptr;
    // What dlib's fit relies on without checking it (Debian builds dlib without asserts): every split reads two of
    // its level's features, every anchor is a landmark. A cache damaged in a way that keeps its length fails here
    // instead of reading out of bounds.
    for (std::size_t i = 0; i < s.nodes(); ++i)
        if (m->idx1_[i] >= s.features || m->idx2_[i] >= s.features)
            return nullptr;
    for (const auto& level : m->anchors_)
        for (unsigned long a : level)
            if (a >= s.n / 2)
                return nullptr;
    return m;
}

MappedShapePredictor::~MappedShapePredictor()
{
    if (map_)
        ::munmap(map_, length_);
}

} // namespace coart::face_detail
