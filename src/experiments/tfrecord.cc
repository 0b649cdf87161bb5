#include "experiments/tfrecord.h"

#include <array>

#include "core/error.h"
#include "core/files.h"
#include "experiments/run_dir.h"

namespace lagea::experiments {
namespace {

constexpr uint32_t kMaskDelta = 0xa282ead8u;
constexpr size_t kHeaderBytes = 12, kFooterBytes = 4;

std::array<uint32_t, 256> crc_table() {
  std::array<uint32_t, 256> table{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int bit = 0; bit < 8; ++bit) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
    table[i] = c;
  }
  return table;
}

uint64_t load_le(const char* p, int bytes) {
  uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | static_cast<uint8_t>(p[i]);
  return v;
}

void append_le(std::string& out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}

}  // namespace

uint32_t crc32c(std::string_view data) {
  static const std::array<uint32_t, 256> table = crc_table();
  uint32_t c = 0xffffffffu;
  for (char ch : data) c = table[(c ^ static_cast<uint8_t>(ch)) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

uint32_t masked_crc32c(std::string_view data) {
  uint32_t c = crc32c(data);
  return ((c >> 15) | (c << 17)) + kMaskDelta;
}

std::string tfrecord(std::string_view data) {
  std::string out;
  append_le(out, data.size(), 8);
  append_le(out, masked_crc32c(out), 4);
  out += data;
  append_le(out, masked_crc32c(data), 4);
  return out;
}

std::vector<std::string> read_tfrecords(const std::filesystem::path& path) {
  std::string bytes = read_file(path);
  std::vector<std::string> records;
  size_t at = 0;
  while (at + kHeaderBytes <= bytes.size()) {
    const char* head = bytes.data() + at;
    if (load_le(head + 8, 4) != masked_crc32c({head, 8})) {
      fail("'{}': record at byte {} has a bad length CRC", path.string(), at);
    }
    uint64_t length = load_le(head, 8);
    if (at + kHeaderBytes + length + kFooterBytes > bytes.size()) break;  // torn: the writer died
    std::string_view data(head + kHeaderBytes, length);
    if (load_le(head + kHeaderBytes + length, 4) != masked_crc32c(data)) {
      fail("'{}': record at byte {} has a bad data CRC", path.string(), at);
    }
    records.emplace_back(data);
    at += kHeaderBytes + length + kFooterBytes;
  }
  return records;
}

}  // namespace lagea::experiments
