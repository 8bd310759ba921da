// check_downlink: the offline half of the end-to-end test. Recomputes, from
// the raw IMU frames gait-mcu-sim sent, what the paper's pipeline gives in
// batch (same unit conversion as the bridge, same calibration file, batched
// inference), and compares every answer the bridge sent down with it.
// Exit 0 when every sent sample got exactly one answer and every valid
// answer matches; 1 otherwise, with the reason on stderr.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "batch_comparison.hpp"
#include "gaitdds/core/io/calibration_file.hpp"
#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/core/online/estimate_checks.hpp"
#include "gaitdds/core/signal/gait_phase.hpp"
#include "gaitdds/core/signal/preprocessor.hpp"
#include "gaitdds/mcu_link/messages.hpp"
#include "gaitdds/mcu_link/raw_units.hpp"
#include "gaitdds/sensor_bridge/bridge_config.hpp"
#include "gaitdds/tools/command_line.hpp"

namespace {

using namespace gaitdds;

std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path + ": cannot open");
  }
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
      row.push_back(std::stod(field));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

struct Answer {
  bool valid = false;
  std::uint16_t invalid_reasons = 0;
  double phase = 0, slope = 0;
  int mode = 0;
  double p[3] = {0, 0, 0};
};

// One network's outputs over a recording, a column per ready window.
struct NetworkBatch {
  core::nn::MatrixX<float> outputs;
  std::map<std::uint32_t, Eigen::Index> column_of_seq;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"check_downlink: downlinked estimates = offline batch pipeline on the same samples"};
  std::string uplink, downlink, bridge_config, calibration, estimator_path, classifier_path;
  int device_index = 0;
  std::size_t min_valid = 1;
  app.add_option("--uplink-log", uplink)->required();
  app.add_option("--downlink-log", downlink)->required();
  app.add_option("--bridge-config", bridge_config)->required();
  app.add_option("--calibration", calibration)->required();
  app.add_option("--estimator", estimator_path)->required();
  app.add_option("--classifier", classifier_path)->required();
  app.add_option("--device-index", device_index);
  app.add_option("--min-valid", min_valid,
                 "fewest valid answers to accept (counting those refused for a mode/slope disagreement the batch "
                 "answer has too)");
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }

  try {
    const auto config = sensor_bridge::load_bridge_config(bridge_config);
    const auto* device = config.device_by_index(static_cast<std::uint8_t>(device_index));
    if (device == nullptr) {
      throw std::runtime_error("device index not in the bridge config");
    }
    const auto estimator = core::model::load_model(estimator_path);
    const auto classifier = core::model::load_model(classifier_path);
    const auto stats = core::io::load_calibration_file(calibration).devices.at(device->device_id).stats;

    std::vector<std::uint32_t> seqs;
    std::vector<core::signal::SagittalSample> samples;
    for (const auto& r : read_csv(uplink)) {
      if (r.at(8) != 1.0) {
        throw std::runtime_error("the uplink log has unsent or corrupted samples; this check needs a clean stream");
      }
      const std::array<std::int16_t, 3> acc = {static_cast<std::int16_t>(r[2]), static_cast<std::int16_t>(r[3]),
                                               static_cast<std::int16_t>(r[4])};
      const std::array<std::int16_t, 3> gyro = {static_cast<std::int16_t>(r[5]), static_cast<std::int16_t>(r[6]),
                                                static_cast<std::int16_t>(r[7])};
      const auto imu = mcu_link::convert_imu(acc, gyro, device->ranges, device->mounting);
      seqs.push_back(static_cast<std::uint32_t>(r[0]));
      samples.push_back({imu.acc_mps2[1], imu.acc_mps2[0], imu.gyro_radps[2]});
    }
    // Each network's batch answers, by the sequence number of the sample that
    // ends its window (the two windows may differ in length).
    const auto batch_of = [&](const core::model::Model& model) {
      const core::signal::WindowBatch batch = core::signal::build_windows(model.features, stats, samples);
      Eigen::Map<const core::nn::MatrixX<float>> inputs(
          batch.inputs.data(), static_cast<Eigen::Index>(batch.input_size), static_cast<Eigen::Index>(batch.rows()));
      NetworkBatch result{core::model::predict_batch(model, inputs), {}};
      for (std::size_t c = 0; c < batch.rows(); ++c) {
        result.column_of_seq[seqs[batch.sample_indices[c]]] = static_cast<Eigen::Index>(c);
      }
      return result;
    };
    const NetworkBatch estimates = batch_of(estimator);
    const NetworkBatch modes = batch_of(classifier);
    const auto& phase_slope = estimates.outputs;
    const auto& probabilities = modes.outputs;
    // Both networks' columns for a sample, when both windows are ready.
    const auto columns_of = [&](std::uint32_t seq) -> std::optional<std::pair<Eigen::Index, Eigen::Index>> {
      const auto e = estimates.column_of_seq.find(seq);
      const auto m = modes.column_of_seq.find(seq);
      if (e == estimates.column_of_seq.end() || m == modes.column_of_seq.end()) {
        return std::nullopt;
      }
      return std::make_pair(e->second, m->second);
    };

    std::map<std::uint32_t, std::vector<Answer>> answers;
    for (const auto& r : read_csv(downlink)) {
      if (static_cast<int>(r.at(1)) != device_index ||
          (static_cast<std::uint16_t>(r[3]) & mcu_link::kInvalidWatchdog) != 0) {
        continue;
      }
      answers[static_cast<std::uint32_t>(r[4])].push_back(
          {r[2] == 1.0, static_cast<std::uint16_t>(r[3]), r[5], r[6], static_cast<int>(r[7]), {r[8], r[9], r[10]}});
    }

    std::size_t missing = 0, duplicated = 0, valid = 0, valid_without_reference = 0;
    // Answers refused only because mode and slope disagree: each must
    // disagree in the batch answer too.
    std::size_t disagreeing = 0, disagreeing_unlike_batch = 0;
    const core::online::EstimateBounds bounds;
    test::BatchComparison comparison;
    for (const std::uint32_t seq : seqs) {
      const auto found = answers.find(seq);
      if (found == answers.end()) {
        ++missing;
        continue;
      }
      duplicated += found->second.size() - 1;
      const Answer& a = found->second.front();
      if (a.invalid_reasons == mcu_link::kInvalidModeSlopeDisagree) {
        ++disagreeing;
        const auto columns = columns_of(seq);
        Eigen::Index batch_mode = 0;
        if (columns) {
          probabilities.col(columns->second).maxCoeff(&batch_mode);
        }
        disagreeing_unlike_batch += !columns || core::online::mode_slope_disagreement(
                                                    static_cast<int>(batch_mode), phase_slope(2, columns->first),
                                                    bounds) == core::online::ModeSlopeDisagreement::kNone
                                        ? 1U
                                        : 0U;
      }
      if (!a.valid) {
        continue;
      }
      ++valid;
      const auto columns = columns_of(seq);
      if (!columns) {
        ++valid_without_reference;
        continue;
      }
      comparison.add(a.phase, a.slope, a.mode, {a.p[0], a.p[1], a.p[2]}, phase_slope, columns->first, probabilities,
                     columns->second);
    }
    std::printf(
        "check_downlink: %zu samples sent, %zu answered (%zu missing, %zu answered twice), %zu valid, %zu refused "
        "for a mode/slope disagreement; valid vs batch: %s\n",
        seqs.size(), seqs.size() - missing, missing, duplicated, valid, disagreeing, comparison.describe().c_str());
    bool ok = true;
    const auto require = [&](bool condition, const char* what) {
      if (!condition) {
        std::fprintf(stderr, "check_downlink: FAILED: %s\n", what);
        ok = false;
      }
    };
    require(missing == 0, "a sent sample got no answer");
    require(duplicated == 0, "a sample got more than one answer");
    require(valid + disagreeing >= min_valid, "too few valid answers");
    require(disagreeing_unlike_batch == 0, "a mode/slope disagreement the batch answer does not have");
    require(valid_without_reference == 0, "a valid answer for a sample whose batch window is not ready");
    require(comparison.equal(), "the downlink differs from batch (1e-3 % / 1e-3° / 1e-4 or a mode)");
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "check_downlink: %s\n", e.what());
    return 2;
  }
}
