#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gaitdds/offline/tuning/search_space.hpp"

namespace gaitdds::offline::tuning {

// A configuration tried and how it did: its unit coordinates per dimension and
// a loss (lower is better; NaN: failed, counted as worst).
struct Observation {
  std::vector<double> unit_point;
  double loss = 0.0;
};

struct ParzenOptions {
  std::size_t startup_trials = 5;  // uniform draws before the model takes over
  double good_fraction = 0.25;     // the best quarter of the observations is "good"
  std::size_t candidates = 24;     // drawn from the good density per proposal
};

// The tree-structured Parzen estimator (Bergstra et al. 2011), each dimension
// on its own: the observations are split into the best `good_fraction` and
// the rest, each side's density is a mixture of truncated Gaussians (one per
// observation, widths from the gaps to its neighbours, plus a flat prior) or,
// for a choice, smoothed counts; the proposal is the candidate drawn from the
// good density with the highest ratio good / rest. Deterministic in the
// history and the seed, on every platform (its own uniform and normal draws).
class ParzenSampler {
 public:
  ParzenSampler(SearchSpace space, ParzenOptions options);

  [[nodiscard]] std::vector<double> propose(const std::vector<Observation>& history, std::uint64_t seed) const;

 private:
  SearchSpace space_;
  ParzenOptions options_;
};

}  // namespace gaitdds::offline::tuning
