#pragma once

// LAMMPS text dumps (`dump custom` and `dump local`, not binary or gzipped): one or more frames,
// each
//
//   [ITEM: UNITS / <style>]          (dump_modify units yes: first frame only)
//   [ITEM: TIME / <time>]            (dump_modify time yes)
//   ITEM: TIMESTEP / <step>
//   ITEM: NUMBER OF <LABEL> / <n>    (LABEL: ATOMS for dump custom, ENTRIES for dump local)
//   ITEM: BOX BOUNDS <b1> <b2> <b3> / xlo xhi / ylo yhi / zlo zhi
//   ITEM: <LABEL> <column names>
//   n rows of numbers
//
// The generic reader (DumpFrame) keeps every column as doubles, looked up by name. The typed
// views read the split-bottom shear deck's snapshots (SI units):
//
//   ParticleFrame  `dump custom` with id type radius mass x y z vx vy vz omegax omegay omegaz, by
//                  name, in any order; other columns are kept as `extra`.
//   ContactFrame   `dump local` of `compute property/local patom1 patom2` and `compute pair/local
//                  dist dx dy dz fx fy fz p1 p2 p3 p13 p14 p15`, by position (the names of compute
//                  columns, c_ID[k], carry no meaning); further columns are kept as `extra`.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace splitbottom {

// The simulation box of a frame, in the run's length unit. Only orthogonal boxes (triclinic
// dumps are rejected).
struct DumpBox {
  std::string boundary;       // the three boundary flags as written, e.g. "ff ff fm"
  std::array<double, 3> lo{}; // xlo ylo zlo
  std::array<double, 3> hi{}; // xhi yhi zhi
};

bool operator==(const DumpBox &a, const DumpBox &b);
inline bool operator!=(const DumpBox &a, const DumpBox &b)
{
  return !(a == b);
}

// One frame of a text dump, every column as doubles (integers up to 2^53 are exact).
struct DumpFrame {
  std::string source;             // file name, used in messages
  std::size_t line = 0;           // 1-based line of the frame's first ITEM line
  std::size_t first_row_line = 0; // line of row 0; row k is on line first_row_line + k
  std::string units;              // ITEM: UNITS (carried over from the file's first frame), or ""
  std::optional<double> time;     // ITEM: TIME, when the dump writes it
  std::int64_t timestep = 0;
  std::string label; // "ATOMS" (dump atom/custom) or "ENTRIES" (dump local, by default)
  DumpBox box;
  std::vector<std::string> columns; // from the ITEM: <LABEL> line, in file order
  std::size_t n_rows = 0;
  std::vector<double> values; // n_rows x columns.size(), row-major

  bool is_local() const { return label != "ATOMS"; }
  double value(std::size_t row, std::size_t column) const
  {
    return values[row * columns.size() + column];
  }
  std::vector<double> column_values(std::size_t column) const;
  // Index of the first column with this exact (case-sensitive) name.
  std::optional<std::size_t> find_column(std::string_view name) const;
  // As find_column, but throws std::runtime_error naming the file, the frame and its columns.
  std::size_t column(std::string_view name) const;
};

// Reads the frames of one text dump in order, one at a time (a paper-size snapshot is tens of MB).
// Throws std::runtime_error("<source>:<line>: <problem>") for a missing or unreadable file, a
// file that is not a text dump (first line not an ITEM line, binary data, an unknown or
// misplaced ITEM), a triclinic box, a frame with fewer rows than it announced or a line cut off
// (the last line without its newline: a run killed while writing), more rows than announced,
// rows with the wrong number of fields, non-numeric or non-finite (nan, inf) values, and
// timesteps that do not increase from frame to frame, and an empty file (nothing was written).
class DumpReader {
 public:
  explicit DumpReader(const std::filesystem::path &path);
  DumpReader(std::istream &in, std::string source_name); // `in` must outlive the reader
  DumpReader(DumpReader &&) noexcept;
  DumpReader &operator=(DumpReader &&) noexcept;
  ~DumpReader();

  // The next frame, or nullopt at the end of the file.
  std::optional<DumpFrame> next();
  const std::string &source() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Every frame of a file (or stream), in file order; errors as DumpReader.
std::vector<DumpFrame> read_dump_file(const std::filesystem::path &path);
std::vector<DumpFrame> parse_dump(std::istream &in, const std::string &source_name);

// A named column that a typed frame does not interpret, kept so that nothing is lost.
struct DumpColumn {
  std::string name;
  std::vector<double> values;
};

bool operator==(const DumpColumn &a, const DumpColumn &b);
inline bool operator!=(const DumpColumn &a, const DumpColumn &b)
{
  return !(a == b);
}

// A particle snapshot: one entry per grain in each vector, in the dump's row order (the deck
// sorts by id). SI units.
struct ParticleFrame {
  std::string source; // the dump file (or where the frame was read from)
  std::int64_t timestep = 0;
  DumpBox box; // m
  std::vector<std::int64_t> id;
  std::vector<std::int64_t> type;
  std::vector<double> radius_m, mass_kg;
  std::vector<double> x_m, y_m, z_m;
  std::vector<double> vx_m_per_s, vy_m_per_s, vz_m_per_s;
  std::vector<double> omegax_rad_per_s, omegay_rad_per_s, omegaz_rad_per_s;
  std::vector<DumpColumn> extra; // further columns of the dump, in file order

  std::size_t size() const { return id.size(); }
};

bool operator==(const ParticleFrame &a, const ParticleFrame &b);
inline bool operator!=(const ParticleFrame &a, const ParticleFrame &b)
{
  return !(a == b);
}

// The dump custom columns a ParticleFrame needs (any order).
const std::vector<std::string> &particle_dump_columns();

// Branch of the luding law a pair is on (pair/local p13).
enum class ContactBranch : std::int8_t {
  none = 0,      // within the neighbour cutoff, not touching
  loading = 1,   // f = k1 delta
  unloading = 2, // un-/reloading, f = k2 (delta - delta0)
  limit = 3,     // plastic limit, f = kp (delta - phi_f a12)
  adhesive = 4,  // f = -kc delta
};
const char *to_string(ContactBranch branch);

// A contact snapshot: one entry per pair within the neighbour cutoff (rows with branch none are
// pairs that do not touch). SI units. Forces act on grain id1 (its partner id2 feels the
// opposite). dx dy dz are the centre-to-centre vector x(id1) - x(id2), oriented like the forces:
// LAMMPS's pair/local writes x(lower id) - x(higher id) whatever the pair order
// (compute_pair_local.cpp, `directionCorrection`; LAMMPS 4Feb2025), so the reader flips their
// sign in the rows where id1 > id2 (about 4% of the rows of the tiny scene).
struct ContactFrame {
  std::string source;
  std::int64_t timestep = 0;
  DumpBox box;                             // m
  std::vector<std::int64_t> id1, id2;      // patom1 patom2
  std::vector<double> distance_m;          // dist: centre distance
  std::vector<double> dx_m, dy_m, dz_m;    // x(id1) - x(id2)
  std::vector<double> fnx_N, fny_N, fnz_N; // fx fy fz: normal force on id1
  std::vector<double> ftx_N, fty_N, ftz_N; // p1 p2 p3: tangential force on id1
  std::vector<ContactBranch> branch;       // p13
  std::vector<double> max_overlap_m;       // p14: largest overlap of the contact, dm
  std::vector<double> pulloff_force_N;     // p15: pull-off force at dm, <= 0
  std::vector<DumpColumn> extra;           // columns after the fifteen above

  std::size_t size() const { return id1.size(); }
  bool touching(std::size_t k) const { return branch[k] != ContactBranch::none; }
  std::size_t n_touching() const;
};

bool operator==(const ContactFrame &a, const ContactFrame &b);
inline bool operator!=(const ContactFrame &a, const ContactFrame &b)
{
  return !(a == b);
}

// The plain names of the fifteen contact columns, in order; position k also accepts the compute
// reference c_<pid>[k + 1] (k < 2) or c_<pf>[k - 1] (k >= 2), and id1/id2 for patom1/patom2.
const std::vector<std::string> &contact_dump_columns();

// Typed views of a generic frame. Throw std::runtime_error("<source>:<line>: <problem>") for the
// wrong kind of dump (a dump local where particles are expected, or the reverse), missing
// particle columns, contact columns that do not match the layout above, ids that are not
// positive integers, duplicate particle ids, types that are not integers >= 1, and branches
// other than 0-4.
ParticleFrame to_particle_frame(const DumpFrame &frame);
ContactFrame to_contact_frame(const DumpFrame &frame);

// Every frame of a particle or contact dump, in file order.
std::vector<ParticleFrame> read_particle_dump(const std::filesystem::path &path);
std::vector<ContactFrame> read_contact_dump(const std::filesystem::path &path);

} // namespace splitbottom
