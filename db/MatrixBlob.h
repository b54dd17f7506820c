#pragma once
// MatrixBlob — the binary form of a trained matrix in the project file (docs/project-format.md):
//   "CAMX" | u16 version (1) | u16 scalar type (1 = float64) | u32 rows | u32 cols | u32 CRC-32 of the payload
//   | rows*cols little-endian float64, column-major.
// Decoding is for untrusted files: the header, the expected shape, the exact byte size and the checksum are all
// checked before a single value is read, and each failure names the matrix and says what is wrong.
#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace coart::db {

std::vector<std::uint8_t> encodeMatrix(const Eigen::MatrixXd& m);
std::vector<std::uint8_t> encodeVector(const Eigen::VectorXd& v);

/// Expected shape; -1 accepts any extent in that dimension.
struct MatrixShape {
    long long rows = -1;
    long long cols = -1;
};

/// Throws coart::Error("<what>: ...") on a bad header, a shape other than `expected`, a wrong size or checksum.
Eigen::MatrixXd decodeMatrix(const std::vector<std::uint8_t>& blob, const std::string& what, MatrixShape expected = {});
Eigen::VectorXd decodeVector(const std::vector<std::uint8_t>& blob, const std::string& what, long long size = -1);

/// The shape stored in a blob's header (validated as decodeMatrix does, without reading the payload).
MatrixShape matrixBlobShape(const std::vector<std::uint8_t>& blob, const std::string& what);

/// CRC-32 (IEEE 802.3, as zlib's crc32) of a byte range.
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

} // namespace coart::db
