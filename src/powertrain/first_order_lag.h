// locosim — first-order lag y = u / (τ·s + 1).
// Owns: one lag state, advanced exactly for an input held over the step (zero-order hold):
// y ← u + (y − u)·e^(−Δt/τ). Exact for any step, so a lag shorter than the step stays stable.
// Used for the diesel–alternator (6.6) and the inverter + motor (6.7).
#pragma once

#include <cmath>

namespace locosim {

class FirstOrderLag {
 public:
  FirstOrderLag() = default;
  /// τ ≥ 0 [s]; τ = 0 passes the input through.
  explicit FirstOrderLag(double time_constant_s, double initial_output = 0.0)
      : time_constant_s_(time_constant_s), output_(initial_output) {}

  /// Pre-computes the decay for a fixed step Δt [s]; call before advanceFixed().
  void setStep(double step_s) { decay_ = time_constant_s_ > 0.0 ? std::exp(-step_s / time_constant_s_) : 0.0; }
  /// Advances one fixed step (see setStep) with the input held; returns the new output.
  double advanceFixed(double input) {
    output_ = input + (output_ - input) * decay_;
    return output_;
  }
  /// Advances by an arbitrary step.
  double advance(double input, double step_s) {
    const double decay = time_constant_s_ > 0.0 ? std::exp(-step_s / time_constant_s_) : 0.0;
    output_ = input + (output_ - input) * decay;
    return output_;
  }

  double output() const { return output_; }
  void reset(double output) { output_ = output; }
  double timeConstant() const { return time_constant_s_; }

 private:
  double time_constant_s_ = 0.0;
  double output_ = 0.0;
  double decay_ = 0.0;
};

}  // namespace locosim
