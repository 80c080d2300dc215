#pragma once
// A strict little XML reader for tests of the files seedtwin writes (VTK XML): elements,
// attributes in double quotes and text; a mismatched or unclosed tag throws. No entities,
// comments or CDATA (the writers emit none).

#include <cctype>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace seedtwin::testing {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<XmlElement> children;

  const XmlElement& child(const std::string& wanted) const {
    for (const XmlElement& element : children)
      if (element.name == wanted)
        return element;
    throw std::runtime_error("<" + name + "> has no <" + wanted + ">");
  }
  // The child with attribute key = value.
  const XmlElement& childWith(const std::string& key, const std::string& value) const {
    for (const XmlElement& element : children)
      if (element.attributes.count(key) && element.attributes.at(key) == value)
        return element;
    throw std::runtime_error("<" + name + "> has no child with " + key + "=\"" + value + "\"");
  }
  template <typename T>
  std::vector<T> values() const {
    std::istringstream stream(text);
    std::vector<T> parsed;
    T value;
    while (stream >> value)
      parsed.push_back(value);
    if (!stream.eof())
      throw std::runtime_error("<" + name + "> holds text that is not a number list");
    return parsed;
  }
};

class XmlReader {
public:
  explicit XmlReader(std::string text) : text_(std::move(text)) {}

  XmlElement document() {
    skipSpace();
    if (text_.compare(at_, 5, "<?xml") == 0)
      at_ = text_.find("?>", at_) + 2;
    skipSpace();
    XmlElement root = element();
    skipSpace();
    if (at_ != text_.size())
      throw std::runtime_error("text after the root element");
    return root;
  }

private:
  void skipSpace() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_])))
      ++at_;
  }
  void expect(char wanted) {
    if (at_ >= text_.size() || text_[at_] != wanted)
      throw std::runtime_error(std::string("expected '") + wanted + "' at offset " +
                               std::to_string(at_));
    ++at_;
  }
  std::string name() {
    const std::size_t start = at_;
    while (at_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[at_])) ||
                                  text_[at_] == '_' || text_[at_] == '-' || text_[at_] == ':'))
      ++at_;
    if (at_ == start)
      throw std::runtime_error("expected a name at offset " + std::to_string(at_));
    return text_.substr(start, at_ - start);
  }
  XmlElement element() {
    expect('<');
    XmlElement parsed;
    parsed.name = name();
    for (;;) {
      skipSpace();
      if (text_.compare(at_, 2, "/>") == 0) {
        at_ += 2;
        return parsed;
      }
      if (text_[at_] == '>') {
        ++at_;
        break;
      }
      const std::string key = name();
      expect('=');
      expect('"');
      const std::size_t end = text_.find('"', at_);
      if (end == std::string::npos)
        throw std::runtime_error("unterminated attribute " + key);
      if (!parsed.attributes.emplace(key, text_.substr(at_, end - at_)).second)
        throw std::runtime_error("attribute " + key + " twice");
      at_ = end + 1;
    }
    for (;;) {
      const std::size_t next = text_.find('<', at_);
      if (next == std::string::npos)
        throw std::runtime_error("<" + parsed.name + "> is not closed");
      parsed.text += text_.substr(at_, next - at_);
      at_ = next;
      if (text_.compare(at_, 2, "</") == 0) {
        at_ += 2;
        if (name() != parsed.name)
          throw std::runtime_error("<" + parsed.name + "> closed by another tag");
        skipSpace();
        expect('>');
        return parsed;
      }
      parsed.children.push_back(element());
    }
  }

  std::string text_;
  std::size_t at_ = 0;
};

} // namespace seedtwin::testing
