#pragma once

// CSV form of a Profile: a header naming the columns r, z, omega, sigma (any order, extra columns
// ignored), one sample per line, '#' starts a comment. Units: r and z in m, omega and sigma
// dimensionless.

#include "splitbottom/core/profile.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>

namespace splitbottom {

// Throw std::runtime_error("<source>:<line>: <problem>") on any malformed input: missing or
// duplicate columns, non-numeric or non-finite fields, truncated or over-long lines, sigma <= 0,
// empty input or a header without data.
Profile read_profile_csv(const std::filesystem::path &path);
Profile parse_profile_csv(std::istream &in, const std::string &source_name);

// Writes the header "r,z,omega,sigma" and one line per sample at full double precision.
// Lines in `comment` are written first, each prefixed with "# ".
void write_profile_csv(std::ostream &out, const Profile &profile, const std::string &comment = {});
void write_profile_csv(const std::filesystem::path &path, const Profile &profile,
                       const std::string &comment = {});

} // namespace splitbottom
