// Text that came from a server (error bodies, replies) made safe before it is printed or stored:
// servers may send bytes that are not UTF-8 (which the JSON writer of feedback.jsonl refuses)
// and gateways echo the API key in their errors ("Incorrect API key provided: sk-...").
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>

namespace lagea::net {

// Valid UTF-8 on one line: each byte that does not start a well-formed UTF-8 sequence becomes
// U+FFFD, control characters (line breaks included) become spaces, and text over `max_bytes`
// is cut at a character boundary with "..." appended.
std::string printable(std::string_view text, size_t max_bytes = std::numeric_limits<size_t>::max());

// `text` with every occurrence of `secret` replaced by "[redacted]"; unchanged when secret is
// empty.
std::string redact(std::string text, std::string_view secret);

}  // namespace lagea::net
