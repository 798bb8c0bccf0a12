// locosim — terminal progress bar.
// Owns: drawing "[#####-----]  50 %" on stderr while a run goes, only when stderr is a
// terminal and the user did not ask for --quiet.
#pragma once

namespace locosim {

class ProgressBar {
 public:
  /// Draws nothing unless `enabled` and stderr is a terminal.
  explicit ProgressBar(bool enabled);
  ~ProgressBar();
  void update(double fraction);
  void finish();
  bool shown() const { return shown_; }

 private:
  bool shown_;
  int last_percent_ = -1;
};

}  // namespace locosim
