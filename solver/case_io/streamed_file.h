// StreamedFile: a table that grows under its real name while the run goes on (history.csv,
// sections_history.csv), so that a run that is killed leaves every row it completed where a user
// looks for it. Rows are composed in buffer() and Flush() hands them to the operating system in
// one write: a killed process leaves whole rows, never half a row. (A flush reaches the kernel,
// not the disk: it survives the process, not a power cut; nothing here calls fsync.)
//
// For checkpoints (solver/checkpoint/run_checkpoint.h) it keeps a StreamMark of what has been
// flushed, the byte count and the FNV-1a 64 hash of the bytes; a resumed run reopens the file at
// the checkpoint's mark, checks that the bytes before it are the ones that were written, cuts off
// the rows written after the checkpoint, and appends from there. Used by RunCase
// (run_driver.cc); files written once stay AtomicFile's.
#pragma once

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "solver/checkpoint/fnv1a64.h"

namespace upanel {

struct StreamMark {
  std::uint64_t bytes = 0;  // flushed so far
  std::uint64_t hash = Fnv1a64().value();  // FNV-1a 64 of those bytes
};

class StreamedFile {
 public:
  // Creates (or empties) FOLDER/NAME. Throws std::runtime_error naming it when it cannot.
  StreamedFile(const std::string& folder, const std::string& name);
  // Reopens FOLDER/NAME to continue after `mark`: its first mark.bytes bytes must hash to
  // mark.hash (else CheckpointError "PATH: ... changed since the checkpoint"); what follows them
  // is removed. Nothing is changed when the check fails.
  StreamedFile(const std::string& folder, const std::string& name, const StreamMark& mark,
               const std::string& checkpoint_path);
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;

  // Rows being composed; they reach the file at the next Flush().
  std::ostream& buffer() { return buffer_; }
  // Appends the buffered text in one write and flushes it. Throws std::runtime_error when the
  // write fails (disk full).
  void Flush();
  const StreamMark& mark() const { return mark_; }
  // Flushes and closes; throws std::runtime_error when a write failed.
  void Close();
  const std::string& name() const { return name_; }

 private:
  std::string name_, path_;
  std::ofstream out_;
  std::ostringstream buffer_;
  StreamMark mark_;
  Fnv1a64 hash_;
};

}  // namespace upanel
