#include "solver/checkpoint/checkpoint_text_writer.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace upanel {

void CheckpointTextWriter::Separate() {
  if (!open_) throw std::logic_error("CheckpointTextWriter: a value before its key");
  text_ += ' ';
}

CheckpointTextWriter& CheckpointTextWriter::Key(std::string_view key) {
  if (open_) text_ += '\n';
  text_ += key;
  open_ = true;
  return *this;
}

CheckpointTextWriter& CheckpointTextWriter::Int(long long value) {
  Separate();
  text_ += std::to_string(value);
  return *this;
}

CheckpointTextWriter& CheckpointTextWriter::Real(double value) {
  Separate();
  char buffer[40];
  char* p = buffer;
  double magnitude = value;
  if (std::signbit(value)) {
    *p++ = '-';
    magnitude = -value;
  }
  if (std::isfinite(magnitude)) {
    *p++ = '0';
    *p++ = 'x';
  }
  // Shortest hex digits that give back the same double (to_chars without a precision).
  const auto r = std::to_chars(p, buffer + sizeof buffer, magnitude, std::chars_format::hex);
  text_.append(buffer, r.ptr);
  return *this;
}

CheckpointTextWriter& CheckpointTextWriter::Vector(const Vec3& v) {
  return Real(v.x()).Real(v.y()).Real(v.z());
}

CheckpointTextWriter& CheckpointTextWriter::Vector(const Vec2& v) { return Real(v.x()).Real(v.y()); }

CheckpointTextWriter& CheckpointTextWriter::Word(std::string_view word) {
  if (word.empty() || word.find_first_of(" \"\n") != std::string_view::npos) {
    throw std::logic_error("CheckpointTextWriter: not a word: '" + std::string(word) + "'");
  }
  Separate();
  text_ += word;
  return *this;
}

CheckpointTextWriter& CheckpointTextWriter::Text(std::string_view text) {
  Separate();
  text_ += '"';
  for (char c : text) {
    if (c == '\\' || c == '"') {
      text_ += '\\';
      text_ += c;
    } else if (c == '\n') {
      text_ += "\\n";
    } else {
      text_ += c;
    }
  }
  text_ += '"';
  return *this;
}

void CheckpointTextWriter::Reals(std::string_view key, std::span<const double> values) {
  Key(key).Int(static_cast<long long>(values.size()));
  for (double v : values) Real(v);
}

void CheckpointTextWriter::Reals(std::string_view key, const Eigen::VectorXd& values) {
  Reals(key, std::span<const double>(values.data(), static_cast<size_t>(values.size())));
}

void CheckpointTextWriter::Vectors(std::string_view key, std::span<const Vec3> values) {
  Key(key).Int(static_cast<long long>(values.size()));
  for (const Vec3& v : values) Vector(v);
}

void CheckpointTextWriter::Vectors(std::string_view key, std::span<const Vec2> values) {
  Key(key).Int(static_cast<long long>(values.size()));
  for (const Vec2& v : values) Vector(v);
}

const std::string& CheckpointTextWriter::text() {
  if (open_) {
    text_ += '\n';
    open_ = false;
  }
  return text_;
}

}  // namespace upanel
