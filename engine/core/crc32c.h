// CRC-32C (Castagnoli), the checksum of iSCSI, ext4 and LevelDB: every file ohprl writes and
// reads back carries one per tensor (engine/nn/safetensors.h). The SSE4.2 instruction computes
// it where the processor has one (8 bytes a step), a table otherwise; both give the same value.
#pragma once

#include <cstddef>
#include <cstdint>

namespace ohprl {

/// The CRC-32C of `size` bytes at `data`, continuing from `crc` (0 to start): crc32c(a + b) ==
/// crc32c(b, crc32c(a)). crc32c("123456789") is 0xe3069283.
[[nodiscard]] std::uint32_t crc32c(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace ohprl
