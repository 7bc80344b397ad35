#include "render/atomic_path.h"

#include <filesystem>
#include <fstream>
#include <system_error>

namespace upanel::render {

namespace fs = std::filesystem;

AtomicPath::AtomicPath(std::string path) : path_(std::move(path)) {
  const fs::path p(path_);
  std::string name = ".";
  name += p.filename().string();
  name += ".tmp";
  temporary_ = (p.parent_path() / name).string();
}

AtomicPath::~AtomicPath() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temporary_, ec);
  }
}

bool AtomicPath::Commit(std::string* error) {
  std::error_code ec;
  fs::rename(temporary_, path_, ec);
  if (ec) {
    if (error) *error = "cannot rename " + temporary_ + " to " + path_ + ": " + ec.message();
    return false;
  }
  committed_ = true;
  return true;
}

bool WriteTextFileAtomically(const std::string& path, const std::string& text, std::string* error) {
  AtomicPath target(path);
  {
    std::ofstream out(target.temporary(), std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      if (error) *error = "cannot write " + target.temporary();
      return false;
    }
  }
  return target.Commit(error);
}

}  // namespace upanel::render
