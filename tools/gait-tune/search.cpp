#include "search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "gaitdds/offline/tuning/parzen_sampler.hpp"
#include "gaitdds/tools/fold_runner.hpp"

namespace gaitdds::tools::tune {

namespace {

using offline::tuning::TrialRecord;

crossval::Role role_of(const offline::training::TrainConfig& config) {
  switch (config.role) {
    case offline::training::NetworkRole::Estimator:
      return crossval::kEstimator;
    case offline::training::NetworkRole::Classifier:
      return crossval::kClassifier;
    case offline::training::NetworkRole::Baseline:
      break;
  }
  return crossval::kBaseline;
}

// The first `first` of n indexes evenly spread over them, then the rest in
// order: each rung's folds include the smaller rungs'.
std::vector<std::size_t> spread_order(std::size_t n, std::size_t first) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < first; ++i) {
    order.push_back(i * n / first);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (std::find(order.begin(), order.end(), i) == order.end()) {
      order.push_back(i);
    }
  }
  return order;
}

std::string describe_space(const offline::tuning::SearchSpace& space) {
  std::string text;
  for (const auto& d : space) {
    text += d.field + "=";
    if (d.kind == offline::tuning::Dimension::Kind::Choice) {
      for (const auto& c : d.choices) {
        text += c + "|";
      }
    } else {
      text += d.value_at(0.0) + ".." + d.value_at(1.0) + (d.log_scale ? " log" : "");
    }
    text += "; ";
  }
  return text;
}

std::string joined(const std::vector<std::size_t>& numbers) {
  std::string text;
  for (const std::size_t n : numbers) {
    text += std::to_string(n) + " ";
  }
  return text;
}

std::size_t scored_folds(const std::vector<TrialRecord>& trials) {
  std::size_t n = 0;
  for (const TrialRecord& t : trials) {
    n += t.folds.size();
  }
  return n;
}

std::uint64_t proposal_seed(std::uint64_t seed, std::size_t trial, std::size_t attempt) {
  return seed * 0x9E3779B97F4A7C15ULL + trial * 1000003ULL + attempt;
}

}  // namespace

HyperparameterSearch::HyperparameterSearch(SearchSettings settings, const TrialConfigs& configs,
                                           std::vector<offline::eval::SubjectRecordings> subjects,
                                           const std::atomic<bool>& stop_requested)
    : settings_(std::move(settings)),
      configs_(configs),
      subjects_(std::move(subjects)),
      stop_requested_(stop_requested) {
  const std::size_t n = subjects_.size();
  const std::size_t first = std::clamp<std::size_t>(settings_.first_rung_folds, 1, n);
  fold_order_ = spread_order(n, first);
  for (std::size_t folds = first;; folds = std::min(n, folds * settings_.reduction)) {
    rung_folds_.push_back(folds);
    if (folds == n) {
      break;
    }
  }
  std::filesystem::create_directories(settings_.out_dir);
  check_extremes();
  const std::size_t base_weights = configs_.base().architecture().parameter_count();
  if (settings_.max_weights > 0 && base_weights > settings_.max_weights) {
    throw std::invalid_argument("the base configuration's network has " + std::to_string(base_weights) +
                                " weights, more than --max-weights " + std::to_string(settings_.max_weights));
  }
  load_or_start_state();
}

std::vector<std::pair<std::string, std::string>> HyperparameterSearch::description() const {
  std::string recordings;
  for (const auto& s : subjects_) {
    for (const auto& p : s.paths) {
      recordings += p.filename().string() + " ";
    }
  }
  std::vector<std::pair<std::string, std::string>> entries = {
      {"role", configs_.role_name()},
      {"objective", std::string(offline::tuning::to_string(settings_.objective))},
      {"seed", std::to_string(settings_.seed)},
      {"trials_per_round", std::to_string(settings_.trials_per_round)},
      {"rungs (folds)", joined(rung_folds_)},
      {"startup_trials", std::to_string(settings_.startup_trials)},
      {"margin_samples", std::to_string(settings_.margin_samples)},
      {"space", describe_space(settings_.space)},
      {"base configuration", configs_.base_text()},
      {"recordings", recordings}};
  if (settings_.max_weights > 0) {
    entries.emplace_back("max_weights", std::to_string(settings_.max_weights));
  }
  if (settings_.max_phase_mae_rise_points) {
    char bound[32];
    std::snprintf(bound, sizeof bound, "%g", *settings_.max_phase_mae_rise_points);
    entries.emplace_back("max_phase_mae_rise", bound);
  }
  return entries;
}

// Every field at both ends of its range must make a valid configuration.
void HyperparameterSearch::check_extremes() const {
  for (const double u : {0.0, 1.0}) {
    std::vector<std::string> values;
    for (const auto& d : settings_.space) {
      values.push_back(d.value_at(u));
    }
    (void)configs_.write_trial(settings_.space, values, "range-check", settings_.out_dir / "range-check.yaml");
  }
  std::filesystem::remove(settings_.out_dir / "range-check.yaml");
}

void HyperparameterSearch::load_or_start_state() {
  const auto wanted = description();
  if (!std::filesystem::exists(state_path())) {
    state_.description = wanted;
    save_state();
    return;
  }
  state_ = offline::tuning::load_tuning_state(state_path());
  const auto find = [](const auto& entries, const std::string& key) {
    return std::find_if(entries.begin(), entries.end(), [&key](const auto& entry) { return entry.first == key; });
  };
  for (const auto& [key, value] : wanted) {
    const auto it = find(state_.description, key);
    if (it == state_.description.end() || it->second != value) {
      throw std::invalid_argument(state_path().string() + ": description: " + key +
                                  " differs from this search's: it is another search (use another --out)");
    }
  }
  for (const auto& [key, value] : state_.description) {
    if (find(wanted, key) == wanted.end()) {
      throw std::invalid_argument(state_path().string() + ": description: " + key +
                                  " is not set in this search: it is another search (use another --out)");
    }
  }
  for (const TrialRecord& t : state_.trials) {
    if (t.values.size() != settings_.space.size()) {
      throw std::invalid_argument(state_path().string() + ": trials[" + std::to_string(t.id) +
                                  "].values: not one per searched field");
    }
    prepare_trial_config(t.id);
  }
  std::printf("gait-tune: resuming %s: %zu trials, %zu folds scored\n", state_path().c_str(), state_.trials.size(),
              scored_folds(state_.trials));
}

std::filesystem::path HyperparameterSearch::trial_dir(std::size_t trial) const {
  char name[32];
  std::snprintf(name, sizeof name, "trial-%03zu", trial);
  return settings_.out_dir / name;
}

void HyperparameterSearch::prepare_trial_config(std::size_t trial) {
  const TrialRecord& t = state_.trials.at(trial);
  std::filesystem::create_directories(trial_dir(trial));
  const std::string model_id = configs_.role_name() + "-tune-trial-" + std::to_string(trial);
  trial_configs_.resize(std::max(trial_configs_.size(), trial + 1));
  trial_configs_[trial] =
      configs_.write_trial(settings_.space, t.values, model_id, trial_dir(trial) / (configs_.role_name() + ".yaml"));
}

std::size_t HyperparameterSearch::weights_of(const std::vector<std::string>& values) const {
  const std::filesystem::path candidate = settings_.out_dir / "candidate.yaml";
  const std::size_t weights =
      configs_.write_trial(settings_.space, values, "candidate", candidate).architecture().parameter_count();
  std::filesystem::remove(candidate);
  return weights;
}

void HyperparameterSearch::add_trial(bool reference) {
  TrialRecord t;
  t.id = state_.trials.size();
  t.reference = reference;
  if (reference) {
    t.values = offline::tuning::values_in(settings_.space, configs_.base());
  } else {
    // The trials of the earlier rounds, whatever --trials was: a search
    // extended later proposes what it would have proposed in one run.
    const std::size_t round_start = t.id - t.id % round_size();
    std::vector<offline::tuning::Observation> history;
    for (std::size_t i = 0; i < round_start; ++i) {
      const TrialRecord& earlier = state_.trials[i];
      if (const auto loss = loss_at(earlier, rung_folds_.front())) {
        offline::tuning::Observation o;
        for (std::size_t d = 0; d < settings_.space.size(); ++d) {
          o.unit_point.push_back(settings_.space[d].unit_of(earlier.values[d]));
        }
        o.loss = *loss;
        history.push_back(std::move(o));
      }
    }
    const offline::tuning::ParzenSampler sampler(settings_.space, {settings_.startup_trials, 0.25, 24});
    // A proposal that was tried already, or whose network is too big, is
    // drawn again (rejection sampling from the same proposal density).
    constexpr std::size_t kAttempts = 200;
    bool found = false;
    for (std::size_t attempt = 0; attempt < kAttempts && !found; ++attempt) {
      const std::vector<double> point = sampler.propose(history, proposal_seed(settings_.seed, t.id, attempt));
      t.values.clear();
      for (std::size_t d = 0; d < settings_.space.size(); ++d) {
        t.values.push_back(settings_.space[d].value_at(point[d]));
      }
      const bool seen = std::any_of(state_.trials.begin(), state_.trials.end(),
                                    [&t](const TrialRecord& other) { return other.values == t.values; });
      found = !seen && (settings_.max_weights == 0 || weights_of(t.values) <= settings_.max_weights);
    }
    if (!found) {
      throw std::invalid_argument("trial " + std::to_string(t.id) + ": " + std::to_string(kAttempts) +
                                  " proposals were all tried already or over --max-weights: widen the space, raise "
                                  "the limit or ask for fewer --trials");
    }
  }
  std::filesystem::remove_all(trial_dir(t.id));  // models of an earlier search in this folder are not this trial's
  state_.trials.push_back(t);
  prepare_trial_config(t.id);
}

void HyperparameterSearch::add_round() {
  const std::size_t count =
      std::min(settings_.trials - state_.trials.size(), round_size() - state_.trials.size() % round_size());
  for (std::size_t i = 0; i < count; ++i) {
    add_trial(state_.trials.empty());
  }
  save_state();
}

std::optional<offline::tuning::FoldTotals> HyperparameterSearch::pooled_at(const TrialRecord& trial,
                                                                           std::size_t folds) const {
  offline::tuning::FoldTotals pooled;
  for (std::size_t i = 0; i < folds; ++i) {
    const auto it = trial.folds.find(subjects_[fold_order_[i]].subject);
    if (it == trial.folds.end()) {
      return std::nullopt;
    }
    pooled.merge(it->second);
  }
  return pooled;
}

std::optional<double> HyperparameterSearch::value_at(const TrialRecord& trial, std::size_t folds) const {
  const auto pooled = pooled_at(trial, folds);
  return pooled ? std::optional(pooled->value(settings_.objective)) : std::nullopt;
}

const TrialRecord& HyperparameterSearch::base_trial() const {
  const auto base =
      std::find_if(state_.trials.begin(), state_.trials.end(), [](const TrialRecord& t) { return t.reference; });
  if (base == state_.trials.end()) {
    throw std::logic_error("a search state without its base configuration");
  }
  return *base;
}

std::optional<double> HyperparameterSearch::loss_at(const TrialRecord& trial, std::size_t folds) const {
  const auto pooled = pooled_at(trial, folds);
  if (!pooled) {
    return std::nullopt;
  }
  if (!settings_.max_phase_mae_rise_points) {
    return offline::tuning::loss_of(settings_.objective, pooled->value(settings_.objective));
  }
  // The base is trial 0, scored on every rung its round's trials are.
  const auto base = pooled_at(base_trial(), folds);
  if (!base) {
    return std::nullopt;
  }
  return offline::tuning::loss_within_phase_bound(settings_.objective, *pooled, *base,
                                                  *settings_.max_phase_mae_rise_points);
}

// "  phase MAE 1.31 % (+0.04)" against the base on the same folds, and
// whether that is past the bound; empty without a bound or a score.
std::string HyperparameterSearch::phase_bound_note(const TrialRecord& trial, std::size_t folds) const {
  if (!settings_.max_phase_mae_rise_points || folds == 0) {
    return "";
  }
  const auto pooled = pooled_at(trial, folds);
  const auto base = pooled_at(base_trial(), folds);
  if (!pooled || !base) {
    return "";
  }
  const double mae = pooled->value(offline::tuning::Objective::PhaseMae);
  const double rise = offline::tuning::phase_mae_rise_points(*pooled, *base);
  char text[96];
  std::snprintf(text, sizeof text, "  phase MAE %.2f %% (%+.2f%s)", mae, rise,
                rise > *settings_.max_phase_mae_rise_points ? ", past the bound" : "");
  return text;
}

std::vector<std::size_t> HyperparameterSearch::trials_deserving(std::size_t rung) const {
  std::vector<std::size_t> deserving;
  if (rung == 0) {
    for (const TrialRecord& t : state_.trials) {
      deserving.push_back(t.id);
    }
    return deserving;
  }
  std::vector<std::pair<double, std::size_t>> ranked;  // loss on the rung below, trial
  for (const TrialRecord& t : state_.trials) {
    if (const auto loss = loss_at(t, rung_folds_[rung - 1])) {
      ranked.emplace_back(*loss, t.id);
    }
  }
  std::stable_sort(ranked.begin(), ranked.end());
  const std::size_t keep = (ranked.size() + settings_.reduction - 1) / settings_.reduction;
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    if (i < keep || state_.trials[ranked[i].second].reference) {
      deserving.push_back(ranked[i].second);
    }
  }
  return deserving;
}

bool HyperparameterSearch::complete_rungs() {
  for (std::size_t rung = 0; rung < rung_folds_.size(); ++rung) {
    // The rung below is complete, so who deserves this rung does not change while it runs.
    const std::vector<std::size_t> deserving = trials_deserving(rung);
    std::vector<FoldTask> tasks;
    for (const std::size_t trial : deserving) {
      for (std::size_t i = 0; i < rung_folds_[rung]; ++i) {
        if (state_.trials[trial].folds.count(subjects_[fold_order_[i]].subject) == 0) {
          tasks.push_back({trial, fold_order_[i]});
        }
      }
    }
    if (!run_tasks(tasks)) {
      return false;
    }
    for (const std::size_t trial : deserving) {
      const bool scored_now =
          std::any_of(tasks.begin(), tasks.end(), [trial](const FoldTask& t) { return t.trial == trial; });
      if (const auto value = value_at(state_.trials[trial], rung_folds_[rung]); value && scored_now) {
        std::printf("trial %zu: %s %.2f %% over %zu folds%s\n", trial,
                    std::string(offline::tuning::to_string(settings_.objective)).c_str(), *value, rung_folds_[rung],
                    phase_bound_note(state_.trials[trial], rung_folds_[rung]).c_str());
      }
    }
    std::fflush(stdout);
  }
  return true;
}

bool HyperparameterSearch::run_tasks(const std::vector<FoldTask>& tasks) {
  std::atomic<std::size_t> next{0};
  std::string first_error;
  std::mutex error_mutex;
  std::atomic<bool> failed{false};
  const auto worker = [&] {
    for (std::size_t i = next++; i < tasks.size() && !stop_requested_ && !failed; i = next++) {
      try {
        run_task(tasks[i]);
      } catch (const std::exception& e) {
        const std::lock_guard lock(error_mutex);
        if (first_error.empty()) {
          first_error = "trial " + std::to_string(tasks[i].trial) + ", fold " + subjects_[tasks[i].subject].subject +
                        ": " + e.what();
        }
        failed = true;
      }
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 0; j < std::min<std::size_t>(settings_.jobs, tasks.size()); ++j) {
    threads.emplace_back(worker);
  }
  for (std::thread& t : threads) {
    t.join();
  }
  if (failed) {
    throw std::runtime_error(first_error);
  }
  return !stop_requested_;
}

void HyperparameterSearch::run_task(const FoldTask& task) {
  crossval::FoldSettings fold;
  const crossval::Role role = role_of(trial_configs_.at(task.trial));
  fold.configs[role] = trial_configs_[task.trial];
  fold.out_dir = trial_dir(task.trial);
  fold.validation_subjects = 0;
  fold.margin_samples = settings_.margin_samples;
  fold.keep_existing_models = true;  // a model saved before an interruption is this trial's
  const auto start = std::chrono::steady_clock::now();
  const crossval::FoldResult result =
      crossval::run_fold(fold, subjects_, task.subject, stop_requested_, [](const std::string&) {});
  if (result.interrupted) {
    return;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::lock_guard lock(state_mutex_);
  TrialRecord& trial = state_.trials[task.trial];
  trial.folds[result.subject] = offline::tuning::FoldTotals::of(result.scores[role].steady.scores());
  trial.training_seconds += seconds;
  std::printf("trial %zu: fold %s scored in %.0f s\n", task.trial, result.subject.c_str(), seconds);
  std::fflush(stdout);
  offline::tuning::save_tuning_state(state_, state_path());
}

void HyperparameterSearch::save_state() {
  const std::lock_guard lock(state_mutex_);
  offline::tuning::save_tuning_state(state_, state_path());
}

bool HyperparameterSearch::run() {
  while (true) {
    if (!complete_rungs()) {
      return false;
    }
    if (state_.trials.size() >= settings_.trials) {
      return true;
    }
    add_round();
  }
}

std::optional<std::size_t> HyperparameterSearch::best_trial() const {
  std::optional<std::size_t> best;
  double best_loss = HUGE_VAL;
  for (const TrialRecord& t : state_.trials) {
    const auto loss = loss_at(t, subjects_.size());
    if (loss && (!best || *loss < best_loss)) {
      best = t.id;
      best_loss = *loss;
    }
  }
  return best;
}

void HyperparameterSearch::print_report() const {
  const std::string objective(offline::tuning::to_string(settings_.objective));
  std::printf("\ngait-tune: %zu trials, objective %s (pooled steady gait), rungs of", state_.trials.size(),
              objective.c_str());
  for (const std::size_t f : rung_folds_) {
    std::printf(" %zu", f);
  }
  std::printf(" folds of %zu\n", subjects_.size());
  for (const TrialRecord& t : state_.trials) {
    std::printf("trial %3zu%s", t.id, t.reference ? " (base)" : "       ");
    std::size_t deepest_folds = 0;
    for (std::size_t r = 0; r < rung_folds_.size(); ++r) {
      const auto v = value_at(t, rung_folds_[r]);
      if (v) {
        std::printf("  %zu folds %6.2f", rung_folds_[r], *v);
        deepest_folds = rung_folds_[r];
      } else {
        std::printf("  %zu folds   —   ", rung_folds_[r]);
      }
    }
    std::printf("  %5.1f min %7zu weights ", t.training_seconds / 60.0,
                trial_configs_[t.id].architecture().parameter_count());
    for (std::size_t d = 0; d < settings_.space.size(); ++d) {
      std::printf(" %s=%s", settings_.space[d].field.c_str(), t.values[d].c_str());
    }
    std::printf("%s\n", phase_bound_note(t, deepest_folds).c_str());
  }
  const auto best = best_trial();
  if (!best) {
    std::printf("no trial has been scored on every fold yet\n");
    return;
  }
  std::printf("best: trial %zu, %s %.2f over all %zu folds%s", *best, objective.c_str(),
              *value_at(state_.trials[*best], subjects_.size()), subjects_.size(),
              phase_bound_note(state_.trials[*best], subjects_.size()).c_str());
  for (const TrialRecord& t : state_.trials) {
    if (t.reference && t.id != *best) {
      if (const auto v = value_at(t, subjects_.size())) {
        std::printf(" (the base configuration, trial %zu: %.2f)", t.id, *v);
      }
    }
  }
  std::printf("\n");
}

bool HyperparameterSearch::write_best() const {
  const auto best = best_trial();
  if (!best) {
    return false;
  }
  const TrialRecord& t = state_.trials[*best];
  std::vector<std::filesystem::path> train;
  for (const auto& s : subjects_) {
    train.insert(train.end(), s.paths.begin(), s.paths.end());
  }
  const std::string role = configs_.role_name();
  configs_.write_training_file(settings_.space, t.values, train, settings_.out_dir / ("best-" + role + ".yaml"));
  std::filesystem::copy_file(trial_dir(*best) / (role + ".yaml"),
                             settings_.out_dir / ("best-" + role + ".crossval.yaml"),
                             std::filesystem::copy_options::overwrite_existing);
  std::printf("wrote %s (gait-train, every recording of the search) and %s (gait-crossval)\n",
              (settings_.out_dir / ("best-" + role + ".yaml")).c_str(),
              (settings_.out_dir / ("best-" + role + ".crossval.yaml")).c_str());
  return true;
}

}  // namespace gaitdds::tools::tune
