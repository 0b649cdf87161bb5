// Base64 (RFC 4648, with padding) for data URLs in OpenAI-style image parts.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace lagea::net {

std::string base64_encode(std::span<const uint8_t> bytes);

}  // namespace lagea::net
