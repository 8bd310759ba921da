// gait-recorded-samples: the gait/imu samples in the recorder's MCAP files,
// one CSV row each (file,device_id,seq,host_time_ns), for bench/soak/run.sh
// to account for every sample the bridge published. Per file one line on
// stderr: "FILE: N gait/imu samples, complete" or "..., cut: WHY".
// Exit 0; 1 if a file is not MCAP at all or holds an undecodable sample.
#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "gaitdds/offline/formats/mcap.hpp"
#include "gaitdds/service/cdr_codec.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/tools/command_line.hpp"

namespace {

using namespace gaitdds;
namespace mcap = offline::formats::mcap;

// Prints the file's samples; false if one could not be decoded.
bool print_samples(const std::string& path) {
  const mcap::Contents contents = mcap::read_file(path);
  std::size_t samples = 0, undecodable = 0;
  for (const mcap::Message& m : contents.messages) {
    if (contents.channels.at(m.channel_id).topic != service::topics::kImu) {
      continue;
    }
    msg::ImuSample sample;
    if (!service::from_cdr<msg::ImuSamplePubSubType>(m.data, sample)) {
      ++undecodable;
      continue;
    }
    ++samples;
    std::printf("%s,%s,%u,%lld\n", path.c_str(), sample.device_id().c_str(), sample.seq(),
                static_cast<long long>(sample.host_time_ns()));
  }
  std::fprintf(stderr, "%s: %zu gait/imu samples, %s%s\n", path.c_str(), samples,
               contents.complete ? "complete" : ("cut: " + contents.truncation).c_str(),
               undecodable > 0 ? (", " + std::to_string(undecodable) + " undecodable").c_str() : "");
  return undecodable == 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gait-recorded-samples: every gait/imu sample in the recorder's MCAP files, as CSV"};
  std::vector<std::string> files;
  app.add_option("files", files, "MCAP files")->required()->check(CLI::ExistingFile);
  if (const std::optional<int> exit_code = tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  std::printf("file,device_id,seq,host_time_ns\n");
  bool all_decoded = true;
  for (const std::string& path : files) {
    try {
      all_decoded = print_samples(path) && all_decoded;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "gait-recorded-samples: %s\n", e.what());
      all_decoded = false;
    }
  }
  return all_decoded ? 0 : 1;
}
