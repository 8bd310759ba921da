#include "learning_curve.hpp"

#include <algorithm>
#include <cmath>

namespace gaitdds::tools {

offline::plot::Figure learning_curve_figure(const std::vector<offline::training::EpochReport>& log,
                                            const std::string& title) {
  offline::plot::Panel panel;
  panel.x_label = "epoch";
  panel.y_label = "loss (dimensionless)";
  std::vector<double> epochs, train, validation_epochs, validation;
  for (const auto& r : log) {
    epochs.push_back(static_cast<double>(r.epoch));
    train.push_back(r.train_loss);
    if (!std::isnan(r.validation_loss)) {  // nan: trained without a validation set
      validation_epochs.push_back(static_cast<double>(r.epoch));
      validation.push_back(r.validation_loss);
    }
  }
  panel.title = validation.empty() ? "loss per epoch (no validation set: the model is the last epoch's)"
                                   : "loss per epoch (the model is the kept epoch's)";
  std::vector<double> all_losses = train;
  all_losses.insert(all_losses.end(), validation.begin(), validation.end());
  const auto [low, high] = std::minmax_element(all_losses.begin(), all_losses.end());
  const auto best = static_cast<double>(log.back().best_epoch);
  panel.series.push_back({"training", epochs, train, "#1f77b4", false});
  if (!validation.empty()) {
    panel.series.push_back({"validation", validation_epochs, validation, "#d62728", false});
  }
  panel.series.push_back({"kept epoch", {best, best}, {*low, *high}, "#444444", true});
  offline::plot::Figure figure;
  figure.title = title;
  figure.panel_width_px = 720.0;
  figure.panel_height_px = 320.0;
  figure.panels.push_back(std::move(panel));
  return figure;
}

}  // namespace gaitdds::tools
