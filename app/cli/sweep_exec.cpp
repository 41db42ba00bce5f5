#include "cli/sweep_exec.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "core/file_io.h"
#include "store/store.h"

extern char** environ;

namespace seeker::cli {

namespace fs = std::filesystem;

namespace {

using clock_type = std::chrono::steady_clock;

std::string absolute(const std::string& p) {
    std::error_code ec;
    const auto a = fs::absolute(p, ec);
    return ec ? p : a.lexically_normal().string();
}

// A child `self sweep cell SWEEP --index I`, its output to log; -1 when it could not start.
pid_t startCell(const std::string& self, const std::string& sweep, int index, const std::string& log) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    const std::string idx = std::to_string(index);
    const char* argv[] = {self.c_str(), "sweep", "cell", sweep.c_str(), "--index", idx.c_str(), nullptr};
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, self.c_str(), &fa, nullptr, const_cast<char**>(argv), environ);
    posix_spawn_file_actions_destroy(&fa);
    return rc == 0 ? pid : -1;
}

std::string lastLine(const std::string& file) {
    std::ifstream in(file);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    return last;
}

// Runs a program and returns its exit status (-1: could not run it), its output in out.
int runProgram(const std::string& command, std::string& out) {
    out.clear();
    FILE* p = popen((command + " 2>&1").c_str(), "r");
    if (!p) return -1;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    const int st = pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

bool onPath(const std::string& program) {
    std::string out;
    return runProgram("command -v " + program, out) == 0;
}

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

}  // namespace

std::string selfExecutable() {
    std::error_code ec;
    const auto p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("seeker-cli") : p.string();
}

bool runLocally(const SweepSpec& spec, const std::vector<SweepCell>& cells, int jobs, const std::string& self) {
    FileLock lock;
    if (Status st = lockSweepResults(spec, lock); !st) {
        std::cerr << "seeker-cli sweep run: error: " << st.error << (st.kind == ErrorKind::Busy ? ": wait for it to end (sweep status)" : "") << "\n";
        return false;
    }
    std::vector<const SweepCell*> todo;
    for (const auto& c : cells)
        if (!cellFinished(spec, c)) todo.push_back(&c);
    std::cerr << "sweep " << spec.name << ": " << (cells.size() - todo.size()) << " of " << cells.size() << " cells finished before; running "
              << todo.size() << ", " << jobs << " at a time\n";
    std::error_code ec;
    fs::create_directories(spec.resultsDir + "/logs", ec);
    if (ec) {
        std::cerr << "seeker-cli sweep run: error: " << spec.resultsDir << "/logs: " << ec.message() << "\n";
        return false;
    }
    const std::string sweep = absolute(spec.file);
    std::map<pid_t, std::pair<const SweepCell*, clock_type::time_point>> running;
    size_t next = 0, done = 0;
    int failed = 0;
    double busySeconds = 0;
    const auto t0 = clock_type::now();
    while (next < todo.size() || !running.empty()) {
        while (next < todo.size() && int(running.size()) < jobs) {
            const SweepCell* c = todo[next++];
            const pid_t pid = startCell(self, sweep, c->index, spec.resultsDir + "/logs/" + c->key + ".log");
            if (pid < 0) {
                std::cerr << "seeker-cli sweep run: error: cannot start " << self << "\n";
                return false;
            }
            running[pid] = {c, clock_type::now()};
        }
        int status = 0;
        const pid_t pid = waitpid(-1, &status, 0);
        if (pid < 0) break;
        auto it = running.find(pid);
        if (it == running.end()) continue;
        const SweepCell* c = it->second.first;
        const double secs = std::chrono::duration<double>(clock_type::now() - it->second.second).count();
        running.erase(it);
        ++done;
        busySeconds += secs;
        const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && cellFinished(spec, *c);
        failed += !ok;
        const double eta = busySeconds / double(done) * double(todo.size() - done) / double(std::max(1, jobs));
        std::cerr << "[" << done << "/" << todo.size() << "] cell " << c->index << " (" << spec.scenarios[c->scenario].name << ", " << c->label()
                  << ") " << (ok ? "finished" : "FAILED: " + lastLine(spec.resultsDir + "/logs/" + c->key + ".log")) << " in " << int(secs)
                  << " s; ETA " << int(eta / 60) << " min " << int(eta) % 60 << " s\n";
    }
    const double wall = std::chrono::duration<double>(clock_type::now() - t0).count();
    std::cerr << "sweep " << spec.name << ": " << (todo.size() - size_t(failed)) << " cells finished, " << failed << " failed, wall time "
              << int(wall) << " s\n";
    return failed == 0;
}

bool submitToSlurm(const SweepSpec& spec, const std::vector<SweepCell>& cells, const SlurmOptions& o, const std::string& self,
                   std::vector<std::string>& jobIds, std::string& error) {
    if (!onPath("sbatch")) return error = "sbatch was not found: install Slurm (apt install slurm-wlm) on a host that may submit jobs", false;
    std::vector<int> todo;
    for (const auto& c : cells)
        if (!cellFinished(spec, c)) todo.push_back(c.index);
    if (todo.empty()) {
        std::cout << "every cell of " << spec.name << " has finished; nothing to submit\n";
        return true;
    }
    const std::string dir = absolute(spec.resultsDir) + "/slurm";
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return error = dir + ": " + ec.message(), false;
    const auto stamp =
        std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
    for (size_t first = 0, part = 0; first < todo.size(); first += 1000, ++part) {
        const size_t n = std::min<size_t>(1000, todo.size() - first);
        const std::string base = dir + "/" + stamp + "-" + std::to_string(part);
        std::string list;
        for (size_t k = 0; k < n; ++k) list += std::to_string(todo[first + k]) + "\n";
        std::ostringstream sh;
        sh << "#!/bin/bash\n#SBATCH --job-name=seeker-" << spec.name << "\n#SBATCH --array=0-" << n - 1
           << "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
           << "#SBATCH --output=" << dir << "/%A_%a.out\n";
        if (!o.partition.empty()) sh << "#SBATCH --partition=" << o.partition << "\n";
        if (!o.time.empty()) sh << "#SBATCH --time=" << o.time << "\n";
        if (!o.mem.empty()) sh << "#SBATCH --mem=" << o.mem << "\n";
        sh << "# Seeker sweep " << spec.name << ": array task k runs the cell on line k + 1 of " << base << ".cells\n"
           << "export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1\n"
           << "index=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << quoted(base + ".cells") << ")\n"
           << "exec " << quoted(self) << " sweep cell " << quoted(absolute(spec.file)) << " --index \"$index\"\n";
        Status st = writeFileAtomic(base + ".cells", list).at(base + ".cells");
        if (st) st = writeFileAtomic(base + ".sbatch", sh.str()).at(base + ".sbatch");
        if (!st) return error = st.error, false;
        std::string out;
        const int rc = runProgram("sbatch --parsable " + quoted(base + ".sbatch"), out);
        while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
        if (rc != 0) return error = "sbatch refused the job (exit " + std::to_string(rc) + "): " + out, false;
        const std::string id = out.substr(0, out.find(';'));
        jobIds.push_back(id);
        std::ofstream(dir + "/jobs.txt", std::ios::app) << id << "\t" << n << " cells\t" << base << ".sbatch\n";
        std::cout << "submitted job " << id << ": " << n << " cells of " << spec.name << " as array tasks 0-" << n - 1 << "\n";
    }
    return true;
}

bool waitForSlurm(const std::vector<std::string>& jobIds, double timeoutSeconds, std::string& error) {
    std::string ids;
    for (const auto& j : jobIds) ids += (ids.empty() ? "" : ",") + j;
    const auto t0 = clock_type::now();
    while (true) {
        std::string out;
        if (runProgram("squeue -h -j " + ids + " -o %i", out) != 0 && out.find("Invalid job id") == std::string::npos)
            return error = "squeue failed: " + out, false;
        if (out.find_first_not_of(" \n") == std::string::npos || out.find("Invalid job id") != std::string::npos) return true;
        if (std::chrono::duration<double>(clock_type::now() - t0).count() > timeoutSeconds)
            return error = "the jobs are still queued or running", false;
        std::this_thread::sleep_for(std::chrono::seconds(2));
    }
}

bool collectCells(const SweepSpec& spec, const std::vector<SweepCell>& cells, Store& store) {
    int merged = 0, skipped = 0, runs = 0, failed = 0, damaged = 0;
    for (const auto& c : cells) {
        CellResult r;
        if (Status st = readCellResult(spec, c, r); !st) {
            if (st.kind == ErrorKind::Damaged) {
                std::cerr << "seeker-cli sweep collect: warning: cell " << c.index << " skipped: " << st.error << "\n";
                ++damaged;
            }
            continue;
        }
        int n = 0;
        bool already = false;
        Status st = store.mergeRunsFrom(cellDatabase(spec, c), "sweep " + spec.name + " cell " + c.key, n, already);
        if (!st) {
            std::cerr << "seeker-cli sweep collect: error: cell " << c.index << " (" << c.key << "): " << st.error << "\n";
            ++failed;
        } else if (already) {
            ++skipped;
        } else {
            ++merged;
            runs += n;
        }
    }
    std::cout << "merged " << merged << " cells (" << runs << " runs) into " << store.path() << "; " << skipped << " merged before; " << damaged
              << " damaged; " << (int(cells.size()) - merged - skipped - failed - damaged) << " not finished\n";
    return failed == 0;
}

bool printStatus(const SweepSpec& spec, const std::vector<SweepCell>& cells) {
    int finished = 0, attempted = 0;
    std::vector<std::string> damaged;
    for (const auto& c : cells) {
        CellResult r;
        const Status st = readCellResult(spec, c, r);
        if (st)
            ++finished;
        else if (st.kind == ErrorKind::Damaged)
            damaged.push_back(st.error);
        else if (fs::exists(cellAttemptsFile(spec, c)))
            ++attempted;
    }
    std::cout << "sweep " << spec.name << ": " << finished << " finished, " << attempted << " started but not finished, " << damaged.size()
              << " damaged, " << (int(cells.size()) - finished - attempted - int(damaged.size())) << " not started (" << cells.size() << " cells)\n";
    for (const auto& d : damaged) std::cout << "damaged: " << d << " (sweep run moves it aside and runs the cell again)\n";
    std::ifstream jobs(spec.resultsDir + "/slurm/jobs.txt");
    std::string ids;
    for (std::string line; std::getline(jobs, line);) ids += (ids.empty() ? "" : ",") + line.substr(0, line.find('\t'));
    if (ids.empty()) return true;
    std::string out;
    if (onPath("squeue") && runProgram("squeue -h -r -j " + ids + " -o '%i %T %M %R'", out) == 0)
        std::cout << "queued or running tasks (squeue):\n" << (out.empty() ? "  none\n" : out);
    if (onPath("sacct")) {
        const int rc = runProgram("sacct -n -P -X -j " + ids + " -o JobID,State,Elapsed,ExitCode", out);
        if (rc == 0 && !out.empty())
            std::cout << "accounting (sacct):\n" << out;
        else
            std::cout << "sacct: no accounting on this cluster; finished cells are read from the results folder\n";
    }
    return true;
}

}  // namespace seeker::cli
