#pragma once

#include <string>
#include <vector>

#include "gaitdds/offline/plot/svg_figure.hpp"
#include "gaitdds/offline/training/trainer.hpp"

namespace gaitdds::tools {

// Training and validation loss per epoch, with the epoch early stopping kept.
[[nodiscard]] offline::plot::Figure learning_curve_figure(const std::vector<offline::training::EpochReport>& log,
                                                          const std::string& title);

}  // namespace gaitdds::tools
