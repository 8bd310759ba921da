#pragma once

// Leave-one-subject-out cross-validation (docs/training.md#cross-validation):
// each subject in turn is the test set, the others train, and early stopping
// watches subjects of the training side only, never the test subject.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitdds/core/model/model.hpp"

namespace gaitdds::offline::eval {

// One subject's recordings (metadata `subject`) and which labels they carry.
struct SubjectRecordings {
  std::string subject;
  std::vector<std::filesystem::path> paths;
  bool has_phase_labels = false;  // a gait phase or slope label somewhere: an estimator can learn from it
  bool has_mode_labels = false;   // LW, SA or SD somewhere: a classifier can
};

class CrossValidationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads every recording (its labels only matter here) and groups the paths by
// subject, subjects in sorted order. Throws CrossValidationError for fewer
// than three subjects, and what read_recording throws.
[[nodiscard]] std::vector<SubjectRecordings> group_by_subject(const std::vector<std::filesystem::path>& paths);

struct FoldSplit {
  std::vector<std::filesystem::path> train, validation;
  std::vector<std::string> validation_subjects;
};

// The fold that tests subjects[test_index] for a network of `kind`: the
// `validation_subject_count` subjects after it (in cyclic order) whose
// recordings carry that network's labels are its validation set, every other
// subject trains. Throws CrossValidationError when too few subjects carry them.
[[nodiscard]] FoldSplit leave_one_subject_out(const std::vector<SubjectRecordings>& subjects, std::size_t test_index,
                                              core::model::ModelKind kind, std::size_t validation_subject_count);

}  // namespace gaitdds::offline::eval
