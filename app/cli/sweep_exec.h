#pragma once
// The two executors of a sweep: child processes on this machine, or a Slurm job array. Both run
// `seeker-cli sweep cell SWEEP --index I`; the cells' folders are the one result.
#include <string>
#include <vector>

#include "sweep/sweep.h"

namespace seeker {
class Store;
}

namespace seeker::cli {

// This program's path (what the executors run for a cell): /proc/self/exe, else "seeker-cli".
std::string selfExecutable();

// Runs the unfinished cells, jobs at a time, each in its own process (single-threaded), with
// progress and an ETA on stderr; its log in <results>/logs/<key>.log. True when all finished.
bool runLocally(const SweepSpec& spec, const std::vector<SweepCell>& cells, int jobs, const std::string& self);

struct SlurmOptions {
    std::string partition, time, mem;
};
// Writes <results>/slurm/<job>.sbatch and the list of its cells and submits it with sbatch (an
// array of at most 1000 tasks a job); the job ids go to <results>/slurm/jobs.txt. False with a
// sentence when sbatch is missing or refuses.
bool submitToSlurm(const SweepSpec& spec, const std::vector<SweepCell>& cells, const SlurmOptions& o, const std::string& self,
                   std::vector<std::string>& jobIds, std::string& error);
// Polls squeue until none of the jobs is queued or running (or timeoutSeconds pass).
bool waitForSlurm(const std::vector<std::string>& jobIds, double timeoutSeconds, std::string& error);
// Merges the finished cells' databases into store (each once), reporting counts on stdout and
// failures on stderr; false when any failed.
bool collectCells(const SweepSpec& spec, const std::vector<SweepCell>& cells, Store& store);
// The cells' states and the recorded jobs' states (squeue; sacct when accounting answers).
bool printStatus(const SweepSpec& spec, const std::vector<SweepCell>& cells);

}  // namespace seeker::cli
