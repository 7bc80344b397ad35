// AtomicPath: the temporary name a render output is written under before it is renamed onto its
// final name, so that a reader (ParaView polling a series, a browser, a crashed run) never sees a
// half-written file. DIR/NAME is written as DIR/.NAME.tmp, the convention of the run outputs.
// Commit() renames; a destroyed AtomicPath that was not committed removes the temporary file.
#pragma once

#include <string>

namespace upanel::render {

class AtomicPath {
 public:
  explicit AtomicPath(std::string path);
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;
  ~AtomicPath();

  const std::string& path() const { return path_; }
  const std::string& temporary() const { return temporary_; }
  // Renames the temporary file onto the final path. False with a message when that fails.
  bool Commit(std::string* error);

 private:
  std::string path_, temporary_;
  bool committed_ = false;
};

// Writes `text` to `path` through an AtomicPath. False with a message on failure.
bool WriteTextFileAtomically(const std::string& path, const std::string& text, std::string* error);

}  // namespace upanel::render
