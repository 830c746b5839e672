#pragma once

// Reading back the JSON files the analysis wrote: errors name the file and the entry. Private to
// the library.

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace splitbottom::detail {

inline nlohmann::json read_json(const std::filesystem::path &path)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", path.string()));
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception &e) {
    throw std::runtime_error(fmt::format("{}: not JSON: {}", path.string(), e.what()));
  }
}

// The entry `key` of `j` as a double; throws naming the file and the key.
inline double json_number(const nlohmann::json &j, const std::string &key,
                          const std::filesystem::path &file)
{
  if (!j.is_object() || !j.contains(key) || !j[key].is_number())
    throw std::runtime_error(fmt::format("{}: no number '{}'", file.string(), key));
  return j[key].get<double>();
}

} // namespace splitbottom::detail
