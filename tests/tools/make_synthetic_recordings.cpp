// Writes labelled synthetic recordings (tools/common/synthetic_walk.hpp) for
// the tool tests: make_synthetic_recordings <out_dir> <count> [seconds_per_mode]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "synthetic_walk.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: make_synthetic_recordings <out_dir> <count> [seconds_per_mode]\n");
    return 2;
  }
  const std::filesystem::path out_dir = argv[1];
  const int count = std::atoi(argv[2]);
  const double seconds = argc > 3 ? std::atof(argv[3]) : 15.0;
  std::filesystem::create_directories(out_dir);
  using gaitdds::core::io::ModeLabel;
  for (int i = 1; i <= count; ++i) {
    gaitdds::tools::SyntheticWalk walk{
        .stride_s = 1.0 + 0.05 * i, .sample_rate_hz = 200.0, .seed = static_cast<std::uint64_t>(i)};
    auto recording = walk.labelled_recording({{ModeLabel::LevelWalking, seconds},
                                              {ModeLabel::StairAscent, seconds},
                                              {ModeLabel::LevelWalking, seconds},
                                              {ModeLabel::StairDescent, seconds},
                                              {ModeLabel::NotWalking, 3.0},
                                              {ModeLabel::LevelWalking, seconds}});
    recording.metadata.subject = "synthetic-" + std::to_string(i);
    gaitdds::core::io::write_recording(recording, out_dir / ("synthetic-" + std::to_string(i) + ".csv"));
  }
  return 0;
}
