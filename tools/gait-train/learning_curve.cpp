#include "learning_curve.hpp"

#include <algorithm>

namespace gaitdds::tools {

offline::plot::Figure learning_curve_figure(const std::vector<offline::training::EpochReport>& log,
                                            const std::string& title) {
  offline::plot::Panel panel;
  panel.title = "loss per epoch (the model is the best validation epoch's)";
  panel.x_label = "epoch";
  panel.y_label = "loss (dimensionless)";
  std::vector<double> epochs, train, validation;
  for (const auto& r : log) {
    epochs.push_back(static_cast<double>(r.epoch));
    train.push_back(r.train_loss);
    validation.push_back(r.validation_loss);
  }
  const auto [low, high] = std::minmax_element(validation.begin(), validation.end());
  const auto [train_low, train_high] = std::minmax_element(train.begin(), train.end());
  const double bottom = std::min(*low, *train_low);
  const double top = std::max(*high, *train_high);
  const auto best = static_cast<double>(log.back().best_epoch);
  panel.series.push_back({"training", epochs, train, "#1f77b4", false});
  panel.series.push_back({"validation", epochs, validation, "#d62728", false});
  panel.series.push_back({"kept epoch", {best, best}, {bottom, top}, "#444444", true});
  offline::plot::Figure figure;
  figure.title = title;
  figure.panel_width_px = 720.0;
  figure.panel_height_px = 320.0;
  figure.panels.push_back(std::move(panel));
  return figure;
}

}  // namespace gaitdds::tools
