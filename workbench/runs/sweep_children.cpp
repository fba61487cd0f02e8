#include "workbench/runs/sweep_children.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "workbench/files/run_folder.hpp"
#include "workbench/runs/progress.hpp"
#include "workbench/runs/result_row.hpp"
#include "workbench/runs/sweep_folder.hpp"

extern char** environ;

namespace crater::runs {

namespace fs = std::filesystem;

namespace {

// Starts `crater run RECIPE --point K --out RUN` with its output in `log_file`,
// in a process group of its own: a Ctrl-C reaches the sweep, which passes it
// on once, so each run stops cleanly instead of being killed by a second one.
// A run that is not reused replaces what its folder held (an older recipe's run).
pid_t spawn_point(const std::string& exe, const SweepOptions& o, std::size_t index, bool resume, const fs::path& run,
                  const fs::path& log_file) {
  fs::create_directories(run.parent_path());
  std::vector<std::string> args = {exe, "run", "--out", run.string(), "--overwrite", "--threads", std::to_string(o.threads)};
  if (resume) {
    args.insert(args.end(), {"--resume", run.string() + ".interrupted"});
  } else {
    args.insert(args.end(), {o.recipe_path, "--point", std::to_string(index)});
    for (const auto& s : o.sets) args.insert(args.end(), {"--set", s});
  }
  if (o.force) args.push_back("--force");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const std::string log = log_file.string();
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = -1;
  const int err = posix_spawn(&pid, exe.c_str(), &files, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (err != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", exe, std::strerror(err)));
  return pid;
}

std::string tail_of(const fs::path& file, std::size_t n) {
  const auto lines = lines_of(read_text(file));
  std::string out;
  for (std::size_t i = lines.size() > n ? lines.size() - n : 0; i < lines.size(); ++i) out += "    " + lines[i] + "\n";
  return out;
}

// "d = 12.3, H = 40.1, at rest, 83 s" from a finished run's result row.
std::string result_brief(const fs::path& run) {
  std::vector<std::string> names, values;
  std::istringstream h(result_header()), v(result_line(run));
  for (std::string s; std::getline(h, s, ',');) names.push_back(s);
  for (std::string s; std::getline(v, s, ',');) values.push_back(s);
  std::map<std::string, std::string> m;
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) m[names[i]] = values[i];
  return fmt::format("d = {:.2f}, H = {:.1f}, {}, {:.0f} s wall", std::stod(m["depth"]), std::stod(m["H"]),
                     m["at_rest"] == "1" ? "at rest" : "NOT at rest (max_time)", std::stod(m["wall_seconds"]));
}

// The ended run's log, moved into the folder it left (files/staged_folder.hpp):
// its run folder if it finished, else the folder it kept when it stopped
// early, told from an older one by having been written since `spawned`.
// Returns where the log is.
fs::path file_log(const fs::path& run, const fs::path& log_file, bool finished, fs::file_time_type spawned) {
  std::error_code ec;
  std::vector<fs::path> folders = {run};
  if (!finished) folders = {fs::path(run.string() + ".interrupted"), fs::path(run.string() + ".failed")};
  for (const fs::path& folder : folders) {
    if (!fs::is_directory(folder, ec) || fs::last_write_time(folder, ec) < spawned) continue;
    const fs::path moved = files::run_folder::log_in(folder);
    fs::rename(log_file, moved, ec);
    if (!ec) return moved;
  }
  return log_file;
}

// The report of a child that ended with `status`, counted into `out`;
// `ended` of `to_run` have ended so far (for the ETA).
void report_ended(const fs::path& run, const fs::path& log, const std::string& label, int status, std::size_t ended,
                  std::size_t to_run, SweepClock::time_point start, SweepOutcome& out) {
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && run_finished(run);
  if (ok) {
    ++out.ran;
    const double wall = elapsed_since(start);
    const double eta = wall / static_cast<double>(ended) * static_cast<double>(to_run - ended);
    std::fprintf(stderr, "sweep: [%zu/%zu] %s: %s   elapsed %s, ETA %s\n", out.reused + out.ran, out.in_shard,
                 label.c_str(), result_brief(run).c_str(), clock_text(wall).c_str(), clock_text(eta).c_str());
  } else if (out.interrupted) {
    std::fprintf(stderr, "sweep: %s stopped; it will rerun on resume\n", label.c_str());
  } else {
    ++out.failed;
    std::fprintf(stderr, "sweep: %s FAILED (%s); last lines of %s:\n%s", label.c_str(),
                 WIFEXITED(status) ? fmt::format("exit {}", WEXITSTATUS(status)).c_str()
                                   : fmt::format("signal {}", WTERMSIG(status)).c_str(),
                 log.c_str(), tail_of(log, 5).c_str());
  }
}

}  // namespace

void run_children(std::deque<std::size_t> queue, const std::vector<char>& resumable,
                  const std::vector<recipe::SweepPoint>& points, const fs::path& dir, const SweepOptions& o,
                  SweepClock::time_point start, SweepOutcome& out) {
  ::setenv("CRATER_CACHE", o.cache_dir.c_str(), 1);
  const std::string exe = fs::read_symlink("/proc/self/exe").string();
  struct Running {
    std::size_t point;
    fs::file_time_type spawned;
  };
  std::map<pid_t, Running> running;
  const std::size_t to_run = queue.size();
  std::size_t ended = 0;
  while (!queue.empty() || !running.empty()) {
    if (interrupt_requested() && !out.interrupted) {
      out.interrupted = true;
      std::fprintf(stderr, "sweep: stopping; waiting for %zu running run(s) to stop cleanly\n", running.size());
      for (const auto& [pid, run] : running) ::kill(pid, SIGINT);
      queue.clear();
    }
    while (!out.interrupted && static_cast<int>(running.size()) < o.jobs && !queue.empty()) {
      const std::size_t i = queue.front();
      queue.pop_front();
      const fs::path log = files::run_folder::run_log_while_running(dir, points[i].label);
      // A second's margin: file times may be coarser than the clock.
      const fs::file_time_type spawned = fs::file_time_type::clock::now() - std::chrono::seconds(1);
      if (resumable[i]) std::fprintf(stderr, "sweep: %s continues from its checkpoint\n", points[i].label.c_str());
      running[spawn_point(exe, o, i, resumable[i] != 0, files::run_folder::run_of(dir, points[i].label), log)] = {
          i, spawned};
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid == 0 || (pid < 0 && errno == EINTR)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    if (pid < 0) throw std::runtime_error(fmt::format("waiting for the runs: {}", std::strerror(errno)));
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const auto [i, spawned] = it->second;
    running.erase(it);
    ++ended;
    const fs::path run = files::run_folder::run_of(dir, points[i].label);
    const bool exited_ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    const fs::path log =
        file_log(run, files::run_folder::run_log_while_running(dir, points[i].label), exited_ok, spawned);
    report_ended(run, log, points[i].label, status, ended, to_run, start, out);
  }
}

}  // namespace crater::runs
