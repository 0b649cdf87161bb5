#include "learn/archive.h"

#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/error.h"

namespace lagea::learn {
namespace {

constexpr char kMagic[8] = {'L', 'A', 'G', 'E', 'A', 'C', 'K', 'P'};
constexpr uint32_t kVersion = 2;  // 2: no addresses, padding or clock values in the records

struct Header {
  char magic[8];
  uint32_t version;
  uint32_t crc;
  uint64_t payload;
};
static_assert(sizeof(Header) == 24);

unsigned long crc_update(unsigned long crc, const void* data, size_t n) {
  // zlib takes at most uInt bytes per call
  const auto* p = static_cast<const Bytef*>(data);
  while (n > 0) {
    uInt chunk = static_cast<uInt>(std::min<size_t>(n, 1u << 30));
    crc = crc32(crc, p, chunk);
    p += chunk;
    n -= chunk;
  }
  return crc;
}

void read_exact(std::FILE* f, void* out, size_t n, const std::string& path) {
  if (std::fread(out, 1, n, f) != n) fail("checkpoint '{}' is truncated", path);
}

}  // namespace

ArchiveWriter::ArchiveWriter(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp"), crc_(crc32(0, nullptr, 0)) {
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (!file_) fail("cannot write checkpoint '{}': {}", tmp_, std::strerror(errno));
  Header placeholder{};
  if (std::fwrite(&placeholder, sizeof placeholder, 1, file_) != 1) {
    fail("cannot write checkpoint '{}': {}", tmp_, std::strerror(errno));
  }
}

ArchiveWriter::~ArchiveWriter() {
  if (file_) {
    std::fclose(file_);
    std::remove(tmp_.c_str());
  }
}

void ArchiveWriter::write(const void* data, size_t n) {
  if (n > 0 && std::fwrite(data, 1, n, file_) != n) {
    fail("cannot write checkpoint '{}': {}", tmp_, std::strerror(errno));
  }
  crc_ = crc_update(crc_, data, n);
  payload_ += n;
}

void ArchiveWriter::put(std::string_view name, std::span<const char> bytes) {
  LAGEA_CHECK(file_ != nullptr);
  auto name_size = static_cast<uint32_t>(name.size());
  uint64_t size = bytes.size();
  write(&name_size, sizeof name_size);
  write(name.data(), name.size());
  write(&size, sizeof size);
  write(bytes.data(), bytes.size());
}

void ArchiveWriter::commit() {
  LAGEA_CHECK(file_ != nullptr);
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = kVersion;
  h.crc = static_cast<uint32_t>(crc_);
  h.payload = payload_;
  bool ok = std::fseek(file_, 0, SEEK_SET) == 0 && std::fwrite(&h, sizeof h, 1, file_) == 1 &&
            std::fflush(file_) == 0 && ::fsync(fileno(file_)) == 0;
  ok = (std::fclose(file_) == 0) && ok;
  file_ = nullptr;
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    fail("cannot finish checkpoint '{}': {}", path_, std::strerror(errno));
  }
}

ArchiveReader::ArchiveReader(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) fail("cannot read checkpoint '{}': {}", path, std::strerror(errno));
  Header h{};
  if (std::fread(&h, sizeof h, 1, file_) != 1 || std::memcmp(h.magic, kMagic, sizeof kMagic)) {
    fail("'{}' is not a lagea checkpoint (bad or missing header)", path);
  }
  if (h.version != kVersion) {
    fail("checkpoint '{}' has format version {}; this build reads version {}", path, h.version,
         kVersion);
  }
  uint64_t on_disk = std::filesystem::file_size(path) - sizeof h;
  if (on_disk != h.payload) {
    fail("checkpoint '{}' is truncated or padded: header promises {} payload bytes, file has {}",
         path, h.payload, on_disk);
  }
  // verify the whole payload before trusting any record
  std::vector<char> chunk(1 << 20);
  unsigned long crc = crc32(0, nullptr, 0);
  for (uint64_t left = h.payload; left > 0;) {
    size_t n = static_cast<size_t>(std::min<uint64_t>(left, chunk.size()));
    read_exact(file_, chunk.data(), n, path);
    crc = crc_update(crc, chunk.data(), n);
    left -= n;
  }
  if (static_cast<uint32_t>(crc) != h.crc) {
    fail("checkpoint '{}' is corrupt (checksum mismatch)", path);
  }
  // index the records
  uint64_t pos = sizeof h, end = sizeof h + h.payload;
  std::fseek(file_, static_cast<long>(pos), SEEK_SET);
  while (pos < end) {
    uint32_t name_size = 0;
    uint64_t size = 0;
    read_exact(file_, &name_size, sizeof name_size, path);
    std::string name(name_size, '\0');
    read_exact(file_, name.data(), name_size, path);
    read_exact(file_, &size, sizeof size, path);
    pos += sizeof name_size + name_size + sizeof size;
    if (size > end - pos) fail("checkpoint '{}' has a record '{}' past its end", path, name);
    index_[name] = {pos, size};
    pos += size;
    std::fseek(file_, static_cast<long>(pos), SEEK_SET);
  }
}

ArchiveReader::~ArchiveReader() {
  if (file_) std::fclose(file_);
}

const ArchiveReader::Entry& ArchiveReader::entry(std::string_view name) const {
  auto it = index_.find(std::string(name));
  if (it == index_.end()) fail("checkpoint '{}' has no record '{}'", path_, name);
  return it->second;
}

uint64_t ArchiveReader::size(std::string_view name) const { return entry(name).size; }

void ArchiveReader::check_whole_elements(std::string_view name, size_t element_size) const {
  if (size(name) % element_size != 0) {
    fail("checkpoint record '{}' has a partial element ({} bytes, elements of {})", name,
         size(name), element_size);
  }
}

std::string ArchiveReader::get(std::string_view name) const {
  std::string out(entry(name).size, '\0');
  read_into(name, std::span(out.data(), out.size()));
  return out;
}

void ArchiveReader::read_into(std::string_view name, std::span<char> out) const {
  const Entry& e = entry(name);
  if (out.size() != e.size) {
    fail("checkpoint '{}': record '{}' has {} bytes, expected {}", path_, name, e.size, out.size());
  }
  std::fseek(file_, static_cast<long>(e.offset), SEEK_SET);
  read_exact(file_, out.data(), out.size(), path_);
}

}  // namespace lagea::learn
