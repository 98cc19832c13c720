#include "core/io/json.h"

#include <cmath>
#include <cstdio>

#include "core/io/number_format.h"
#include "core/io/text_file.h"

namespace acrl {

JsonValue::JsonValue(Array a)
    : m_type(Type::kArray), m_array(std::make_shared<Array>(std::move(a))) {}
JsonValue::JsonValue(Object o)
    : m_type(Type::kObject), m_object(std::make_shared<Object>(std::move(o))) {}

bool JsonValue::asBool() const {
  if (m_type != Type::kBool) throw JsonError("JSON value is not a boolean");
  return m_bool;
}
double JsonValue::asNumber() const {
  if (m_type != Type::kNumber) throw JsonError("JSON value is not a number");
  return m_number;
}
const std::string& JsonValue::asString() const {
  if (m_type != Type::kString) throw JsonError("JSON value is not a string");
  return m_string;
}
const JsonValue::Array& JsonValue::asArray() const {
  if (m_type != Type::kArray) throw JsonError("JSON value is not an array");
  return *m_array;
}
const JsonValue::Object& JsonValue::asObject() const {
  if (m_type != Type::kObject) throw JsonError("JSON value is not an object");
  return *m_object;
}

const JsonValue& JsonValue::at(const std::string& key) const {
  const Object& o = asObject();
  const auto it = o.find(key);
  if (it == o.end()) throw JsonError("JSON object has no member \"" + key + "\"");
  return it->second;
}

bool JsonValue::contains(const std::string& key) const {
  return m_type == Type::kObject && m_object->count(key) > 0;
}

JsonValue& JsonValue::operator[](const std::string& key) {
  if (m_type == Type::kNull) *this = object();
  if (m_type != Type::kObject) throw JsonError("JSON value is not an object");
  if (m_object.use_count() > 1) m_object = std::make_shared<Object>(*m_object);  // copy on write
  return (*m_object)[key];
}

void JsonValue::push(JsonValue value) {
  if (m_type == Type::kNull) *this = array();
  if (m_type != Type::kArray) throw JsonError("JSON value is not an array");
  if (m_array.use_count() > 1) m_array = std::make_shared<Array>(*m_array);
  m_array->push_back(std::move(value));
}

namespace {

// JSON's two-character escapes (RFC 8259, section 7), read and written from one table: the
// character and the letter after the backslash
struct ShortEscape {
  char raw;
  char letter;
};
constexpr ShortEscape kShortEscapes[] = {{'"', '"'},  {'\\', '\\'}, {'/', '/'},  {'\b', 'b'},
                                         {'\f', 'f'}, {'\n', 'n'},  {'\r', 'r'}, {'\t', 't'}};

const ShortEscape* shortEscapeOf(char raw) {
  for (const ShortEscape& e : kShortEscapes)
    if (e.raw == raw) return &e;
  return nullptr;
}

const ShortEscape* shortEscapeFor(char letter) {
  for (const ShortEscape& e : kShortEscapes)
    if (e.letter == letter) return &e;
  return nullptr;
}

void dumpString(std::string& out, const std::string& s) {
  out += '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && ch != '"' && ch != '\\') {  // '/' may stand unescaped
      out += ch;
    } else if (const ShortEscape* e = shortEscapeOf(ch)) {
      out += '\\';
      out += e->letter;
    } else {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    }
  }
  out += '"';
}

void newline(std::string& out, int indent, int depth) {
  if (indent <= 0) return;
  out += '\n';
  out.append(static_cast<std::size_t>(indent * depth), ' ');
}

}  // namespace

void JsonValue::dumpTo(std::string& out, int indent, int depth) const {
  switch (m_type) {
    case Type::kNull:
      out += "null";
      break;
    case Type::kBool:
      out += m_bool ? "true" : "false";
      break;
    case Type::kNumber:
      // JSON has no NaN or infinity: write null, which readers treat as missing
      if (std::isfinite(m_number))
        appendDouble(out, m_number);
      else
        out += "null";
      break;
    case Type::kString:
      dumpString(out, m_string);
      break;
    case Type::kArray: {
      out += '[';
      bool first = true;
      for (const JsonValue& v : *m_array) {
        if (!first) out += ',';
        first = false;
        newline(out, indent, depth + 1);
        v.dumpTo(out, indent, depth + 1);
      }
      if (!m_array->empty()) newline(out, indent, depth);
      out += ']';
      break;
    }
    case Type::kObject: {
      out += '{';
      bool first = true;
      for (const auto& [key, v] : *m_object) {
        if (!first) out += ',';
        first = false;
        newline(out, indent, depth + 1);
        dumpString(out, key);
        out += indent > 0 ? ": " : ":";
        v.dumpTo(out, indent, depth + 1);
      }
      if (!m_object->empty()) newline(out, indent, depth);
      out += '}';
      break;
    }
  }
}

std::string JsonValue::dump(int indent) const {
  std::string out;
  dumpTo(out, indent, 0);
  return out;
}

namespace {

class Parser {
 public:
  Parser(std::string_view text, std::string sourceName)
      : m_text(withoutByteOrderMark(text)), m_source(std::move(sourceName)) {}

  JsonValue document() {
    JsonValue v = value(0);
    skipSpace();
    if (m_pos != m_text.size()) fail("unexpected text after the document: " + found());
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    const TextPosition p = textPositionOf(m_text, m_pos);
    throw JsonError(textLocation(m_source, p.line, p.column) + why);
  }

  // Line breaks occur only in white space (a string may not hold a raw one), so the line is
  // counted here alone.
  void skipSpace() {
    while (m_pos < m_text.size() && (m_text[m_pos] == ' ' || m_text[m_pos] == '\n' ||
                                     m_text[m_pos] == '\r' || m_text[m_pos] == '\t')) {
      if (m_text[m_pos] == '\n') {
        ++m_line;
        m_lineStart = m_pos + 1;
      }
      ++m_pos;
    }
  }

  int column() const { return static_cast<int>(m_pos - m_lineStart) + 1; }

  // What stands at the current position, for a message.
  std::string found() const {
    return m_pos >= m_text.size() ? std::string("the end of the text")
                                  : quotedForMessage(m_text.substr(m_pos, 12), 12);
  }

  bool consume(std::string_view word) {
    if (m_text.substr(m_pos, word.size()) != word) return false;
    m_pos += word.size();
    return true;
  }

  JsonValue value(int depth) {
    skipSpace();
    const int line = m_line, col = column();
    JsonValue v = bareValue(depth);
    v.setPosition(line, col);
    return v;
  }

  JsonValue bareValue(int depth) {
    if (depth > 64) fail("nesting too deep");
    if (m_pos >= m_text.size()) fail("unexpected end of text");
    const char c = m_text[m_pos];
    if (c == '{') return objectValue(depth);
    if (c == '[') return arrayValue(depth);
    if (c == '"') return JsonValue(stringValue());
    if (consume("true")) return JsonValue(true);
    if (consume("false")) return JsonValue(false);
    if (consume("null")) return JsonValue();
    return numberValue();
  }

  JsonValue objectValue(int depth) {
    ++m_pos;  // {
    JsonValue::Object o;
    std::map<std::string, int> keyLines;  // for the message about a repeated member
    skipSpace();
    if (consume("}")) return JsonValue(std::move(o));
    while (true) {
      skipSpace();
      if (m_pos >= m_text.size() || m_text[m_pos] != '"')
        fail("expected a member name, found " + found());
      const std::size_t keyPos = m_pos;
      const int keyLine = m_line;
      std::string key = stringValue();
      if (const auto seen = keyLines.find(key); seen != keyLines.end()) {
        m_pos = keyPos;
        fail("member " + quotedForMessage(key) + " appears twice (first on line " +
             std::to_string(seen->second) + ")");
      }
      keyLines.emplace(key, keyLine);
      skipSpace();
      if (!consume(":")) fail("expected ':' after a member name, found " + found());
      o[key] = value(depth + 1);
      skipSpace();
      if (consume(",")) continue;
      if (consume("}")) return JsonValue(std::move(o));
      fail("expected ',' or '}' in an object, found " + found());
    }
  }

  JsonValue arrayValue(int depth) {
    ++m_pos;  // [
    JsonValue::Array a;
    skipSpace();
    if (consume("]")) return JsonValue(std::move(a));
    while (true) {
      a.push_back(value(depth + 1));
      skipSpace();
      if (consume(",")) continue;
      if (consume("]")) return JsonValue(std::move(a));
      fail("expected ',' or ']' in an array, found " + found());
    }
  }

  std::string stringValue() {
    ++m_pos;  // opening quote
    std::string out;
    while (true) {
      if (m_pos >= m_text.size()) fail("unterminated string");
      const char c = m_text[m_pos++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (m_pos >= m_text.size()) fail("unterminated escape");
      const char e = m_text[m_pos++];
      if (e == 'u') {
        appendCodePoint(out, hex4());
      } else if (const ShortEscape* escape = shortEscapeFor(e)) {
        out += escape->raw;
      } else {
        fail("unknown escape");
      }
    }
  }

  unsigned hex4() {
    if (m_pos + 4 > m_text.size()) fail("short \\u escape");
    unsigned v = 0;
    for (int i = 0; i < 4; ++i) {
      const char h = m_text[m_pos++];
      v <<= 4;
      if (h >= '0' && h <= '9')
        v |= unsigned(h - '0');
      else if (h >= 'a' && h <= 'f')
        v |= unsigned(h - 'a' + 10);
      else if (h >= 'A' && h <= 'F')
        v |= unsigned(h - 'A' + 10);
      else
        fail("bad hex digit in \\u escape");
    }
    return v;
  }

  void appendCodePoint(std::string& out, unsigned cp) {
    if (cp >= 0xD800 && cp <= 0xDBFF) {  // surrogate pair
      if (!consume("\\u")) fail("lone high surrogate");
      const unsigned low = hex4();
      if (low < 0xDC00 || low > 0xDFFF) fail("bad low surrogate");
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
    } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
      fail("lone low surrogate");
    }
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
  }

  // RFC 8259 number: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
  JsonValue numberValue() {
    const std::size_t start = m_pos;
    const auto digit = [this]() {
      return m_pos < m_text.size() && m_text[m_pos] >= '0' && m_text[m_pos] <= '9';
    };
    const auto digits = [&]() {
      const std::size_t from = m_pos;
      while (digit()) ++m_pos;
      return m_pos > from;
    };
    if (m_pos < m_text.size() && m_text[m_pos] == '-') ++m_pos;
    if (m_pos < m_text.size() && m_text[m_pos] == '0') {
      ++m_pos;
    } else if (!digits()) {
      m_pos = start;
      fail("expected a value, found " + found());
    }
    if (m_pos < m_text.size() && m_text[m_pos] == '.') {
      ++m_pos;
      if (!digits()) fail("expected digits after the decimal point");
    }
    if (m_pos < m_text.size() && (m_text[m_pos] == 'e' || m_text[m_pos] == 'E')) {
      ++m_pos;
      if (m_pos < m_text.size() && (m_text[m_pos] == '+' || m_text[m_pos] == '-')) ++m_pos;
      if (!digits()) fail("expected digits in the exponent");
    }
    const auto number = parseDouble(m_text.substr(start, m_pos - start));
    if (!number) {
      m_pos = start;
      fail("number out of range");
    }
    return JsonValue(*number);
  }

  std::string_view m_text;
  std::string m_source;
  std::size_t m_pos = 0;
  int m_line = 1;
  std::size_t m_lineStart = 0;
};

}  // namespace

JsonValue parseJson(std::string_view text) { return Parser(text, "JSON").document(); }

JsonValue parseJson(std::string_view text, const std::string& sourceName) {
  return Parser(text, sourceName).document();
}

}  // namespace acrl
