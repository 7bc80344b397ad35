// Image sequences of a run and the movie made from them.
//
// ImageSequenceWriter is the observer (Simulation::AddObserver) that renders every N-th step
// with one SceneRenderer into DIR/<name>_NNNNNN.png (step number, six digits). Like
// VtkSeriesWriter it never stops the run: the first failure is kept and later frames are skipped.
// When the run ends (OnFinish) it encodes the frames into `movie`, if one is asked for.
//
// EncodeMovie turns the frames into an MP4 (H.264, yuv420p, even size) or an animated GIF
// (palette made from the frames), chosen by the output's extension, by running ffmpeg when it
// is on PATH. Without ffmpeg it does nothing and says so in the result (kSkippedNoFfmpeg): a movie
// is a convenience, the PNG frames are the product.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/scene.h"
#include "solver/simulation/snapshot.h"

namespace upanel::render {

struct MovieResult {
  enum class Status { kWritten, kSkippedNoFfmpeg, kNoFrames, kFailed };
  Status status = Status::kFailed;
  std::string path;     // the movie, when written
  std::string message;  // what happened, one line (also for a skip)
};

struct ImageSequenceOptions {
  std::string directory;     // created (with parents) if missing
  std::string name = "frame";
  int every = 1;             // render the steps with step % every == 0
  SceneOptions scene;
  // Encoded from the frames by OnFinish (EncodeMovie: .mp4 or .gif); empty: no movie.
  std::string movie;
  double movie_frames_per_second = 10.0;

  bool IsValid(std::string* error) const;
};

class ImageSequenceWriter : public SimulationObserver {
 public:
  // nullptr with a message for invalid options or when no renderer can be made.
  static std::unique_ptr<ImageSequenceWriter> Create(ImageSequenceOptions options,
                                                     std::string* error);
  void OnStep(const SimulationSnapshot& snapshot) override;
  void OnFinish(const SimulationSummary& summary) override;

  bool ok() const { return error_.empty(); }
  // What OnFinish did about the movie (status kNoFrames with an empty message before it ran, or
  // when no movie was asked for).
  const MovieResult& movie() const { return movie_; }
  const std::string& error() const { return error_; }
  const std::vector<std::string>& frames() const { return frames_; }  // written, in order
  const ImageSequenceOptions& options() const { return options_; }

 private:
  ImageSequenceWriter(ImageSequenceOptions options, std::unique_ptr<SceneRenderer> scene);
  ImageSequenceOptions options_;
  std::unique_ptr<SceneRenderer> scene_;
  std::vector<std::string> frames_;
  std::string error_;
  MovieResult movie_{MovieResult::Status::kNoFrames, "", ""};
};

// `frames` in playing order (all the same size); `output` ends in .mp4 or .gif. Written as
// .NAME.tmp and renamed. `ffmpeg` empty: looked up on PATH.
MovieResult EncodeMovie(const std::vector<std::string>& frames, const std::string& output,
                        double frames_per_second = 10.0, const std::string& ffmpeg = "");
// The path of ffmpeg on PATH, or "" when there is none.
std::string FindFfmpeg();

}  // namespace upanel::render
