#pragma once

#include <filesystem>
#include <vector>

#include "gaitdds/tools/fold_runner.hpp"

namespace gaitdds::tools::crossval {

// The folds in the layout of the paper's Table II: one column per left-out
// subject, then all subjects pooled, then the mean and standard deviation
// over the folds; steady gait, then transitions; then the pooled confusion
// matrices.
void print_report(const std::vector<FoldResult>& folds, const FoldSettings& settings);

// Every fold's scores, the pooled ones and the mean/sd of each table row.
void write_json(const std::vector<FoldResult>& folds, const FoldSettings& settings, const std::filesystem::path& path);

}  // namespace gaitdds::tools::crossval
