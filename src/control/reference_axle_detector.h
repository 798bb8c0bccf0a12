// locosim — the detection block: which axle a group controller regulates (SPEC Fig 6.6/6.7).
// Owns: the rule that picks the reference axle of a group of axles from their creep estimates:
//   fastest   the axle with the largest creep — the one about to slip (default);
//   mean      the group's mean creep (no single axle; reported as axle 0);
//   fixed:N   always axle N (1-based; fixed:N,M gives one axle per group, e.g. per bogie).
// A group never sees axles outside it.
#pragma once

#include <string>
#include <vector>

namespace locosim {

class ReferenceAxleDetector {
 public:
  enum class Rule { Fastest, Mean, Fixed };

  /// Parses "fastest", "mean", "fixed:N" or "fixed:N,M,…"; std::invalid_argument otherwise.
  static ReferenceAxleDetector parse(const std::string& text);
  ReferenceAxleDetector() = default;
  ReferenceAxleDetector(Rule rule, std::vector<int> fixed_axles = {}) : rule_(rule), fixed_(std::move(fixed_axles)) {}

  struct Choice {
    int axle = 0;          ///< 1-based axle number; 0 for the mean
    double creep = 0.0;    ///< the creep the group controller regulates [-]
  };

  /// Picks from the group `axles` (0-based indices into `creep`); `group` numbers the group
  /// (0, 1, …) for fixed rules with one axle per group. Throws std::invalid_argument if a fixed
  /// axle is not in the group.
  Choice choose(const std::vector<int>& axles, const double* creep, int group = 0) const;

  Rule rule() const { return rule_; }
  const std::vector<int>& fixedAxles() const { return fixed_; }

 private:
  Rule rule_ = Rule::Fastest;
  std::vector<int> fixed_;  // 1-based
};

}  // namespace locosim
