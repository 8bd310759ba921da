// gait-train: trains the estimator, the classifier or the no-history baseline
// from labelled recordings (docs/training.md).
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <optional>
#include <string>

#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/core/util/memory.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/training/dataset.hpp"
#include "gaitdds/offline/training/train_config.hpp"
#include "gaitdds/offline/training/train_model.hpp"
#include "gaitdds/offline/training/training_log.hpp"
#include "gaitdds/offline/training/training_sets.hpp"
#include "gaitdds/tools/command_line.hpp"
#include "learning_curve.hpp"

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;

std::atomic<bool> g_stop_requested{false};

void request_stop(int /*signal*/) { g_stop_requested.store(true); }

std::string duration_text(double seconds) {
  const auto s = static_cast<long>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

void print_epoch(const training::EpochReport& r, const nn::TrainingOptions& o) {
  const std::string left = duration_text(r.seconds * static_cast<double>(o.max_epochs - r.epoch));
  if (o.patience == 0) {
    std::printf("epoch %4zu/%zu  train %.5f  val %.5f  %.1f s  left: %s (no early stopping)\n", r.epoch, o.max_epochs,
                r.train_loss, r.validation_loss, r.seconds, left.c_str());
  } else {
    const std::size_t patience_left = o.patience - (r.epoch - r.best_epoch);
    std::printf(
        "epoch %4zu  train %.5f  val %.5f  best %zu (%.5f)  %.1f s  left: at most %s, early stop in %zu epochs "
        "without improvement\n",
        r.epoch, r.train_loss, r.validation_loss, r.best_epoch, r.best_validation_loss, r.seconds, left.c_str(),
        patience_left);
  }
  std::fflush(stdout);
}

int run(const training::TrainConfig& config, const std::filesystem::path& config_folder) {
  std::printf("gait-train: %s '%s', window %zu samples, %zu inputs\n", to_string(config.kind()).c_str(),
              config.model_id.c_str(), config.features.window_length_samples, config.features.network_input_size());
  training::TrainingSets sets =
      training::load_training_sets(config, [](const std::string& line) { std::printf("%s\n", line.c_str()); });
  training::Dataset& train = sets.train;
  training::Dataset& validation = sets.validation;
  std::printf("training samples: %zu, validation samples: %zu\n", train.samples(), validation.samples());
  if (!config.initial_model.empty()) {
    std::printf("fine-tuning %s\n", config.initial_model.string().c_str());
  }

  training::TrainingLogWriter log(config.log);
  bool log_failure_reported = false;
  const nn::TrainingOptions& o = config.options;
  std::printf(
      "batch %zu, learning rate %g, dropout %.2f, patience %zu (0: none), at most %zu epochs, seed %llu, %d "
      "thread(s)\n",
      o.batch_size, o.adam.learning_rate, o.dropout_rate, o.patience, o.max_epochs,
      static_cast<unsigned long long>(o.seed), o.threads);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  training::TrainingHooks hooks;
  hooks.on_epoch = [&](const training::EpochReport& r) {
    if (!log.add(r) && !log_failure_reported) {
      std::fprintf(stderr, "gait-train: warning: %s; training goes on\n", log.error().c_str());
      log_failure_reported = true;
    }
    print_epoch(r, o);
  };
  hooks.stop_requested = [] { return g_stop_requested.load(); };
  training::TrainedModel trained = training::train_model(config, std::move(train), std::move(validation), hooks);

  const training::TrainingResult& result = trained.result;
  if (result.best_epoch == 0) {
    std::fprintf(stderr, "gait-train: interrupted before the first epoch ended: no model written\n");
    return 130;
  }
  // Relative to the configuration file, as its author wrote them: no build paths in a shipped model.
  const std::filesystem::path folder = config_folder.lexically_normal();
  for (const auto& p : config.train) {
    trained.model.training.data.push_back(
        std::filesystem::absolute(p).lexically_normal().lexically_relative(folder).string());
  }
  model::save_model(trained.model, config.output);
  const std::filesystem::path curve = std::filesystem::path(config.log).replace_extension(".svg");
  plot::write_svg(gaitdds::tools::learning_curve_figure(result.history, "learning curve of " + config.model_id), curve);

  const char* why =
      result.interrupted ? "interrupted (Ctrl-C)" : (result.early_stopped ? "early stopping" : "max_epochs reached");
  const model::TrainingMetadata& meta = trained.model.training;
  std::printf("%s after %zu epochs; %s epoch %zu, validation loss %.5f\n", why, meta.epochs_run,
              o.patience == 0 ? "kept the last" : "best", meta.best_epoch, meta.validation_loss);
  std::printf("wrote %s, %s and %s\n", config.output.string().c_str(), config.log.string().c_str(),
              curve.string().c_str());
  return result.interrupted ? 130 : 0;
}

// Draws an existing training log (--learning-curve).
int draw_learning_curve(const std::filesystem::path& log_path, std::filesystem::path svg_path) {
  if (svg_path.empty()) {
    svg_path = std::filesystem::path(log_path).replace_extension(".svg");
  }
  const std::vector<training::EpochReport> log = training::read_training_log(log_path);
  plot::write_svg(gaitdds::tools::learning_curve_figure(log, "learning curve: " + log_path.filename().string()),
                  svg_path);
  std::printf("wrote %s (%zu epochs, kept epoch %zu)\n", svg_path.string().c_str(), log.size(), log.back().best_epoch);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-train: trains a gait phase/slope estimator, a mode classifier or the no-time-history baseline\n"
      "from labelled recordings. Defaults are the paper's hyper-parameters; see docs/training.md.\n"
      "Ctrl-C stops and saves the best model so far (exit code 130)."};
  std::string config_path;
  int threads = 0;
  std::size_t max_epochs = 0;
  std::string curve_of_log, curve_path;
  app.add_option("config", config_path, "training configuration (YAML)");
  app.add_option("--learning-curve", curve_of_log,
                 "draw the learning curve of an existing training log (CSV) as SVG instead of training; gait-train "
                 "draws it beside the log after every training anyway");
  app.add_option("--out", curve_path, "SVG to write for --learning-curve (default: the log's name with .svg)");
  app.add_option("--threads", threads, "override the config's thread count")->check(CLI::Range(1, 256));
  app.add_option("--max-epochs", max_epochs, "override the config's max_epochs")->check(CLI::Range(1, 100000));
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  gaitdds::core::util::keep_freed_memory_for_reuse();

  try {
    if (!curve_of_log.empty()) {
      return draw_learning_curve(curve_of_log, curve_path);
    }
    if (config_path.empty()) {
      std::fprintf(stderr, "gait-train: config: a training configuration is required (or --learning-curve LOG)\n");
      return gaitdds::tools::kExitBadInput;
    }
    training::TrainConfig config = training::load_train_config(config_path);
    if (threads > 0) {
      config.options.threads = threads;
    }
    if (max_epochs > 0) {
      config.options.max_epochs = max_epochs;
    }
    return run(config, std::filesystem::absolute(config_path).parent_path());
  } catch (const training::TrainingLogError& e) {
    std::fprintf(stderr, "gait-train: %s\n", e.what());
    return 2;
  } catch (const training::TrainConfigError& e) {
    std::fprintf(stderr, "gait-train: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-train: %s\n", e.what());
    return 1;
  }
}
