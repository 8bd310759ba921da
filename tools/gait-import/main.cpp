// gait-import: HuGaDB v1 → labelled 200 Hz recordings of each shank, with a
// report of everything it excluded and why (docs/real-data.md).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "gaitdds/core/io/atomic_file.hpp"
#include "gaitdds/offline/import/hugadb_import.hpp"
#include "gaitdds/tools/command_line.hpp"

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;
namespace hugadb = formats::hugadb;

struct Totals {
  std::size_t files_read = 0;
  std::size_t recordings = 0;
  std::size_t with_phase = 0;
  std::size_t strides = 0;
  double walking_s = 0.0;
  std::map<std::string, std::size_t> exclusions;  // reason (without its figures) → count
};

// "shank accelerometer saturated (2 g): 12.3 % of ..." → "shank accelerometer saturated (2 g)".
std::string reason_kind(const std::string& reason) { return reason.substr(0, reason.find(':')); }

std::string format(const char* pattern, double value) {
  if (std::isnan(value)) {
    return "";
  }
  char text[32];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

void add_report_row(std::ostringstream& report, const std::filesystem::path& file, const std::string& side,
                    const import::HugadbImport& result) {
  const auto& s = result.strides;
  report << file.filename().string() << '\t' << side << '\t' << (result.recording ? "imported" : "excluded") << '\t'
         << result.excluded_because << '\t' << result.phase_note << '\t' << format("%.1f", result.walking_s) << '\t'
         << format("%.1f", result.level_walking_for_normalization_s) << '\t'
         << format("%.2f", 100.0 * result.shank_gyro_clipped_fraction) << '\t'
         << format("%.2f", 100.0 * result.shank_acc_saturated_fraction) << '\t'
         << format("%.2f", 100.0 * result.foot_gyro_clipped_fraction) << '\t' << result.swings_detected << '\t'
         << s.strides_kept << '\t' << s.removed_too_short << '\t' << s.removed_too_long << '\t'
         << s.removed_implausible_stance << '\t' << format("%.1f", result.median_stance_percent[0]) << '\t'
         << format("%.1f", result.median_stance_percent[1]) << '\t' << format("%.1f", result.median_stance_percent[2])
         << '\n';
}

struct Request {
  std::string hugadb_dir, out_dir;
  std::vector<int> subjects;
  std::string side = "both";
  import::HugadbImportOptions options;
};

void add_options(CLI::App& app, Request& r) {
  app.add_option("--hugadb", r.hugadb_dir, "HuGaDB folder (with Data/ and corrupted_gyro.tsv)")->required();
  app.add_option("--out", r.out_dir, "folder for the recordings and import-report.tsv")->required();
  app.add_option("--subjects", r.subjects, "subject numbers, comma separated (default: all)")->delimiter(',');
  app.add_option("--side", r.side, "left, right or both")
      ->check(CLI::IsMember({"left", "right", "both"}))
      ->capture_default_str();
  app.add_option("--stair-slope-deg", r.options.stair_slope_deg, "nominal slope label of SA (+) and SD (-)")
      ->capture_default_str();
  app.add_option("--max-acc-saturated", r.options.max_acc_saturated_fraction,
                 "exclude a shank whose accelerometer saturates on more of its walking samples than this")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--min-level-walking-s", r.options.min_level_walking_s,
                 "exclude a recording with less level walking for its normalisation")
      ->capture_default_str();
  app.add_option("--normalization-margin-samples", r.options.normalization_margin_samples,
                 "level walking this far from a mode change counts for the normalisation")
      ->capture_default_str();
}

// Imports one leg of one file: a recording written, or an exclusion counted.
void import_leg(const Request& request, const std::filesystem::path& path, const hugadb::File& file,
                const std::string& leg, const hugadb::CorruptionList& corrupt, std::ostringstream& report,
                Totals& totals) {
  const import::HugadbImport result = import::import_hugadb(file, leg, corrupt, request.options);
  add_report_row(report, path, leg, result);
  if (!result.recording) {
    ++totals.exclusions[reason_kind(result.excluded_because)];
    return;
  }
  const auto csv = std::filesystem::path(request.out_dir) / (path.stem().string() + "_" + leg + ".csv");
  formats::write_recording(*result.recording, csv);
  ++totals.recordings;
  totals.walking_s += result.walking_s;
  totals.strides += result.strides.strides_kept;
  totals.with_phase += result.phase_note.empty() ? 1U : 0U;
  if (!result.phase_note.empty()) {
    ++totals.exclusions["phase labels (kept for the classifier): " + reason_kind(result.phase_note)];
  }
}

Totals import_all(const Request& request) {
  std::ostringstream report;
  report << "file\tside\tstatus\texcluded_because\tphase_note\twalking_s\tlevel_walking_for_normalization_s"
            "\tshank_gyro_clipped_percent\tshank_acc_saturated_percent\tfoot_gyro_clipped_percent\tswings"
            "\tstrides_kept\tstrides_too_short\tstrides_too_long\tstrides_implausible_stance"
            "\tmedian_stance_percent_LW\tmedian_stance_percent_SA\tmedian_stance_percent_SD\n";
  const std::filesystem::path root(request.hugadb_dir);
  const std::vector<std::filesystem::path> files =
      hugadb::data_files(root, std::set<int>(request.subjects.begin(), request.subjects.end()));
  const hugadb::CorruptionList corrupt = hugadb::read_corruption_list(root / "corrupted_gyro.tsv");
  if (files.empty()) {
    throw formats::RecordingError(root.string() + "/Data: no HuGaDB_v1_*.txt files of the requested subjects");
  }
  std::filesystem::create_directories(request.out_dir);
  Totals totals;
  for (const auto& path : files) {
    const hugadb::File file = hugadb::read_file(path);
    ++totals.files_read;
    for (const std::string leg : {"left", "right"}) {
      if (request.side == "both" || request.side == leg) {
        import_leg(request, path, file, leg, corrupt, report, totals);
      }
    }
  }
  const auto report_path = std::filesystem::path(request.out_dir) / "import-report.tsv";
  io::write_file_atomically(report_path, [&](std::ostream& out) { out << report.str(); });
  return totals;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-import: HuGaDB v1 → one labelled 200 Hz recording per file and leg (CSV + YAML, "
      "docs/recording-format.md):\n"
      "shank channels in the project's frame (Lanczos-8 resampling from 56.35 Hz), mode labels from 'act'\n"
      "(walking LW, going_up SA, going_down SD, the rest NW), gait phase from the same-side foot IMU's events,\n"
      "slope labels 0 / +nominal / -nominal. Corrupted, clipped or saturated channels are excluded and reported."};
  Request request;
  add_options(app, request);
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }

  Totals totals;
  try {
    totals = import_all(request);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-import: %s\n", e.what());
    return 2;
  }
  std::printf("gait-import: %zu files read, %zu recordings written to %s (%.1f min of walking and stairs)\n",
              totals.files_read, totals.recordings, request.out_dir.c_str(), totals.walking_s / 60.0);
  std::printf("  with phase labels: %zu recordings, %zu strides\n", totals.with_phase, totals.strides);
  for (const auto& [reason, count] : totals.exclusions) {
    std::printf("  excluded %4zu: %s\n", count, reason.c_str());
  }
  std::printf("  per file and leg: %s/import-report.tsv\n", request.out_dir.c_str());
  return 0;
}
