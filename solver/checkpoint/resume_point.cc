#include "solver/checkpoint/resume_point.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/case_io/json_text.h"
#include "solver/case_io/output_schema.h"
#include "solver/checkpoint/checkpoint_error.h"
#include "solver/checkpoint/fnv1a64.h"

namespace upanel {

namespace {

namespace fs = std::filesystem;

bool ReadBytes(const fs::path& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  *text = s.str();
  return !in.bad();
}

// Refuses a folder whose run has ended, or that is not a run's at all.
void CheckRunning(const fs::path& dir) {
  const fs::path path = dir / output_files::kSummary;
  std::string text;
  if (!fs::is_directory(dir)) throw CheckpointError(dir.string() + ": no such folder; nothing to resume");
  if (!ReadBytes(path, &text)) {
    throw CheckpointError(path.string() + ": missing: " + dir.string() +
                          " is not the output folder of an upanel run");
  }
  const Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("termination") ||
      !j["termination"].is_string()) {
    throw CheckpointError(path.string() + ": expected a run summary with a \"termination\", got " +
                          (j.is_discarded() ? "text that is not JSON" : "no termination"));
  }
  const std::string termination = j["termination"];
  if (termination == "running") return;
  std::string steps;
  if (j.contains("steps") && j.contains("steps_requested")) {
    steps = " after " + j["steps"].dump() + " of " + j["steps_requested"].dump() + " steps";
  }
  throw CheckpointError(dir.string() + ": the run has already ended (summary.json: " + termination +
                        steps + "); there is nothing to resume, and nothing was changed");
}

}  // namespace

ResumePoint PrepareResume(const std::string& out_dir) {
  const fs::path dir(out_dir);
  CheckRunning(dir);
  const fs::path checkpoint_path = dir / kCheckpointFile;
  const fs::path case_path = dir / output_files::kCase;
  std::string checkpoint_text, case_text;
  if (!ReadBytes(checkpoint_path, &checkpoint_text)) {
    throw CheckpointError(checkpoint_path.string() +
                          ": missing: the run was started without checkpoints "
                          "(--checkpoint-every N, simulation.checkpoint_every) or was stopped "
                          "before its first; start it again");
  }
  if (!ReadBytes(case_path, &case_text)) {
    throw CheckpointError(case_path.string() + ": missing: " + checkpoint_path.string() +
                          " continues the case the run wrote there");
  }
  const RunCheckpointHeader h = ReadRunCheckpointHeader(checkpoint_text, checkpoint_path.string());
  if (h.upanel_version != UPANEL_VERSION) {
    throw CheckpointError(checkpoint_path.string() + ": written by upanel " + h.upanel_version +
                          "; this is upanel " + UPANEL_VERSION +
                          ", which resumes only its own checkpoints (a step of another version "
                          "need not give the same bits)");
  }
  const std::string hash = Fnv1a64::ToHex(Fnv1a64::Of(case_text));
  if (h.case_hash != hash) {
    throw CheckpointError(checkpoint_path.string() + ": written for case hash " + h.case_hash +
                          " by upanel " + h.upanel_version + "; " + case_path.string() +
                          " now hashes to " + hash +
                          ": the case was changed after the run started, so the checkpoint does "
                          "not continue it");
  }
  ResumePoint p{LoadCase(case_path.string()),
                ReadRunCheckpoint(checkpoint_text, checkpoint_path.string())};
  if ((p.c.mode == CaseMode::k2D) != p.checkpoint.header.two_d) {
    throw CheckpointError(checkpoint_path.string() + ": a " + (h.two_d ? "2-D" : "3-D") +
                          " checkpoint for the " + (h.two_d ? "3-D" : "2-D") + " case " +
                          case_path.string());
  }
  return p;
}

}  // namespace upanel
