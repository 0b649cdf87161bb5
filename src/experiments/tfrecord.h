// TFRecord framing, the container of TensorBoard event files: each record is its length (uint64,
// little-endian), the masked CRC-32C of those 8 bytes, the data, and the masked CRC-32C of the
// data. The mask (rotate right by 15, add a constant) keeps a CRC of data that itself holds
// CRCs from degenerating.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace lagea::experiments {

// CRC-32C (Castagnoli, reflected polynomial 0x82F63B78) of `data`.
uint32_t crc32c(std::string_view data);
uint32_t masked_crc32c(std::string_view data);

// One framed record, ready to append to a file.
std::string tfrecord(std::string_view data);

// The records of a TFRecord file. A torn record at the end (what a killed writer leaves) is
// dropped; a CRC mismatch anywhere else throws lagea::Error naming the file and the offset.
std::vector<std::string> read_tfrecords(const std::filesystem::path& path);

}  // namespace lagea::experiments
