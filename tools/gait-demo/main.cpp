// gait-demo: the README's main job. Runs the paper's preprocessing on a
// built-in synthetic walk and prints what each stage produced.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <string>

#include "gaitdds/core/signal/gait_phase.hpp"
#include "gaitdds/core/signal/preprocessor.hpp"
#include "synthetic_walk.hpp"

namespace {

using namespace gaitdds::core;

void print_coefficients(const char* name, const FilterCoefficients& c) {
  std::printf("  %-40s b = [%.8f, %.8f, %.8f]  a = [1, %.8f, %.8f]\n", name, c.b[0], c.b[1], c.b[2], c.a[1], c.a[2]);
}

NormalizationStats calibrate(const FeatureConfig& config, std::span<const SagittalSample> level_walking) {
  NormalizationAccumulator accumulator;
  for (const auto& features : extract_features(config, level_walking)) {
    if (features) {
      accumulator.add(*features);
    }
  }
  return accumulator.finish(static_cast<std::size_t>(config.sample_rate_hz));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-demo: the paper's preprocessing (filters, pseudo-integration, normalisation, 300 ms window)\n"
      "on a built-in synthetic walk. The DDS services will be driven from here once they exist."};
  double duration_s = 30.0;
  double calibration_s = 10.0;
  std::uint64_t seed = 1;
  app.add_option("--duration-s", duration_s, "length of the synthetic walk")->check(CLI::Range(5.0, 3600.0));
  app.add_option("--calibration-s", calibration_s, "level walking used for normalisation")
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--seed", seed, "noise seed");
  CLI11_PARSE(app, argc, argv);
  if (calibration_s > duration_s) {
    std::fprintf(stderr, "gait-demo: --calibration-s %.1f is longer than --duration-s %.1f\n", calibration_s,
                 duration_s);
    return 2;
  }

  const FeatureConfig config;
  auto samples = gaitdds::tools::SyntheticWalk{.seed = seed}.generate(duration_s);
  const std::size_t nan_index = samples.size() / 2;
  samples[nan_index].gyro_ml_radps = std::numeric_limits<double>::quiet_NaN();

  std::printf("gaitdds demo: offline preprocessing of a synthetic walk\n");
  std::printf("input: %.1f s at %.0f Hz = %zu samples (stride 1.10 s), one NaN injected at t = %.3f s\n\n", duration_s,
              config.sample_rate_hz, samples.size(), static_cast<double>(nan_index) / config.sample_rate_hz);

  std::printf("filters (paper II.C, bilinear transform):\n");
  print_coefficients("Butterworth low-pass 2nd order 12 Hz",
                     design_butterworth_lowpass_2nd_order(config.lowpass_cutoff_hz, config.sample_rate_hz));
  print_coefficients("pseudo-integrator T = 1 s (angle)",
                     design_pseudo_integrator(config.angle_time_constant_s, config.sample_rate_hz));
  print_coefficients("pseudo-integrator T = 1/3 s (velocity)",
                     design_pseudo_integrator(config.velocity_time_constant_s, config.sample_rate_hz));

  const auto calibration_samples = static_cast<std::size_t>(calibration_s * config.sample_rate_hz);
  NormalizationStats stats;
  try {
    stats = calibrate(config, std::span(samples).first(calibration_samples));
  } catch (const NormalizationError& e) {
    std::fprintf(stderr, "gait-demo: %s\n", e.what());
    return 1;
  }
  std::printf("\nnormalisation from the first %.1f s of level walking (%zu samples):\n", calibration_s,
              stats.samples_used);
  std::printf("  %-16s %12s %12s\n", "feature", "mean", "std");
  for (std::size_t f = 0; f < kFeatureCount; ++f) {
    std::printf("  %-16s %12.5f %12.5f\n", std::string(kFeatureNames[f]).c_str(), stats.mean[f], stats.std[f]);
  }

  const WindowBatch batch = build_windows(config, stats, samples);
  std::size_t invalid = 0;
  for (const auto status : batch.status) {
    invalid += status == PreprocessStatus::InvalidInput ? 1U : 0U;
  }
  std::printf("\nwindows: %zu samples -> %zu network inputs of %zu x %zu = %zu values\n", samples.size(), batch.rows(),
              config.window_length_samples, kFeatureCount, batch.input_size);
  std::printf("  %zu sample(s) rejected as invalid input; the window refilled for %zu samples after each restart\n",
              invalid, config.window_length_samples - 1);

  const auto last = batch.row(batch.rows() - 1);
  std::printf("  newest sample of the last window (normalised):");
  for (std::size_t f = 0; f < kFeatureCount; ++f) {
    std::printf(" %+.3f", static_cast<double>(last[batch.input_size - kFeatureCount + f]));
  }
  std::printf("\n\ngait phase transform (paper II.C.4):\n");
  for (const double phase : {0.0, 25.0, kLiftoffPhasePercent, 99.0}) {
    const PhaseVector v = phase_to_vector(phase);
    std::printf("  %5.1f %% -> (x, y) = (%+.4f, %+.4f) -> %5.1f %%\n", phase, v.x, v.y, vector_to_phase(v));
  }
  std::printf("  circular error between 99 %% and 1 %% = %.1f %%\n", circular_phase_error(99.0, 1.0));
  return 0;
}
