#include "db/MatrixBlob.h"

#include "core/Error.h"

#include <zlib.h>

#include <bit>
#include <cstring>

namespace coart::db {

namespace {

static_assert(std::endian::native == std::endian::little, "MatrixBlob stores little-endian values");

constexpr char kMagic[4] = {'C', 'A', 'M', 'X'};
constexpr std::uint16_t kVersion = 1;
constexpr std::uint16_t kFloat64 = 1;
constexpr std::size_t kHeader = 20;
// Largest matrix a project may hold: 2^27 values (1 GiB); a canonical 160x200 region basis is ~32,000 x 16.
constexpr std::uint64_t kMaxValues = 1ull << 27;

template <typename T>
void put(std::vector<std::uint8_t>& out, std::size_t at, T v)
{
    std::memcpy(out.data() + at, &v, sizeof v);
}

template <typename T>
T get(const std::vector<std::uint8_t>& in, std::size_t at)
{
    T v;
    std::memcpy(&v, in.data() + at, sizeof v);
    return v;
}

} // namespace

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc)
{
    // zlib's (already linked through libzip and OpenCV); crc32_z takes a size_t length.
    return static_cast<std::uint32_t>(::crc32_z(crc, static_cast<const Bytef*>(data), size));
}

std::vector<std::uint8_t> encodeMatrix(const Eigen::MatrixXd& m)
{
    const std::size_t payload = static_cast<std::size_t>(m.size()) * sizeof(double);
    std::vector<std::uint8_t> out(kHeader + payload);
    std::memcpy(out.data(), kMagic, 4);
    put<std::uint16_t>(out, 4, kVersion);
    put<std::uint16_t>(out, 6, kFloat64);
    put<std::uint32_t>(out, 8, static_cast<std::uint32_t>(m.rows()));
    put<std::uint32_t>(out, 12, static_cast<std::uint32_t>(m.cols()));
    if (payload)
        std::memcpy(out.data() + kHeader, m.data(), payload); // Eigen's default storage is column-major
    put<std::uint32_t>(out, 16, crc32(out.data() + kHeader, payload));
    return out;
}

std::vector<std::uint8_t> encodeVector(const Eigen::VectorXd& v) { return encodeMatrix(v); }

MatrixShape matrixBlobShape(const std::vector<std::uint8_t>& blob, const std::string& what)
{
    if (blob.size() < kHeader)
        throw Error(what + ": matrix blob is " + std::to_string(blob.size()) + " bytes, shorter than its header");
    if (std::memcmp(blob.data(), kMagic, 4) != 0)
        throw Error(what + ": not a matrix blob (bad magic)");
    const auto version = get<std::uint16_t>(blob, 4);
    if (version != kVersion)
        throw Error(what + ": matrix blob version " + std::to_string(version) + " is not supported (this build reads " +
                    std::to_string(kVersion) + ")");
    if (get<std::uint16_t>(blob, 6) != kFloat64)
        throw Error(what + ": unknown scalar type in matrix blob");
    const std::uint64_t rows = get<std::uint32_t>(blob, 8), cols = get<std::uint32_t>(blob, 12);
    if (rows > kMaxValues || cols > kMaxValues || rows * cols > kMaxValues)
        throw Error(what + ": matrix of " + std::to_string(rows) + " x " + std::to_string(cols) + " is too large");
    if (blob.size() != kHeader + rows * cols * sizeof(double))
        throw Error(what + ": matrix blob of " + std::to_string(rows) + " x " + std::to_string(cols) + " should be " +
                    std::to_string(kHeader + rows * cols * sizeof(double)) + " bytes but is " +
                    std::to_string(blob.size()));
    return {static_cast<long long>(rows), static_cast<long long>(cols)};
}

Eigen::MatrixXd decodeMatrix(const std::vector<std::uint8_t>& blob, const std::string& what, MatrixShape expected)
{
    const MatrixShape s = matrixBlobShape(blob, what);
    if ((expected.rows >= 0 && s.rows != expected.rows) || (expected.cols >= 0 && s.cols != expected.cols))
        throw Error(what + ": stored matrix is " + std::to_string(s.rows) + " x " + std::to_string(s.cols) +
                    ", expected " + (expected.rows >= 0 ? std::to_string(expected.rows) : std::string("any")) +
                    " x " + (expected.cols >= 0 ? std::to_string(expected.cols) : std::string("any")));
    const std::size_t payload = blob.size() - kHeader;
    if (crc32(blob.data() + kHeader, payload) != get<std::uint32_t>(blob, 16))
        throw Error(what + ": matrix blob checksum mismatch (the stored values are damaged)");
    Eigen::MatrixXd m(s.rows, s.cols);
    if (payload)
        std::memcpy(m.data(), blob.data() + kHeader, payload);
    return m;
}

Eigen::VectorXd decodeVector(const std::vector<std::uint8_t>& blob, const std::string& what, long long size)
{
    return decodeMatrix(blob, what, {size, 1});
}

} // namespace coart::db
