// Base64 (RFC 4648, with padding) for data URLs in OpenAI-style image parts.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lagea::net {

std::string base64_encode(std::span<const uint8_t> bytes);
// The bytes of padded or unpadded base64 text; throws lagea::Error for a character outside
// the alphabet.
std::vector<uint8_t> base64_decode(std::string_view text);

}  // namespace lagea::net
