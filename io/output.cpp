#include "io/output.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "blocks/error.hpp"
#include "mpi/comm.hpp"

namespace hopf {
namespace fs = std::filesystem;

void prepare_output_dir(const std::string& dir, bool overwrite) {
  std::error_code ec;
  for (const char* f : {"summary.json", "checkpoint.h5"})
    if (!overwrite && fs::exists(fs::path(dir) / f))
      throw Error("output folder '" + dir + "' already holds results (" + f +
                  "): choose another --out, or pass --overwrite to replace them");
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw Error("output folder '" + dir + "': cannot create it (" + ec.message() + ")");
  const std::string probe = (fs::path(dir) / ".hopf-write-test").string();
  std::ofstream t(probe);
  if (!t) throw Error("output folder '" + dir + "': not writable");
  t.close();
  fs::remove(probe, ec);
}

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot write '" + tmp + "'");
    write(out);
    out.flush();
    if (!out) throw Error("writing '" + tmp + "' failed (disk full?)");
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw Error("cannot rename '" + tmp + "' to '" + path + "'");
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
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    std::cerr << "hopf: warning: gnuplot not found, " << png_path << " not drawn (data in " << data << ")\n";
    return false;
  }
  // gnuplot's own notices (e.g. "empty x range" while a sweep has one point) go to a log, not the console
  const std::string log = script + ".log", cmd = "gnuplot '" + script + "' >'" + log + "' 2>&1";
  if (std::system(cmd.c_str()) != 0) {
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
