#include "gaitdds/offline/eval/cross_validation.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "gaitdds/offline/formats/recording.hpp"

namespace gaitdds::offline::eval {

std::vector<SubjectRecordings> group_by_subject(const std::vector<std::filesystem::path>& paths) {
  std::map<std::string, SubjectRecordings> by_subject;
  for (const auto& path : paths) {
    const formats::Recording r = formats::read_recording(path);
    SubjectRecordings& s = by_subject[r.metadata.subject];
    s.subject = r.metadata.subject;
    s.paths.push_back(path);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const bool gait = formats::is_gait_mode(r.mode[i]) || r.mode[i] == formats::ModeLabel::Unlabelled;
      s.has_phase_labels |= gait && (!std::isnan(r.phase_percent[i]) || !std::isnan(r.slope_deg[i]));
      s.has_mode_labels |= formats::is_gait_mode(r.mode[i]);
    }
  }
  if (by_subject.size() < 3) {
    throw CrossValidationError(
        "leave-one-subject-out needs recordings of at least 3 subjects (metadata 'subject'), got " +
        std::to_string(by_subject.size()));
  }
  std::vector<SubjectRecordings> subjects;
  for (auto& [name, s] : by_subject) {
    subjects.push_back(std::move(s));
  }
  return subjects;
}

FoldSplit leave_one_subject_out(const std::vector<SubjectRecordings>& subjects, std::size_t test_index,
                                core::model::ModelKind kind, std::size_t validation_subject_count) {
  const auto carries_labels = [kind](const SubjectRecordings& s) {
    return kind == core::model::ModelKind::Estimator ? s.has_phase_labels : s.has_mode_labels;
  };
  std::vector<bool> validation(subjects.size(), false);
  std::size_t chosen = 0;
  for (std::size_t step = 1; step < subjects.size() && chosen < validation_subject_count; ++step) {
    const std::size_t k = (test_index + step) % subjects.size();
    if (carries_labels(subjects[k])) {
      validation[k] = true;
      ++chosen;
    }
  }
  FoldSplit split;
  for (std::size_t k = 0; k < subjects.size(); ++k) {
    if (k == test_index) {
      continue;
    }
    auto& set = validation[k] ? split.validation : split.train;
    set.insert(set.end(), subjects[k].paths.begin(), subjects[k].paths.end());
    if (validation[k]) {
      split.validation_subjects.push_back(subjects[k].subject);
    }
  }
  const bool train_has_labels = std::any_of(subjects.begin(), subjects.end(), [&](const SubjectRecordings& s) {
    const auto k = static_cast<std::size_t>(&s - subjects.data());
    return k != test_index && !validation[k] && carries_labels(s);
  });
  if (chosen < validation_subject_count || !train_has_labels) {
    throw CrossValidationError("fold of subject " + subjects[test_index].subject + ": too few other subjects carry " +
                               (kind == core::model::ModelKind::Estimator ? "phase" : "mode") + " labels for " +
                               std::to_string(validation_subject_count) + " validation subject(s) and a training set");
  }
  return split;
}

}  // namespace gaitdds::offline::eval
