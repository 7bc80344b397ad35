// PrepareResume: what `upanel run --resume OUT` continues from, read and checked before anything
// in OUT is changed. OUT must be a run that has not ended (summary.json says "running"), with a
// checkpoint written by this very upanel version for the case OUT/case.yaml holds now (its
// FNV-1a 64 hash). Called by the CLI's run command; RunCase (run_driver.h) then continues the run
// from the checkpoint (RunOptions::resume).
#pragma once

#include <string>

#include "solver/case_io/case_file.h"
#include "solver/checkpoint/run_checkpoint.h"

namespace upanel {

struct ResumePoint {
  Case c;                   // OUT/case.yaml, loaded as `upanel run` loads a case
  RunCheckpoint checkpoint;  // OUT/checkpoint
};

// Throws CheckpointError with a message that says what is wrong and what differs:
//   OUT: the run has already ended (summary.json: completed after 40 of 40 steps); nothing to resume
//   OUT/checkpoint: written by upanel 0.0.9; this is upanel 0.1.0, which resumes only its own
//   OUT/checkpoint: written for case hash X by upanel 0.1.0; OUT/case.yaml now hashes to Y
// and CaseError when OUT/case.yaml does not load.
ResumePoint PrepareResume(const std::string& out_dir);

}  // namespace upanel
