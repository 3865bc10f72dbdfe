// A small JSON writer (the CLI's --json output, glTF): objects, arrays, strings, and numbers in
// the shortest form that reads back to the same double.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace spax {

class Json {
public:
  Json& begin_object();
  Json& end_object();
  Json& begin_array();
  Json& end_array();
  Json& key(std::string_view name);
  Json& value(std::string_view text);
  Json& value(const char* text) { return value(std::string_view(text)); }
  Json& value(double number);
  Json& value(int number) { return value(static_cast<double>(number)); }
  Json& value(bool flag);
  Json& numbers(const double* values, std::size_t count);
  Json& raw(std::string_view json);  // a value that is JSON text already (another writer's output, a file)
  const std::string& str() const { return out_; }

private:
  void separate();
  void write_string(std::string_view text);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

std::string json_number(double value);

}  // namespace spax
