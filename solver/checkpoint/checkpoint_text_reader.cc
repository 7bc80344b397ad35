#include "solver/checkpoint/checkpoint_text_reader.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

#include "solver/checkpoint/checkpoint_error.h"

namespace upanel {

namespace {

// A long line (a wake row) is cut in messages.
std::string Shown(std::string_view s) {
  constexpr std::size_t kMax = 60;
  return s.size() <= kMax ? std::string(s) : std::string(s.substr(0, kMax)) + "...";
}

}  // namespace

CheckpointTextReader::CheckpointTextReader(std::string text, std::string path)
    : text_(std::move(text)), path_(std::move(path)) {}

void CheckpointTextReader::Fail(std::string_view expected, std::string_view got) const {
  throw CheckpointError(path_ + ":" + std::to_string(line_) + ": expected " + std::string(expected) +
                        ", got " + std::string(got));
}

void CheckpointTextReader::Fail(std::string_view expected) const {
  Fail(expected, "`" + Shown(Line()) + "`");
}

std::string_view CheckpointTextReader::Line() const {
  return std::string_view(text_).substr(line_start_, line_end_ - line_start_);
}

std::string CheckpointTextReader::PeekKey() const {
  if (AtEnd()) return "";
  const std::size_t end = text_.find_first_of(" \n", next_);
  return text_.substr(next_, (end == std::string::npos ? text_.size() : end) - next_);
}

CheckpointTextReader& CheckpointTextReader::Key(std::string_view key) {
  if (open_) End();
  ++line_;
  if (AtEnd()) {
    line_start_ = line_end_ = text_.size();
    Fail("`" + std::string(key) + "`", "the end of the file (it is cut short)");
  }
  line_start_ = next_;
  const std::size_t newline = text_.find('\n', next_);
  if (newline == std::string::npos) {
    line_end_ = text_.size();
    Fail("a line ending in a newline (the file is cut short)");
  }
  line_end_ = newline;
  next_ = newline + 1;
  cursor_ = line_start_;
  open_ = true;
  key_ = key;
  const std::string_view first = Token("`" + std::string(key) + "`");
  if (first != key) Fail("`" + std::string(key) + "`");
  return *this;
}

std::string_view CheckpointTextReader::Token(std::string_view what) {
  if (!open_) Fail(what, "no line");
  if (cursor_ > line_start_) {
    if (cursor_ >= line_end_ || text_[cursor_] != ' ') {
      Fail(std::string(what) + " after `" + key_ + "`", "`" + Shown(Line()) + "` (too few values)");
    }
    ++cursor_;
  }
  const std::size_t end = std::min(text_.find(' ', cursor_), line_end_);
  if (end == cursor_) Fail(std::string(what), "`" + Shown(Line()) + "` (an empty value)");
  const std::string_view t = std::string_view(text_).substr(cursor_, end - cursor_);
  cursor_ = end;
  return t;
}

long long CheckpointTextReader::Int(std::string_view what) {
  const std::string_view t = Token(what);
  long long v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
    Fail(std::string(what) + " in `" + key_ + "`", "`" + Shown(t) + "`");
  }
  return v;
}

long long CheckpointTextReader::Int(long long lo, long long hi, std::string_view what) {
  const long long v = Int(what);
  if (v < lo || v > hi) Fail(std::string(what) + " in `" + key_ + "`", std::to_string(v));
  return v;
}

double CheckpointTextReader::Real() {
  constexpr std::string_view kWhat = "a hexadecimal real (0x1.8p+1)";
  const std::string_view t = Token(kWhat);
  std::string_view digits = t;
  const bool negative = !digits.empty() && digits[0] == '-';
  if (negative) digits.remove_prefix(1);
  double v = 0.0;
  std::from_chars_result r{};
  if (digits.substr(0, 2) == "0x") {
    digits.remove_prefix(2);
    r = std::from_chars(digits.data(), digits.data() + digits.size(), v, std::chars_format::hex);
  } else if (digits == "inf" || digits == "nan") {
    v = digits == "inf" ? std::numeric_limits<double>::infinity()
                        : std::numeric_limits<double>::quiet_NaN();
    r.ptr = digits.data() + digits.size();
  } else {
    r.ec = std::errc::invalid_argument;
  }
  if (r.ec != std::errc() || r.ptr != digits.data() + digits.size() || digits.empty()) {
    Fail(std::string(kWhat) + " in `" + key_ + "`", "`" + Shown(t) + "`");
  }
  return negative ? -v : v;
}

Vec3 CheckpointTextReader::Vector3() {
  const double x = Real(), y = Real();
  return Vec3(x, y, Real());
}

Vec2 CheckpointTextReader::Vector2() {
  const double x = Real();
  return Vec2(x, Real());
}

std::string CheckpointTextReader::Word(std::string_view what) { return std::string(Token(what)); }

std::string CheckpointTextReader::Text() {
  // A quoted text may hold spaces, so it is read here rather than by Token.
  if (!open_ || cursor_ >= line_end_ || text_[cursor_] != ' ' || cursor_ + 1 >= line_end_ ||
      text_[cursor_ + 1] != '"') {
    Fail("a quoted text after `" + key_ + "`");
  }
  cursor_ += 2;
  std::string out;
  while (true) {
    if (cursor_ >= line_end_) Fail("a closing quote");
    const char c = text_[cursor_++];
    if (c == '"') break;
    if (c == '\\') {
      if (cursor_ >= line_end_) Fail("an escape after a backslash");
      const char e = text_[cursor_++];
      if (e == 'n') {
        out += '\n';
      } else if (e == '\\' || e == '"') {
        out += e;
      } else {
        Fail("one of \\\\ \\\" \\n");
      }
    } else {
      out += c;
    }
  }
  return out;
}

void CheckpointTextReader::End() {
  if (!open_) return;
  if (cursor_ != line_end_) {
    Fail("no more values after `" + key_ + "`", "`" + Shown(Line()) + "` (too many values)");
  }
  open_ = false;
}

std::vector<double> CheckpointTextReader::Reals(std::string_view key) {
  Key(key);
  const long long n = Int(0, std::numeric_limits<int>::max(), "a count");
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(std::min<long long>(n, 1 << 20)));
  for (long long i = 0; i < n; ++i) v.push_back(Real());
  End();
  return v;
}

Eigen::VectorXd CheckpointTextReader::RealVector(std::string_view key) {
  const std::vector<double> v = Reals(key);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<Vec3> CheckpointTextReader::Vectors3(std::string_view key) {
  Key(key);
  const long long n = Int(0, std::numeric_limits<int>::max(), "a count");
  std::vector<Vec3> v;
  v.reserve(static_cast<std::size_t>(std::min<long long>(n, 1 << 20)));
  for (long long i = 0; i < n; ++i) v.push_back(Vector3());
  End();
  return v;
}

std::vector<Vec2> CheckpointTextReader::Vectors2(std::string_view key) {
  Key(key);
  const long long n = Int(0, std::numeric_limits<int>::max(), "a count");
  std::vector<Vec2> v;
  v.reserve(static_cast<std::size_t>(std::min<long long>(n, 1 << 20)));
  for (long long i = 0; i < n; ++i) v.push_back(Vector2());
  End();
  return v;
}

}  // namespace upanel
