// Writing XML documents (the MaterialX and Mitsuba exports) through libxml2's tree, so names and
// values are escaped and the output is well-formed by construction.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace spax {

class XmlWriter {
public:
  using Node = void*;  // an element of this document
  using Attributes = std::vector<std::pair<std::string, std::string>>;

  explicit XmlWriter(const std::string& root_name, const Attributes& attributes = {});
  ~XmlWriter();
  XmlWriter(const XmlWriter&) = delete;
  XmlWriter& operator=(const XmlWriter&) = delete;

  Node root() const { return root_; }
  Node element(Node parent, const std::string& name, const Attributes& attributes = {});
  void comment(Node parent, const std::string& text);
  std::string str() const;  // with the XML declaration, indented

private:
  void* doc_;
  Node root_;
};

}  // namespace spax
