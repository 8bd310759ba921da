// gait-foot-events: the foot-IMU gait event detector (docs/labelling.md#foot-imu)
// held against IPOL's hand-checked footsteps: median and 95th-percentile
// timing error of liftoff (toe-off) and touchdown (heel strike), and the
// share of missed and extra events, on all subjects, on the subjects the
// detector's offsets were fitted on (1–6) and on the others (7–12).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "gaitdds/core/io/atomic_file.hpp"
#include "gaitdds/offline/formats/ipol.hpp"
#include "gaitdds/offline/labels/foot_imu_events.hpp"
#include "gaitdds/tools/command_line.hpp"

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;
namespace ipol = formats::ipol;

constexpr double kMatchToleranceS = 0.15;
constexpr std::size_t kSagittalAxis = 1;  // Gyr_Y: positive = toes swinging up/forward (checked on the data)

struct Tally {
  std::vector<double> liftoff_errors_s, touchdown_errors_s;
  std::size_t reference = 0, missed = 0, extra = 0;

  void add(const labels::EventMatch& liftoff, const labels::EventMatch& touchdown, std::size_t steps) {
    liftoff_errors_s.insert(liftoff_errors_s.end(), liftoff.errors_s.begin(), liftoff.errors_s.end());
    touchdown_errors_s.insert(touchdown_errors_s.end(), touchdown.errors_s.begin(), touchdown.errors_s.end());
    reference += 2 * steps;
    missed += liftoff.missed + touchdown.missed;
    extra += liftoff.extra + touchdown.extra;
  }
  [[nodiscard]] double missed_extra_percent() const {
    return reference == 0 ? 0.0 : 100.0 * static_cast<double>(missed + extra) / static_cast<double>(reference);
  }
};

double percentile_abs_ms(std::vector<double> errors_s, double p) {
  if (errors_s.empty()) {
    return NAN;
  }
  for (double& e : errors_s) {
    e = std::abs(e) * 1000.0;
  }
  std::sort(errors_s.begin(), errors_s.end());
  const double position = p / 100.0 * static_cast<double>(errors_s.size() - 1);
  const auto i = static_cast<std::size_t>(position);
  const double w = position - static_cast<double>(i);
  return i + 1 < errors_s.size() ? (1 - w) * errors_s[i] + w * errors_s[i + 1] : errors_s[i];
}

// Reference steps of one foot that lie in the walking part and in the file
// (some published trials list a step after the recording ends).
std::vector<std::pair<long, long>> usable_steps(const std::vector<std::pair<long, long>>& steps,
                                                const ipol::Trial& trial, std::size_t samples, bool with_u_turn,
                                                std::size_t& outside) {
  std::vector<std::pair<long, long>> kept;
  for (const auto& s : steps) {
    const bool in_walk =
        s.first >= trial.walking.first && s.second <= trial.walking.second && s.second < static_cast<long>(samples);
    const bool in_turn = s.second >= trial.u_turn.first && s.first <= trial.u_turn.second;
    if (!in_walk) {
      ++outside;
    } else if (with_u_turn || !in_turn) {
      kept.push_back(s);
    }
  }
  return kept;
}

template <typename Keep>
std::vector<double> times_where(const std::vector<double>& times_s, Keep keep) {
  std::vector<double> out;
  std::copy_if(times_s.begin(), times_s.end(), std::back_inserter(out), keep);
  return out;
}

// One row per missed reference event (with its step number in the trial,
// counting from 1, and of how many) and per extra detection.
void list_misses(std::ostream& out, const std::string& trial, const std::string& foot, const char* event,
                 const std::vector<double>& reference_s, const std::vector<double>& detected_s,
                 const labels::EventMatch& match) {
  for (const std::size_t i : match.missed_references) {
    out << trial << '\t' << foot << '\t' << event << "\tmissed\t" << reference_s[i] << '\t' << i + 1 << '/'
        << reference_s.size() << '\n';
  }
  for (const std::size_t k : match.extra_detections) {
    out << trial << '\t' << foot << '\t' << event << "\textra\t" << detected_s[k] << "\t\n";
  }
}

struct Request {
  std::string ipol_dir;
  bool with_u_turn = true;
  double require_median_ms = 0.0;
  std::string json_path;
  std::string misses_path;
  labels::FootEventOptions detector;
};

void add_options(CLI::App& app, Request& r) {
  app.add_option("--ipol", r.ipol_dir, "IPOL folder (with GaitData/)")->required();
  app.add_option("--with-u-turn", r.with_u_turn, "score the steps of the U-turn too")->capture_default_str();
  app.add_option("--require-median-ms", r.require_median_ms, "exit 1 if a median timing error is larger");
  app.add_option("--json", r.json_path, "write the figures as JSON");
  labels::FootEventOptions& d = r.detector;
  app.add_option("--swing-rate", d.swing_rate_radps, "swing: rate above this (rad/s)")->capture_default_str();
  app.add_option("--min-swing-s", d.min_swing_s, "swing: at least this long")->capture_default_str();
  app.add_option("--heel-strike-level", d.heel_strike_level_radps, "touchdown: rate falls through this")
      ->capture_default_str();
  app.add_option("--heel-strike-search-s", d.heel_strike_search_s,
                 "touchdown: that far after the rate falls through zero, else a flat landing")
      ->capture_default_str();
  app.add_option("--misses", r.misses_path, "list every missed and extra event (TSV: trial, foot, event, kind, time)");
}

// Everything scored over all trials.
struct Results {
  std::map<std::string, Tally> groups;  // "all subjects", "fitted on (1-6)", "held out (7-12)"
  std::ostringstream misses;
  std::size_t trials = 0, lost_packets = 0, duplicate_packets = 0, outside = 0;
};

std::vector<std::filesystem::path> trial_files(const std::filesystem::path& data) {
  if (!std::filesystem::is_directory(data)) {
    throw std::runtime_error(data.string() + ": not a directory (expected IPOL's GaitData/ folder)");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(data)) {
    if (e.path().extension() == ".json") {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Detects one foot's events and matches them with the trial's reference steps.
void score_foot(const Request& request, const ipol::Trial& trial, const std::string& trial_name,
                const std::string& foot_name, const std::vector<std::pair<long, long>>& steps,
                const ipol::FootRecording& foot, Results& results) {
  std::vector<double> rate;
  for (const auto& g : foot.gyro_radps) {
    rate.push_back(g[kSagittalAxis]);
  }
  const double fs = foot.sample_rate_hz;
  const auto reference = usable_steps(steps, trial, rate.size(), request.with_u_turn, results.outside);
  std::vector<double> liftoff_ref, touchdown_ref;
  for (const auto& [toe_off, heel_strike] : reference) {
    liftoff_ref.push_back(static_cast<double>(toe_off) / fs);
    touchdown_ref.push_back(static_cast<double>(heel_strike) / fs);
  }
  const labels::FootEvents detected = labels::detect_foot_events(rate, fs, request.detector);
  const double from_s = static_cast<double>(trial.walking.first) / fs - kMatchToleranceS;
  const double to_s = static_cast<double>(trial.walking.second) / fs + kMatchToleranceS;
  // Detections are scored inside the walk and, when the U-turn is left
  // out, outside it: there they are neither matched nor extra.
  const double turn_from = static_cast<double>(trial.u_turn.first) / fs - kMatchToleranceS;
  const double turn_to = static_cast<double>(trial.u_turn.second) / fs + kMatchToleranceS;
  const auto scored = [&](double t) {
    return t >= from_s && t <= to_s && (request.with_u_turn || t < turn_from || t > turn_to);
  };
  const auto liftoffs = times_where(detected.liftoff_s, scored);
  const auto touchdowns = times_where(detected.touchdown_s, scored);
  const auto liftoff = labels::match_events(liftoff_ref, liftoffs, kMatchToleranceS);
  const auto touchdown = labels::match_events(touchdown_ref, touchdowns, kMatchToleranceS);
  list_misses(results.misses, trial_name, foot_name, "liftoff", liftoff_ref, liftoffs, liftoff);
  list_misses(results.misses, trial_name, foot_name, "touchdown", touchdown_ref, touchdowns, touchdown);
  results.groups["all subjects"].add(liftoff, touchdown, reference.size());
  results.groups[trial.subject <= 6 ? "fitted on (1-6)" : "held out (7-12)"].add(liftoff, touchdown, reference.size());
}

void score_all(const Request& request, Results& results) {
  results.misses << "trial\tfoot\tevent\tkind\ttime_s\tstep_of_trial\n";
  const std::filesystem::path data = std::filesystem::path(request.ipol_dir) / "GaitData";
  for (const auto& json : trial_files(data)) {
    const ipol::Trial trial = ipol::read_trial(json);
    ++results.trials;
    for (const auto& [suffix, steps] :
         {std::pair{"_lf.txt", &trial.left_steps}, std::pair{"_rf.txt", &trial.right_steps}}) {
      const ipol::FootRecording foot = ipol::read_foot_file(data / (json.stem().string() + suffix));
      results.lost_packets += foot.lost_packets;
      results.duplicate_packets += foot.duplicate_packets;
      score_foot(request, trial, json.stem().string(), std::string(suffix).substr(1, 2), *steps, foot, results);
    }
  }
}

// Prints one row per subject group; false if a median is above the requirement.
bool print_table(const Request& request, const Results& results) {
  std::printf(
      "IPOL: %zu trials, %zu lost packets interpolated, %zu logged twice, %zu listed steps outside the walk or the "
      "file; %s\n",
      results.trials, results.lost_packets, results.duplicate_packets, results.outside,
      request.with_u_turn ? "U-turn included" : "U-turn left out");
  std::printf("%-18s %8s | %9s %9s | %9s %9s | %7s %7s %8s\n", "subjects", "events", "TO med", "TO p95", "TD med",
              "TD p95", "missed", "extra", "m+e %");
  bool meets = true;
  for (const auto& [name, t] : results.groups) {
    const double to_median = percentile_abs_ms(t.liftoff_errors_s, 50);
    const double td_median = percentile_abs_ms(t.touchdown_errors_s, 50);
    std::printf("%-18s %8zu | %6.1f ms %6.1f ms | %6.1f ms %6.1f ms | %7zu %7zu %7.2f%%\n", name.c_str(), t.reference,
                to_median, percentile_abs_ms(t.liftoff_errors_s, 95), td_median,
                percentile_abs_ms(t.touchdown_errors_s, 95), t.missed, t.extra, t.missed_extra_percent());
    if (request.require_median_ms > 0.0 &&
        (to_median > request.require_median_ms || td_median > request.require_median_ms)) {
      meets = false;
    }
  }
  return meets;
}

void write_json(const Results& results, const std::filesystem::path& path) {
  io::write_file_atomically(path, [&](std::ostream& json) {
    json << "{";
    const char* separator = "";
    for (const auto& [name, t] : results.groups) {
      json << separator << "\"" << name << "\": {\"events\": " << t.reference
           << ", \"liftoff_median_ms\": " << percentile_abs_ms(t.liftoff_errors_s, 50)
           << ", \"liftoff_p95_ms\": " << percentile_abs_ms(t.liftoff_errors_s, 95)
           << ", \"touchdown_median_ms\": " << percentile_abs_ms(t.touchdown_errors_s, 50)
           << ", \"touchdown_p95_ms\": " << percentile_abs_ms(t.touchdown_errors_s, 95) << ", \"missed\": " << t.missed
           << ", \"extra\": " << t.extra << "}";
      separator = ", ";
    }
    json << "}\n";
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-foot-events: detects touchdown and liftoff from foot IMUs and compares them with IPOL's hand-checked\n"
      "footsteps (timing error, missed and extra events)."};
  Request request;
  add_options(app, request);
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }

  bool meets = false;
  try {
    Results results;
    score_all(request, results);
    meets = print_table(request, results);
    if (!request.json_path.empty()) {
      write_json(results, request.json_path);
    }
    if (!request.misses_path.empty()) {
      io::write_file_atomically(request.misses_path, [&](std::ostream& out) { out << results.misses.str(); });
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-foot-events: %s\n", e.what());
    return 2;
  }
  if (!meets) {
    std::printf("gait-foot-events: a median timing error is above %.0f ms\n", request.require_median_ms);
    return 1;
  }
  return 0;
}
