#include "solver/case_io/streamed_file.h"

#include <filesystem>
#include <stdexcept>

#include "solver/checkpoint/checkpoint_error.h"

namespace upanel {

namespace fs = std::filesystem;

StreamedFile::StreamedFile(const std::string& folder, const std::string& name)
    : name_(name), path_((fs::path(folder) / name).string()),
      out_(path_, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error(path_ + ": cannot create the file");
}

StreamedFile::StreamedFile(const std::string& folder, const std::string& name,
                           const StreamMark& mark, const std::string& checkpoint_path)
    : name_(name), path_((fs::path(folder) / name).string()) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path_, ec);
  if (ec) throw CheckpointError(path_ + ": cannot be read (" + ec.message() + "); " + checkpoint_path +
                                " continues it after its first " + std::to_string(mark.bytes) + " bytes");
  if (size < mark.bytes) {
    throw CheckpointError(path_ + ": " + std::to_string(size) + " bytes, shorter than the " +
                          std::to_string(mark.bytes) + " it had at the checkpoint (" +
                          checkpoint_path + "); it was changed since");
  }
  {
    std::ifstream in(path_, std::ios::binary);
    std::string chunk(1 << 16, '\0');
    std::uint64_t left = mark.bytes;
    while (left > 0 && in) {
      const std::streamsize n = static_cast<std::streamsize>(std::min<std::uint64_t>(left, chunk.size()));
      in.read(chunk.data(), n);
      hash_.Update(std::string_view(chunk.data(), static_cast<size_t>(in.gcount())));
      left -= static_cast<std::uint64_t>(in.gcount());
    }
    if (left > 0) throw CheckpointError(path_ + ": cannot be read back to the checkpoint's length");
  }
  if (hash_.value() != mark.hash) {
    throw CheckpointError(path_ + ": its first " + std::to_string(mark.bytes) +
                          " bytes hash to " + Fnv1a64::ToHex(hash_.value()) + ", not to the " +
                          Fnv1a64::ToHex(mark.hash) + " of " + checkpoint_path +
                          "; it was changed since the checkpoint");
  }
  fs::resize_file(path_, mark.bytes, ec);
  if (ec) throw std::runtime_error(path_ + ": cannot cut it back to the checkpoint: " + ec.message());
  out_.open(path_, std::ios::binary | std::ios::app);
  if (!out_) throw std::runtime_error(path_ + ": cannot reopen the file");
  mark_ = mark;
}

void StreamedFile::Flush() {
  const std::string text = buffer_.str();
  buffer_.str(std::string());
  out_.write(text.data(), static_cast<std::streamsize>(text.size()));
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": writing failed");
  hash_.Update(text);
  mark_.bytes += text.size();
  mark_.hash = hash_.value();
}

void StreamedFile::Close() {
  Flush();
  out_.close();
  if (out_.fail()) throw std::runtime_error(path_ + ": writing failed");
}

}  // namespace upanel
