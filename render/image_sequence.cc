#include "render/image_sequence.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "render/atomic_path.h"

namespace upanel::render {

namespace fs = std::filesystem;

bool ImageSequenceOptions::IsValid(std::string* error) const {
  const auto fail = [&](const std::string& m) {
    if (error) *error = "ImageSequenceOptions: " + m;
    return false;
  };
  if (directory.empty()) return fail("directory is empty");
  if (name.empty() || name.find('/') != std::string::npos) return fail("name must be a file name");
  if (every < 1) return fail("every must be >= 1");
  if (!movie.empty() && !(movie_frames_per_second > 0.0))
    return fail("movie_frames_per_second must be > 0");
  return scene.IsValid(error);
}

std::unique_ptr<ImageSequenceWriter> ImageSequenceWriter::Create(ImageSequenceOptions options,
                                                                 std::string* error) {
  if (!options.IsValid(error)) return nullptr;
  std::error_code ec;
  fs::create_directories(options.directory, ec);
  if (ec) {
    if (error) *error = "cannot create " + options.directory + ": " + ec.message();
    return nullptr;
  }
  auto scene = SceneRenderer::Create(options.scene, error);
  if (scene == nullptr) return nullptr;
  return std::unique_ptr<ImageSequenceWriter>(
      new ImageSequenceWriter(std::move(options), std::move(scene)));
}

ImageSequenceWriter::ImageSequenceWriter(ImageSequenceOptions options,
                                         std::unique_ptr<SceneRenderer> scene)
    : options_(std::move(options)), scene_(std::move(scene)) {}

void ImageSequenceWriter::OnStep(const SimulationSnapshot& snapshot) {
  if (!ok() || snapshot.step % options_.every != 0) return;
  char name[64];
  std::snprintf(name, sizeof name, "_%06d.png", snapshot.step);
  const std::string path = (fs::path(options_.directory) / (options_.name + name)).string();
  if (scene_->RenderPng(snapshot, path, &error_)) frames_.push_back(path);
}

void ImageSequenceWriter::OnFinish(const SimulationSummary& /*summary*/) {
  // The frames written so far make a movie whether the run completed or stopped early.
  if (options_.movie.empty()) return;
  movie_ = EncodeMovie(frames_, options_.movie, options_.movie_frames_per_second);
}

std::string FindFfmpeg() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

namespace {

// Runs argv[0] with the arguments, stdout and stderr into `log`; the exit status, or -1.
int RunProgram(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    const int null_in = open("/dev/null", O_RDONLY);
    if (null_in >= 0) dup2(null_in, 0);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string LastLine(const std::string& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

MovieResult EncodeMovie(const std::vector<std::string>& frames, const std::string& output,
                        double frames_per_second, const std::string& ffmpeg_path) {
  MovieResult result;
  const std::string ext = fs::path(output).extension().string();
  if (ext != ".mp4" && ext != ".gif") {
    result.message = "movie: the output must end in .mp4 or .gif: " + output;
    return result;
  }
  if (frames.empty()) {
    result.status = MovieResult::Status::kNoFrames;
    result.message = "movie: no frames to encode";
    return result;
  }
  const std::string ffmpeg = ffmpeg_path.empty() ? FindFfmpeg() : ffmpeg_path;
  if (ffmpeg.empty()) {
    result.status = MovieResult::Status::kSkippedNoFfmpeg;
    result.message = "movie skipped: ffmpeg is not on PATH (the PNG frames are written)";
    return result;
  }
  AtomicPath target(output);
  // The frames, in order, as an ffmpeg concat list (any names, any numbering).
  const std::string list = target.temporary() + ".txt";
  const std::string log = target.temporary() + ".log";
  {
    std::ofstream out(list);
    const double duration = 1.0 / frames_per_second;
    const auto quoted = [](const std::string& f) {
      std::string q;  // a single quote inside '...' is written '\''
      for (char c : fs::absolute(f).string()) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      return q;
    };
    for (const std::string& f : frames) out << "file '" << quoted(f) << "'\nduration " << duration << "\n";
    // The concat demuxer uses the last duration only when the last file is listed twice.
    out << "file '" << quoted(frames.back()) << "'\n";
  }
  std::vector<std::string> args = {ffmpeg, "-y", "-loglevel", "error", "-f", "concat",
                                   "-safe", "0", "-i", list};
  char fps[32];
  std::snprintf(fps, sizeof fps, "%g", frames_per_second);
  if (ext == ".mp4") {
    args.insert(args.end(), {"-vf", std::string("fps=") + fps + ",scale=trunc(iw/2)*2:trunc(ih/2)*2",
                             "-c:v", "libx264", "-pix_fmt", "yuv420p", "-f", "mp4",
                             target.temporary()});
  } else {
    args.insert(args.end(), {"-vf",
                             std::string("fps=") + fps +
                                 ",split[a][b];[a]palettegen[p];[b][p]paletteuse",
                             "-loop", "0", "-f", "gif", target.temporary()});
  }
  const int status = RunProgram(args, log);
  std::error_code ec;
  if (status != 0 || !fs::is_regular_file(target.temporary(), ec) ||
      fs::file_size(target.temporary(), ec) == 0) {
    result.message = "movie: ffmpeg failed (status " + std::to_string(status) + "): " + LastLine(log);
    fs::remove(list, ec);
    fs::remove(log, ec);
    return result;
  }
  fs::remove(list, ec);
  fs::remove(log, ec);
  std::string error;
  if (!target.Commit(&error)) {
    result.message = "movie: " + error;
    return result;
  }
  result.status = MovieResult::Status::kWritten;
  result.path = output;
  result.message = "movie written: " + output + " (" + std::to_string(frames.size()) + " frames)";
  return result;
}

}  // namespace upanel::render
