// Checkpoint files: named binary records behind a header with a magic, a version, the payload
// size and a checksum. A writer streams records to PATH.tmp and renames it over PATH only once
// everything is on disk, so a half-written checkpoint never carries the final name; a reader
// verifies size and checksum before handing out any record, so a truncated or corrupted file is
// refused with a clear lagea::Error instead of being half-loaded.
//
// Layout: "LAGEACKP" | u32 version | u32 CRC-32 of the payload | u64 payload bytes | payload,
// payload = records of u32 name length | name | u64 size | bytes (host byte order).
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace lagea::learn {

class ArchiveWriter {
 public:
  explicit ArchiveWriter(std::string path);
  ~ArchiveWriter();  // without commit(): removes the temp file
  ArchiveWriter(const ArchiveWriter&) = delete;
  ArchiveWriter& operator=(const ArchiveWriter&) = delete;

  void put(std::string_view name, std::span<const char> bytes);
  template <typename T>
  void put_value(std::string_view name, const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(name, std::span(reinterpret_cast<const char*>(&value), sizeof value));
  }
  template <typename T>
  void put_vector(std::string_view name, const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(name, std::span(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)));
  }
  // Finishes the header, flushes to disk and renames PATH.tmp to PATH.
  void commit();

 private:
  void write(const void* data, size_t n);

  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
  uint64_t payload_ = 0;
  unsigned long crc_;  // zlib CRC-32 of the payload so far
};

class ArchiveReader {
 public:
  // Throws lagea::Error if the file is missing, not a checkpoint, truncated or corrupt.
  explicit ArchiveReader(const std::string& path);
  ~ArchiveReader();
  ArchiveReader(const ArchiveReader&) = delete;
  ArchiveReader& operator=(const ArchiveReader&) = delete;

  bool has(std::string_view name) const { return index_.count(std::string(name)) > 0; }
  uint64_t size(std::string_view name) const;
  std::string get(std::string_view name) const;
  // Reads a record straight into `out`, whose size must match the record's.
  void read_into(std::string_view name, std::span<char> out) const;
  template <typename T>
  T get_value(std::string_view name) const {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    read_into(name, std::span(reinterpret_cast<char*>(&value), sizeof value));
    return value;
  }
  // Throws lagea::Error when the record's size is not a whole number of elements.
  template <typename T>
  std::vector<T> get_vector(std::string_view name) const {
    static_assert(std::is_trivially_copyable_v<T>);
    check_whole_elements(name, sizeof(T));
    std::vector<T> values(size(name) / sizeof(T));
    read_into(name, std::span(reinterpret_cast<char*>(values.data()), values.size() * sizeof(T)));
    return values;
  }

 private:
  struct Entry {
    uint64_t offset, size;
  };
  const Entry& entry(std::string_view name) const;
  void check_whole_elements(std::string_view name, size_t element_size) const;

  std::string path_;
  std::FILE* file_ = nullptr;
  std::map<std::string, Entry> index_;
};

}  // namespace lagea::learn
