// JsonWriter: a small streaming JSON writer for the fit reports (objects, arrays, numbers in the
// shortest form that reads back to the same double, non-finite numbers as null, escaped strings),
// two-space indented. It checks nesting with assertions only: callers are this library's reports.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace upanel::fit {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  void BeginObject();
  void EndObject();
  void BeginArray();
  void EndArray();
  // Inside an object: the next value's key.
  void Key(const std::string& key);
  void Value(double v);
  void Value(int v);
  void Value(bool v);
  void Value(const std::string& v);
  void Value(const char* v) { Value(std::string(v)); }
  void Null();

  // Key + value in one call.
  template <typename T>
  void Field(const std::string& key, const T& v) {
    Key(key);
    Value(v);
  }

 private:
  void BeforeValue();
  void WriteString(const std::string& v);
  void Newline();

  std::ostream& out_;
  std::vector<bool> first_;   // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace upanel::fit
