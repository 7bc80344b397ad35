// RunCheckpoint: everything `upanel run --resume OUT` needs to continue a run in place, as one
// text file, OUT/checkpoint, that RunCase (solver/case_io/run_driver.h) writes every
// simulation.checkpoint_every steps through an AtomicFile (OUT/.checkpoint.tmp, then renamed), so
// a run killed while writing it keeps the previous one. PrepareResume (resume_point.h) reads it.
//
// Format 2 (kFormat; 2 added the sheets' sides), one `KEY VALUES...` line each
// (CheckpointTextWriter: reals in hex floating point, which read back to the same bits; counts
// before lists):
//   upanel-checkpoint 2                  the magic word and the format version
//   upanel_version 0.1.0                 the upanel that wrote it; only the same version resumes
//   case_hash 1f0c...                    FNV-1a 64 (fnv1a64.h) of OUT/case.yaml's bytes
//   mode 3d | 2d
//   threads N                            OpenMP threads of the run (a resume uses them by default)
//   run.steps N                          steps completed; the state is after step N
//   run.max_linear_residual R            over steps 1..N, for summary.json
//   streams N, then N x `stream NAME BYTES HASH`: history.csv (and sections_history.csv) as
//                                        they were right after step N: length and FNV-1a 64
//   state simulation | simulation_2d     then the state's lines (simulation_state_io.h or
//                                        simulation_2d_state_io.h)
//   potential_histories N, then per history `potential_history STEP DEPTH` and DEPTH x
//                                        `phi COUNT VALUES...`, newest first: the perturbation
//                                        potential the flow fields (outputs.fields) kept of the
//                                        steps before for their dphi/dt (FieldProbes), STEP the
//                                        newest's (-1: none); absent in a run without fields
//   end HASH                             FNV-1a 64 of every byte before this line
// Reading checks the header lines first (ReadRunCheckpointHeader) so that a checkpoint of another
// version or case is refused for that reason, before its body is parsed.
#pragma once

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "solver/case_io/streamed_file.h"
#include "solver/simulation/simulation_state.h"
#include "solver/two_d/simulation_2d.h"

namespace upanel {

struct RunCheckpointHeader {
  static constexpr int kFormat = 2;
  int format = kFormat;
  std::string upanel_version;
  std::string case_hash;    // 16 hex digits
  bool two_d = false;
  int threads = 0;
};

struct RunCheckpoint {
  RunCheckpointHeader header;
  int steps = 0;
  double max_linear_residual = 0.0;
  std::vector<std::pair<std::string, StreamMark>> streams;  // file name in OUT, its mark
  std::variant<SimulationState, two_d::Simulation2DState> state;
  // Per flow field, the potential of the steps before (FieldProbes::History): without it a
  // field written within three steps after a resume would have no dphi/dt, hence no cp.
  struct PotentialHistory {
    int step = -1;                                  // of newest_first.front()
    std::vector<std::vector<double>> newest_first;  // one value per grid point
  };
  std::vector<PotentialHistory> potential_histories;
};

inline constexpr char kCheckpointFile[] = "checkpoint";

std::string RunCheckpointText(const RunCheckpoint& checkpoint);
// The header lines of `text` (`path` names it in messages). Throws CheckpointError for a file
// that is not a checkpoint, or of another format (naming the upanel version that wrote it).
RunCheckpointHeader ReadRunCheckpointHeader(const std::string& text, const std::string& path);
// The whole checkpoint, its end hash checked. Throws CheckpointError.
RunCheckpoint ReadRunCheckpoint(const std::string& text, const std::string& path);

}  // namespace upanel
