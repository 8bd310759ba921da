// check_recording: the offline half of the replay → services → recorder test.
// Decodes the recorder's MCAP files, and checks that every replayed IMU sample
// is in them with exactly one gait/phase and one gait/mode estimate, that
// every valid estimate equals the offline batch pipeline on the same
// recording (same calibration), and that the paper's metrics computed from
// the recorded estimates equal gait-eval's (eval::evaluate_model) on the same
// recording. Optionally writes what it decoded as CSV for the Foxglove
// decoder test. Exit 0 pass, 1 fail (reason on stderr), 2 bad input.
#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "batch_comparison.hpp"
#include "gaitdds/core/io/calibration_file.hpp"
#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/core/online/estimate_checks.hpp"
#include "gaitdds/offline/eval/estimate_check_rates.hpp"
#include "gaitdds/offline/eval/evaluate.hpp"
#include "gaitdds/offline/formats/mcap.hpp"
#include "gaitdds/offline/training/dataset.hpp"
#include "gaitdds/service/cdr_codec.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/tools/command_line.hpp"

namespace {

using namespace gaitdds;
namespace mcap = offline::formats::mcap;

struct Decoded {
  std::map<std::uint32_t, int> imu_count;  // by seq
  std::map<std::uint32_t, std::vector<msg::GaitPhaseEstimate>> phase;
  std::map<std::uint32_t, std::vector<msg::ModeEstimate>> mode;
  std::size_t files = 0, complete_files = 0, undecodable = 0;
};

template <typename PubSubType, typename T>
bool decode(const mcap::Message& m, T& sample, Decoded& d) {
  if (service::from_cdr<PubSubType>(m.data, sample)) {
    return true;
  }
  ++d.undecodable;
  return false;
}

Decoded read_recordings(const std::filesystem::path& dir, std::ofstream& dump) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".mcap") {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  Decoded d;
  for (const auto& path : files) {
    const mcap::Contents c = mcap::read_file(path);
    ++d.files;
    d.complete_files += c.complete ? 1 : 0;
    for (const mcap::Message& m : c.messages) {
      const std::string& topic = c.channels.at(m.channel_id).topic;
      if (topic == service::topics::kImu) {
        msg::ImuSample s;
        if (decode<msg::ImuSamplePubSubType>(m, s, d)) {
          ++d.imu_count[s.seq()];
        }
      } else if (topic == service::topics::kPhase) {
        msg::GaitPhaseEstimate s;
        if (decode<msg::GaitPhaseEstimatePubSubType>(m, s, d)) {
          d.phase[s.source_seq()].push_back(s);
          if (dump.is_open()) {
            dump << "phase," << s.source_seq() << ',' << s.phase_percent() << ',' << s.slope_deg() << ",,,,,"
                 << static_cast<int>(s.status()) << '\n';
          }
        }
      } else if (topic == service::topics::kMode) {
        msg::ModeEstimate s;
        if (decode<msg::ModeEstimatePubSubType>(m, s, d)) {
          d.mode[s.source_seq()].push_back(s);
          if (dump.is_open()) {
            dump << "mode," << s.source_seq() << ",,," << static_cast<int>(s.mode()) << ',' << s.probabilities()[0]
                 << ',' << s.probabilities()[1] << ',' << s.probabilities()[2] << ',' << static_cast<int>(s.status())
                 << '\n';
          }
        }
      }
    }
  }
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"check_recording: recorded estimates = offline batch pipeline; recorded metrics = gait-eval's"};
  std::string recordings_dir, walk_path, calibration_path, estimator_path, classifier_path, dump_path;
  std::size_t min_valid = 1;
  app.add_option("--recordings", recordings_dir, "folder with the recorder's .mcap files")->required();
  app.add_option("--walk", walk_path, "the replayed labelled recording (CSV)")->required();
  app.add_option("--calibration", calibration_path)->required();
  app.add_option("--estimator", estimator_path)->required();
  app.add_option("--classifier", classifier_path)->required();
  app.add_option("--min-valid", min_valid, "fewest valid phase estimates to accept");
  app.add_option("--dump-csv", dump_path, "write the decoded estimates as CSV");
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }

  try {
    const offline::formats::Recording walk = offline::formats::read_recording(walk_path);
    const auto estimator = core::model::load_model(estimator_path);
    const auto classifier = core::model::load_model(classifier_path);
    const auto stats = core::io::load_calibration_file(calibration_path).devices.at(walk.metadata.device_id).stats;
    std::ofstream dump;
    if (!dump_path.empty()) {
      dump.open(dump_path);
      dump << "topic,source_seq,phase_percent,slope_deg,mode,p_lw,p_sa,p_sd,status\n";
      dump.precision(17);
    }
    const Decoded d = read_recordings(recordings_dir, dump);

    const offline::eval::RecordingPredictions batch_phase = offline::eval::predict_recording(estimator, walk, stats);
    const offline::eval::RecordingPredictions batch_mode = offline::eval::predict_recording(classifier, walk, stats);
    std::map<std::uint32_t, Eigen::Index> column_of_seq;
    for (std::size_t c = 0; c < batch_phase.sample_indices.size(); ++c) {
      column_of_seq[static_cast<std::uint32_t>(batch_phase.sample_indices[c])] = static_cast<Eigen::Index>(c);
    }

    // Streaming = batch, sample by sample; and the paper's scores over the
    // samples the services called valid, from the recording and from batch.
    const std::vector<bool> near =
        offline::training::near_mode_change(walk.mode, offline::eval::kPaperTransitionMarginSamples);
    offline::eval::ScoreAccumulator recorded_steady, batch_steady;
    std::size_t missing_imu = 0, missing_estimates = 0, duplicated = 0, valid = 0, valid_without_reference = 0;
    std::size_t implausible = 0, checks_differ = 0;
    const core::online::EstimateBounds bounds;
    // The batch answer of one column, as the services would send it. Both
    // batches share the estimator's sample indices (same features).
    const auto batch_answer = [&](Eigen::Index c) {
      return offline::eval::batch_answer(batch_phase.outputs, c, batch_mode.outputs, c, bounds);
    };
    // gait-eval's steady-gait scores over the samples whose batch answers pass the checks.
    for (std::size_t c = 0; c < batch_phase.sample_indices.size(); ++c) {
      const std::size_t i = batch_phase.sample_indices[c];
      const offline::eval::BatchAnswer a = batch_answer(static_cast<Eigen::Index>(c));
      if (near[i] || !offline::formats::is_gait_mode(walk.mode[i]) || a.failed_checks != 0) {
        continue;
      }
      batch_steady.add_phase(walk.phase_percent[i], a.phase.phase_percent);
      batch_steady.add_slope(walk.slope_deg[i], a.phase.slope_deg);
      batch_steady.add_mode(static_cast<std::size_t>(walk.mode[i]), static_cast<std::size_t>(a.mode.mode));
    }
    test::BatchComparison comparison;
    for (std::uint32_t seq = 0; seq < walk.size(); ++seq) {
      missing_imu += d.imu_count.contains(seq) ? 0U : 1U;
      const auto phase = d.phase.find(seq);
      const auto mode = d.mode.find(seq);
      if (phase == d.phase.end() || mode == d.mode.end()) {
        ++missing_estimates;
        continue;
      }
      duplicated += phase->second.size() - 1 + mode->second.size() - 1;
      const msg::GaitPhaseEstimate& p = phase->second.front();
      const msg::ModeEstimate& m = mode->second.front();
      if (p.status() == msg::ESTIMATE_IMPLAUSIBLE || m.status() == msg::ESTIMATE_IMPLAUSIBLE) {
        ++implausible;
        const auto column = column_of_seq.find(seq);
        checks_differ += column == column_of_seq.end() ||
                                 batch_answer(column->second).failed_checks != (p.failed_checks() | m.failed_checks())
                             ? 1U
                             : 0U;
        continue;
      }
      if (p.status() != msg::ESTIMATE_VALID || m.status() != msg::ESTIMATE_VALID) {
        continue;
      }
      ++valid;
      const auto column = column_of_seq.find(seq);
      if (column == column_of_seq.end()) {
        ++valid_without_reference;
        continue;
      }
      comparison.add(p.phase_percent(), p.slope_deg(), static_cast<int>(m.mode()), m.probabilities(),
                     batch_phase.outputs, column->second, batch_mode.outputs, column->second);
      if (near[seq] || !offline::formats::is_gait_mode(walk.mode[seq])) {
        continue;
      }
      recorded_steady.add_phase(walk.phase_percent[seq], p.phase_percent());
      recorded_steady.add_slope(walk.slope_deg[seq], p.slope_deg());
      recorded_steady.add_mode(static_cast<std::size_t>(walk.mode[seq]), static_cast<std::size_t>(m.mode()));
    }
    const offline::eval::Scores recorded = recorded_steady.scores();
    const offline::eval::Scores batch = batch_steady.scores();

    std::printf(
        "check_recording: %zu files (%zu closed properly), %zu undecodable; %zu samples replayed, %zu missing from "
        "gait/imu, %zu without both estimates, %zu duplicated; %zu valid, %zu implausible (%zu with other checks "
        "failed than in batch); valid vs batch: %s\n",
        d.files, d.complete_files, d.undecodable, walk.size(), missing_imu, missing_estimates, duplicated, valid,
        implausible, checks_differ, comparison.describe().c_str());
    std::printf(
        "  steady gait, from the recording: phase MAE %.4f %% (%zu), slope MAE %.4f° (%zu), accuracy %.4f %% (%zu)\n"
        "  steady gait, batch, checks passed: phase MAE %.4f %% (%zu), slope MAE %.4f° (%zu), accuracy %.4f %% (%zu)\n",
        recorded.phase_mae_percent, recorded.phase_samples, recorded.slope_mae_deg, recorded.slope_samples,
        100 * recorded.accuracy, recorded.mode_samples, batch.phase_mae_percent, batch.phase_samples,
        batch.slope_mae_deg, batch.slope_samples, 100 * batch.accuracy, batch.mode_samples);
    bool ok = true;
    const auto require = [&](bool condition, const char* what) {
      if (!condition) {
        std::fprintf(stderr, "check_recording: FAILED: %s\n", what);
        ok = false;
      }
    };
    require(d.files >= 1 && d.files == d.complete_files, "every file closed properly after SIGTERM");
    require(d.undecodable == 0, "a message did not decode");
    require(missing_imu == 0, "a replayed sample is not in the recording");
    require(missing_estimates == 0, "a sample without both estimates in the recording");
    require(duplicated == 0, "an estimate recorded twice");
    require(valid >= min_valid, "too few valid estimates");
    require(valid_without_reference == 0, "a valid estimate for a sample whose batch window is not ready");
    require(comparison.equal(), "recorded estimates differ from the offline batch pipeline");
    require(checks_differ == 0, "an implausible estimate failed other checks than its batch answer");
    require(recorded.phase_samples == batch.phase_samples && recorded.mode_samples == batch.mode_samples,
            "the services left steady-gait samples without a valid estimate whose batch answer passes the checks");
    require(std::abs(recorded.phase_mae_percent - batch.phase_mae_percent) < 1e-4 &&
                std::abs(recorded.slope_mae_deg - batch.slope_mae_deg) < 1e-4 &&
                std::abs(recorded.accuracy - batch.accuracy) < 1e-9,
            "metrics from the recording differ from the batch pipeline's");
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "check_recording: %s\n", e.what());
    return 2;
  }
}
