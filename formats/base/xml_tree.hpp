// A small read-only XML tree parsed by libxml2 with no network, no DTD and no entity
// expansion, plus escaping for writers. Only formats/ uses it.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace spax {

struct XmlNode {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<XmlNode> children;
  int line = 0;

  const std::string* attribute(std::string_view key) const;
  std::vector<const XmlNode*> children_named(std::string_view child) const;
  const XmlNode* child(std::string_view child) const;
};

// Throws InputError "source: XML line N: problem"; documents with a DOCTYPE are refused.
XmlNode parse_xml(std::string_view text, const std::string& source);

// Text safe inside a double-quoted attribute or element content.
std::string xml_escape(std::string_view text);

}  // namespace spax
