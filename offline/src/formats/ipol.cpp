#include "gaitdds/offline/formats/ipol.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gaitdds::offline::formats::ipol {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, std::size_t line, const std::string& problem) {
  throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": " + problem);
}

struct Packet {
  double counter;
  signal::Vec3 acc, gyro;
};

}  // namespace

FootRecording read_foot_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path.string() + ": cannot open IPOL foot file");
  }
  FootRecording r;
  std::string line;
  std::getline(in, line);
  if (std::sscanf(line.c_str(), "Acquisition frequency: %lf Hz", &r.sample_rate_hz) != 1 || !(r.sample_rate_hz > 0)) {
    fail(path, 1, "expected 'Acquisition frequency: <f> Hz', got '" + line + "'");
  }
  std::getline(in, line);
  if (line.rfind("PacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z", 0) != 0) {
    fail(path, 2, "expected the header PacketCounter Acc_X Acc_Y Acc_Z Gyr_X Gyr_Y Gyr_Z ...");
  }
  std::vector<Packet> packets;
  for (std::size_t number = 3; std::getline(in, line); ++number) {
    if (line.empty()) {
      continue;
    }
    std::istringstream fields(line);
    Packet p{};
    fields >> p.counter >> p.acc[0] >> p.acc[1] >> p.acc[2] >> p.gyro[0] >> p.gyro[1] >> p.gyro[2];
    if (!fields || !std::isfinite(p.counter) || p.counter < 0) {
      fail(path, number, "expected PacketCounter and six numbers");
    }
    if (!packets.empty() && p.counter == packets.back().counter) {
      ++r.duplicate_packets;  // the receiver logged a packet twice: keep the first
      continue;
    }
    if (!packets.empty() && p.counter < packets.back().counter) {
      fail(path, number, "PacketCounter " + std::to_string(static_cast<long>(p.counter)) + " goes backwards");
    }
    packets.push_back(p);
  }
  if (packets.empty()) {
    fail(path, 3, "no samples");
  }
  const auto last = static_cast<std::size_t>(packets.back().counter);
  r.acc_mps2.reserve(last + 1);
  std::size_t k = 0;
  for (std::size_t i = 0; i <= last; ++i) {
    const auto t = static_cast<double>(i);
    while (k + 1 < packets.size() && packets[k + 1].counter <= t) {
      ++k;
    }
    const Packet& a = packets[k];
    const Packet& b = packets[std::min(k + 1, packets.size() - 1)];
    const double w = (t <= a.counter || b.counter == a.counter) ? 0.0 : (t - a.counter) / (b.counter - a.counter);
    signal::Vec3 acc{};
    signal::Vec3 gyro{};
    for (std::size_t c = 0; c < 3; ++c) {
      acc[c] = a.acc[c] + w * (b.acc[c] - a.acc[c]);
      gyro[c] = a.gyro[c] + w * (b.gyro[c] - a.gyro[c]);
    }
    r.acc_mps2.push_back(acc);
    r.gyro_radps.push_back(gyro);
  }
  r.lost_packets = last + 1 - static_cast<std::size_t>(packets.front().counter) - packets.size();
  return r;
}

Trial read_trial(const std::filesystem::path& json_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(json_path.string());  // JSON is YAML
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(json_path.string() + ": not valid JSON: " + e.msg);
  }
  const auto field = [&](const char* name) {
    if (!root[name]) {
      throw std::runtime_error(json_path.string() + ": " + name + ": missing");
    }
    return root[name];
  };
  const auto pair = [&](const char* name) {
    const YAML::Node n = field(name);
    if (!n.IsSequence() || n.size() != 2) {
      throw std::runtime_error(json_path.string() + ": " + name + ": must be [start, end]");
    }
    return std::pair<long, long>{n[0].as<long>(), n[1].as<long>()};
  };
  const auto steps = [&](const char* name) {
    std::vector<std::pair<long, long>> out;
    for (const YAML::Node& s : field(name)) {
      if (!s.IsSequence() || s.size() != 2) {
        throw std::runtime_error(json_path.string() + ": " + name + ": every step must be [toe-off, heel strike]");
      }
      out.emplace_back(s[0].as<long>(), s[1].as<long>());
    }
    return out;
  };
  try {
    return {field("Subject").as<int>(), field("Trial").as<int>(), pair("TrialBoundaries"),
            pair("UTurnBoundaries"),    steps("LeftFootEvents"),  steps("RightFootEvents")};
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(json_path.string() + ": a field has the wrong type: " + e.msg);
  }
}

}  // namespace gaitdds::offline::formats::ipol
