#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "gaitdds/offline/training/train_config.hpp"
#include "gaitdds/offline/tuning/objective.hpp"
#include "gaitdds/offline/tuning/parzen_sampler.hpp"
#include "gaitdds/offline/tuning/search_space.hpp"
#include "gaitdds/offline/tuning/tuning_state.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gaitdds::offline::tuning;
using gaitdds::offline::training::TrainConfig;
using gaitdds::offline::training::TrainConfigError;

const Dimension& dimension(const SearchSpace& space, const std::string& field) {
  for (const Dimension& d : space) {
    if (d.field == field) {
      return d;
    }
  }
  throw std::invalid_argument(field);
}

TEST(SearchSpace, UnitCoordinatesMapToValuesOnTheirScaleAndBack) {
  const SearchSpace space = default_search_space();
  const Dimension& rate = dimension(space, "learning_rate");
  EXPECT_EQ(rate.value_at(0.0), "0.0001");
  EXPECT_EQ(rate.value_at(0.5), "0.001");  // the geometric middle of 1e-4..1e-2
  EXPECT_EQ(rate.value_at(1.0), "0.01");
  EXPECT_NEAR(rate.unit_of("0.001"), 0.5, 1e-12);
  const Dimension& units = dimension(space, "hidden_units");
  EXPECT_EQ(units.value_at(0.5), "91");  // sqrt(32 · 256) = 90.5, rounded
  const Dimension& activation = dimension(space, "hidden_activation");
  EXPECT_EQ(activation.value_at(0.2), "relu");
  EXPECT_EQ(activation.value_at(0.7), "tanh");
  EXPECT_EQ(activation.value_at(1.0), "tanh");
  EXPECT_EQ(activation.unit_of("tanh"), 0.75);
  EXPECT_EQ(dimension(space, "weight_decay").unit_of("0"), 0.0);  // outside the log range: its lower end
  EXPECT_THROW((void)activation.unit_of("sigmoid"), std::invalid_argument);
}

TEST(SearchSpace, TheBaseConfigurationsValuesAreItsEffectiveSettings) {
  TrainConfig classifier;
  classifier.role = gaitdds::offline::training::NetworkRole::Classifier;
  classifier.options.max_epochs = 4;
  const SearchSpace space = default_search_space();
  const std::vector<std::string> values = values_in(space, classifier);
  ASSERT_EQ(values.size(), space.size());
  EXPECT_EQ(values[0], "60");    // window_length_samples
  EXPECT_EQ(values[1], "2");     // hidden_layers: the paper's classifier
  EXPECT_EQ(values[2], "128");   // hidden_units
  EXPECT_EQ(values[3], "tanh");  // hidden_activation
  EXPECT_EQ(values[8], "4");     // max_epochs
}

class SearchSpaceFile : public gaitdds::test::TempDirTest {
 protected:
  fs::path write(const std::string& text) const {
    const fs::path p = dir_ / "space.yaml";
    std::ofstream(p) << text;
    return p;
  }
  std::string error(const std::string& text) const {
    try {
      (void)load_search_space(write(text));
    } catch (const TrainConfigError& e) {
      return e.what();
    }
    return "loaded";
  }
};

TEST_F(SearchSpaceFile, NarrowsRangesAndKeepsOnlyTheListedFields) {
  const SearchSpace space = load_search_space(
      write("only: [learning_rate, hidden_activation]\nlearning_rate: {low: 0.001, high: 0.004, log: true}\n"
            "hidden_activation: {choices: [relu]}\n"));
  ASSERT_EQ(space.size(), 2U);
  EXPECT_EQ(space[0].field, "hidden_activation");
  EXPECT_EQ(space[0].value_at(0.9), "relu");
  EXPECT_EQ(space[1].value_at(0.5), "0.002");
}

TEST_F(SearchSpaceFile, ABadFieldOrRangeIsOneLineNamingFileAndField) {
  gaitdds::test::expect_one_line_mentioning(error("dropout: {low: 0, high: 1}\n"), "dropout");
  gaitdds::test::expect_one_line_mentioning(error("learning_rate: {low: 0.01, high: 0.001}\n"), "learning_rate.high");
  gaitdds::test::expect_one_line_mentioning(error("weight_decay: {low: 0, high: 0.1, log: true}\n"),
                                            "weight_decay.low");
  gaitdds::test::expect_one_line_mentioning(error("only: [seed]\n"), "only");
  gaitdds::test::expect_one_line_mentioning(error("hidden_units: {low: 8}\n"),
                                            "space.yaml: hidden_units.high: missing");
}

TEST(FoldTotals, PooledFiguresWeighEverySampleOnce) {
  gaitdds::offline::eval::Scores a;
  a.confusion = {{{90, 10, 0}, {0, 10, 0}, {0, 0, 0}}};
  a.phase_samples = 100;
  a.phase_mae_percent = 2.0;
  gaitdds::offline::eval::Scores b;
  b.confusion = {{{100, 0, 0}, {0, 0, 0}, {0, 5, 5}}};
  b.phase_samples = 300;
  b.phase_mae_percent = 1.0;
  b.slope_sign_samples = 10;
  b.slope_sign_accuracy = 0.9;
  FoldTotals pooled = FoldTotals::of(a);
  pooled.merge(FoldTotals::of(b));
  EXPECT_NEAR(pooled.value(Objective::Accuracy), 100.0 * 205.0 / 220.0, 1e-9);
  EXPECT_NEAR(pooled.value(Objective::BalancedAccuracy), 100.0 * (190.0 / 200.0 + 1.0 + 0.5) / 3.0, 1e-9);
  EXPECT_NEAR(pooled.value(Objective::PhaseMae), (200.0 + 300.0) / 400.0, 1e-12);
  EXPECT_NEAR(pooled.value(Objective::SlopeSign), 90.0, 1e-12);
  EXPECT_TRUE(std::isnan(FoldTotals{}.value(Objective::Accuracy)));
  EXPECT_LT(loss_of(Objective::Accuracy, 99.0), loss_of(Objective::Accuracy, 98.0));
  EXPECT_LT(loss_of(Objective::PhaseMae, 1.0), loss_of(Objective::PhaseMae, 2.0));
}

namespace {
FoldTotals estimator_totals(double phase_mae_percent, std::size_t slope_sign_correct_of_100) {
  FoldTotals t;
  t.phase_samples = 1000;
  t.phase_abs_error_sum_percent = phase_mae_percent * 1000.0;
  t.slope_sign_samples = 100;
  t.slope_sign_correct = slope_sign_correct_of_100;
  return t;
}
}  // namespace

TEST(Objective, APhaseBoundRanksTrialsPastItBelowEveryTrialWithinIt) {
  const FoldTotals base = estimator_totals(1.30, 96);
  const FoldTotals within = estimator_totals(1.34, 97);
  const FoldTotals past = estimator_totals(1.40, 99);
  const FoldTotals further_past = estimator_totals(1.60, 100);
  const auto loss = [&base](const FoldTotals& t) {
    return loss_within_phase_bound(Objective::SlopeSign, t, base, 0.05);
  };
  EXPECT_DOUBLE_EQ(loss(base), loss_of(Objective::SlopeSign, 96.0));
  EXPECT_DOUBLE_EQ(loss(within), loss_of(Objective::SlopeSign, 97.0));
  EXPECT_GT(loss(past), loss_of(Objective::SlopeSign, 0.0));       // worse than any sign within the bound
  EXPECT_GT(loss(further_past), loss(past));                       // drawn back towards the bound
  EXPECT_DOUBLE_EQ(loss(estimator_totals(1.20, 96)), loss(base));  // nor a bonus for a smaller phase error
}

TEST(Objective, NamesRoundTrip) {
  for (const Objective o :
       {Objective::BalancedAccuracy, Objective::Accuracy, Objective::PhaseMae, Objective::SlopeSign}) {
    EXPECT_EQ(parse_objective(to_string(o)), o);
  }
  EXPECT_FALSE(parse_objective("f1"));
}

// A two-dimensional toy whose loss is the distance to (0.8, tanh).
double toy_loss(const std::vector<double>& u) { return std::abs(u[0] - 0.8) + (u[1] < 0.5 ? 0.5 : 0.0); }

TEST(ParzenSampler, IsSeededAndConcentratesNearTheBestObservations) {
  const SearchSpace space = {Dimension{"learning_rate", Dimension::Kind::Real, 1e-4, 1e-2, true, {}},
                             Dimension{"hidden_activation", Dimension::Kind::Choice, 0, 1, false, {"relu", "tanh"}}};
  const ParzenSampler sampler(space, {5, 0.25, 24});
  std::vector<Observation> history;
  for (std::size_t i = 0; i < 40; ++i) {
    const std::vector<double> u = sampler.propose(history, 100 + i);
    EXPECT_EQ(u, sampler.propose(history, 100 + i)) << "same history and seed, same proposal";
    ASSERT_EQ(u.size(), 2U);
    EXPECT_GE(u[0], 0.0);
    EXPECT_LE(u[0], 1.0);
    history.push_back({u, toy_loss(u)});
  }
  double random_losses = 0.0, late_losses = 0.0;
  for (std::size_t i = 0; i < 5; ++i) {
    random_losses += history[i].loss;  // the uniform start-up draws
  }
  for (std::size_t i = 30; i < 35; ++i) {
    late_losses += history[i].loss;
  }
  EXPECT_LT(late_losses, random_losses / 2.0) << "the model's proposals are not better than random ones";
  std::size_t tanh_late = 0;
  for (std::size_t i = 20; i < 40; ++i) {
    tanh_late += history[i].unit_point[1] >= 0.5 ? 1U : 0U;
  }
  EXPECT_GE(tanh_late, 14U) << "the better choice is not proposed more often";
}

TEST(ParzenSampler, AFailedTrialCountsAsTheWorst) {
  const SearchSpace space = {Dimension{"dropout_rate", Dimension::Kind::Real, 0.0, 0.5, false, {}}};
  const ParzenSampler sampler(space, {2, 0.25, 64});
  std::vector<Observation> history = {{{0.1}, std::nan("")}, {{0.9}, 1.0}, {{0.12}, std::nan("")}, {{0.88}, 1.1}};
  std::size_t near_good = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    near_good += sampler.propose(history, seed)[0] > 0.5 ? 1U : 0U;
  }
  EXPECT_GE(near_good, 15U);
}

class TuningStateFile : public gaitdds::test::TempDirTest {};

TEST_F(TuningStateFile, RoundTripsAndNamesTheFieldOfABrokenFile) {
  TuningState state;
  state.description = {{"role", "classifier"}, {"base configuration", "model: classifier\nmax_epochs: 4\n"}};
  TrialRecord t;
  t.id = 0;
  t.reference = true;
  t.values = {"60", "tanh", "0.001"};
  t.training_seconds = 12.5;
  FoldTotals totals;
  totals.confusion = {{{5, 1, 0}, {0, 7, 2}, {1, 0, 9}}};
  totals.phase_samples = 3;
  totals.phase_abs_error_sum_percent = 4.25;
  t.folds["hugadb-01"] = totals;
  state.trials.push_back(t);
  const fs::path path = dir_ / "tune-state.yaml";
  save_tuning_state(state, path);
  const TuningState loaded = load_tuning_state(path);
  EXPECT_EQ(loaded.description, state.description);
  ASSERT_EQ(loaded.trials.size(), 1U);
  EXPECT_EQ(loaded.trials[0].values, t.values);
  EXPECT_TRUE(loaded.trials[0].reference);
  EXPECT_EQ(loaded.trials[0].training_seconds, 12.5);
  EXPECT_EQ(loaded.trials[0].folds.at("hugadb-01"), totals);

  std::ofstream(path) << "description: []\ntrials:\n  - {id: 0, reference: true, values: [], training_seconds: 1, "
                         "folds: {s1: {confusion: [[1, 2]], phase_samples: 0, phase_abs_error_sum_percent: 0, "
                         "slope_sign_samples: 0, slope_sign_correct: 0}}}\n";
  try {
    (void)load_tuning_state(path);
    FAIL() << "a confusion matrix of one row was accepted";
  } catch (const TrainConfigError& e) {
    gaitdds::test::expect_one_line_mentioning(e.what(), "tune-state.yaml: trials[0].folds.s1.confusion");
  }
}

}  // namespace
