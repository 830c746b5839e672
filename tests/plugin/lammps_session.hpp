// A LAMMPS instance driven through the C library interface, for tests.
#pragma once

#include <library.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace splitbottom::test {

// Commands that fail throw LammpsError with LAMMPS's own message.
struct LammpsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class LammpsSession {
 public:
  LammpsSession()
  {
    const char *args[] = {"lmp", "-log", "none", "-screen", "none", "-nocite"};
    handle_ = lammps_open_no_mpi(6, const_cast<char **>(args), nullptr);
    if (!handle_) throw LammpsError("cannot create a LAMMPS instance");
  }
  ~LammpsSession() { lammps_close(handle_); }
  LammpsSession(const LammpsSession &) = delete;
  LammpsSession &operator=(const LammpsSession &) = delete;

  void command(const std::string &cmd)
  {
    lammps_command(handle_, cmd.c_str());
    check(cmd);
  }

  void commands(const std::string &block)
  {
    lammps_commands_string(handle_, block.c_str());
    check(block);
  }

  // per-atom vector quantity ordered by atom id (ids 1..N)
  std::vector<std::array<double, 3>> gather3(const char *name)
  {
    const auto n = static_cast<int>(lammps_get_natoms(handle_));
    std::vector<double> flat(3 * n);
    lammps_gather_atoms(handle_, name, 1, 3, flat.data());
    std::vector<std::array<double, 3>> out(n);
    for (int i = 0; i < n; i++) out[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
    return out;
  }

  // rows of a local compute (e.g. compute pair/local)
  std::vector<std::vector<double>> local_rows(const char *id, int ncols)
  {
    auto *rows =
        static_cast<int *>(lammps_extract_compute(handle_, id, LMP_STYLE_LOCAL, LMP_SIZE_ROWS));
    check(std::string("extract compute ") + id);
    const int n = rows ? *rows : 0;
    std::vector<std::vector<double>> out;
    if (n == 0) return out;
    if (ncols == 1) {
      auto *v = static_cast<double *>(
          lammps_extract_compute(handle_, id, LMP_STYLE_LOCAL, LMP_TYPE_VECTOR));
      for (int i = 0; i < n; i++) out.push_back({v[i]});
    } else {
      auto **a = static_cast<double **>(
          lammps_extract_compute(handle_, id, LMP_STYLE_LOCAL, LMP_TYPE_ARRAY));
      for (int i = 0; i < n; i++) out.emplace_back(a[i], a[i] + ncols);
    }
    return out;
  }

  double natoms() { return lammps_get_natoms(handle_); }
  void *handle() { return handle_; }

 private:
  void check(const std::string &what)
  {
    if (lammps_has_error(handle_)) {
      char buf[2048];
      lammps_get_last_error_message(handle_, buf, sizeof(buf));
      throw LammpsError(std::string(buf) + " [in: " + what.substr(0, 200) + "]");
    }
  }

  void *handle_ = nullptr;
};

} // namespace splitbottom::test
