#pragma once
// coart::Error — the one exception type the engine throws for bad input or a failed step. Its message is meant
// for a user: it names the file, clip, region or parameter and says what is wrong.
#include <stdexcept>
#include <string>

namespace coart {

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& what) : std::runtime_error(what) {}
};

} // namespace coart
