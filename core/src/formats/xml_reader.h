#pragma once
// A thin layer over rapidxml for the URDF reader: parsing with line and column in syntax errors,
// the size limits, and attribute accessors that name an XPath-like location in their errors.
// Private to the library.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace rapidxml {
template <class Ch>
class xml_node;
template <class Ch>
class xml_document;
}  // namespace rapidxml

namespace articulate::detail {

using XmlNode = rapidxml::xml_node<char>;

/// A parsed XML document that owns its text buffer (rapidxml parses in place).
class XmlDocument {
 public:
  /// Parses `text`. Throws Error("xml", "line L, column C: ...") for syntax errors and truncation,
  /// and Error("xml") for documents beyond limits::kMaxUrdfBytes or limits::kMaxUrdfElements.
  explicit XmlDocument(std::string_view text);
  ~XmlDocument();
  XmlDocument(const XmlDocument&) = delete;
  XmlDocument& operator=(const XmlDocument&) = delete;

  /// The first top-level element named `name`, or nullptr.
  const XmlNode* root(const char* name) const;

 private:
  std::vector<char> buffer_;
  rapidxml::xml_document<char>* document_;
};

/// An element and its XPath-like location, such as `robot/joint[3]`.
struct XmlElement {
  const XmlNode* node;
  std::string path;

  /// Child elements named `name`, each with its path `path/name[k]` (1-based, as in XPath).
  std::vector<XmlElement> children(const char* name) const;
  /// The first child named `name` (path `path/name`), or an element with node nullptr.
  XmlElement child(const char* name) const;
  /// Location of attribute `name`: `path@name`.
  std::string at(const char* name) const { return path + "@" + name; }
  /// The attribute's value, or nullptr when absent.
  const std::string* attribute(const char* name, std::string& storage) const;
  /// The attribute's value; throws Error(at(name), "is missing") when absent, or when empty and
  /// `allowEmpty` is false.
  std::string required(const char* name, bool allowEmpty = false) const;
  /// A finite number; `fallback` when absent. Throws Error naming at(name) when unparsable.
  double number(const char* name, double fallback) const;
  /// Three finite numbers separated by white space; `fallback` when absent.
  Eigen::Vector3d vector3(const char* name, const Eigen::Vector3d& fallback) const;
};

/// Parses one finite number (C locale, no trailing characters except white space).
double parseNumber(std::string_view text, const std::string& field);

/// `text` with &, <, >, " and ' escaped, for attribute values.
std::string escapeXml(const std::string& text);

}  // namespace articulate::detail
