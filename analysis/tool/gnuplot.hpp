#pragma once

// Internal to sbtool: writing a gnuplot script next to its data and running it.

#include <filesystem>
#include <fstream>
#include <string>

namespace sbtool {

// gnuplot single-quoted string.
std::string gp_quote(const std::string &s);

// A panel that says `what` in its middle: gnuplot refuses an empty data file or a log axis
// without positive values, so a plot with nothing to show gets this instead.
std::string gp_empty_panel(const std::string &what);

// A scratch folder for the script and its data: removed afterwards unless `keep` names it (or
// gnuplot failed, so that the script can be inspected).
class WorkDir {
 public:
  explicit WorkDir(const std::string &keep);
  ~WorkDir();
  WorkDir(const WorkDir &) = delete;
  WorkDir &operator=(const WorkDir &) = delete;
  const std::filesystem::path &path() const { return path_; }
  void keep() { keep_ = true; }

 private:
  std::filesystem::path path_;
  bool keep_;
};

std::ofstream open_file(const std::filesystem::path &p);

// Throws std::runtime_error (exit 2) when gnuplot is not found, for an output that is neither
// .png nor .svg, and when gnuplot fails.
struct GnuplotJob {
  std::string gnuplot = "gnuplot"; // a name on PATH, or a path
  std::filesystem::path out;       // .png or .svg
  std::string provenance;          // the command line, as a comment at the top of the script
  int width_px = 1200, height_px = 520;
};

// Checks that gnuplot exists and the output format is known, before any data is written.
void check_gnuplot(const GnuplotJob &job);
// A job for `out`, checked as above unless `out` is empty (no plot asked for).
GnuplotJob checked_job(const std::string &gnuplot, const std::string &out, int width_px,
                       int height_px, std::string provenance);
// Writes <dir>/plot.gp with the terminal, the output and `body`, and runs it.
void run_gnuplot(const GnuplotJob &job, WorkDir &dir, const std::string &body);

} // namespace sbtool
