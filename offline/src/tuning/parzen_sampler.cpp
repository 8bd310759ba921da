#include "gaitdds/offline/tuning/parzen_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <variant>

namespace gaitdds::offline::tuning {

namespace {

// Uniform in [0, 1) and standard normal from the 64-bit Mersenne twister,
// whose output the standard fixes (the std distributions are the library's).
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11U) * 0x1.0p-53; }
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * uniform());
  }

 private:
  std::mt19937_64 engine_;
};

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

// A mixture of Gaussians truncated to [0, 1]: one per observed coordinate and
// a wide prior at the middle.
class UnitMixture {
 public:
  explicit UnitMixture(std::vector<double> centres) {
    std::sort(centres.begin(), centres.end());
    const double min_width = 1.0 / std::min(100.0, static_cast<double>(centres.size()) + 1.0);
    for (std::size_t i = 0; i < centres.size(); ++i) {
      const double left = centres[i] - (i == 0 ? 0.0 : centres[i - 1]);
      const double right = (i + 1 == centres.size() ? 1.0 : centres[i + 1]) - centres[i];
      add(centres[i], std::clamp(std::max(left, right), min_width, 1.0));
    }
    add(0.5, 1.0);
  }

  [[nodiscard]] double log_density(double u) const {
    double sum = 0.0;
    for (const Component& c : components_) {
      const double z = (u - c.centre) / c.width;
      sum += std::exp(-0.5 * z * z) / (c.width * std::sqrt(2.0 * std::numbers::pi) * c.mass_in_unit);
    }
    return std::log(sum / static_cast<double>(components_.size()) + std::numeric_limits<double>::min());
  }

  [[nodiscard]] double sample(Draws& draws) const {
    const auto pick = std::min(static_cast<std::size_t>(draws.uniform() * static_cast<double>(components_.size())),
                               components_.size() - 1);
    const Component& c = components_[pick];
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double u = c.centre + c.width * draws.normal();
      if (u >= 0.0 && u <= 1.0) {
        return u;
      }
    }
    return std::clamp(c.centre, 0.0, 1.0);
  }

 private:
  struct Component {
    double centre, width, mass_in_unit;
  };
  void add(double centre, double width) {
    components_.push_back({centre, width, normal_cdf((1.0 - centre) / width) - normal_cdf(-centre / width)});
  }
  std::vector<Component> components_;
};

// Counts per choice plus one (the prior), as probabilities.
class ChoiceCounts {
 public:
  ChoiceCounts(const std::vector<double>& coordinates, std::size_t choices) : weights_(choices, 1.0) {
    for (const double u : coordinates) {
      weights_[index_of(u)] += 1.0;
    }
    double total = 0.0;
    for (const double w : weights_) {
      total += w;
    }
    for (double& w : weights_) {
      w /= total;
    }
  }
  [[nodiscard]] double log_density(double u) const { return std::log(weights_[index_of(u)]); }
  [[nodiscard]] double sample(Draws& draws) const {
    double r = draws.uniform();
    for (std::size_t k = 0; k < weights_.size(); ++k) {
      if ((r -= weights_[k]) < 0.0) {
        return centre_of(k);
      }
    }
    return centre_of(weights_.size() - 1);
  }

 private:
  [[nodiscard]] std::size_t index_of(double u) const {
    return std::min(static_cast<std::size_t>(std::clamp(u, 0.0, 1.0) * static_cast<double>(weights_.size())),
                    weights_.size() - 1);
  }
  [[nodiscard]] double centre_of(std::size_t k) const {
    return (static_cast<double>(k) + 0.5) / static_cast<double>(weights_.size());
  }
  std::vector<double> weights_;
};

// One dimension's density over one side of the split.
class DimensionDensity {
 public:
  DimensionDensity(const Dimension& d, const std::vector<double>& coordinates)
      : density_(d.kind == Dimension::Kind::Choice ? Density(ChoiceCounts(coordinates, d.choices.size()))
                                                   : Density(UnitMixture(coordinates))) {}
  [[nodiscard]] double log_density(double u) const {
    return std::visit([u](const auto& density) { return density.log_density(u); }, density_);
  }
  [[nodiscard]] double sample(Draws& draws) const {
    return std::visit([&draws](const auto& density) { return density.sample(draws); }, density_);
  }

 private:
  using Density = std::variant<UnitMixture, ChoiceCounts>;
  Density density_;
};

double ordered_loss(double loss) { return std::isnan(loss) ? std::numeric_limits<double>::infinity() : loss; }

}  // namespace

ParzenSampler::ParzenSampler(SearchSpace space, ParzenOptions options) : space_(std::move(space)), options_(options) {}

std::vector<double> ParzenSampler::propose(const std::vector<Observation>& history, std::uint64_t seed) const {
  Draws draws(seed);
  std::vector<double> point(space_.size());
  if (history.size() < std::max<std::size_t>(options_.startup_trials, 2)) {
    for (double& u : point) {
      u = draws.uniform();
    }
    return point;
  }
  std::vector<const Observation*> ranked;
  for (const Observation& o : history) {
    ranked.push_back(&o);
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const Observation* a, const Observation* b) {
    return ordered_loss(a->loss) < ordered_loss(b->loss);
  });
  const auto good_count = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::ceil(options_.good_fraction * static_cast<double>(ranked.size()))), 1,
      ranked.size() - 1);
  std::vector<DimensionDensity> good, rest;
  for (std::size_t d = 0; d < space_.size(); ++d) {
    std::vector<double> good_coordinates, rest_coordinates;
    for (std::size_t i = 0; i < ranked.size(); ++i) {
      (i < good_count ? good_coordinates : rest_coordinates).push_back(ranked[i]->unit_point[d]);
    }
    good.emplace_back(space_[d], good_coordinates);
    rest.emplace_back(space_[d], rest_coordinates);
  }
  double best_ratio = -std::numeric_limits<double>::infinity();
  std::vector<double> candidate(space_.size());
  for (std::size_t c = 0; c < std::max<std::size_t>(options_.candidates, 1); ++c) {
    double log_ratio = 0.0;
    for (std::size_t d = 0; d < space_.size(); ++d) {
      candidate[d] = good[d].sample(draws);
      log_ratio += good[d].log_density(candidate[d]) - rest[d].log_density(candidate[d]);
    }
    if (log_ratio > best_ratio) {
      best_ratio = log_ratio;
      point = candidate;
    }
  }
  return point;
}

}  // namespace gaitdds::offline::tuning
