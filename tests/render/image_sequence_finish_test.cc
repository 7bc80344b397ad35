// ImageSequenceWriter::OnFinish: when the run ends, the frames become the movie asked for in the
// options (or the writer says why not); with none asked for it does nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include "render/image_sequence.h"
#include "render_test_support.h"

namespace upanel::render {
namespace {

namespace fs = std::filesystem;

ImageSequenceOptions SmallFrames(const fs::path& dir) {
  ImageSequenceOptions o;
  o.directory = (dir / "frames").string();
  o.scene.width = 160;
  o.scene.height = 120;
  return o;
}

TEST(ImageSequence, TheRunsEndEncodesTheMovieAskedFor) {
  const fs::path dir = testing::FreshDirectory("image_sequence_finish");
  ImageSequenceOptions o = SmallFrames(dir);
  o.movie = (dir / "run.gif").string();
  std::string error;
  auto writer = ImageSequenceWriter::Create(o, &error);
  ASSERT_NE(writer, nullptr) << error;
  testing::RunWing(testing::CoarseWing(4, 2), 3, {writer.get()});
  ASSERT_EQ(writer->frames().size(), 3u);
  if (FindFfmpeg().empty()) {
    EXPECT_EQ(writer->movie().status, MovieResult::Status::kSkippedNoFfmpeg);
    EXPECT_FALSE(fs::exists(dir / "run.gif"));
  } else {
    EXPECT_EQ(writer->movie().status, MovieResult::Status::kWritten) << writer->movie().message;
    EXPECT_GT(fs::file_size(dir / "run.gif"), 1000u);
  }
}

TEST(ImageSequence, WithoutAMovieTheRunsEndDoesNothing) {
  const fs::path dir = testing::FreshDirectory("image_sequence_no_movie");
  std::string error;
  auto writer = ImageSequenceWriter::Create(SmallFrames(dir), &error);
  ASSERT_NE(writer, nullptr) << error;
  testing::RunWing(testing::CoarseWing(4, 2), 2, {writer.get()});
  EXPECT_EQ(writer->movie().status, MovieResult::Status::kNoFrames);
  EXPECT_TRUE(writer->movie().message.empty());
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".gif");
}

}  // namespace
}  // namespace upanel::render
