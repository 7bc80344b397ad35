// AtomicFile: an output file that appears under its name only when complete. It is written to
// FOLDER/.NAME.tmp and renamed to FOLDER/NAME by Commit(); destroyed uncommitted (an error
// unwound the run) it removes the temporary file, so a reader never sees a half-written file.
// Used by RunCase for every file it writes once (case.yaml, summary.json, the last step's tables,
// the checkpoint); the tables that grow during the run are StreamedFile's (streamed_file.h).
#pragma once

#include <fstream>
#include <string>

namespace upanel {

class AtomicFile {
 public:
  // Opens the temporary file; throws std::runtime_error naming it when it cannot be created.
  AtomicFile(const std::string& folder, const std::string& name);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::ofstream& stream() { return out_; }
  // Closes and renames; throws std::runtime_error when a write or the rename failed.
  void Commit();
  const std::string& name() const { return name_; }

 private:
  std::string name_, final_path_, temp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace upanel
