#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace acrl {

/// A JSON document value: enough of RFC 8259 to write and read the project's own files
/// (summaries, parameters). Objects keep their keys sorted.
class JsonValue {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  using Array = std::vector<JsonValue>;
  using Object = std::map<std::string, JsonValue>;

  JsonValue() = default;
  JsonValue(bool b) : m_type(Type::kBool), m_bool(b) {}
  JsonValue(double d) : m_type(Type::kNumber), m_number(d) {}
  JsonValue(int i) : JsonValue(static_cast<double>(i)) {}
  JsonValue(long i) : JsonValue(static_cast<double>(i)) {}
  JsonValue(long long i) : JsonValue(static_cast<double>(i)) {}
  JsonValue(std::string s) : m_type(Type::kString), m_string(std::move(s)) {}
  JsonValue(const char* s) : JsonValue(std::string(s)) {}
  JsonValue(Array a);
  JsonValue(Object o);

  static JsonValue array() { return JsonValue(Array{}); }
  static JsonValue object() { return JsonValue(Object{}); }

  Type type() const { return m_type; }
  bool isNull() const { return m_type == Type::kNull; }
  bool isNumber() const { return m_type == Type::kNumber; }
  bool isString() const { return m_type == Type::kString; }
  bool isObject() const { return m_type == Type::kObject; }
  bool isArray() const { return m_type == Type::kArray; }

  /// Typed access; each throws JsonError if the value is of another type.
  bool asBool() const;
  double asNumber() const;
  const std::string& asString() const;
  const Array& asArray() const;
  const Object& asObject() const;

  /// Object member access. `at` throws JsonError if the key is missing; `operator[]` turns a
  /// null value into an object and inserts the key.
  const JsonValue& at(const std::string& key) const;
  bool contains(const std::string& key) const;
  JsonValue& operator[](const std::string& key);
  /// Appends to an array (a null value becomes an array).
  void push(JsonValue value);

  /// Serialises; indent > 0 pretty-prints with that many spaces per level.
  std::string dump(int indent = 2) const;

  /// Where parseJson() found the value (1-based line and byte column; 0 for a value built in
  /// code), so that a reader can name the line of a value it refuses.
  int line() const { return m_line; }
  int column() const { return m_column; }
  void setPosition(int line, int column) {
    m_line = line;
    m_column = column;
  }

 private:
  void dumpTo(std::string& out, int indent, int depth) const;

  Type m_type = Type::kNull;
  bool m_bool = false;
  double m_number = 0.0;
  std::string m_string;
  std::shared_ptr<Array> m_array;  // shared_ptr keeps the type copyable while incomplete
  std::shared_ptr<Object> m_object;
  int m_line = 0;
  int m_column = 0;
};

/// A malformed document or a wrong-typed access. what() gives the reason and, for parse
/// errors, the line and column.
class JsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a whole JSON text; a leading UTF-8 byte-order mark is skipped. An object that names
/// a member twice is refused (naming both lines): the application's files never do, and the
/// last one silently winning would hide an edit. Throws JsonError "JSON line L, column C: ...".
JsonValue parseJson(std::string_view text);
/// The same, with errors reading "<sourceName> line L, column C: ...".
JsonValue parseJson(std::string_view text, const std::string& sourceName);

}  // namespace acrl
