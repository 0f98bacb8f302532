#include "io/output.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "blocks/error.hpp"
#include "io/run_guard.hpp"
#include "mpi/comm.hpp"

namespace hopf {
namespace fs = std::filesystem;

namespace {

// Runs a program found on PATH with stdout and stderr into log; its exit status, -1 when it cannot be
// started. Not std::system: that ignores SIGINT in this process while the child runs, so an interrupt
// arriving while a plot is drawn would be lost (io/run_guard.hpp).
int run_program(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

void prepare_output_dir(const std::string& dir, bool overwrite) {
  claim_output_dir(dir);  // creates it; refuses a folder another run holds before anything else is said of it
  std::error_code ec;
  for (const char* f : {"summary.json", "checkpoint.h5"})
    if (!overwrite && fs::exists(fs::path(dir) / f))
      throw InputError("output folder '" + dir + "' already holds results (" + f +
                  "): choose another --out, or pass --overwrite to replace them");
  const std::string probe = (fs::path(dir) / ".hopf-write-test").string();
  std::ofstream t(probe);
  if (!t) throw InputError("output folder '" + dir + "': not writable");
  t.close();
  fs::remove(probe, ec);
}

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InternalError("cannot write '" + tmp + "'");
    write(out);
    out.flush();
    if (!out) throw InternalError("writing '" + tmp + "' failed (disk full?)");
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw InternalError("cannot rename '" + tmp + "' to '" + path + "'");
}

void write_json(const std::string& path, const nlohmann::json& j) {
  write_file_atomic(path, [&](std::ostream& o) { o << j.dump(2) << "\n"; });
}

bool plot_png(const std::string& png_path, const PlotSpec& spec) { return plot_png(png_path, std::vector<PlotSpec>{spec}); }

bool plot_png(const std::string& png_path, const std::vector<PlotSpec>& panels) {
  const std::string base = png_path.substr(0, png_path.size() - (png_path.size() > 4 ? 4 : 0));
  const std::string data = base + ".plotdata", script = base + ".gp";
  write_file_atomic(data, [&](std::ostream& o) {
    o.precision(10);
    for (const PlotSpec& spec : panels)
      for (const Series& s : spec.series) {
        o << "# " << s.title << "\n";
        for (size_t k = 0; k < s.x.size(); ++k) {
          if (std::isnan(s.x[k])) o << "\n";  // NaN separates polylines
          else o << s.x[k] << " " << s.y[k] << "\n";
        }
        o << "\n\n";
      }
  });
  write_file_atomic(script, [&](std::ostream& o) {
    o << "set terminal pngcairo size 1200," << 800 + 400 * (panels.size() - 1) << " noenhanced font 'sans,11'\n"
      << "set output '" << png_path << "'\n";
    if (panels.size() > 1) o << "set multiplot layout " << panels.size() << ",1\n";
    int index = 0;
    for (const PlotSpec& spec : panels) {
      o << "set title '" << spec.title << "'\nset xlabel '" << spec.xlabel << "'\nset ylabel '" << spec.ylabel << "'\n"
        << "set grid\nset key outside right\n";
      o << (spec.equal_axes ? "set size ratio -1\n" : "set size noratio\n");
      if (spec.xmin != 0 || spec.xmax != 0) o << "set xrange [" << spec.xmin << ":" << spec.xmax << "]\n";
      else o << "set xrange [*:*]\n";
      if (spec.ymin != 0 || spec.ymax != 0) o << "set yrange [" << spec.ymin << ":" << spec.ymax << "]\n";
      else o << (spec.reverse_y ? "set yrange [*:*] reverse\n" : "set yrange [*:*] noreverse\n");
      o << "plot ";
      for (size_t k = 0; k < spec.series.size(); ++k, ++index)
        o << (k ? ", " : "") << "'" << data << "' index " << index << " with " << spec.series[k].style << " title '"
          << spec.series[k].title << "'";
      o << "\n";
    }
    if (panels.size() > 1) o << "unset multiplot\n";
  });
  // gnuplot's own notices (e.g. "empty x range" while a sweep has one point) go to a log, not the console
  const std::string log = script + ".log";
  const int status = run_program({"gnuplot", script}, log);
  if (status == -1) {
    std::cerr << "hopf: warning: gnuplot not found, " << png_path << " not drawn (data in " << data << ")\n";
    return false;
  }
  if (status != 0) {
    std::cerr << "hopf: warning: gnuplot failed on " << script << " (its messages: " << log << ")\n";
    return false;
  }
  return true;
}
nlohmann::json run_figures(const Comm& comm, double wall_s) {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double rss_mib = double(ru.ru_maxrss) / 1024.0;  // Linux: KiB
  const MpiStats& m = mpi_stats();
  const double per = m.halo_exchanges > 0 ? 1.0 / double(m.halo_exchanges) : 0.0;
  const double mpi_max = comm.max(m.seconds);
  return {{"peak_rss_mib_max_rank", comm.max(rss_mib)},
          {"peak_rss_mib_all_ranks", comm.sum(rss_mib)},
          {"mpi_seconds_max_rank", mpi_max},
          {"mpi_share", wall_s > 0 ? mpi_max / wall_s : 0.0},
          {"mpi_collectives", m.reductions},
          {"halo_exchanges", m.halo_exchanges},
          {"halo_messages_per_exchange_max_rank", comm.max(double(m.halo_messages) * per)},
          {"halo_bytes_per_exchange_max_rank", comm.max(double(m.halo_bytes) * per)}};
}

}  // namespace hopf
