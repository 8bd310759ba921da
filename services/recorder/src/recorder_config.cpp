#include "gaitdds/recorder/recorder_config.hpp"

#include <set>

namespace gaitdds::recorder {

RecorderConfig load_recorder_config(const std::filesystem::path& path) {
  const auto root = core::io::YamlConfigReader::load_file(path);
  std::set<std::string> known = service::common_config_fields();
  known.insert("files");
  known.insert("streams_from");
  root.reject_unknown(known);
  RecorderConfig config;
  config.common = service::read_common_config(root);
  std::string streams_from = "bundles";
  root.optional("streams_from", streams_from);
  if (streams_from == "samples") {
    config.streams = service::StreamSource::kSamples;
  } else if (streams_from != "bundles") {
    root.fail("streams_from", "must be bundles or samples, not '" + streams_from + "'");
  }
  if (const auto files = root.optional_section("files")) {
    files->reject_unknown(
        {"output_dir", "file_prefix", "rotate_mb", "rotate_after_s", "flush_period_ms", "retry_period_ms"});
    FileOptions& f = config.files;
    if (files->has("output_dir")) {
      f.output_dir = files->path_field("output_dir");
    }
    files->optional("file_prefix", f.file_prefix);
    if (f.file_prefix.empty() || f.file_prefix.find('/') != std::string::npos) {
      files->fail("file_prefix", "must be a non-empty file name without '/'");
    }
    double rotate_mb = static_cast<double>(f.rotate_bytes) / (1024.0 * 1024.0);
    files->optional("rotate_mb", rotate_mb);
    if (!(rotate_mb >= 0.01)) {
      files->fail("rotate_mb", "must be >= 0.01");
    }
    f.rotate_bytes = static_cast<std::uint64_t>(rotate_mb * 1024.0 * 1024.0);
    int rotate_after_s = static_cast<int>(f.rotate_after.count());
    files->optional("rotate_after_s", rotate_after_s);
    if (rotate_after_s < 1) {
      files->fail("rotate_after_s", "must be >= 1");
    }
    f.rotate_after = std::chrono::seconds(rotate_after_s);
    int flush_ms = static_cast<int>(f.flush_period.count());
    files->optional("flush_period_ms", flush_ms);
    if (flush_ms < 1 || flush_ms > 100) {
      files->fail("flush_period_ms", "must be in [1, 100] (a crash may lose at most 100 ms)");
    }
    f.flush_period = std::chrono::milliseconds(flush_ms);
    int retry_ms = static_cast<int>(f.retry_period.count());
    files->optional("retry_period_ms", retry_ms);
    if (retry_ms < 10) {
      files->fail("retry_period_ms", "must be >= 10");
    }
    f.retry_period = std::chrono::milliseconds(retry_ms);
  }
  return config;
}

}  // namespace gaitdds::recorder
