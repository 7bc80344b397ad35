#include "solver/case_io/atomic_file.h"

#include <filesystem>
#include <stdexcept>

namespace upanel {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(const std::string& folder, const std::string& name)
    : name_(name),
      final_path_((fs::path(folder) / name).string()),
      temp_path_((fs::path(folder) / ("." + name + ".tmp")).string()),
      out_(temp_path_, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error(temp_path_ + ": cannot create the file");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  fs::remove(temp_path_, ec);
}

void AtomicFile::Commit() {
  if (committed_) return;
  out_.close();
  if (out_.fail()) throw std::runtime_error(temp_path_ + ": writing failed");
  std::error_code ec;
  fs::rename(temp_path_, final_path_, ec);
  if (ec) throw std::runtime_error(final_path_ + ": cannot rename from " + temp_path_ + ": " + ec.message());
  committed_ = true;
}

}  // namespace upanel
