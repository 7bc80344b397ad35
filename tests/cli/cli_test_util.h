// Helpers shared by the CLI tests: a scratch folder that removes itself, file reading and
// writing, and running the upanel binary with its exit status, stdout and stderr captured.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace upanel::cli_test {

namespace fs = std::filesystem;

inline std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void WriteFile(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  std::string line;
  while (std::getline(s, line)) lines.push_back(line);
  return lines;
}

// Lines that are not '#' comments: the column header and the rows of a CSV file.
inline std::vector<std::string> CsvLines(const fs::path& p) {
  std::vector<std::string> out;
  for (const std::string& l : Lines(ReadFile(p))) {
    if (!l.empty() && l[0] != '#') out.push_back(l);
  }
  return out;
}

inline std::vector<std::string> Split(const std::string& line, char sep = ',') {
  std::vector<std::string> parts;
  std::stringstream s(line);
  std::string part;
  while (std::getline(s, part, sep)) parts.push_back(part);
  return parts;
}

// Every file under a folder (relative name -> content), to show a folder was left untouched.
inline std::map<std::string, std::string> FolderContents(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = ReadFile(e.path());
  }
  return files;
}

class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "upanel_cli_XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

inline std::string UpanelBinary() { return std::string(UPANEL_BINARY_DIR) + "/tools/upanel"; }

inline std::string CaseData(const std::string& name) {
  return std::string(UPANEL_TEST_DATA_DIR) + "/cases/" + name;
}

// Runs `upanel ARGS...` (each argument quoted), capturing its streams in `scratch`.
inline CommandResult RunUpanel(const std::vector<std::string>& args, const ScratchDir& scratch) {
  std::string cmd = ShellQuote(UpanelBinary());
  for (const std::string& a : args) {
    cmd += ' ';
    cmd += ShellQuote(a);
  }
  const fs::path out = scratch / ".stdout", err = scratch / ".stderr";
  cmd += " >";
  cmd += ShellQuote(out.string());
  cmd += " 2>";
  cmd += ShellQuote(err.string());
  CommandResult r;
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(out);
  r.err = ReadFile(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

// The value of `"key": VALUE` in a flat JSON text, as written (quotes kept), or "" if absent.
inline std::string JsonValue(const std::string& json, const std::string& key) {
  std::string k(1, '"');
  k += key;
  k += "\": ";
  const size_t at = json.find(k);
  if (at == std::string::npos) return "";
  const size_t start = at + k.size();
  const size_t end = json.find_first_of(",\n}", start);
  return json.substr(start, end - start);
}

}  // namespace upanel::cli_test
