// Writes one valid frame of each message type (and a stream of several) as
// the fuzzer's first inputs: without them it would rarely get a CRC-32 right.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "gaitdds/mcu_link/frame_codec.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds DIR\n");
    return 2;
  }
  using namespace gaitdds::mcu_link;
  const std::vector<Message> messages{
      ImuSampleMessage{0, 0, 41, 205000, {100, -16384, 2}, {-3, 1500, 7}},
      FootForceMessage{1, 0, 41, 205000, {12, 900, 4000}},
      ModeButtonMessage{0, 1, 3, 9000000, 1, 3000},
      EstimateMessage{0, 1, 0, 41, 62.5F, 30.0F, 1, {0.1F, 0.8F, 0.1F}, 850},
  };
  std::vector<std::uint8_t> stream;
  for (std::size_t i = 0; i < messages.size(); ++i) {
    const std::vector<std::uint8_t> frame = encode_frame(messages[i]);
    std::ofstream(std::string(argv[1]) + "/seed-" + std::to_string(i), std::ios::binary)
        .write(reinterpret_cast<const char*>(frame.data()), static_cast<std::streamsize>(frame.size()));
    stream.insert(stream.end(), frame.begin(), frame.end());
  }
  std::ofstream(std::string(argv[1]) + "/seed-stream", std::ios::binary)
      .write(reinterpret_cast<const char*>(stream.data()), static_cast<std::streamsize>(stream.size()));
  return 0;
}
