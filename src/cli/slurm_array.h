// locosim — a sweep's points as one Slurm job array (`locosim sweep --slurm`).
// Owns: the task list (one line per array task: the ids of the points it runs), the job script
// (#SBATCH lines for the array, its throttle, one CPU per task and the task logs under
// DIR/slurm/, then `locosim sweep --run-task`), the submission through `sbatch --parsable`
// with the user's sbatch options passed through, and reading the job's progress back from
// `squeue` (is any task left?) and `sacct` or `scontrol` (how each task ended).
// Slurm does the scheduling; nothing here decides where or when a task runs.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "studies/sweep_directory.h"

namespace locosim {

struct SlurmArrayOptions {
  std::size_t points_per_task = 1;  ///< points one array task runs, one after the other
  std::size_t throttle = 0;         ///< at most this many tasks at once (`--array=…%N`); 0: Slurm's limit
  std::vector<std::string> sbatch_arguments;  ///< passed to sbatch before the script, as given
};

struct SlurmSubmission {
  std::string job_id;
  std::string script, task_list;
  std::size_t tasks = 0;
  int number = 0;  ///< the submission's number in DIR/slurm (1, 2, …)
};

/// The outcome of a command: its exit status and what it printed (stdout and stderr).
struct CommandResult {
  int status = -1;
  std::string output;
};
/// Runs `words` (the first the program, looked up on PATH) and collects its output.
CommandResult runCommand(const std::vector<std::string>& words);

/// Writes the task list and the job script for the points `ids` and submits them. Throws
/// OutputError (the files) or ConfigError (sbatch missing or refusing, with its message).
SlurmSubmission submitSweepArray(const SweepDirectory& directory, const SweepPlan& plan, const std::vector<std::string>& ids,
                                 const SlurmArrayOptions& options, const std::string& locosim_program);

/// The ids of the points on line `task_index` of `task_list`. Throws ConfigError.
std::vector<std::string> taskPoints(const std::string& task_list, std::size_t task_index);

/// Whether any task of `job_id` is still pending or running (squeue). A job squeue no longer
/// knows has ended. `problem` receives squeue's message when it could not be asked.
bool slurmJobActive(const std::string& job_id, std::string& problem);

/// How each array task of `job_id` ended, task index → "STATE exit CODE:SIGNAL": from sacct, or
/// where the cluster keeps no accounting from `scontrol show job` (while the controller still
/// holds the job). Empty, with `problem` set, where neither answers.
std::map<std::size_t, std::string> slurmTaskStates(const std::string& job_id, std::string& problem);

}  // namespace locosim
