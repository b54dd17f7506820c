#pragma once
// Base64 (RFC 4648, standard alphabet, padded) — small binary values inside JSON, e.g. a model's neutral reference
// image as PNG in the project's normalisation settings.
#include <string>
#include <vector>

namespace coart {

std::string encodeBase64(const std::vector<unsigned char>& bytes);
/// Throws coart::Error on a character outside the alphabet or a length that is not a multiple of 4.
std::vector<unsigned char> decodeBase64(const std::string& text);

} // namespace coart
