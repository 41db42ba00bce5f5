// seeker-cli sweep: plan, run (local executor), submit (Slurm job array), status, collect, stats,
// and cell (what both executors run for one cell).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/sweep_exec.h"
#include "core/file_io.h"
#include "store/store.h"
#include "sweep/sweep.h"

namespace seeker::cli {

namespace {

const char* kSweepHelp = R"(Usage: seeker-cli sweep SUBCOMMAND SWEEP.json [options]

A sweep file ("format": "seeker-sweep", docs/sweeps.md) lists scenarios, training seeds, a grid
(or list) of training-setting overrides and evaluation seeds; each cell is one training and one
comparison of the trained policy with planners. Each cell writes its own folder (database,
checkpoint, done.json) under the sweep's results folder; finished cells are never run again.

  plan SWEEP                    list the cells: index, key, scenario, seed, overrides, state
  run SWEEP [--jobs N]          run the unfinished cells on this machine, N at a time (default:
                                one per core), each single-threaded; exit 1 if any failed
  submit SWEEP --slurm [--partition P] [--time T] [--mem M]
                                submit the unfinished cells as one Slurm job array (sbatch); the
                                array task id picks the cell
  status SWEEP                  finished, failed and pending cells; the submitted jobs' states
                                (squeue, and sacct where accounting is on)
  collect SWEEP [--db PATH]     merge the finished cells' runs into the main database, skipping
                                cells merged before
  stats SWEEP [--json] [-o FILE]
                                mean, median, IQM and 95 % bootstrap intervals over training
                                seeds; probability of improvement of the policy over each planner
  cell SWEEP --index I          run one cell (what the executors run)
)";

bool loadSpec(const std::string& command, const Args& args, SweepSpec& spec, std::vector<SweepCell>& cells) {
    if (args.positional().size() != 1) {
        usageError("sweep " + command, "give one SWEEP file");
        return false;
    }
    auto loaded = loadSweepFile(args.positional()[0]);
    if (reportFailure(loaded)) return false;
    spec = *loaded.value;
    cells = planSweep(spec);
    return true;
}

std::string cellState(const SweepSpec& spec, const SweepCell& c) {
    CellResult r;
    const Status st = readCellResult(spec, c, r);
    if (st) return "finished";
    if (st.kind == ErrorKind::Damaged) return "damaged (" + st.error + ")";
    std::ifstream a(cellAttemptsFile(spec, c));
    int n = 0;
    for (std::string line; std::getline(a, line);) ++n;
    return n ? "unfinished (" + std::to_string(n) + " attempt" + (n > 1 ? "s)" : ")") : "pending";
}

int plan(const Args& args) {
    SweepSpec spec;
    std::vector<SweepCell> cells;
    if (!loadSpec("plan", args, spec, cells)) return kExitFailure;
    std::cout << "sweep " << spec.name << ": " << cells.size() << " cells (" << spec.scenarios.size() << " scenarios x " << spec.trainingSeeds.size()
              << " training seeds x " << spec.configs.size() << " configurations), results in " << spec.resultsDir << "\n";
    for (const auto& c : cells)
        std::cout << c.index << "\t" << c.key << "\t" << spec.scenarios[c.scenario].name << "\t" << c.label() << "\t" << cellState(spec, c) << "\n";
    return kExitOk;
}

int cell(const Args& args) {
    SweepSpec spec;
    std::vector<SweepCell> cells;
    if (!loadSpec("cell", args, spec, cells)) return kExitFailure;
    long long index = -1;
    std::string err;
    if (!args.has("--index") || !args.integer("--index", index, 0, (long long)cells.size() - 1, err))
        return usageError("sweep cell", err.empty() ? "--index I is required" : err);
    const SweepCell& c = cells[size_t(index)];
    if (Status st = runSweepCell(spec, c); !st) {
        std::cerr << "seeker-cli sweep cell: error: cell " << c.index << " (" << spec.scenarios[c.scenario].name << ", " << c.label()
                  << "): " << st.error << "\n";
        return kExitFailure;
    }
    std::cout << "cell " << c.index << " " << c.key << " finished\n";
    return kExitOk;
}

int collect(const Args& args) {
    SweepSpec spec;
    std::vector<SweepCell> cells;
    if (!loadSpec("collect", args, spec, cells)) return kExitFailure;
    Status err;
    auto store = Store::open(args.value("--db").value_or(Store::defaultPath()), Store::Mode::ReadWrite, err);
    if (!store) {
        return fail("sweep collect", err.error);
    }
    return collectCells(spec, cells, *store) ? kExitOk : kExitFailure;
}

int stats(const Args& args) {
    SweepSpec spec;
    std::vector<SweepCell> cells;
    if (!loadSpec("stats", args, spec, cells)) return kExitFailure;
    const SweepReport r = sweepReport(spec, cells);
    if (r.cellsDone == 0) {
        return fail("sweep stats", "no cell of ", spec.name, " has finished yet (seeker-cli sweep status)",
                    r.damaged.empty() ? "" : "; damaged: " + r.damaged.front());
    }
    const std::string md = args.has("--json") ? sweepReportJson(r).dump(2) + "\n" : sweepReportMarkdown(r);
    if (auto out = args.value("--output")) {
        if (Status st = writeFileAtomic(*out, md); !st) {
            return fail("sweep stats", *out, ": ", st.error);
        }
    }
    std::cout << md;
    return kExitOk;
}

}  // namespace

int cmdSweep(const Argv& a) {
    if (a.empty() || a[0] == "--help" || a[0] == "-h" || wantsHelp(a)) {
        (a.empty() ? std::cerr : std::cout) << kSweepHelp;
        return a.empty() ? kExitUsage : kExitOk;
    }
    const std::string sub = a[0];
    Argv rest(a.begin() + 1, a.end());
    Args args;
    std::string err;
    const std::vector<OptionSpec> spec = {{"--jobs", "-j", true}, {"--slurm", "", false}, {"--partition", "", true},
                                          {"--time", "", true},   {"--mem", "", true},    {"--db", "", true},
                                          {"--index", "", true},  {"--json", "", false},  {"--output", "-o", true}};
    if (!args.parse(rest, spec, err)) return usageError("sweep " + sub, err);
    if (sub == "plan") return plan(args);
    if (sub == "cell") return cell(args);
    if (sub == "collect") return collect(args);
    if (sub == "stats") return stats(args);
    if (sub == "run" || sub == "submit" || sub == "status") {
        SweepSpec s;
        std::vector<SweepCell> cells;
        if (!loadSpec(sub, args, s, cells)) return kExitFailure;
        if (sub == "run") {
            long long jobs = std::max(1L, sysconf(_SC_NPROCESSORS_ONLN));
            if (!args.integer("--jobs", jobs, 1, 1024, err)) return usageError("sweep run", err);
            return runLocally(s, cells, int(jobs), selfExecutable()) ? kExitOk : kExitFailure;
        }
        if (sub == "submit") {
            if (!args.has("--slurm")) return usageError("sweep submit", "say where: --slurm (the one scheduler Seeker submits to)");
            SlurmOptions o{args.value("--partition").value_or(""), args.value("--time").value_or(""), args.value("--mem").value_or("")};
            std::vector<std::string> jobIds;
            return submitToSlurm(s, cells, o, selfExecutable(), jobIds, err)
                       ? kExitOk
                       : (std::cerr << "seeker-cli sweep submit: error: " << err << "\n", kExitFailure);
        }
        return printStatus(s, cells) ? kExitOk : kExitFailure;
    }
    return usageError("sweep", "unknown subcommand '" + sub + "'");
}

}  // namespace seeker::cli
