// locosim — named rail friction conditions.
// Owns: the table of named Polach parameter sets ("dry", "wet" of SPEC Table 6.2 built in,
// plus any a scenario config defines) and name → index lookup. Models refer to a condition
// by its index, so the hot loop never compares strings.
#pragma once

#include <string>
#include <vector>

#include "contact/polach.h"

namespace locosim {

struct FrictionCondition {
  std::string name;
  PolachFriction parameters;
};

/// The "sanded" condition a scenario gets when it turns sanding on without defining one
/// (contact/rail_cleaning.h, docs/rail_cleaning.md): assumed values between the reference
/// wet and dry rail — μ_s = 0.40, A = 0.45, B = 0.3 s/m, k_A = 0.45, k_S = 0.12.
inline constexpr PolachFriction kSandedRail{0.40, 0.45, 0.3, 0.45, 0.12};

class FrictionLibrary {
 public:
  /// The reference conditions of SPEC Table 6.2: "dry" and "wet".
  static FrictionLibrary withReferenceConditions();

  /// Adds a condition, or replaces the one of the same name. Returns its index.
  int define(const std::string& name, const PolachFriction& parameters);

  /// Index of `name`, or -1 if there is none.
  int find(const std::string& name) const;
  const FrictionCondition& get(int index) const { return conditions_.at(index); }
  int size() const { return static_cast<int>(conditions_.size()); }
  /// The names joined by `separator`: "dry, wet, …" for messages, "dry,wet" for the HDF5
  /// attribute /friction@condition_names.
  std::string namesList(const std::string& separator = ", ") const;
  /// The names in index order.
  std::vector<std::string> names() const;

 private:
  std::vector<FrictionCondition> conditions_;
};

}  // namespace locosim
