// locosim — the directory a sweep writes, and what it says about each point.
// Owns the layout (docs/sweep.md):
//   DIR/sweep_plan.yaml       the plan (studies/sweep_plan.h), written before anything runs;
//                             a later sweep into DIR resumes it, or is refused if it differs
//   DIR/points/<id>.h5        a point's result file: complete when it exists (the writer
//                             publishes it by rename at the end of its run)
//   DIR/points/<id>.status    how the point's last attempt ended: done or failed, exit code,
//                             wall time, host, the error message (YAML)
//   DIR/manifest.csv          points → files and their status
//   DIR/<name>_summary.csv|md the one table (studies/sweep_table.h)
//   DIR/slurm/                job scripts, task lists and task logs of --slurm submissions
// and the states: a point is done when its result file exists, failed when its last attempt
// wrote a failure and no result, invalid when the plan refused its scenario, else pending
// (never run, or interrupted: an interrupted run leaves no file and simply runs again).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "studies/sweep_plan.h"

namespace locosim {

enum class PointState { Pending, Done, Failed, Invalid };
/// "pending", "done", "failed", "invalid".
const char* pointStateName(PointState state);

struct PointStatus {
  PointState state = PointState::Pending;
  int exit_code = 0;
  double wall_s = std::numeric_limits<double>::quiet_NaN();
  std::string host;
  std::string finished_utc;
  std::string error;
};

class SweepDirectory {
 public:
  explicit SweepDirectory(std::string root);
  const std::string& root() const { return root_; }
  std::string planFile() const;
  std::string manifestFile() const;
  std::string slurmDirectory() const;
  /// DIR/points/<id>.h5, and the same relative to DIR (as the tables name it).
  std::string resultFile(const std::string& id) const;
  static std::string relativeResultFile(const std::string& id);
  std::string statusFile(const std::string& id) const;
  /// DIR/<name>_summary (add .csv / .md).
  std::string summaryBase(const SweepPlan& plan) const;

  bool hasPlan() const;
  /// Creates DIR/points and writes the plan (atomically). Throws OutputError.
  void writePlan(const SweepPlan& plan) const;
  /// Throws ConfigError naming the file when it is missing or not a plan.
  SweepPlan readPlan() const;

  /// The point's state from its files (see the banner).
  PointStatus status(const PlannedPoint& point) const;
  /// Every point's, in plan order.
  std::vector<PointStatus> statuses(const SweepPlan& plan) const;
  /// Records the end of an attempt (atomically). Throws OutputError.
  void recordAttempt(const PlannedPoint& point, const PointStatus& status) const;
  /// Writes DIR/manifest.csv: point, status, file, wall_s, host, exit_code, error, then the swept columns.
  void writeManifest(const SweepPlan& plan, const std::vector<PointStatus>& statuses) const;

 private:
  std::string root_;
};

}  // namespace locosim
