#include "splitbottom/io/dump_io.hpp"

#include "dump_file_support.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace splitbottom {
namespace {

std::vector<DumpFrame> parse(const std::string &text, const std::string &name = "particles.0.dump")
{
  std::istringstream in(text);
  return parse_dump(in, name);
}

// The message of the runtime_error that reading `text` (as frames, then as typed frames with
// `typed`) throws, or "" if nothing throws.
template <class Typed>
std::string typed_error(const std::string &text, Typed typed,
                        const std::string &name = "particles.0.dump")
{
  try {
    for (const auto &frame : parse(text, name)) typed(frame);
  } catch (const std::runtime_error &e) {
    return e.what();
  }
  return "";
}

std::string read_error(const std::string &text, const std::string &name = "particles.0.dump")
{
  return typed_error(
      text, [](const DumpFrame &) {}, name);
}

// The head of a real particles dump of the tiny scene (rows as LAMMPS formats them, %.10g).
const char *kRealParticles =
    "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff fm\n"
    "-3.0433333333333298e-02 3.0433333333333298e-02\n"
    "-3.0433333333333298e-02 3.0433333333333298e-02\n"
    "0.0000000000000000e+00 4.4478289745201079e-02\n"
    "ITEM: ATOMS id type radius mass x y z vx vy vz omegax omegay omegaz\n"
    "1 3 0.001324685683 1.947408819e-05 -0.004205002586 -0.02584263608 0.001321405071 0 0 0 "
    "-0.009967245994 -0.0406139169 -0.04723539325\n"
    "2 3 0.00127371816 1.731165656e-05 -0.0016291615 -0.02617693155 0.00126444312 0 0 0 "
    "-0.001708364699 -0.005273569779 -0.01415601563\n";

// ... and of its contacts dump (a trailing blank on each row, "-0" for a zero pull-off force).
const char *kRealContacts =
    "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n2\nITEM: BOX BOUNDS ff ff fm\n"
    "-3.0433333333333298e-02 3.0433333333333298e-02\n"
    "-3.0433333333333298e-02 3.0433333333333298e-02\n"
    "0.0000000000000000e+00 4.4478289745201079e-02\n"
    "ITEM: ENTRIES c_pid[1] c_pid[2] c_pf[1] c_pf[2] c_pf[3] c_pf[4] c_pf[5] c_pf[6] c_pf[7] "
    "c_pf[8] c_pf[9] c_pf[10] c_pf[11] c_pf[12] c_pf[13]\n"
    "1 2 0.002598067634 -0.002575841087 0.0003342954725 5.696195148e-05 -3.332894581e-05 "
    "4.325467028e-06 7.370337417e-07 2.769986322e-08 2.512057335e-07 -2.216653972e-07 2 "
    "7.524735516e-07 -0 \n"
    "222 1 0.002882440282 0.001735138213 0.001539800308 0.001710781216 -0 -0 -0 0 0 0 0 0 0 \n";

TEST(DumpReader, ReadsARealParticleFrame)
{
  const auto frames = parse(kRealParticles);
  ASSERT_EQ(frames.size(), 1u);
  const auto &f = frames[0];
  EXPECT_EQ(f.source, "particles.0.dump");
  EXPECT_EQ(f.line, 1u);
  EXPECT_EQ(f.first_row_line, 10u);
  EXPECT_EQ(f.timestep, 0);
  EXPECT_EQ(f.label, "ATOMS");
  EXPECT_FALSE(f.is_local());
  EXPECT_EQ(f.box.boundary, "ff ff fm");
  EXPECT_EQ(f.box.lo[0], -3.0433333333333298e-02);
  EXPECT_EQ(f.box.hi[2], 4.4478289745201079e-02);
  EXPECT_EQ(f.columns.size(), 13u);
  EXPECT_EQ(f.n_rows, 2u);
  EXPECT_EQ(f.value(1, f.column("x")), -0.0016291615);
  EXPECT_EQ(f.value(0, f.column("omegaz")), -0.04723539325);
  EXPECT_FALSE(f.time);
  EXPECT_EQ(f.units, "");

  const auto p = to_particle_frame(f);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.id, (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(p.type, (std::vector<std::int64_t>{3, 3}));
  EXPECT_EQ(p.radius_m[0], 0.001324685683);
  EXPECT_EQ(p.mass_kg[1], 1.731165656e-05);
  EXPECT_EQ(p.z_m[1], 0.00126444312);
  EXPECT_EQ(p.vx_m_per_s[0], 0.0);
  EXPECT_EQ(p.omegay_rad_per_s[1], -0.005273569779);
  EXPECT_TRUE(p.extra.empty());
  EXPECT_EQ(p.box, f.box);
}

TEST(DumpReader, ReadsARealContactFrameByPosition)
{
  const auto frames = parse(kRealContacts, "contacts.0.dump");
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].label, "ENTRIES");
  EXPECT_TRUE(frames[0].is_local());
  const auto c = to_contact_frame(frames[0]);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.id1, (std::vector<std::int64_t>{1, 222}));
  EXPECT_EQ(c.id2, (std::vector<std::int64_t>{2, 1}));
  EXPECT_EQ(c.distance_m[0], 0.002598067634);
  EXPECT_EQ(c.dx_m[0], -0.002575841087); // id1 < id2: as written
  EXPECT_EQ(c.dz_m[0], 5.696195148e-05);
  EXPECT_EQ(c.dx_m[1], -0.001735138213); // id1 > id2: LAMMPS wrote x(1) - x(222)
  EXPECT_EQ(c.dy_m[1], -0.001539800308);
  EXPECT_EQ(c.dz_m[1], -0.001710781216);
  EXPECT_EQ(c.fnx_N[0], -3.332894581e-05);
  EXPECT_EQ(c.fnz_N[0], 7.370337417e-07);
  EXPECT_EQ(c.ftx_N[0], 2.769986322e-08);
  EXPECT_EQ(c.ftz_N[0], -2.216653972e-07);
  EXPECT_EQ(c.branch, (std::vector<ContactBranch>{ContactBranch::unloading, ContactBranch::none}));
  EXPECT_EQ(c.max_overlap_m[0], 7.524735516e-07);
  EXPECT_EQ(c.pulloff_force_N[0], 0.0);
  EXPECT_TRUE(std::signbit(c.pulloff_force_N[0])); // "-0" as written
  EXPECT_TRUE(c.touching(0));
  EXPECT_FALSE(c.touching(1));
  EXPECT_EQ(c.n_touching(), 1u);
  EXPECT_STREQ(to_string(c.branch[0]), "unloading");
}

TEST(DumpReader, SyntheticValuesRoundTripExactly)
{
  const auto p = to_particle_frame(parse(test::particle_dump_text(1234, 7))[0]);
  ASSERT_EQ(p.size(), 7u);
  EXPECT_EQ(p.timestep, 1234);
  for (std::size_t k = 0; k < 7; ++k) {
    const std::int64_t id = static_cast<std::int64_t>(k + 1);
    EXPECT_EQ(p.id[k], id);
    EXPECT_EQ(p.type[k], 1 + id % 3);
    EXPECT_EQ(p.radius_m[k], test::particle_value(1234, id, 2));
    EXPECT_EQ(p.mass_kg[k], test::particle_value(1234, id, 3));
    EXPECT_EQ(p.x_m[k], test::particle_value(1234, id, 4));
    EXPECT_EQ(p.y_m[k], test::particle_value(1234, id, 5));
    EXPECT_EQ(p.z_m[k], test::particle_value(1234, id, 6));
    EXPECT_EQ(p.vx_m_per_s[k], test::particle_value(1234, id, 7));
    EXPECT_EQ(p.vy_m_per_s[k], test::particle_value(1234, id, 8));
    EXPECT_EQ(p.vz_m_per_s[k], test::particle_value(1234, id, 9));
    EXPECT_EQ(p.omegax_rad_per_s[k], test::particle_value(1234, id, 10));
    EXPECT_EQ(p.omegay_rad_per_s[k], test::particle_value(1234, id, 11));
    EXPECT_EQ(p.omegaz_rad_per_s[k], test::particle_value(1234, id, 12));
  }

  const auto c = to_contact_frame(parse(test::contact_dump_text(99, 9), "contacts.99.dump")[0]);
  ASSERT_EQ(c.size(), 9u);
  for (int k = 0; k < 9; ++k) {
    const auto pair = test::contact_pair(99, k);
    const double sign = pair.id1 > pair.id2 ? -1.0 : 1.0;
    EXPECT_EQ(c.id1[k], pair.id1);
    EXPECT_EQ(c.id2[k], pair.id2);
    EXPECT_EQ(c.distance_m[k], pair.values[0]);
    EXPECT_EQ(c.dx_m[k], sign * pair.values[1]);
    EXPECT_EQ(c.dy_m[k], sign * pair.values[2]);
    EXPECT_EQ(c.dz_m[k], sign * pair.values[3]);
    EXPECT_EQ(c.fnx_N[k], pair.values[4]);
    EXPECT_EQ(c.fny_N[k], pair.values[5]);
    EXPECT_EQ(c.fnz_N[k], pair.values[6]);
    EXPECT_EQ(c.ftx_N[k], pair.values[7]);
    EXPECT_EQ(c.fty_N[k], pair.values[8]);
    EXPECT_EQ(c.ftz_N[k], pair.values[9]);
    EXPECT_EQ(static_cast<double>(c.branch[k]), pair.values[10]);
    EXPECT_EQ(c.max_overlap_m[k], pair.values[11]);
    EXPECT_EQ(c.pulloff_force_N[k], pair.values[12]);
  }
  EXPECT_EQ(c.n_touching(), 7u);
}

TEST(DumpReader, ParticleColumnsByNameInAnyOrderWithExtras)
{
  const std::string text = "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\n"
                           "ITEM: BOX BOUNDS pp pp ff\n0 1\n0 2\n0 3\n"
                           "ITEM: ATOMS z y x c_ke omegaz omegay omegax vz vy vx mass radius "
                           "type id\n"
                           "3 2 1 0.5 12 11 10 9 8 7 6 5 4 20\n"
                           "-3 -2 -1 0.25 -12 -11 -10 -9 -8 -7 -6 -5 2 10\n";
  const auto p = to_particle_frame(parse(text)[0]);
  EXPECT_EQ(p.id, (std::vector<std::int64_t>{20, 10})); // unsorted ids are fine
  EXPECT_EQ(p.type, (std::vector<std::int64_t>{4, 2}));
  EXPECT_EQ(p.x_m, (std::vector<double>{1, -1}));
  EXPECT_EQ(p.z_m, (std::vector<double>{3, -3}));
  EXPECT_EQ(p.radius_m, (std::vector<double>{5, -5}));
  EXPECT_EQ(p.vx_m_per_s, (std::vector<double>{7, -7}));
  EXPECT_EQ(p.omegaz_rad_per_s, (std::vector<double>{12, -12}));
  ASSERT_EQ(p.extra.size(), 1u);
  EXPECT_EQ(p.extra[0].name, "c_ke");
  EXPECT_EQ(p.extra[0].values, (std::vector<double>{0.5, 0.25}));
  EXPECT_EQ(p.box.boundary, "pp pp ff");
  EXPECT_EQ(p.box.hi, (std::array<double, 3>{1, 2, 3}));
}

TEST(DumpReader, ContactColumnsAcceptPlainNamesAndExtras)
{
  const std::string plain = "patom1 patom2 dist dx dy dz fx fy fz p1 p2 p3 p13 p14 p15 c_extra";
  std::string text =
      test::dump_header(7, 1, "ENTRIES", plain) + "3 4 1 2 3 4 5 6 7 8 9 10 4 12 -13 99\n";
  auto c = to_contact_frame(parse(text, "contacts.7.dump")[0]);
  EXPECT_EQ(c.id1[0], 3);
  EXPECT_EQ(c.dz_m[0], 4.0);
  EXPECT_EQ(c.branch[0], ContactBranch::adhesive);
  EXPECT_EQ(c.pulloff_force_N[0], -13.0);
  ASSERT_EQ(c.extra.size(), 1u);
  EXPECT_EQ(c.extra[0].name, "c_extra");
  EXPECT_EQ(c.extra[0].values[0], 99.0);

  // id1/id2 and other compute IDs than the deck's
  text = test::dump_header(7, 1, "ENTRIES",
                           "id1 id2 c_x[1] c_x[2] c_x[3] c_x[4] c_x[5] c_x[6] c_x[7] c_x[8] "
                           "c_x[9] c_x[10] c_x[11] c_x[12] c_x[13]") +
         "3 4 1 2 3 4 5 6 7 8 9 10 3 12 -13\n";
  c = to_contact_frame(parse(text, "contacts.7.dump")[0]);
  EXPECT_EQ(c.branch[0], ContactBranch::limit);
}

TEST(DumpReader, ReadsMultiFrameFilesWithUnitsAndTime)
{
  const std::string text = "ITEM: UNITS\nsi\nITEM: TIME\n0\n" + test::particle_dump_text(0, 3) +
                           "\nITEM: TIME\n0.0154421678173572\n" +
                           test::particle_dump_text(1000, 2) + test::particle_dump_text(2000, 4);
  std::istringstream in(text);
  DumpReader reader(in, "particles.dump");
  auto f = reader.next();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->timestep, 0);
  EXPECT_EQ(f->units, "si");
  EXPECT_EQ(f->time, std::optional<double>(0.0));
  EXPECT_EQ(f->n_rows, 3u);
  f = reader.next();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->timestep, 1000);
  EXPECT_EQ(f->line, 18u);   // its ITEM: TIME, after a blank line
  EXPECT_EQ(f->units, "si"); // written once, holds for the file
  EXPECT_EQ(f->time, std::optional<double>(0.0154421678173572));
  f = reader.next();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->timestep, 2000);
  EXPECT_FALSE(f->time);
  EXPECT_EQ(to_particle_frame(*f).size(), 4u);
  EXPECT_FALSE(reader.next());
  EXPECT_FALSE(reader.next());
}

TEST(DumpReader, FrameWithoutRows)
{
  const auto frames = parse(test::dump_header(50, 0, "ENTRIES", test::kContactColumns) +
                                test::contact_dump_text(60, 1),
                            "contacts.dump");
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].n_rows, 0u);
  EXPECT_EQ(to_contact_frame(frames[0]).size(), 0u);
  EXPECT_EQ(to_contact_frame(frames[1]).size(), 1u);
}

TEST(DumpReader, RejectsTruncatedFiles)
{
  const std::string full = test::particle_dump_text(300, 5); // rows on lines 10-14
  // the last row cut in the middle (no newline)
  auto e = read_error(full.substr(0, full.size() - 8));
  EXPECT_CONTAINS(e, "particles.0.dump:14: line cut off");
  EXPECT_CONTAINS(e, "announced 5 atoms, the file ends after 4");
  EXPECT_CONTAINS(e, "truncated");
  // whole rows missing: named at the frame's first line
  e = read_error(full.substr(0, full.find("\n4 ") + 1));
  EXPECT_CONTAINS(e, "particles.0.dump:1: the frame at line 1 (timestep 300) announced 5 atoms, "
                     "the file ends after 3");
  // the header cut short
  e = read_error(full.substr(0, full.find("ITEM: BOX")));
  EXPECT_CONTAINS(e, "particles.0.dump:1:");
  EXPECT_CONTAINS(e, "ends inside the frame header, before 'ITEM: BOX BOUNDS'");
  e = read_error(full.substr(0, full.find("ITEM: ATOMS") + 14));
  EXPECT_CONTAINS(e, "particles.0.dump:9:");
  EXPECT_CONTAINS(e, "truncated");
  // a second frame cut short
  const std::string two = full + test::contact_dump_text(400, 3);
  e = read_error(two.substr(0, two.size() - 30), "contacts.dump");
  EXPECT_CONTAINS(e, "contacts.dump:26: line cut off");
  EXPECT_CONTAINS(e, "(timestep 400) announced 3 ENTRIES, the file ends after 2");
  // a frame that announces more rows than it has, followed by the next frame
  const std::string short_frame = test::dump_header(0, 3, "ATOMS", test::kParticleColumns) +
                                  "1 1 1 1 1 1 1 1 1 1 1 1 1\n" + full;
  e = read_error(short_frame);
  EXPECT_CONTAINS(e, "particles.0.dump:11: the frame at line 1 (timestep 0) announced 3 atoms, "
                     "but a new frame starts after 1 rows");
}

TEST(DumpReader, RejectsWrongFiles)
{
  EXPECT_CONTAINS(read_error(""), "particles.0.dump: empty file: not a LAMMPS text dump");
  EXPECT_CONTAINS(read_error("\n\n"), "empty file");
  auto e = read_error("# Chunk-averaged data for fix prof and group mobile\n"
                      "# Timestep Number-of-chunks Total-count\n");
  EXPECT_CONTAINS(e, "particles.0.dump:1: not a LAMMPS text dump");
  EXPECT_CONTAINS(e, "found '# Chunk-averaged data");
  e = read_error("r,z,omega,sigma\n0.05,0.01,0.5,0.01\n");
  EXPECT_CONTAINS(e, "particles.0.dump:1: not a LAMMPS text dump");
  e = read_error(std::string("\x1f\x8b\x08\x00\x00\x00", 6)); // gzip magic
  EXPECT_CONTAINS(e, "not a LAMMPS text dump");
  EXPECT_CONTAINS(e, "gzipped");
  e = read_error("ITEM: NUMBER OF ATOMS\n3\n");
  EXPECT_CONTAINS(e, "particles.0.dump:1: not a LAMMPS text dump: expected 'ITEM: TIMESTEP'");
  // a dump local where particles are expected, and the reverse
  e = typed_error(test::contact_dump_text(0, 1), [](const DumpFrame &f) { to_particle_frame(f); });
  EXPECT_CONTAINS(e, "particles.0.dump:1: a dump local (ITEM: ENTRIES c_pid[1]");
  e = typed_error(
      test::particle_dump_text(0, 1), [](const DumpFrame &f) { to_contact_frame(f); },
      "contacts.0.dump");
  EXPECT_CONTAINS(e, "contacts.0.dump:1: a dump of atoms (ITEM: ATOMS), not a contact dump");
  // triclinic boxes
  std::string tri = test::particle_dump_text(0, 1);
  tri.replace(tri.find("BOX BOUNDS ff"), 13, "BOX BOUNDS xy xz yz ff");
  EXPECT_CONTAINS(read_error(tri), "particles.0.dump:5: triclinic box");
}

TEST(DumpReader, RejectsMalformedFields)
{
  const std::string full = test::particle_dump_text(0, 3); // rows on lines 10-12
  auto with_row = [&](const std::string &row) {
    std::string text = full;
    const auto at = text.find("\n2 ") + 1;
    text.replace(at, text.find('\n', at) - at, row);
    return text;
  };
  auto e = read_error(with_row("2 1 0.001 1e-5 0.1 abc 0.3 0 0 0 0 0 0"));
  EXPECT_CONTAINS(e, "particles.0.dump:11: non-numeric or out-of-range value 'abc' in column 'y'");
  e = read_error(with_row("2 1 0.001 1e-5 0.1 0.2 0.3 nan 0 0 0 0 0"));
  EXPECT_CONTAINS(e, "particles.0.dump:11: non-finite value 'nan' in column 'vx'");
  e = read_error(with_row("2 1 0.001 1e-5 0.1 0.2 0.3 0 -inf 0 0 0 0"));
  EXPECT_CONTAINS(e, "non-finite value '-inf' in column 'vy'");
  e = read_error(with_row("2 1 0.001 1e-5 0.1 0.2 0.3 0 0 0 0 0"));
  EXPECT_CONTAINS(e, "particles.0.dump:11: expected 13 fields (id type radius");
  EXPECT_CONTAINS(e, "found 12");
  e = typed_error(with_row("2.5 1 0.001 1e-5 0.1 0.2 0.3 0 0 0 0 0 0"),
                  [](const DumpFrame &f) { to_particle_frame(f); });
  EXPECT_CONTAINS(e, "particles.0.dump:11: atom id (column 'id') = 2.5 is not an integer >= 1");
  e = typed_error(with_row("1 1 0.001 1e-5 0.1 0.2 0.3 0 0 0 0 0 0"),
                  [](const DumpFrame &f) { to_particle_frame(f); });
  EXPECT_CONTAINS(e, "particles.0.dump:11: atom id 1 appears twice in the frame (also on line 10)");
  e = typed_error(with_row("2 0 0.001 1e-5 0.1 0.2 0.3 0 0 0 0 0 0"),
                  [](const DumpFrame &f) { to_particle_frame(f); });
  EXPECT_CONTAINS(e, "particles.0.dump:11: atom type (column 'type') = 0 is not an integer >= 1");
  // more rows than announced
  e = read_error(full + "4 1 0.001 1e-5 0.1 0.2 0.3 0 0 0 0 0 0\n");
  EXPECT_CONTAINS(e, "particles.0.dump:13: expected the next frame's 'ITEM: TIMESTEP'");
  EXPECT_CONTAINS(e, "more rows than the frame at line 1 (timestep 0) announced, 3 atoms?");
  // header values
  std::string bad = full;
  bad.replace(bad.find("\n0\n") + 1, 1, "zero");
  EXPECT_CONTAINS(read_error(bad), "particles.0.dump:2: expected an integer timestep");
  bad = full;
  bad.replace(bad.find("\n3\n") + 1, 1, "-3");
  EXPECT_CONTAINS(read_error(bad), "particles.0.dump:4: expected a number of ATOMS >= 0");
  bad = full;
  bad.replace(bad.find("ITEM: ATOMS"), 11, "ITEM: ENTRIES");
  EXPECT_CONTAINS(read_error(bad), "particles.0.dump:9: expected 'ITEM: ATOMS <columns>'");
  // time order
  e = read_error(full + test::particle_dump_text(0, 3));
  EXPECT_CONTAINS(e, "particles.0.dump:14: timestep 0 does not follow the previous frame's 0");
}

TEST(DumpReader, RejectsWrongColumns)
{
  std::string text =
      test::dump_header(0, 1, "ATOMS", "id type x y z vx vy vz") + "1 1 0 0 0 0 0 0\n";
  auto e = typed_error(text, [](const DumpFrame &f) { to_particle_frame(f); });
  EXPECT_CONTAINS(e, "particles.0.dump:1: particle dump without the columns radius mass omegax "
                     "omegay omegaz (it has: id type x y z vx vy vz");

  auto contact_error = [](const std::string &columns, const std::string &row) {
    return typed_error(
        test::dump_header(0, 1, "ENTRIES", columns) + row + "\n",
        [](const DumpFrame &f) { to_contact_frame(f); }, "contacts.0.dump");
  };
  const std::string row15 = "1 2 1 2 3 4 5 6 7 8 9 10 2 12 -13";
  e = contact_error("c_pid[1] c_pid[2] c_pf[1] c_pf[2] c_pf[3]", "1 2 3 4 5");
  EXPECT_CONTAINS(e, "contacts.0.dump:1: contact dump with 5 columns");
  EXPECT_CONTAINS(e, "expected 15: patom1 patom2 dist dx dy dz fx fy fz p1 p2 p3 p13 p14 p15");
  e = contact_error("c_pid[1] c_pid[2] c_pf[1] c_pf[3] c_pf[2] c_pf[4] c_pf[5] c_pf[6] c_pf[7] "
                    "c_pf[8] c_pf[9] c_pf[10] c_pf[11] c_pf[12] c_pf[13]",
                    row15);
  EXPECT_CONTAINS(e, "contact dump column 4 is 'c_pf[3]', expected 'dx' or c_<pair/local>[2]");
  e = contact_error("patom1 patom2 dist dx dy dz fx fy fz p1 p2 p3 p14 p13 p15", row15);
  EXPECT_CONTAINS(e, "column 13 is 'p14', expected 'p13'");
  e = contact_error("c_pid[1] c_pid[2] c_pf[1] c_pf[2] c_pf[3] c_pf[4] c_pf[5] c_pf[6] c_pf[7] "
                    "c_pf[8] c_pf[9] c_pf[10] c_other[11] c_pf[12] c_pf[13]",
                    row15);
  EXPECT_CONTAINS(e, "column 13 is 'c_other[11]'");
  e = contact_error(test::kContactColumns, "1 2 1 2 3 4 5 6 7 8 9 10 5 12 -13");
  EXPECT_CONTAINS(e, "contacts.0.dump:10: contact branch (p13, column 'c_pf[11]') = 5 is not one "
                     "of 0-4");
  e = contact_error(test::kContactColumns, "0 2 1 2 3 4 5 6 7 8 9 10 2 12 -13");
  EXPECT_CONTAINS(e, "contacts.0.dump:10: patom1 (column 'c_pid[1]') = 0 is not an integer >= 1");
}

TEST(DumpReader, MissingFileIsNamed)
{
  try {
    read_dump_file("/nonexistent/particles.0.dump");
    FAIL() << "no exception";
  } catch (const std::runtime_error &e) {
    EXPECT_CONTAINS(e.what(), "/nonexistent/particles.0.dump: cannot open dump file");
  }
}

} // namespace
} // namespace splitbottom
