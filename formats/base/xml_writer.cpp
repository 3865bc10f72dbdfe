#include "formats/base/xml_writer.hpp"

#include <stdexcept>

#include <libxml/tree.h>

namespace spax {
namespace {

const xmlChar* x(const std::string& s) { return reinterpret_cast<const xmlChar*>(s.c_str()); }

void set_attributes(xmlNodePtr node, const XmlWriter::Attributes& attributes) {
  for (const auto& [name, value] : attributes) xmlNewProp(node, x(name), x(value));
}

}  // namespace

XmlWriter::XmlWriter(const std::string& root_name, const Attributes& attributes) {
  xmlDocPtr doc = xmlNewDoc(reinterpret_cast<const xmlChar*>("1.0"));
  xmlNodePtr root = xmlNewNode(nullptr, x(root_name));
  if (!doc || !root) throw std::bad_alloc();
  xmlDocSetRootElement(doc, root);
  set_attributes(root, attributes);
  doc_ = doc, root_ = root;
}

XmlWriter::~XmlWriter() { xmlFreeDoc(static_cast<xmlDocPtr>(doc_)); }

XmlWriter::Node XmlWriter::element(Node parent, const std::string& name, const Attributes& attributes) {
  xmlNodePtr node = xmlNewChild(static_cast<xmlNodePtr>(parent), nullptr, x(name), nullptr);
  if (!node) throw std::bad_alloc();
  set_attributes(node, attributes);
  return node;
}

void XmlWriter::comment(Node parent, const std::string& text) {
  // "--" may not appear inside an XML comment.
  std::string safe = text;
  for (std::size_t at; (at = safe.find("--")) != std::string::npos;) safe.replace(at, 2, "- -");
  xmlAddChild(static_cast<xmlNodePtr>(parent), xmlNewComment(x(safe)));
}

std::string XmlWriter::str() const {
  xmlChar* buffer = nullptr;
  int size = 0;
  xmlDocDumpFormatMemoryEnc(static_cast<xmlDocPtr>(doc_), &buffer, &size, "UTF-8", 1);
  if (!buffer) throw std::bad_alloc();
  std::string out(reinterpret_cast<const char*>(buffer), static_cast<std::size_t>(size));
  xmlFree(buffer);
  return out;
}

}  // namespace spax
