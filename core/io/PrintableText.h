#pragma once
// PrintableText — a message that may quote bytes of untrusted input (a corrupt manifest, a zip entry name) made
// safe for a terminal and a log: one line of valid UTF-8.
#include <string>
#include <string_view>

namespace coart {

/// `text` with valid UTF-8 kept as it is and every other byte — control characters (newline included, so the
/// message stays one line), DEL, C1 controls, and each byte of an invalid or overlong UTF-8 sequence — written
/// as \xNN (two upper-case hex digits). Tab is kept.
std::string printableText(std::string_view text);

} // namespace coart
