// SHA-256 (FIPS 180-4): the checksum of every .spax chunk, manifest and table.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace spax {

using Sha256Digest = std::array<std::uint8_t, 32>;

class Sha256 {
public:
  // Uses the CPU's SHA extensions when it has them; `portable` forces the plain C++ rounds
  // (tests compare the two).
  explicit Sha256(bool portable = false);
  void update(std::span<const std::uint8_t> data);
  Sha256Digest finish();

private:
  void block(const std::uint8_t* p);
  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;
  bool force_portable_;
};

// Whether this CPU runs SHA-256 with its SHA extensions (SHA-NI).
bool sha256_uses_cpu_extensions();

Sha256Digest sha256(std::span<const std::uint8_t> data);
std::string to_hex(std::span<const std::uint8_t> bytes);

}  // namespace spax
