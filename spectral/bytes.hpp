// Plain values and arrays of them appended to a byte string and read back in the same order:
// the tile files of an interrupted fit, and what MPI ranks hand each other. The bytes are this
// machine's (no byte-order conversion: files and ranks of one cluster share an architecture).
#pragma once
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace spax {

template <typename T>
void put(std::string& out, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}
template <typename T>
void put_all(std::string& out, const std::vector<T>& values) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// Reads sizeof(T) bytes at `pos` and moves past them; false (nothing read) past the end.
template <typename T>
bool get(const std::string& in, std::size_t& pos, T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (pos > in.size() || in.size() - pos < sizeof(T)) return false;
  std::memcpy(&value, in.data() + pos, sizeof(T)), pos += sizeof(T);
  return true;
}
template <typename T>
bool get_all(const std::string& in, std::size_t& pos, std::vector<T>& values, std::size_t count) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (pos > in.size() || count > (in.size() - pos) / sizeof(T)) return false;
  values.resize(count);
  std::memcpy(values.data(), in.data() + pos, count * sizeof(T)), pos += count * sizeof(T);
  return true;
}

// Bytes this program wrote itself (another rank's): running short is a bug, not bad input.
class ByteReader {
public:
  explicit ByteReader(const std::string& in) : in_(in) {}
  template <typename T>
  T get() {
    T value;
    if (!spax::get(in_, pos_, value)) throw std::logic_error("ByteReader: past the end");
    return value;
  }
  template <typename T>
  std::vector<T> get_all(std::size_t count) {
    std::vector<T> values;
    if (!spax::get_all(in_, pos_, values, count)) throw std::logic_error("ByteReader: past the end");
    return values;
  }
  bool done() const { return pos_ == in_.size(); }

private:
  const std::string& in_;
  std::size_t pos_ = 0;
};

}  // namespace spax
