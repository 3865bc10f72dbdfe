#include "formats/base/xml_tree.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include "spectral/error.hpp"

namespace spax {

const std::string* XmlNode::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return &v;
  return nullptr;
}

std::vector<const XmlNode*> XmlNode::children_named(std::string_view child_name) const {
  std::vector<const XmlNode*> out;
  for (const auto& c : children)
    if (c.name == child_name) out.push_back(&c);
  return out;
}

const XmlNode* XmlNode::child(std::string_view child_name) const {
  for (const auto& c : children)
    if (c.name == child_name) return &c;
  return nullptr;
}

namespace {

XmlNode convert(xmlNodePtr node, int depth, const std::string& source) {
  if (depth > 64) throw InputError(source + ": XML nested deeper than 64 levels");
  XmlNode out;
  out.name = reinterpret_cast<const char*>(node->name);
  out.line = static_cast<int>(xmlGetLineNo(node));
  for (xmlAttrPtr a = node->properties; a; a = a->next) {
    xmlChar* value = xmlNodeGetContent(reinterpret_cast<xmlNodePtr>(a));
    out.attributes.emplace_back(reinterpret_cast<const char*>(a->name), value ? reinterpret_cast<const char*>(value) : "");
    xmlFree(value);
  }
  for (xmlNodePtr c = node->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE) out.children.push_back(convert(c, depth + 1, source));
  return out;
}

}  // namespace

XmlNode parse_xml(std::string_view text, const std::string& source) {
  xmlParserCtxtPtr context = xmlNewParserCtxt();
  if (!context) throw std::bad_alloc();
  // No XML_PARSE_NOENT (entities stay unexpanded), no XML_PARSE_DTDLOAD, no network, no huge nodes.
  xmlDocPtr doc = xmlCtxtReadMemory(context, text.data(), static_cast<int>(text.size()), source.c_str(), nullptr,
                                    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  std::string message;
  if (const xmlError* e = xmlCtxtGetLastError(context); e && e->message && e->level >= XML_ERR_ERROR) {
    message = "XML line " + std::to_string(e->line) + ": " + e->message;
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  }
  xmlFreeParserCtxt(context);
  if (!doc || !message.empty()) {
    if (doc) xmlFreeDoc(doc);
    throw InputError(source + ": " + (message.empty() ? "not well-formed XML" : message));
  }
  if (doc->intSubset || doc->extSubset) {
    xmlFreeDoc(doc);
    throw InputError(source + ": the XML has a DOCTYPE; DTDs and entities are not allowed");
  }
  xmlNodePtr root = xmlDocGetRootElement(doc);
  if (!root) {
    xmlFreeDoc(doc);
    throw InputError(source + ": empty XML document");
  }
  try {
    XmlNode tree = convert(root, 0, source);
    xmlFreeDoc(doc);
    return tree;
  } catch (...) {
    xmlFreeDoc(doc);
    throw;
  }
}

std::string xml_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace spax
